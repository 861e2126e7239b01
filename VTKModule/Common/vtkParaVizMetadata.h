// ParaViz: the decomposition metadata that ParaViz's partitioning and readers attach to their
// output (as field data) and that the ParaViz Render View reads. Header-only, one contract.
//
// Field data arrays (all present or none):
//   "ParaVizGridDimensions"  vtkIntArray, 3 values: Px Py Pz (0 0 0 for a bisection)
//   "ParaVizBox"             vtkIntArray, 1 value: the box this rank owns (i + Px*(j + Py*k) in
//                            a grid, the leaf's box number in a bisection)
//   "ParaVizCutsX|Y|Z"       vtkDoubleArray, P_a + 1 increasing cut positions per axis (grid)
//   "ParaVizBisection"       vtkDoubleArray (bisection, instead of the cuts): the domain
//                            xmin xmax ymin ymax zmin zmax, then per node of the tree (node 0 the
//                            root) axis split low high box; axis -1 for a leaf
//                            (paraviz::Decomposition::Pack without its leading kind)
//   "ParaVizCell"            vtkDoubleArray, 12 values (optional, a grid only): the cuts are
//                            fractional coordinates of the parallelepiped cell with this corner
//                            (3 values) and these edge vectors A, B, C (3 x 3 values), a
//                            triclinic simulation box: x = corner + f0 A + f1 B + f2 C
//   "ParaVizGhostWidth"      vtkDoubleArray, 1 value: how far (world units) this rank's geometry
//                            may reach beyond its box (the largest sphere radius); 0 if unknown
//
// Ghost statistics (optional, of the data update that made the ghosts; the ParaViz Render View
// reports them per frame as ghost_atoms and ghost_exchange_s):
//   "ParaVizGhostAtoms"            vtkIdTypeArray, 1 value: ghost copies this rank holds
//   "ParaVizGhostExchangeSeconds"  vtkDoubleArray, 1 value: wall time of the exchange that
//                                  brought them (owned and ghost atoms, one all-to-all)
//
// Text (optional, vtkStringArray, 1 value): "ParaVizNotPartitioned" (why there is no
// decomposition metadata), "ParaVizReadError" (why a reader's output is empty).
#ifndef vtkParaVizMetadata_h
#define vtkParaVizMetadata_h

#include "Decomposition.h"

#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include <string>

namespace paraviz
{
namespace metadata
{
// The field data arrays' names (the table above).
inline constexpr char GridName[] = "ParaVizGridDimensions";
inline constexpr char BoxName[] = "ParaVizBox";
inline const char* CutsName(int axis)
{
  static const char* names[3] = { "ParaVizCutsX", "ParaVizCutsY", "ParaVizCutsZ" };
  return names[axis];
}
inline constexpr char GhostWidthName[] = "ParaVizGhostWidth";
inline constexpr char BisectionName[] = "ParaVizBisection";
inline constexpr char CellName[] = "ParaVizCell";
inline constexpr char GhostAtomsName[] = "ParaVizGhostAtoms";
inline constexpr char GhostExchangeSecondsName[] = "ParaVizGhostExchangeSeconds";
/// Optional: why the producer could give no decomposition metadata (vtkStringArray, 1 value),
/// e.g. the in situ adaptor for a triclinic box; the ParaViz Render View names it when it falls
/// back to depth compositing.
inline constexpr char NotPartitionedName[] = "ParaVizNotPartitioned";

/// Attaches `text` as the one value of the string array `name` (replacing an older one).
inline void AttachText(vtkDataObject* data, const char* name, const std::string& text)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(text);
  data->GetFieldData()->AddArray(array);
}

/// The text attached by AttachText under `name`, or "" when there is none.
inline std::string ReadText(vtkDataObject* data, const char* name)
{
  vtkFieldData* fd = data ? data->GetFieldData() : nullptr;
  auto* text = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  return text && text->GetNumberOfValues() > 0 ? text->GetValue(0) : std::string();
}

/// Attaches the reason (replacing an older one).
inline void AttachNotPartitioned(vtkDataObject* data, const std::string& reason)
{
  AttachText(data, NotPartitionedName, reason);
}

/// The reason attached by AttachNotPartitioned, or "" when there is none.
inline std::string ReadNotPartitioned(vtkDataObject* data)
{
  return ReadText(data, NotPartitionedName);
}

/// Optional: the error of the read that left this output empty (vtkStringArray, 1 value). The
/// ParaViz readers attach it when a step fails; the ParaViz Render View reports it per frame as
/// input_error, so that a failed step shows as such and not as an empty scene.
inline constexpr char ReadErrorName[] = "ParaVizReadError";

/// Attaches the ghost statistics of this rank to `data`'s field data (replacing older ones).
inline void AttachGhostStatistics(vtkDataObject* data, vtkIdType ghosts, double seconds)
{
  vtkNew<vtkIdTypeArray> count;
  count->SetName(GhostAtomsName);
  count->SetNumberOfValues(1);
  count->SetValue(0, ghosts);
  data->GetFieldData()->AddArray(count);
  vtkNew<vtkDoubleArray> time;
  time->SetName(GhostExchangeSecondsName);
  time->SetNumberOfValues(1);
  time->SetValue(0, seconds);
  data->GetFieldData()->AddArray(time);
}

/// Reads the ghost statistics back; false (outputs untouched) when `data` has none.
inline bool ReadGhostStatistics(vtkDataObject* data, vtkIdType& ghosts, double& seconds)
{
  vtkFieldData* fd = data ? data->GetFieldData() : nullptr;
  auto* count = fd ? vtkIdTypeArray::SafeDownCast(fd->GetAbstractArray(GhostAtomsName)) : nullptr;
  auto* time =
    fd ? vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(GhostExchangeSecondsName)) : nullptr;
  if (!count || !time || count->GetNumberOfValues() != 1 || time->GetNumberOfValues() != 1)
  {
    return false;
  }
  ghosts = count->GetValue(0);
  seconds = time->GetValue(0);
  return true;
}

