#include "PixelSide.h"

#include <cmath>

namespace paraviz
{

std::array<PixelSide, 6> PixelSideFaces(const Viewpoint& v, const std::array<double, 6>& region,
                                        const std::array<std::array<double, 3>, 3>& onScreen,
                                        const std::array<double, 4>& viewport)
{
  std::array<PixelSide, 6> faces{};
  if (!(viewport[2] > 0) || !(viewport[3] > 0))
  {
    return faces;
  }
  for (int f = 0; f < 6; ++f)
  {
    const int a = f / 2;
    const double plane = region[f];
    // On the plane up to the rounding of a change of coordinates (a tilted cell's fractional
    // ones): the order and the per-pixel side then agree (docs/design.md).
    const double tolerance = 1e-12 * (1.0 + std::fabs(plane) + std::fabs(v.Position[a]));
    const bool edgeOn = v.Parallel ? std::fabs(v.Direction[a]) <= 1e-12 *
          std::sqrt(v.Direction[0] * v.Direction[0] + v.Direction[1] * v.Direction[1] +
                    v.Direction[2] * v.Direction[2])
                                   : std::fabs(v.Position[a] - plane) <= tolerance;
    if (!std::isfinite(plane) || !edgeOn)
    {
      continue;
    }
    // g(ndc): how far above the plane the ray runs: the direction's component from the eye on
    // the plane (perspective), the ray's offset from the plane (parallel). Affine in NDC.
    const double g00 = onScreen[0][a] - plane;
    const double gx = onScreen[1][a] - plane - g00;
    const double gy = onScreen[2][a] - plane - g00;
    // ndc = 2 (window - origin) / size - 1.
    PixelSide& s = faces[f];
    s.ByPixel = true;
    s.A = 2.0 * gx / viewport[2];
    s.B = 2.0 * gy / viewport[3];
    s.C = g00 - gx - gy - s.A * viewport[0] - s.B * viewport[1];
  }
  return faces;
}

} // namespace paraviz
