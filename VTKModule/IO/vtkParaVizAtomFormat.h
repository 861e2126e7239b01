// ParaViz: one file format of vtkParaVizAtomReader (private to ParaViz::IO, not wrapped).
//
// A reader's format indexes a file and parses atom lines; vtkParaVizAtomReader does everything
// else (the index refresh, the time step, the piece share and the seek to it, the collective
// error check, the exchange and the metadata). vtkParaVizLAMMPSReader.cxx and
// vtkParaVizXYZReader.cxx each define one.
#ifndef vtkParaVizAtomFormat_h
#define vtkParaVizAtomFormat_h

#include "AtomText.h"
#include "LineScan.h"

#include <memory>
#include <string>
#include <vector>

class vtkPolyData;

namespace paraviz
{
class AtomFormat
{
public:
  /// What the reader needs to know about one indexed step.
  struct Step
  {
    /// Its time value (the steps' times increase).
    double Time = 0;
    /// Where the step's atom lines are (owned by the format's index).
    const text::LineIndex* AtomLines = nullptr;
    /// How errors name the step, e.g. "timestep 1000" or "frame 2".
    std::string Label;
    /// Domain xmin xmax ... zmax to cut (owned by the format); null: the atoms' global bounds.
    const double* Domain = nullptr;
    /// Not empty for a malformed step ("file:line: what"): the reader reports it, on every rank,
    /// when this step is the one asked for; the other steps read normally.
    std::string Error;
    /// A tilted (parallelepiped) cell, cut in its fractional coordinates: the corner (3 values),
    /// then the edge vectors A, B, C (3 x 3); owned by the format; null: cut Domain as it is.
    const double* Cell = nullptr;
  };

  virtual ~AtomFormat() = default;

  /// One rank's share of a step: the next Count atom lines of step Step of File, from Lines
  /// (positioned on the first of them; not opened when Count is 0).
  struct AtomShare
  {
    const std::string& File;
    size_t Step;
    text::LineReader& Lines;
    long long Count;
  };

  /// What went wrong ("file:line: what was expected"), and what the user should know.
  using Messages = text::IndexMessages;

  /**
   * Scans `file` (one rank calls it, no communication; the reader sends the index to the others
   * with Pack / Unpack) and fills `steps`, one per time step,
   * in increasing time (at least one; their pointers stay valid until the next IndexFile).
   * A malformed step in the middle is kept with its Step::Error; an incomplete last step (the
   * file ends inside it) is left out with a `messages.Warning` naming file and line. False with
   * `messages.Error` when no step can be found.
   */
  virtual bool IndexFile(const std::string& file, std::vector<Step>& steps, Messages& messages) = 0;

  /// The mark of the lines that the ranks' parallel scan of a plain text file records for
  /// IndexFromScan (text::ScanRange); empty (the default): the format indexes serially only.
  virtual std::string ScanMark() const { return std::string(); }
  /**
   * As IndexFile, on one rank, from the ranks' scan of the file's lines (`lines`, their marked
   * lines and checkpoints): reads only the block headers, not every line. False when the scan
   * cannot serve (anything IndexFile would report as an error or warning, lines that do not fit
   * the headers): the reader then calls IndexFile, so damaged files keep its messages.
   */
  virtual bool IndexFromScan(const std::string& file, const text::FileLines& lines,
                             std::vector<Step>& steps, Messages& messages)
  {
    (void)file;
    (void)lines;
    (void)steps;
    (void)messages;
    return false;
  }

  /// Appends the index that IndexFile built to `packer`.
  virtual void Pack(text::Packer& packer) const = 0;
  /// Replaces the index by one that Pack wrote and fills `steps` as IndexFile would have; false
  /// when `unpacker` runs out (a truncated message).
  virtual bool Unpack(text::Unpacker& unpacker, std::vector<Step>& steps) = 0;

  /**
   * Parses the lines of `share` into `atoms`, whose points (VTK_DOUBLE, share.Count of them) the
   * reader has made: the positions, and every point array the step has with share.Count tuples
   * (even when it is 0), plus the step's field data. False with `error` ("file:line: ...") on a
   * malformed line.
   */
  virtual bool ReadAtoms(const AtomShare& share, vtkPolyData* atoms, std::string& error) const = 0;
};
} // namespace paraviz

#endif
