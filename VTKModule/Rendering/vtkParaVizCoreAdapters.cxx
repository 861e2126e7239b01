// ParaViz VTK adapters: what the core needs, made from VTK objects (see vtkParaVizCoreAdapters.h).
#include "vtkParaVizCoreAdapters.h"

#include "LocalOrigin.h"
#include "vtkParaVizMetadata.h"
#include "vtkParaVizSphereMapper.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkFloatArray.h>
#include <vtkMapper.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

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
  bool Any = false;      // some non-empty dataset had metadata
  bool Missing = false;  // some non-empty dataset had none
  bool Conflict = false; // two datasets disagree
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
    if (piece.NotPartitioned.empty())
    {
      piece.NotPartitioned = metadata::ReadNotPartitioned(obj);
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

namespace paraviz
{
namespace
{
/// The largest |f(x)| over x in [lo, hi]: f is monotone between its nodes, so the ends and the
/// nodes inside bound it.
double MaxAbsOver(vtkPiecewiseFunction* f, double lo, double hi)
{
  double m = std::max(std::abs(f->GetValue(lo)), std::abs(f->GetValue(hi)));
  const double* nodes = f->GetDataPointer(); // x0 y0 x1 y1 ...
  for (int i = 0, n = f->GetSize(); i < n; ++i)
  {
    if (nodes[2 * i] >= lo && nodes[2 * i] <= hi)
    {
      m = std::max(m, std::abs(nodes[2 * i + 1]));
    }
  }
  return m;
}

/// The range [lo, hi] of a component of the named point array over a dataset or composite's
/// leaves; false when no leaf has it.
bool PointValueRange(vtkDataObject* data, const char* name, int component, double range[2])
{
  bool found = false;
  auto visit = [&](vtkDataSet* ds)
  {
    vtkDataArray* a = ds ? ds->GetPointData()->GetArray(name) : nullptr;
    if (a && a->GetNumberOfTuples() > 0)
    {
      double r[2];
      a->GetRange(r, std::min(std::max(component, 0), a->GetNumberOfComponents() - 1));
      range[0] = found ? std::min(range[0], r[0]) : r[0];
      range[1] = found ? std::max(range[1], r[1]) : r[1];
      found = true;
    }
  };
  paraviz::ForEachDataSet(data, visit);
  return found;
}

/// Grows `rect` (in pixels, floating point) by the projection of the 8 corners of `b`; false
/// when a corner lies on or behind the eye plane.
bool AddProjectedBox(const double b[6], vtkMatrix4x4* worldToClip, int width, int height,
                     double rect[4])
{
  for (int c = 0; c < 8; ++c)
  {
    const double p[4] = { b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)], 1.0 };
    double q[4];
    worldToClip->MultiplyPoint(p, q);
    if (q[3] <= 1e-12)
    {
      return false;
    }
    const double x = 0.5 * (q[0] / q[3] + 1.0) * width;
    const double y = 0.5 * (q[1] / q[3] + 1.0) * height;
    rect[0] = std::min(rect[0], x);
    rect[1] = std::min(rect[1], y);
    rect[2] = std::max(rect[2], x);
    rect[3] = std::max(rect[3], y);
  }
  return true;
}
} // namespace

double PointGaussianReach(vtkPointGaussianMapper* mapper)
{
  double scale = 1;
  double range[2];
  if (mapper->GetScaleArray() && mapper->GetScaleArray()[0] &&
      PointValueRange(mapper->GetInputDataObject(0, 0), mapper->GetScaleArray(),
                      mapper->GetScaleArrayComponent(), range))
  {
    scale = mapper->GetScaleFunction() ? MaxAbsOver(mapper->GetScaleFunction(), range[0], range[1])
                                       : std::max(std::abs(range[0]), std::abs(range[1]));
  }
  return std::abs(mapper->GetScaleFactor()) * scale *
    std::max(1.0, static_cast<double>(mapper->GetTriangleScale()));
}

double VisibleExtent(vtkCamera* camera)
{
  const double distance = camera->GetDistance();
  const double halfHeight = camera->GetParallelProjection()
    ? camera->GetParallelScale()
    : distance * std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2));
  return halfHeight > 0 && halfHeight < distance ? halfHeight : distance;
}

