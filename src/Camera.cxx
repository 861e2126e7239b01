#include "Camera.h"

#include <algorithm>
#include <cmath>

namespace paraviz
{

Viewpoint Camera::GetViewpoint() const
{
  Viewpoint v;
  v.Parallel = this->Parallel;
  v.Position = this->Position;
  double len = 0;
  for (int a = 0; a < 3; ++a)
  {
    v.Direction[a] = this->FocalPoint[a] - this->Position[a];
    len += v.Direction[a] * v.Direction[a];
  }
  len = std::sqrt(len);
  if (len > 0)
  {
    for (int a = 0; a < 3; ++a)
    {
      v.Direction[a] /= len;
    }
  }
  return v;
}

bool Camera::GetFrame(std::array<double, 3>& forward, std::array<double, 3>& right,
                      std::array<double, 3>& up) const
{
  auto normalize = [](std::array<double, 3>& v)
  {
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(len > 0) || !std::isfinite(len))
    {
      return false;
    }
    for (double& x : v)
    {
      x /= len;
    }
    return true;
  };
  for (int a = 0; a < 3; ++a)
  {
    forward[a] = this->FocalPoint[a] - this->Position[a];
  }
  if (!normalize(forward))
  {
    return false;
  }
  const auto& u = this->ViewUp;
  right = { forward[1] * u[2] - forward[2] * u[1], forward[2] * u[0] - forward[0] * u[2],
            forward[0] * u[1] - forward[1] * u[0] };
  if (!normalize(right))
  {
    return false;
  }
  up = { right[1] * forward[2] - right[2] * forward[1],
         right[2] * forward[0] - right[0] * forward[2],
         right[0] * forward[1] - right[1] * forward[0] };
  return true;
}

void Camera::ResetClippingRange(const std::array<double, 6>& bounds)
{
  const Viewpoint v = this->GetViewpoint();
  double nearest = HUGE_VAL, farthest = -HUGE_VAL;
  for (int c = 0; c < 8; ++c)
  {
    double d = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double x = bounds[2 * a + ((c >> a) & 1)];
      d += (x - this->Position[a]) * v.Direction[a];
    }
    nearest = std::min(nearest, d);
    farthest = std::max(farthest, d);
  }
  // A little slack, as vtkRenderer does, so geometry on the bounds is not clipped.
  const double pad = 0.005 * (farthest - nearest) + 1e-12 * std::abs(farthest);
  nearest -= pad;
  farthest += pad;
  if (!(farthest > 0))
  {
    farthest = 1.0; // everything behind the camera: any valid range
  }
  // Keep the depth resolution usable: the near plane is never closer than 1/1000 of the far one.
  nearest = std::max(nearest, 0.001 * farthest);
  this->ClippingRange = { nearest, farthest };
}

} // namespace paraviz
