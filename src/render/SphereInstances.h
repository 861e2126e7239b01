// ParaViz: what the headless sphere renderer hands the GPU, computed on the CPU without GL
// (private to paraviz_render): the eye frame of a camera and one instance per atom that can
// show (its screen rectangle, its depths, its color), in atom order, split into point sprites
// and quads. SphereRenderer draws them with the shaders in shaders/.
#ifndef paraviz_SphereInstances_h
#define paraviz_SphereInstances_h

#include "Camera.h"
#include "SphereRenderer.h"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace paraviz
{
namespace render
{
// One atom as the GPU sees it (one instance of a 4-vertex triangle strip). Window coordinates are
// pixels with (0,0) at the lower left corner of the image; "depth" is the distance along the view
// direction from the eye.
struct Instance
{
  float Rect[4];  // x0 y0 x1 y1: screen rectangle that covers the visible part of the sphere
  float Geo[4];   // pcx pcy dr qz: see the fragment shader
  float Depth[4]; // dc - near, dc, radius, dc - focal distance
  unsigned char Color[4];
};
static_assert(sizeof(Instance) == 52, "Instance must be tightly packed");

/// A vector in double (the eye frame is built in double).
struct Vec3
{
  double X, Y, Z;
};
inline Vec3 Sub(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a.X * b.X + a.Y * b.Y + a.Z * b.Z;
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X };
}
inline bool Normalize(Vec3& v)
{
  const double n = std::sqrt(Dot(v, v));
  if (!(n > 0) || !std::isfinite(n))
  {
    return false;
  }
  v = { v.X / n, v.Y / n, v.Z / n };
  return true;
}

/// The camera as a draw uses it: the eye frame, the clipping range and the size of a pixel.
struct ViewFrame
{
  Vec3 R{ 1, 0, 0 };         // right
  Vec3 U{ 0, 1, 0 };         // orthogonalised view up
  Vec3 F{ 0, 0, -1 };        // towards the focal point
  double FocalDistance = 0;  // eye to focal point
  double Near = 0, Far = 0;  // clipping range
  double Pixel = 0;          // perspective: tangent per pixel; parallel: world units per pixel
  int Width = 0, Height = 0; // the image in pixels
  double EyeToNear = 0;      // focal point's depth minus near
};

/// The eye frame of `camera` for a `width` x `height` image; false (with `error`) for a camera
/// that cannot be drawn (degenerate frame, clipping range, view angle or parallel scale).
bool MakeViewFrame(const Camera& camera, int width, int height, ViewFrame& v, std::string& error);

/**
 * The instances of the atoms that can show in frame `v`, in atom order: atoms whose rectangle
 * lies wholly inside the image and spans at most `maxPointSize` pixels become point sprites
 * (`points`; 0: none), the others quads. Atoms with a radius that is not positive and finite,
 * or a non-finite center, or outside the clipping range or the image, are left out.
 */
void MakeInstances(const Camera& camera, const ViewFrame& v, const Atoms& atoms,
                   double maxPointSize, std::vector<Instance>& points,
                   std::vector<Instance>& quads);
} // namespace render
} // namespace paraviz

#endif
