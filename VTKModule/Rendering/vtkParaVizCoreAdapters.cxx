// ParaViz VTK adapters: what the core needs, made from VTK objects (see vtkParaVizCoreAdapters.h).
#include "vtkParaVizCoreAdapters.h"

#include "vtkParaVizMetadata.h"

#include <vtkCamera.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataSet.h>
#include <vtkSmartPointer.h>

#include <algorithm>

namespace paraviz
{
namespace layout
{
namespace
{
void AddBounds(LocalPiece& piece, const double b[6])
{
  if (!piece.HasData)
  {
    std::copy(b, b + 6, piece.Bounds);
    piece.HasData = true;
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    piece.Bounds[2 * a] = std::min(piece.Bounds[2 * a], b[2 * a]);
    piece.Bounds[2 * a + 1] = std::max(piece.Bounds[2 * a + 1], b[2 * a + 1]);
  }
}

// One leaf or plain dataset. `inherited` is metadata found on an enclosing composite dataset.
struct MetadataState
{
  bool Any = false;       // some non-empty dataset had metadata
  bool Missing = false;   // some non-empty dataset had none
  bool Conflict = false;  // two datasets disagree
  Decomposition D;
  int Box = -1;
  double Ghost = 0;
  double HashValue = 0;
};

void Note(MetadataState& st, bool has, const Decomposition& d, int box, double ghost)
{
  if (!has)
  {
    st.Missing = true;
    return;
  }
  const double h = Hash(d);
  if (!st.Any)
  {
    st.Any = true;
    st.D = d;
    st.Box = box;
    st.Ghost = ghost;
    st.HashValue = h;
    return;
  }
  if (h != st.HashValue || box != st.Box)
  {
    st.Conflict = true;
  }
  st.Ghost = std::max(st.Ghost, ghost);
}

void VisitDataSet(vtkDataSet* ds, LocalPiece& piece, MetadataState& st, bool inheritedHas,
  const Decomposition& inherited, int inheritedBox, double inheritedGhost)
{
  if (!ds || ds->GetNumberOfPoints() == 0)
  {
    return;
  }
  double b[6];
  ds->GetBounds(b);
  AddBounds(piece, b);
  Decomposition d;
  int box = -1;
  double ghost = 0;
  if (metadata::Read(ds, d, box, &ghost))
  {
    Note(st, true, d, box, ghost);
  }
  else
  {
    Note(st, inheritedHas, inherited, inheritedBox, inheritedGhost);
  }
}
} // namespace

LocalPiece Describe(const std::vector<vtkDataObject*>& data)
{
  LocalPiece piece;
  MetadataState st;
  for (vtkDataObject* obj : data)
  {
    if (!obj)
    {
      continue;
    }
    Decomposition outer;
    int outerBox = -1;
    double outerGhost = 0;
    const bool outerHas = metadata::Read(obj, outer, outerBox, &outerGhost);
    if (auto* ds = vtkDataSet::SafeDownCast(obj))
    {
      VisitDataSet(ds, piece, st, false, outer, outerBox, outerGhost);
    }
    else if (auto* cds = vtkCompositeDataSet::SafeDownCast(obj))
    {
      vtkSmartPointer<vtkCompositeDataIterator> it;
      it.TakeReference(cds->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      {
        VisitDataSet(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()), piece, st, outerHas,
          outer, outerBox, outerGhost);
      }
    }
  }
  piece.HasMetadata = st.Any && !st.Missing && !st.Conflict;
  piece.MetadataConflict = st.Conflict || (st.Any && st.Missing);
  if (st.Any)
  {
    piece.Metadata = st.D;
    piece.Box = st.Box;
    piece.GhostWidth = st.Ghost;
  }
  return piece;
}

} // namespace layout

Viewpoint ViewpointOf(vtkCamera* camera)
{
  Viewpoint viewpoint;
  if (!camera)
  {
    return viewpoint;
  }
  viewpoint.Parallel = camera->GetParallelProjection() != 0;
  double p[3], d[3];
  camera->GetPosition(p);
  camera->GetDirectionOfProjection(d);
  for (int a = 0; a < 3; ++a)
  {
    viewpoint.Position[a] = p[a];
    viewpoint.Direction[a] = d[a];
  }
  return viewpoint;
}
} // namespace paraviz
