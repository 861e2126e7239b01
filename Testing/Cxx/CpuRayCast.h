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

/**
 * Calls fn(x, y, o, d) for every pixel of img with the ray through its centre: origin o and a
 * direction d of unit projection on the view axis (so t is measured along it, like a z-buffer).
 */
template <typename Fn>
void ForEachPixelRay(const paraviz::Camera& cam, const paraviz::SubImage& img, Fn&& fn)
{
  std::array<double, 3> f, r, up;
  cam.GetFrame(f, r, up);
  const double aspect = static_cast<double>(img.Width) / img.Height;
  const double half = cam.Parallel ? cam.ParallelScale : std::tan(cam.ViewAngle * M_PI / 360.0);
  for (int y = 0; y < img.Height; ++y)
  {
    for (int x = 0; x < img.Width; ++x)
    {
      const double sx = (2.0 * (x + 0.5) / img.Width - 1.0) * half * aspect;
      const double sy = (2.0 * (y + 0.5) / img.Height - 1.0) * half;
      double o[3], d[3];
      for (int a = 0; a < 3; ++a)
      {
        o[a] = cam.Parallel ? cam.Position[a] + sx * r[a] + sy * up[a] : cam.Position[a];
        d[a] = cam.Parallel ? f[a] : f[a] + sx * r[a] + sy * up[a];
      }
      fn(x, y, o, d);
    }
  }
}

/// The ray's two hits t0 <= t1 of sphere s; false when it misses.
inline bool HitSphere(const Sphere& s, const double o[3], const double d[3], double& t0, double& t1)
{
  const double oc[3] = { o[0] - s.C[0], o[1] - s.C[1], o[2] - s.C[2] };
  const double A = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double B = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
  const double C = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - s.R * s.R;
  const double disc = B * B - A * C;
  if (disc < 0)
  {
    return false;
  }
  t0 = (-B - std::sqrt(disc)) / A;
  t1 = (-B + std::sqrt(disc)) / A;
  return true;
}

/// Ray-casts spheres with the camera: nearest hit's color; depth = t / far in [0, 1].
inline void Cast(const paraviz::Camera& cam, const std::vector<Sphere>& spheres,
                 paraviz::SubImage& img)
{
  const double nearT = cam.ClippingRange[0], farT = cam.ClippingRange[1];
  img.Clear();
  ForEachPixelRay(cam, img,
                  [&](int x, int y, const double* o, const double* d)
                  {
                    double best = farT, t0 = 0, t1 = 0;
                    uint32_t color = 0;
                    for (const Sphere& s : spheres)
                    {
                      if (HitSphere(s, o, d, t0, t1) && t0 > nearT && t0 < best)
                      {
                        best = t0;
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
                  });
}

/**
 * The translucent counterpart of Cast: sphere s has opacity alpha(s) (its color's top byte,
 * set by Translucent()), and every ray meets both of its surfaces (near and far hit, as the
 * impostors' front and back faces); all hits in (near, far) are composited front to back by
 * paraviz::OverPixel from premultiplied colors (no depth: blended images have none).
 */
inline void CastBlended(const paraviz::Camera& cam, const std::vector<Sphere>& spheres,
                        paraviz::SubImage& img)
{
  const double nearT = cam.ClippingRange[0], farT = cam.ClippingRange[1];
  img.Clear();
  std::vector<std::pair<double, uint32_t>> hits;
  ForEachPixelRay(cam, img,
                  [&](int x, int y, const double* o, const double* d)
                  {
                    hits.clear();
                    double t0 = 0, t1 = 0;
                    for (const Sphere& s : spheres)
                    {
                      if (!HitSphere(s, o, d, t0, t1))
                      {
                        continue;
                      }
                      const uint32_t a = s.Color >> 24;
                      uint32_t premultiplied = a << 24;
                      for (int c = 0; c < 3; ++c)
                      {
                        const uint32_t v = (s.Color >> (8 * c)) & 0xffu;
                        premultiplied |= ((v * a + 127) / 255) << (8 * c);
                      }
                      for (double t : { t0, t1 })
                      {
                        if (t > nearT && t < farT)
                        {
                          hits.emplace_back(t, premultiplied);
                        }
                      }
                    }
                    std::sort(hits.begin(), hits.end());
                    uint32_t acc = 0;
                    for (const auto& h : hits)
                    {
                      acc = paraviz::OverPixel(acc, h.second);
                    }
                    img.Color[y * img.Width + x] = acc;
                  });
}

/// The spheres with opacities: every third opaque, the others alpha 40 to 220.
inline std::vector<Sphere> Translucent(std::vector<Sphere> spheres)
{
  for (size_t i = 0; i < spheres.size(); ++i)
  {
    const uint32_t a = i % 3 == 0 ? 255u : 40u + static_cast<uint32_t>((i * 37) % 181);
    spheres[i].Color = (spheres[i].Color & 0x00ffffffu) | (a << 24);
  }
  return spheres;
}

} // namespace raycast

#endif
