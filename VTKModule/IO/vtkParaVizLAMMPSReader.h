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
 * Every atom gets a sphere radius (float point array `radius`) as vtkParaVizAtomReader says:
 * from `TypeRadii`, a `radius` column, the element (an `element` column, an `atomic_number`
 * column, else `TypeElements` by `type`) and the covalent-radius table, times `RadiusScale`.
 *
 * Parallel reading, indexing and errors as in vtkParaVizAtomReader; the domain is the
 * axis-aligned bounding box of the cell (atoms outside, e.g. unwrapped ones, go to the nearest
 * box).
 */
#ifndef vtkParaVizLAMMPSReader_h
#define vtkParaVizLAMMPSReader_h

#include "ParaVizIOModule.h" // for export macro
#include "vtkParaVizAtomReader.h"

class PARAVIZIO_EXPORT vtkParaVizLAMMPSReader : public vtkParaVizAtomReader
{
public:
  static vtkParaVizLAMMPSReader* New();
  vtkTypeMacro(vtkParaVizLAMMPSReader, vtkParaVizAtomReader);

  /// Whether the file looks like a LAMMPS text dump (its first line is an `ITEM:` line).
  static int CanReadFile(const char* filename);

protected:
  vtkParaVizLAMMPSReader();
  ~vtkParaVizLAMMPSReader() override = default;

private:
  vtkParaVizLAMMPSReader(const vtkParaVizLAMMPSReader&) = delete;
  void operator=(const vtkParaVizLAMMPSReader&) = delete;
};

#endif
