// ParaViz core: which side of a clip face a pixel's ray runs, for the faces a viewer sees
// edge-on (the eye exactly on the face's plane, or a parallel projection along it).
#ifndef paraviz_PixelSide_h
#define paraviz_PixelSide_h

#include "VisibilityRank.h"

#include <array>

namespace paraviz
{

/**
 * How the box clip decides one face of a rank's region. Normally by the sphere's hit point
 * (ByPixel false). When the viewer sees the face's plane edge-on, every hit along a pixel's ray
 * lies on the ray's side of the plane, but rays near the plane's image line graze it for their
 * whole length and the float hit points of different spheres at one pixel fall on either side:
 * two boxes would then each keep a hit of that pixel and the visibility order (which, for an eye
 * on the plane, puts the side above it first) could put the farther one in front. ByPixel: the
 * face is decided by the pixel alone, f(x, y) = A x + B y + C at the window coordinates of the
 * pixel centre: f >= 0 when the ray runs at or above the plane (the half-open rule: a ray in the
 * plane belongs above it). Every fragment of a pixel, on every rank, gets the same answer.
 */
struct PixelSide
{
  bool ByPixel = false;
  double A = 0, B = 0, C = 0;
};

/**
 * The six faces of `region` ({xlo, xhi, ylo, yhi, zlo, zhi}, infinite faces allowed: never by
 * pixel) for viewer `v` (the eye or the view direction, in the region's coordinates). A face is
 * ByPixel when it is finite and the eye lies on its plane (perspective) or the view direction
 * has no component along its normal (parallel), both up to 1e-12 relative (the rounding of a
 * change of coordinates, e.g. into a tilted cell's fractions; an eye that close to the plane
 * sees no ray cross it anywhere but at the eye). Then f comes from `onScreen`:
 * the points, in the region's coordinates, that the NDC positions (0,0), (1,0) and (0,1) of one
 * depth unproject to (a perspective ray's direction or a parallel ray's position is affine in
 * NDC at a fixed depth), and `viewport` = {x, y, width, height} of the renderer in window pixels.
 */
std::array<PixelSide, 6> PixelSideFaces(const Viewpoint& v, const std::array<double, 6>& region,
                                        const std::array<std::array<double, 3>, 3>& onScreen,
                                        const std::array<double, 4>& viewport);

} // namespace paraviz

#endif
