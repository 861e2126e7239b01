// ParaViz VTK adapters: what the core needs, made from VTK objects.
//
// Internal helpers (not VTK classes, not wrapped) for the view and the render manager:
// - Describe(): the visible data this rank holds -> the core's layout::LocalPiece (union of the
//   point bounds, decomposition metadata of vtkParaVizMetadata.h and whether it is consistent),
//   which layout::Resolve() (src/Layout.h) turns into the partition of every rank.
// - ViewpointOf(): a vtkCamera -> the core's Viewpoint (eye point or view direction).
// - DrawnRectangle(): the pixels of a renderer's viewport that its visible props can draw to
//   (the compositor reads back only these).
// The controller -> MPI communicator step is paraviz::mpiutil::ControllerComm
// (vtkParaVizMPIUtilities.h).
#ifndef vtkParaVizCoreAdapters_h
#define vtkParaVizCoreAdapters_h

#include "Layout.h"
#include "PixelRectangle.h"
#include "VisibilityRank.h"

#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

class vtkActor;
class vtkCamera;
class vtkDataObject;
class vtkDataSet;
class vtkMapper;
class vtkMatrix4x4;
class vtkPointGaussianMapper;
class vtkPoints;
class vtkRenderer;

namespace paraviz
{
namespace layout
{
/// Describes the local visible data: union of point bounds, metadata consistency.
LocalPiece Describe(const std::vector<vtkDataObject*>& data);
} // namespace layout

/// The viewpoint of a camera (default Viewpoint for nullptr).
Viewpoint ViewpointOf(vtkCamera* camera);

/**
 * Input: a renderer whose camera is set for the frame and the size of its viewport image.
 * Output: a rectangle holding every pixel the renderer's visible props can draw: the 8 corners
 * of each prop's bounds, grown by what a mapper draws beyond its points (the largest splat of a
 * vtkPointGaussianMapper, a few pixels for point sizes and line widths), projected with the
 * camera and clamped to the image. Empty when nothing visible is in view (the frustum's sides,
 * behind the eye). The whole image when it cannot tell: a visible prop without bounds or not
 * using them, or a box reaching behind the eye plane (the eye inside it).
 */
PixelRectangle DrawnRectangle(vtkRenderer* renderer, int width, int height);

/**
 * World distance a Point Gaussian mapper draws beyond its points: the splat radius (scale
 * factor times the largest scale: of the scale array's values over its input, through the scale
 * function when there is one) times the triangle scale (at least 1).
 */
double PointGaussianReach(vtkPointGaussianMapper* mapper);

/**
 * How far from the focal point what the camera shows reaches across the view: the half-height
 * of the view at the focal distance (distance x tan(view angle / 2), or the parallel scale), at
 * most the camera distance. A far camera with a narrow view angle shows a small region: its
 * extent, not its distance, sets how precise the float coordinates must be.
 */
double VisibleExtent(vtkCamera* camera);

/**
 * The local origin of a frame for a mapper drawing an actor (paraviz::LocalOrigin,
 * src/spheres/LocalOrigin.h): the camera's focal point taken into the actor's model coordinates
 * (its matrix inverted, in double) and the camera's VisibleExtent. The same on every rank for the
 * same camera and actor. 0 when the mapper has VTK clipping planes (vtkMapper::AddClippingPlane),
 * which VTK applies to the vertex buffer's coordinates in model space.
 */
std::array<double, 3> LocalOriginOf(vtkCamera* camera, vtkActor* actor, vtkMapper* mapper);

/// Local coordinates (model minus origin) -> world coordinates: actor matrix x T(origin), in
/// double, so a product with the camera's matrices cancels the large translations exactly.
void LocalToWorld(vtkActor* actor, const std::array<double, 3>& origin, vtkMatrix4x4* result);

/// Local coordinates (model minus origin) -> view coordinates: view x actor x T(origin), in
/// double, so the large translations cancel before anything is rounded to float.
void LocalToView(vtkCamera* camera, vtkActor* actor, const std::array<double, 3>& origin,
                 vtkMatrix4x4* result);

/// Float points float(p - origin), each difference taken in double, in the order of points.
vtkSmartPointer<vtkPoints> LocalPoints(vtkPoints* points, const std::array<double, 3>& origin);

/// The ghost statistics of the data a renderer draws (vtkParaVizMetadata.h).
struct GhostStatistics
{
  std::uint64_t Atoms = 0;    ///< summed over the visible actors' inputs (each source once)
  double ExchangeSeconds = 0; ///< the largest exchange time among them
  std::uint64_t Points = 0;   ///< the points of those inputs (each dataset once), ghosts included
};

/**
 * Input: a renderer (may be null). Output: the ghost statistics (paraviz::metadata::
 * ReadGhostStatistics) of the input data of its visible actors' mappers, read from a dataset's
 * field data or, for a composite dataset, from itself or else each of its leaves. Zero when
 * none carries them.
 */
GhostStatistics GhostStatisticsOf(vtkRenderer* renderer);

/// The same statistics of a list of data objects (null entries skipped), each source once.
GhostStatistics GhostStatisticsOf(const std::vector<vtkDataObject*>& data);

/**
 * The spheres that the ParaViz Spheres mappers (vtkParaVizSphereMapper) of the renderer's visible
 * actors drew after occlusion culling, counting only the mappers whose last render came after
 * `since` (a vtkTimeStamp value taken when the frame started; a mapper culled with its actor
 * drew nothing this frame).
 */
std::uint64_t SpheresDrawnSince(vtkRenderer* renderer, vtkMTimeType since);

/**
 * Whether the renderer's last frame drew translucent geometry on this rank: a visible prop of
 * its view props with HasTranslucentPolygonalGeometry() (an opacity below 1, colours with alpha
 * below 1, ...). Such a frame leaves premultiplied colour + alpha over the transparent
 * background, which the compositor blends (paraviz::SubImage::Blend). False for null.
 */
bool DrawsTranslucentGeometry(vtkRenderer* renderer);

/// Calls `visit` with `data` as a dataset, or with every leaf of a composite `data` (a leaf that
/// is not a dataset as null).
void ForEachDataSet(vtkDataObject* data, const std::function<void(vtkDataSet*)>& visit);
} // namespace paraviz

#endif
