/**
 * @class   vtkParaVizAtomReader
 * @brief   Base of the ParaViz particle readers: reads the atoms of one time step of a text file
 *          in parallel and ends with every rank holding the atoms of its own box.
 *
 * A subclass knows one file format: its constructor hands the reader a paraviz::AtomFormat
 * (vtkParaVizAtomFormat.h) with four pure virtual hooks:
 * - IndexFile: scans the whole file once and returns its steps (time value, where the atom lines
 *   are, a label for errors, the cell, or the error of a malformed step);
 * - Pack / Unpack: the index as bytes, so that rank 0 alone reads the file to index it;
 * - ReadAtoms: parses consecutive atom lines of a step into points and point arrays (and adds the
 *   step's field data).
 *
 * This class does the rest, identically for every format:
 * - RequestInformation: rank 0 (re)indexes the file when its name, size or modification time
 *   changed and broadcasts the index (collective over the controller's ranks when it is an MPI
 *   controller of several; otherwise every rank indexes itself), publishes TIME_STEPS,
 *   TIME_RANGE and CAN_HANDLE_PIECE_REQUEST. Errors name the file; rank 0 reports the index
 *   warnings.
 * - RequestData: picks the step (the last one whose time is <= the requested time) and this
 *   piece's share of its atom lines. When the piece request matches the ranks of the controller
 *   (parallel read) each rank parses about 1/P of the lines, one contiguous byte range that
 *   starts at a line the index records (so the ranks together read the step about once), one
 *   allreduce checks that every rank parsed its share (a rank that did not names the file and
 *   line, the others say that another rank failed), and one all-to-all exchange
 * (vtkParaVizPartition::Redistribute) leaves every rank with the atoms of its box of
 * paraviz::FactorGrid(P) over the union of the step's cell (if any) and the atoms' global bounds.
 * Before that exchange every atom gets its sphere radius (the float point array "radius", so it
 * travels with the atom) from TypeElements, TypeRadii, RadiusScale, the file's columns and the
 * covalent-radius table (src/io/AtomRadius.h). Any other piece request is served without
 * communication: the piece parses all lines and keeps the atoms of its box. The output has one
 * vertex cell per atom, the ParaViz decomposition metadata (vtkParaVizMetadata.h, ghost width = the
 * largest "radius"), the subclass's field data and DATA_TIME_STEP. Any error gives an empty output
 * that carries the error (field data "ParaVizReadError", the view's input_error statistic) and
 * returns success, so that what is downstream shows the failed step empty instead of the last one.
 * With ReadAhead, a rank's share of the next step is parsed on a thread of its own while the
 * step renders, and the request for it starts at the exchange (see SetReadAhead).
 *
 * The radius of an atom, first rule that applies, times RadiusScale: (1) TypeRadii's entry for
 * its type; (2) the file's own `radius` column; (3) its element's radius (TypeRadii's entry for
 * the symbol, else the element's covalent radius, Cordero et al. 2008), the element coming from
 * an `element` / `atomic_number` column or the XYZ species, else from TypeElements by type;
 * (4) 1.0. When the user gave a type map and some types fall to (4), rank 0 warns once, naming
 * them. A property that cannot be parsed is an error naming it and the token (empty output).
 */
#ifndef vtkParaVizAtomReader_h
#define vtkParaVizAtomReader_h

#include "ParaVizIOModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for FirstLineLooksRight, LastRadiusWarning, LastReadWarning

class vtkMultiProcessController;
#ifndef __VTK_WRAP__
namespace paraviz
{
class AtomFormat;
namespace radius
{
class Rules;
}
}
#endif

