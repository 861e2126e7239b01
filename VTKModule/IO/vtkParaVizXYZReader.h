/**
 * @class   vtkParaVizXYZReader
 * @brief   Reads XYZ and extended XYZ files (atoms as points) already partitioned for ParaViz.
 *
 * A file is a sequence of frames (each one ParaView time step): a line with the number of atoms
 * N, a comment line, then N atom lines.
 *
 * - Plain XYZ (no `Properties=` in the comment): `species x y z [more columns]`; extra columns
 *   become double arrays named `column5`, `column6`, ... (1-based column numbers).
 * - Extended XYZ: the comment holds key=value pairs (values may be double-quoted), e.g.
 *   `Lattice="a1 a2 a3 b1 b2 b3 c1 c2 c3" Properties=species:S:1:pos:R:3:vel:R:3:id:I:1`.
 *   `pos` (R:3) becomes the points (required). R columns become double arrays, I columns int
 *   arrays (`id` as vtkIdTypeArray), L columns (T/F) int arrays, with as many components as the
 *   count in the property; S columns other than the species are skipped with a warning.
 *
 * The species column (the first S column, normally `species`) becomes two point arrays:
 * `type` (1, 2, ... in order of first appearance of the symbol in the file) and `atomic_number`
 * (0 for symbols that are not elements). Field data `ParaVizSpecies` (vtkStringArray) lists the
 * symbols, entry t-1 being type t. `Lattice` (9 doubles) is kept in field data when present.
 *
 * Time values: the `Time=` key when every frame has one and they increase, else the frame index.
 *
 * Parallel reading and decomposition as in vtkParaVizLAMMPSReader: the domain is the bounding box
 * of the lattice cell (origin 0) when there is a Lattice, else the global bounds of the atoms.
 * Malformed input gives an error naming the file, the line and what was expected, and an empty
 * output.
 */
#ifndef vtkParaVizXYZReader_h
#define vtkParaVizXYZReader_h

#include "ParaVizIOModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkMultiProcessController;

class PARAVIZIO_EXPORT vtkParaVizXYZReader : public vtkPolyDataAlgorithm
{
public:
  static vtkParaVizXYZReader* New();
  vtkTypeMacro(vtkParaVizXYZReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The XYZ / extended XYZ file.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /// The controller used for parallel reads (default: the global controller).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Number of frames found by the last RequestInformation (0 before or on error).
  int GetNumberOfTimeSteps();

  /// Whether the file looks like XYZ (its first non-blank line is one integer).
  static int CanReadFile(const char* filename);

protected:
  vtkParaVizXYZReader();
  ~vtkParaVizXYZReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkParaVizXYZReader(const vtkParaVizXYZReader&) = delete;
  void operator=(const vtkParaVizXYZReader&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
