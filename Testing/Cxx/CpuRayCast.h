// A CPU ray caster of spheres for the MPI compositor tests (no GL): exact and deterministic, so
// composited sub-images can be compared pixel for pixel with a serial cast of all spheres.
#ifndef paraviz_CpuRayCast_h
#define paraviz_CpuRayCast_h

#include "Camera.h"
#include "Decomposition.h"
#include "SubImage.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace raycast
{
struct Sphere
{
  double C[3];
  double R;
  uint32_t Color;
};

/// Spheres of box b, each entirely inside it (deterministic per box).
inline std::vector<Sphere> SpheresOf(const paraviz::Decomposition& d, int b, int count)
{
  std::mt19937 rng(1000 + b);
  std::uniform_real_distribution<double> u(0, 1);
  const auto bb = d.GetBoxBounds(b);
  double ext = HUGE_VAL;
  for (int a = 0; a < 3; ++a)
  {
    ext = std::min(ext, bb[2 * a + 1] - bb[2 * a]);
  }
  std::vector<Sphere> s;
  for (int i = 0; i < count; ++i)
  {
    Sphere sp;
    sp.R = ext * (0.05 + 0.15 * u(rng));
    for (int a = 0; a < 3; ++a)
    {
      const double lo = bb[2 * a] + sp.R, hi = bb[2 * a + 1] - sp.R;
      sp.C[a] = lo + u(rng) * (hi - lo);
    }
    sp.Color = 0xff000000u | (static_cast<uint32_t>(rng()) & 0x00ffffffu) | 0x00010101u;
    s.push_back(sp);
  }
  return s;
}

/// Ray-casts spheres with the camera: nearest hit's color; depth = t / far in [0, 1].
inline void Cast(
  const paraviz::Camera& cam, const std::vector<Sphere>& spheres, paraviz::SubImage& img)
{
  std::array<double, 3> f, r, up;
  cam.GetFrame(f, r, up);
  const double aspect = static_cast<double>(img.Width) / img.Height;
  const double half = cam.Parallel ? cam.ParallelScale : std::tan(cam.ViewAngle * M_PI / 360.0);
  const double nearT = cam.ClippingRange[0], farT = cam.ClippingRange[1];
  img.Clear();
  for (int y = 0; y < img.Height; ++y)
  {
    for (int x = 0; x < img.Width; ++x)
    {
      const double sx = (2.0 * (x + 0.5) / img.Width - 1.0) * half * aspect;
      const double sy = (2.0 * (y + 0.5) / img.Height - 1.0) * half;
      double o[3], d[3];
      for (int a = 0; a < 3; ++a)
      {
        if (cam.Parallel)
        {
          o[a] = cam.Position[a] + sx * r[a] + sy * up[a];
          d[a] = f[a];
        }
        else
        {
          o[a] = cam.Position[a];
          d[a] = f[a] + sx * r[a] + sy * up[a];
        }
      }
      // t measured along the view axis (like a z-buffer): d has unit projection on f.
      double best = farT;
      uint32_t color = 0;
      for (const Sphere& s : spheres)
      {
        double oc[3] = { o[0] - s.C[0], o[1] - s.C[1], o[2] - s.C[2] };
        const double A = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        const double B = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
        const double C = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - s.R * s.R;
        const double disc = B * B - A * C;
        if (disc < 0)
        {
          continue;
        }
        const double t = (-B - std::sqrt(disc)) / A;
        if (t > nearT && t < best)
        {
          best = t;
          color = s.Color;
        }
      }
      const int p = y * img.Width + x;
      if (color)
      {
        img.Color[p] = color;
        if (img.HasDepth())
        {
          img.Depth[p] = static_cast<float>(best / farT);
        }
      }
    }
  }
}

} // namespace raycast

#endif
