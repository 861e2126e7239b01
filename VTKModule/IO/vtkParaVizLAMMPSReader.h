/**
 * @class   vtkParaVizLAMMPSReader
 * @brief   Reads LAMMPS text dump files (atoms as points) already partitioned for ParaViz.
 *
 * Reads `dump atom` / `dump custom` text files: blocks of `ITEM: TIMESTEP`,
 * `ITEM: NUMBER OF ATOMS`, `ITEM: BOX BOUNDS` (orthogonal, or triclinic with `xy xz yz`) and
 * `ITEM: ATOMS <columns>`; other items (e.g. `ITEM: TIME`, `ITEM: UNITS`) are skipped.
 * Each block is one ParaView time step; the time value is the LAMMPS timestep number.
 *
 * Columns, in any order:
 * - positions: `x y z`, else `xu yu zu` (unwrapped), else `xs ys zs` (scaled, multiplied by the
 *   box, triclinic tilt included), else `xsu ysu zsu`. The first complete triple found in that
 *   order is the points; any other triple is kept as ordinary arrays.
 * - every other column becomes a 1-component point array named after it: `id`, `mol` as
 *   vtkIdTypeArray; `type`, `proc`, `procp1`, `ix`, `iy`, `iz` and custom integer properties
 *   `i_<name>` as vtkIntArray (integer values required); `element` (symbols) as vtkIntArray
 *   of atomic numbers; all others vtkDoubleArray.
 *
 * Field data: `LAMMPSTimestep`, `LAMMPSBox` (xlo xhi ylo yhi zlo zhi of the cell),
 * `LAMMPSTilt` (xy xz yz; zeros for orthogonal boxes), `LAMMPSBoundary` (e.g. "pp pp pp"), plus
 * the ParaViz decomposition metadata (vtkParaVizMetadata.h).
 *
 * Parallel reading: when the piece request matches the ranks of the global controller, each rank
 * parses 1/P of the atom lines of the requested step, then one all-to-all exchange leaves every
 * rank with the atoms of its box on paraviz::FactorGrid(P) over the axis-aligned bounding box of
 * the cell (atoms outside, e.g. unwrapped ones, go to the nearest box). Any other piece request
 * is served without communication: the piece parses all atoms and keeps those of its box.
 *
 * The file is indexed once per file name (every rank scans it for the step offsets, so there is
 * no collective in RequestInformation). Malformed input gives an error naming the file, the line
 * and what was expected, and an empty output.
 */
#ifndef vtkParaVizLAMMPSReader_h
#define vtkParaVizLAMMPSReader_h

#include "ParaVizIOModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkMultiProcessController;

class PARAVIZIO_EXPORT vtkParaVizLAMMPSReader : public vtkPolyDataAlgorithm
{
public:
  static vtkParaVizLAMMPSReader* New();
  vtkTypeMacro(vtkParaVizLAMMPSReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The dump file.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /// The controller used for parallel reads (default: the global controller).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Number of time steps found by the last RequestInformation (0 before or on error).
  int GetNumberOfTimeSteps();

  /// Whether the file looks like a LAMMPS text dump (its first line is an `ITEM:` line).
  static int CanReadFile(const char* filename);

protected:
  vtkParaVizLAMMPSReader();
  ~vtkParaVizLAMMPSReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkParaVizLAMMPSReader(const vtkParaVizLAMMPSReader&) = delete;
  void operator=(const vtkParaVizLAMMPSReader&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
