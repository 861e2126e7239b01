// ParaViz core: the camera every rank renders with, and the viewpoint it implies.
#ifndef paraviz_Camera_h
#define paraviz_Camera_h

#include "VisibilityRank.h"

#include <array>

namespace paraviz
{

/**
 * A VTK-style camera. All ranks must use the same camera (and the same clipping range) so that
 * their sub-images line up pixel for pixel. ViewAngle is the vertical view angle in degrees
 * (perspective); ParallelScale is half the viewport height in world units (parallel projection).
 */
struct Camera
{
  std::array<double, 3> Position{ { 0, 0, 1 } };
  std::array<double, 3> FocalPoint{ { 0, 0, 0 } };
  std::array<double, 3> ViewUp{ { 0, 1, 0 } };
  double ViewAngle = 30.0;
  bool Parallel = false;
  double ParallelScale = 1.0;
  std::array<double, 2> ClippingRange{ { 0.01, 1000.0 } };

  /// The viewpoint used for visibility ranks: the eye point, or the view direction (parallel).
  Viewpoint GetViewpoint() const;

  /// The camera's orthonormal frame, VTK conventions: Forward towards the focal point, Up the
  /// view up made orthogonal to it, Right = Forward x Up. False when the focal point equals the
  /// position or the view up is parallel to the view direction.
  bool GetFrame(std::array<double, 3>& forward, std::array<double, 3>& right,
                std::array<double, 3>& up) const;

  /// Sets a clipping range that encloses bounds {xmin,xmax,...} as seen from this camera, the way
  /// vtkRenderer::ResetCameraClippingRange does (near plane clamped to a small fraction of far).
  void ResetClippingRange(const std::array<double, 6>& bounds);
};

} // namespace paraviz

#endif
