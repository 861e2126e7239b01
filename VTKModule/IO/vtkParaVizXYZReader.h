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
 * Every atom gets a sphere radius (float point array `radius`) as vtkParaVizAtomReader says: the
 * species' covalent radius by default (`TypeElements` by type for species that are not element
 * symbols; `TypeRadii`, a `radius:R:1` property and `RadiusScale` as documented there).
 *
 * Parallel reading, indexing and errors as in vtkParaVizAtomReader: the domain is the bounding
 * box of the lattice cell (origin 0) when there is a Lattice, else the global bounds of the atoms.
 */
#ifndef vtkParaVizXYZReader_h
#define vtkParaVizXYZReader_h

#include "ParaVizIOModule.h" // for export macro
#include "vtkParaVizAtomReader.h"

class PARAVIZIO_EXPORT vtkParaVizXYZReader : public vtkParaVizAtomReader
{
public:
  static vtkParaVizXYZReader* New();
  vtkTypeMacro(vtkParaVizXYZReader, vtkParaVizAtomReader);

  /**
   * Whether the file is XYZ text (paraviz::text::LooksLikeXYZ on its first 64 KiB): a count
   * line, a comment line and an atom line `species x y z ...` (or any columns after an extended
   * XYZ comment). Binary files and PLOT3D ASCII grids (which also use *.xyz) are not. ParaView's
   * reader factory calls it to decide whether to offer this reader for a file.
   */
  static int CanReadFile(const char* filename);

protected:
  vtkParaVizXYZReader();
  ~vtkParaVizXYZReader() override = default;

private:
  vtkParaVizXYZReader(const vtkParaVizXYZReader&) = delete;
  void operator=(const vtkParaVizXYZReader&) = delete;
};

#endif