class PARAVIZIO_EXPORT vtkParaVizAtomReader : public vtkPolyDataAlgorithm
{
public:
  vtkAbstractTypeMacro(vtkParaVizAtomReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /// The controller used for parallel reads (default: the global controller).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /// The element of each atom type, e.g. "1:Al 2:O" (blank-, comma- or semicolon-separated
  /// type:symbol pairs; default empty). Used for atoms whose element the file does not give.
  vtkSetStringMacro(TypeElements);
  vtkGetStringMacro(TypeElements);
  ///@}

  ///@{
  /// Radius overrides by type and/or by element symbol, e.g. "1:1.2 2:0.7" or "O:0.7"
  /// (positive numbers; default empty: the covalent radii).
  vtkSetStringMacro(TypeRadii);
  vtkGetStringMacro(TypeRadii);
  ///@}

  ///@{
  /// Multiplies every radius (positive; default 1).
  vtkSetMacro(RadiusScale, double);
  vtkGetMacro(RadiusScale, double);
  ///@}

  ///@{
  /**
   * How the read atoms are cut into the pieces' boxes (vtkParaVizPartition's Balance): 0
   * Uniform (default: FactorGrid(pieces) of equal boxes), 1 Slabs (that grid with equal atoms
   * per slab), 2 Bisection (a k-d tree with equal atoms per piece). Other values: Uniform.
   */
  vtkSetClampMacro(Balance, int, 0, 2);
  vtkGetMacro(Balance, int);
  ///@}

  ///@{
  /**
   * Read ahead: after handing out a step, this rank parses its share of the next one (the one
   * before after a step back: playing backwards) on a thread of its own while the step renders,
   * and the request for it takes what was parsed; only the exchange, which is collective, is
   * left for the request. A request for another step, another setting or a changed file drops
   * it (src/io/ReadAhead.h). It costs one parsed share of memory and pays only where the thread
   * has a CPU the render leaves free. 0 Off, 1 On, 2 Automatic (default): on when this rank may
   * run on at least 2 CPUs and on more CPUs than its node has ranks (paraviz::io::
   * ReadAheadHasACpu; decided at the first read, collectively in a parallel read). A rank bound
   * to one core that renders on a GPU has its core free during the render: set On there
   * (docs/benchmarks.md, "Playback").
   */
  vtkSetClampMacro(ReadAhead, int, 0, 2);
  vtkGetMacro(ReadAhead, int);
  ///@}

  /// Whether this rank's last read started a read-ahead (ReadAhead On, or Automatic and the
  /// thread has a CPU, and a next step to read).
  vtkGetMacro(ReadingAhead, vtkTypeBool);

  ///@{
  /// This rank's parse of the last step read (the seconds its share took to parse, wherever it
  /// was parsed), the seconds the request waited for the read-ahead's thread (0 when it was done
  /// or not used) and the steps taken from the read-ahead since the reader was made.
  vtkGetMacro(LastParseSeconds, double);
  vtkGetMacro(LastReadAheadWaitSeconds, double);
  vtkGetMacro(StepsReadAhead, vtkTypeInt64);
  ///@}

  /// Number of time steps found by the last RequestInformation (0 before or on error).
  int GetNumberOfTimeSteps();

  ///@{
  /// This rank's read counters. BytesReadForIndex: all bytes it read to index files, since the
  /// reader was made (one index per file, not per time step): in a scan its byte range (plus
  /// the block headers on rank 0), in a serial index pass the file on rank 0 and 0 on the
  /// others. BytesReadForStep: bytes it read from the file in the last RequestData (its byte
  /// range of the step).
  /// StepBytes: the size of that step's atom lines.
  vtkGetMacro(BytesReadForIndex, vtkTypeInt64);
  vtkGetMacro(BytesReadForStep, vtkTypeInt64);
  vtkGetMacro(StepBytes, vtkTypeInt64);
  ///@}

  /// Steps read from the file since the reader was made. A re-execution for the step, pieces
  /// and settings of the last successful read (the executive runs the reader again when only
  /// the form of the request changed, e.g. an update without a time step and then one at that
  /// step's time) hands out that read again and does not count.
  vtkGetMacro(StepsRead, vtkTypeInt64);

  /// Whether the last index was made from the ranks' scans of their byte ranges of the file (a
  /// plain text LAMMPS dump whose lines fit its headers; on one rank, one range) rather than by
  /// the serial pass that reads every line (gzip, XYZ, damaged files).
  bool GetIndexedFromScan() const;

protected:
  vtkParaVizAtomReader();
  ~vtkParaVizAtomReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

#ifndef __VTK_WRAP__
  /// The subclass's format (its constructor sets it; the reader owns it).
  void SetFormat(std::unique_ptr<paraviz::AtomFormat> format);

  /// For the subclasses' CanReadFile: 1 when the first non-blank line of `filename` satisfies
  /// `looksRight`, else 0 (also when it cannot be read).
  static int FirstLineLooksRight(const char* filename, bool (*looksRight)(const std::string& line));
#endif

  char* FileName = nullptr;
  char* TypeElements = nullptr;
  char* TypeRadii = nullptr;
  double RadiusScale = 1.0;
  int Balance = 0;
  vtkMultiProcessController* Controller = nullptr;
  vtkTypeInt64 BytesReadForIndex = 0; ///< this rank's bytes read to index the file
  vtkTypeInt64 BytesReadForStep = 0;  ///< this rank's bytes read for the last step
  vtkTypeInt64 StepBytes = 0;         ///< the last step's size in the file
  vtkTypeInt64 StepsRead = 0;         ///< steps read from the file (not handed out again)
  int ReadAhead = 2;
  vtkTypeBool ReadingAhead = 0;
  vtkTypeInt64 StepsReadAhead = 0; ///< steps taken from the read-ahead
  double LastParseSeconds = 0;
  double LastReadAheadWaitSeconds = 0;

private:
  vtkParaVizAtomReader(const vtkParaVizAtomReader&) = delete;
  void operator=(const vtkParaVizAtomReader&) = delete;

#ifndef __VTK_WRAP__
  /// Parses TypeElements, TypeRadii and RadiusScale into `rules`; false (vtkErrorMacro naming
  /// the property and the token, also in `error`) when one cannot be parsed.
  bool ParseRadiusRules(paraviz::radius::Rules& rules, std::string& error);
  /// Piece 0 warns once about the types that fell to the default radius: `missing` (this rank's
  /// share `local`'s) and the other ranks'. Collective over `parallel` when it is not null.
  void WarnAboutRadii(vtkPolyData* local, const std::string& missing,
                      const paraviz::radius::Rules& rules, vtkMultiProcessController* parallel,
                      int piece);
  /// Starts parsing the lines [first, last) of step `step` (this piece's share) on the
  /// read-ahead's thread, for piece `piece` of `pieces` and the reader's settings now.
  void StartReadAhead(size_t step, long long first, long long last, int piece, int pieces,
                      const paraviz::radius::Rules& rules);
#endif

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
  /// The last radius warning, not repeated for every time step.
  std::string LastRadiusWarning;
  /// The last read's warning with its file and step: said once, on piece 0.
  std::string LastReadWarning;
};

#endif
