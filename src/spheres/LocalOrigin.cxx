#include "LocalOrigin.h"

#include <cmath>

namespace paraviz
{

std::array<double, 3> LocalOrigin(const std::array<double, 3>& focalModel, double distance)
{
  std::array<double, 3> origin{ { 0, 0, 0 } };
  if (!(distance > 0) || !std::isfinite(distance))
  {
    return origin;
  }
  const double q = std::ldexp(1.0, std::ilogb(distance) + 3); // >= 4 x distance
  for (int a = 0; a < 3; ++a)
  {
    const double o = q * std::nearbyint(focalModel[a] / q);
    origin[a] = std::isfinite(o) ? o : 0.0;
  }
  return origin;
}

} // namespace paraviz