std::array<double, 3> LocalOriginOf(vtkCamera* camera, vtkActor* actor, vtkMapper* mapper)
{
  vtkPlaneCollection* planes = mapper->GetClippingPlanes();
  if (planes && planes->GetNumberOfItems() > 0)
  {
    return { { 0, 0, 0 } };
  }
  double focal[4] = { 0, 0, 0, 1 };
  camera->GetFocalPoint(focal);
  vtkNew<vtkMatrix4x4> worldToModel;
  vtkMatrix4x4::Invert(actor->GetMatrix(), worldToModel);
  double model[4];
  worldToModel->MultiplyPoint(focal, model);
  if (!(model[3] != 0))
  {
    return { { 0, 0, 0 } };
  }
  return LocalOrigin({ { model[0] / model[3], model[1] / model[3], model[2] / model[3] } },
                     VisibleExtent(camera));
}

void LocalToWorld(vtkActor* actor, const std::array<double, 3>& origin, vtkMatrix4x4* result)
{
  vtkNew<vtkMatrix4x4> shift;
  for (int a = 0; a < 3; ++a)
  {
    shift->SetElement(a, 3, origin[a]);
  }
  vtkMatrix4x4::Multiply4x4(actor->GetMatrix(), shift, result);
}

void LocalToView(vtkCamera* camera, vtkActor* actor, const std::array<double, 3>& origin,
                 vtkMatrix4x4* result)
{
  vtkNew<vtkMatrix4x4> localToWorld;
  LocalToWorld(actor, origin, localToWorld);
  vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), localToWorld, result);
}

vtkSmartPointer<vtkPoints> LocalPoints(vtkPoints* points, const std::array<double, 3>& origin)
{
  const vtkIdType n = points->GetNumberOfPoints();
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  float* out = coordinates->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    for (int a = 0; a < 3; ++a)
    {
      out[3 * i + a] = static_cast<float>(p[a] - origin[a]);
    }
  }
  auto local = vtkSmartPointer<vtkPoints>::New();
  local->SetData(coordinates);
  return local;
}

PixelRectangle DrawnRectangle(vtkRenderer* renderer, int width, int height)
{
  PixelRectangle whole;
  whole.X1 = width;
  whole.Y1 = height;
  vtkCamera* camera = renderer ? renderer->GetActiveCamera() : nullptr;
  if (!camera || width <= 0 || height <= 0)
  {
    return whole;
  }
  vtkMatrix4x4* worldToClip =
    camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1);
  double rect[4] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  double marginPixels = 2; // rasterization rounding
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator pit;
  props->InitTraversal(pit);
  while (vtkProp* prop = props->GetNextProp(pit))
  {
    if (!prop->GetVisibility())
    {
      continue;
    }
    const double* bounds = prop->GetUseBounds() ? prop->GetBounds() : nullptr;
    if (!bounds)
    {
      return whole; // draws somewhere we cannot tell
    }
    if (!vtkMath::AreBoundsInitialized(bounds))
    {
      continue; // nothing to draw
    }
    double b[6];
    std::copy(bounds, bounds + 6, b);
    if (auto* actor = vtkActor::SafeDownCast(prop))
    {
      vtkProperty* property = actor->GetProperty();
      marginPixels =
        std::max(marginPixels, 2.0 + std::max(property->GetPointSize(), property->GetLineWidth()));
      if (auto* gaussian = vtkPointGaussianMapper::SafeDownCast(actor->GetMapper()))
      {
        const double reach = PointGaussianReach(gaussian);
        for (int a = 0; a < 3; ++a)
        {
          b[2 * a] -= reach;
          b[2 * a + 1] += reach;
        }
      }
    }
    if (!AddProjectedBox(b, worldToClip, width, height, rect))
    {
      return whole;
    }
  }
  PixelRectangle r;
  if (rect[0] > rect[2])
  {
    return r; // no visible prop with data
  }
  const auto clamp = [](double v, int hi)
  { return static_cast<int>(std::min(std::max(v, 0.0), static_cast<double>(hi))); };
  r.X0 = clamp(std::floor(rect[0] - marginPixels), width);
  r.Y0 = clamp(std::floor(rect[1] - marginPixels), height);
  r.X1 = clamp(std::ceil(rect[2] + marginPixels), width);
  r.Y1 = clamp(std::ceil(rect[3] + marginPixels), height);
  if (r.IsEmpty())
  {
    r = PixelRectangle(); // outside the frustum's sides
  }
  return r;
}