/// Attaches the decomposition and this rank's box to `data`'s field data.
inline void Attach(vtkDataObject* data, const Decomposition& d, int box, double ghostWidth = 0.0)
{
  vtkFieldData* fd = data->GetFieldData();
  vtkNew<vtkIntArray> grid;
  grid->SetName(GridName);
  grid->SetNumberOfValues(3);
  for (int a = 0; a < 3; ++a)
  {
    grid->SetValue(a, d.GetDims()[a]);
  }
  fd->AddArray(grid);
  vtkNew<vtkIntArray> boxArray;
  boxArray->SetName(BoxName);
  boxArray->SetNumberOfValues(1);
  boxArray->SetValue(0, box);
  fd->AddArray(boxArray);
  for (int a = 0; a < 3 && !d.IsGrid(); ++a)
  {
    fd->RemoveArray(CutsName(a));
  }
  if (!d.IsGrid())
  {
    const std::vector<double> packed = d.Pack();
    vtkNew<vtkDoubleArray> tree;
    tree->SetName(BisectionName);
    tree->SetNumberOfValues(static_cast<vtkIdType>(packed.size()) - 1);
    for (size_t i = 1; i < packed.size(); ++i)
    {
      tree->SetValue(static_cast<vtkIdType>(i - 1), packed[i]);
    }
    fd->AddArray(tree);
  }
  else
  {
    fd->RemoveArray(BisectionName);
  }
  fd->RemoveArray(CellName);
  if (d.HasCell())
  {
    vtkNew<vtkDoubleArray> cell;
    cell->SetName(CellName);
    cell->SetNumberOfValues(12);
    for (int k = 0; k < 3; ++k)
    {
      cell->SetValue(k, d.GetCellOrigin()[k]);
      for (int e = 0; e < 3; ++e)
      {
        cell->SetValue(3 + 3 * e + k, d.GetCellEdges()[e][k]);
      }
    }
    fd->AddArray(cell);
  }
  for (int a = 0; a < 3 && d.IsGrid(); ++a)
  {
    vtkNew<vtkDoubleArray> cuts;
    cuts->SetName(CutsName(a));
    const auto& c = d.GetCuts(a);
    cuts->SetNumberOfValues(static_cast<vtkIdType>(c.size()));
    for (size_t i = 0; i < c.size(); ++i)
    {
      cuts->SetValue(static_cast<vtkIdType>(i), c[i]);
    }
    fd->AddArray(cuts);
  }
  vtkNew<vtkDoubleArray> ghost;
  ghost->SetName(GhostWidthName);
  ghost->SetNumberOfValues(1);
  ghost->SetValue(0, ghostWidth);
  fd->AddArray(ghost);
}

/// Reads the metadata back. Returns false (and leaves the outputs alone) when it is absent or
/// inconsistent.
inline bool Read(vtkDataObject* data, Decomposition& d, int& box, double* ghostWidth = nullptr)
{
  if (!data || !data->GetFieldData())
  {
    return false;
  }
  vtkFieldData* fd = data->GetFieldData();
  auto* grid = vtkIntArray::SafeDownCast(fd->GetAbstractArray(GridName));
  auto* boxArray = vtkIntArray::SafeDownCast(fd->GetAbstractArray(BoxName));
  if (!grid || grid->GetNumberOfValues() != 3 || !boxArray || boxArray->GetNumberOfValues() != 1)
  {
    return false;
  }
  Decomposition result;
  auto* tree = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(BisectionName));
  if (tree)
  {
    std::vector<double> packed{ 1.0 };
    for (vtkIdType i = 0; i < tree->GetNumberOfValues(); ++i)
    {
      packed.push_back(tree->GetValue(i));
    }
    if (!result.Unpack(packed))
    {
      return false;
    }
  }
  else
  {
    std::array<std::vector<double>, 3> cuts;
    for (int a = 0; a < 3; ++a)
    {
      auto* c = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(CutsName(a)));
      if (!c || c->GetNumberOfValues() != grid->GetValue(a) + 1)
      {
        return false;
      }
      for (vtkIdType i = 0; i < c->GetNumberOfValues(); ++i)
      {
        cuts[a].push_back(c->GetValue(i));
      }
    }
    if (!result.SetCuts(cuts))
    {
      return false;
    }
    auto* cell = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(CellName));
    if (cell)
    {
      std::array<double, 3> origin;
      std::array<std::array<double, 3>, 3> edges;
      for (int k = 0; k < 3 && cell->GetNumberOfValues() == 12; ++k)
      {
        origin[k] = cell->GetValue(k);
        for (int e = 0; e < 3; ++e)
        {
          edges[e][k] = cell->GetValue(3 + 3 * e + k);
        }
      }
      if (cell->GetNumberOfValues() != 12 || !result.SetCell(origin, edges))
      {
        return false;
      }
    }
  }
  const int b = boxArray->GetValue(0);
  if (b < 0 || b >= result.GetNumberOfBoxes())
  {
    return false;
  }
  d = result;
  box = b;
  if (ghostWidth)
  {
    auto* g = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(GhostWidthName));
    *ghostWidth = (g && g->GetNumberOfValues() == 1) ? g->GetValue(0) : 0.0;
  }
  return true;
}
} // namespace metadata
} // namespace paraviz

#endif