namespace
{
/**
 * Calls visit(data); when it returns false and `data` is a composite dataset, goes on with each
 * of its blocks (depth first).
 */
void VisitBlocks(vtkDataObject* data, const std::function<bool(vtkDataObject*)>& visit)
{
  if (visit(data))
  {
    return;
  }
  auto* cd = vtkCompositeDataSet::SafeDownCast(data);
  if (!cd)
  {
    return;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cd->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    VisitBlocks(it->GetCurrentDataObject(), visit);
  }
}

/// Adds the points of `data` (a dataset, or the leaves of a composite one) not yet counted.
void AddPoints(vtkDataObject* data, GhostStatistics& total, std::set<void*>& counted)
{
  VisitBlocks(data,
              [&](vtkDataObject* d)
              {
                auto* ds = vtkDataSet::SafeDownCast(d);
                if (ds && counted.insert(ds).second)
                {
                  total.Points += static_cast<std::uint64_t>(ds->GetNumberOfPoints());
                }
                return ds != nullptr;
              });
}

/**
 * Adds the ghost statistics of `data` (itself, else its leaves) to `total`, once per statistics
 * array: the representations of one pipeline (e.g. the active one and a hidden surface) deliver
 * datasets that share their field-data arrays, listed in `counted`.
 */
void AddGhostStatistics(vtkDataObject* data, GhostStatistics& total, std::set<void*>& counted)
{
  VisitBlocks(
    data,
    [&](vtkDataObject* d)
    {
      vtkIdType atoms = 0;
      double seconds = 0;
      if (!metadata::ReadGhostStatistics(d, atoms, seconds))
      {
        return false;
      }
      if (counted.insert(d->GetFieldData()->GetAbstractArray(metadata::GhostAtomsName)).second)
      {
        total.Atoms += static_cast<std::uint64_t>(std::max<vtkIdType>(atoms, 0));
        total.ExchangeSeconds = std::max(total.ExchangeSeconds, seconds);
      }
      return true;
    });
}
} // namespace

namespace
{
/// The mappers of the renderer's visible actors, in the order of its view props.
std::vector<vtkMapper*> VisibleActorMappers(vtkRenderer* renderer)
{
  std::vector<vtkMapper*> mappers;
  vtkPropCollection* props = renderer ? renderer->GetViewProps() : nullptr;
  vtkCollectionSimpleIterator pit;
  if (props)
  {
    props->InitTraversal(pit);
  }
  while (vtkProp* prop = props ? props->GetNextProp(pit) : nullptr)
  {
    auto* actor = vtkActor::SafeDownCast(prop);
    if (vtkMapper* mapper = actor && actor->GetVisibility() ? actor->GetMapper() : nullptr)
    {
      mappers.push_back(mapper);
    }
  }
  return mappers;
}
} // namespace

std::uint64_t SpheresDrawnSince(vtkRenderer* renderer, vtkMTimeType since)
{
  std::uint64_t drawn = 0;
  for (vtkMapper* mapper : VisibleActorMappers(renderer))
  {
    auto* spheres = vtkParaVizSphereMapper::SafeDownCast(mapper);
    if (spheres && spheres->GetLastRenderTime() > since)
    {
      drawn += static_cast<std::uint64_t>(spheres->GetNumberOfDrawnSpheres());
    }
  }
  return drawn;
}

GhostStatistics GhostStatisticsOf(vtkRenderer* renderer)
{
  std::vector<vtkDataObject*> data;
  for (vtkMapper* mapper : VisibleActorMappers(renderer))
  {
    if (mapper->GetNumberOfInputPorts() > 0 && mapper->GetNumberOfInputConnections(0) > 0)
    {
      data.push_back(mapper->GetInputDataObject(0, 0));
    }
  }
  return GhostStatisticsOf(data);
}

bool DrawsTranslucentGeometry(vtkRenderer* renderer)
{
  vtkPropCollection* props = renderer ? renderer->GetViewProps() : nullptr;
  vtkCollectionSimpleIterator pit;
  if (props)
  {
    props->InitTraversal(pit);
  }
  while (vtkProp* prop = props ? props->GetNextProp(pit) : nullptr)
  {
    if (prop->GetVisibility() && prop->HasTranslucentPolygonalGeometry())
    {
      return true;
    }
  }
  return false;
}

GhostStatistics GhostStatisticsOf(const std::vector<vtkDataObject*>& data)
{
  GhostStatistics total;
  std::set<void*> counted, countedPoints;
  for (vtkDataObject* d : data)
  {
    if (d)
    {
      AddGhostStatistics(d, total, counted);
      AddPoints(d, total, countedPoints);
    }
  }
  return total;
}
//------------------------------------------------------------------------------
void ForEachDataSet(vtkDataObject* data, const std::function<void(vtkDataSet*)>& visit)
{
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      visit(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()));
    }
  }
  else
  {
    visit(vtkDataSet::SafeDownCast(data));
  }
}
} // namespace paraviz
