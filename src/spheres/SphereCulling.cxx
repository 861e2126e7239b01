// ParaViz: the occlusion test of sphere impostors, one sphere or footprint at a time (see
// SphereCulling.h; the groups and rounds: SphereCullRounds.cxx).
#include "SphereCulling.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace paraviz
{

namespace
{

/// y = A x for the row-major 4x4 A and the point x = (x0, x1, x2, 1).
void TransformPoint(const double A[16], const double x[3], double y[4])
{
  for (int i = 0; i < 4; ++i)
  {
    y[i] = A[4 * i] * x[0] + A[4 * i + 1] * x[1] + A[4 * i + 2] * x[2] + A[4 * i + 3];
  }
}

/// The pixel-center range [first, last] inside [lo - margin, hi + margin], clamped to [0, size).
void PixelRange(double lo, double hi, double margin, int size, int& first, int& last)
{
  first = static_cast<int>(std::max(std::ceil(lo - 0.5 - margin), 0.0));
  last = static_cast<int>(std::min(std::floor(hi - 0.5 + margin), size - 1.0));
}

/// Pixels whose ray passes within InnerFraction r of the center are decided by the window depth
/// of the ray's first hit on the sphere, which must lie more than HitMargin behind the depth
/// (the GPU computes it in float: there the hit is well conditioned, d hit / d offset <= 2.1, and
/// its rounding stays far below the margin); the rim band outside is decided by the nearest
/// point only.
const double InnerFraction = 0.9;
const double HitMargin = 1e-5;

/// Inverse of the row-major 4x4 A (Gauss-Jordan with partial pivoting); false if singular.
bool Invert4(const double A[16], double inv[16])
{
  double m[4][8];
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      m[i][j] = A[4 * i + j];
      m[i][j + 4] = i == j ? 1 : 0;
    }
  }
  for (int c = 0; c < 4; ++c)
  {
    int p = c;
    for (int i = c + 1; i < 4; ++i)
    {
      p = std::fabs(m[i][c]) > std::fabs(m[p][c]) ? i : p;
    }
    if (!(std::fabs(m[p][c]) > 0))
    {
      return false;
    }
    std::swap(m[p], m[c]);
    const double d = m[c][c];
    for (int j = 0; j < 8; ++j)
    {
      m[c][j] /= d;
    }
    for (int i = 0; i < 4; ++i)
    {
      if (i != c)
      {
        const double f = m[i][c];
        for (int j = 0; j < 8; ++j)
        {
          m[i][j] -= f * m[c][j];
        }
      }
    }
  }
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      inv[4 * i + j] = m[i][j + 4];
    }
  }
  return true;
}

} // namespace

bool PrepareSphereCullView(SphereCullView& v)
{
  v.Prepared = false;
  double inv[16];
  if (v.Width <= 0 || v.Height <= 0 || !Invert4(v.ViewToClip, inv))
  {
    return false;
  }
  // Window (X, Y) -> ndc (2 X / W - 1, 2 Y / H - 1); view point of ndc (x, y, z) =
  // (inv (x, y, z, 1)).xyz / w, affine in X and Y only when w does not depend on x and y.
  const double scale = std::fabs(inv[15]) + std::fabs(inv[14]);
  if (!(std::fabs(inv[12]) <= 1e-12 * scale && std::fabs(inv[13]) <= 1e-12 * scale))
  {
    return false;
  }
  for (int end = 0; end < 2; ++end)
  {
    const double z = end == 0 ? -1.0 : 1.0;
    const double w = inv[14] * z + inv[15];
    if (!(std::fabs(w) > 0))
    {
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      // Coefficients of 1, X and Y.
      const double k0 = (-inv[4 * a] - inv[4 * a + 1] + inv[4 * a + 2] * z + inv[4 * a + 3]) / w;
      const double kx = 2.0 * inv[4 * a] / (v.Width * w);
      const double ky = 2.0 * inv[4 * a + 1] / (v.Height * w);
      double(&out)[3][3] = end == 0 ? v.RayStart : v.RayDir;
      out[0][a] = end == 0 ? k0 : k0 - v.RayStart[0][a];
      out[1][a] = end == 0 ? kx : kx - v.RayStart[1][a];
      out[2][a] = end == 0 ? ky : ky - v.RayStart[2][a];
    }
  }
  // The near plane's view z, a hair nearer the camera (so that "in front of it" is certain).
  v.NearZ = v.RayStart[0][2] + 0.5 * v.Width * v.RayStart[1][2] + 0.5 * v.Height * v.RayStart[2][2];
  v.NearZ += 1e-6 * std::fabs(v.NearZ);
  const double* P = v.ViewToClip;
  const bool rows = P[1] == 0 && P[4] == 0 && P[8] == 0 && P[9] == 0 && P[12] == 0 && P[13] == 0 &&
    P[0] != 0 && P[5] != 0;
  v.StandardForm = rows &&
    (v.Parallel ? P[2] == 0 && P[6] == 0 && P[14] == 0 && P[15] == 1
                : P[3] == 0 && P[7] == 0 && P[14] == -1 && P[15] == 0);
  v.Prepared = std::isfinite(v.NearZ);
  return v.Prepared;
}

namespace
{
/**
 * fp.FrontDepth: the window depth of the sphere's point nearest to the camera plane, c + r e_z
 * (view center c, radius r). False, with the footprint left Undecided, when that point is behind
 * the eye or in front of the near plane, or its depth is not finite (FrontDepth 0 then).
 */
bool SetFrontDepth(const SphereCullView& v, const double c[3], double r, SphereFootprint& fp)
{
  const double* P = v.ViewToClip;
  const double z = P[8] * c[0] + P[9] * c[1] + P[10] * c[2] + P[11] + r * P[10];
  const double w = P[12] * c[0] + P[13] * c[1] + P[14] * c[2] + P[15] + r * P[14];
  if (!(w > 0) || !(z >= -w))
  {
    return false;
  }
  fp.FrontDepth = 0.5 * z / w + 0.5;
  if (!std::isfinite(fp.FrontDepth))
  {
    fp.FrontDepth = 0;
    return false;
  }
  return true;
}

/// The footprint's rectangle from the window bounds lo, hi of the sphere (view center c,
/// radius r), its kind, C and R (FrontDepth already set).
void SetRectangle(const SphereCullView& v, const double c[3], double r, const double lo[2],
                  const double hi[2], SphereFootprint& fp)
{
  PixelRange(lo[0], hi[0], v.Margin, v.Width, fp.X0, fp.X1);
  PixelRange(lo[1], hi[1], v.Margin, v.Height, fp.Y0, fp.Y1);
  std::copy(c, c + 3, fp.C);
  fp.R = r;
  if (fp.X1 < fp.X0 || fp.Y1 < fp.Y0)
  {
    fp.Kind = SphereFootprint::NoPixel;
  }
  else if (fp.X1 - fp.X0 < v.MaxSpan && fp.Y1 - fp.Y0 < v.MaxSpan)
  {
    fp.Kind = SphereFootprint::Pixels;
  }
}

/// A sphere's radius is grown by this factor for its rectangle: the rectangle must hold every
/// pixel center whose ray passes within r (1 + 1e-4) of the center (FootprintHidden counts those).
const double RectangleGrowth = 1 + 1e-4;

/**
 * The footprint for a projection of StandardForm, the sphere at view center c, radius r: the
 * window bounds of the silhouette of the sphere of radius r RectangleGrowth. Perspective
 * (w = -z): for screen axis a the planes through the eye that contain the other screen axis and
 * touch the sphere cut the screen at u = a / -z = (-c_a c_z +- r sqrt(c_a^2 + c_z^2 - r^2)) /
 * (c_z^2 - r^2), and ndc_a = P_aa u - P_a2; parallel: ndc_a = P_aa (c_a +- r) + P_a3.
 */
SphereFootprint StandardFootprint(const SphereCullView& v, const double c[3], double r)
{
  SphereFootprint fp;
  if (!SetFrontDepth(v, c, r, fp))
  {
    return fp;
  }
  const double* P = v.ViewToClip;
  const double g = r * RectangleGrowth;
  const double den = c[2] * c[2] - g * g;
  if (!v.Parallel && !(den > 0 && c[2] < 0))
  {
    return fp; // the grown sphere reaches the eye's plane
  }
  const double size[2] = { static_cast<double>(v.Width), static_cast<double>(v.Height) };
  double lo[2], hi[2];
  for (int a = 0; a < 2; ++a)
  {
    const double scale = P[5 * a];
    double n0, n1;
    if (v.Parallel)
    {
      n0 = scale * (c[a] - g) + P[4 * a + 3];
      n1 = scale * (c[a] + g) + P[4 * a + 3];
    }
    else
    {
      const double t = g * std::sqrt(c[a] * c[a] + den);
      n0 = scale * (-c[a] * c[2] - t) / den - P[4 * a + 2];
      n1 = scale * (-c[a] * c[2] + t) / den - P[4 * a + 2];
    }
    lo[a] = (0.5 * std::min(n0, n1) + 0.5) * size[a];
    hi[a] = (0.5 * std::max(n0, n1) + 0.5) * size[a];
    if (!std::isfinite(lo[a]) || !std::isfinite(hi[a]))
    {
      return fp;
    }
  }
  SetRectangle(v, c, r, lo, hi, fp);
  return fp;
}

/// The geometry shader's construction, replayed in double (see the header).
SphereFootprint FootprintOf(const SphereCullView& v, const float p[3], float radius)
{
  SphereFootprint fp;
  if (!v.Prepared)
  {
    return fp;
  }
  const double local[3] = { p[0], p[1], p[2] };
  const double r = radius;
  double c4[4];
  TransformPoint(v.LocalToView, local, c4);
  const double c[3] = { c4[0], c4[1], c4[2] };
  if (c[2] - r > v.NearZ)
  {
    fp.Kind = SphereFootprint::NoPixel; // wholly in front of the near plane (or behind the eye)
    return fp;
  }
  if (v.StandardForm)
  {
    return StandardFootprint(v, c, r);
  }
  double across[3] = { 1, 0, 0 };
  double up[3] = { 0, 1, 0 };
  double s = r;
  // The point of the sphere nearest to the camera plane: window depth grows with -z, so no hit
  // of the sphere has a smaller window depth (the point nearest to the eye would not do: off the
  // view axis a hit can lie nearer to the camera plane than it).
  if (!v.Parallel)
  {
    const double d = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    // The geometry shader drops spheres with d <= r (in float): near that, let it decide.
    if (!(d > r * (1 + 1e-5)) || !std::isfinite(d))
    {
      return fp;
    }
    const double dir[3] = { -c[0] / d, -c[1] / d, -c[2] / d };
    // up = normalize(dir x e_x) = (0, dir_z, -dir_y) / |.|; across = up x dir.
    const double n = std::sqrt(dir[1] * dir[1] + dir[2] * dir[2]);
    if (!(n > 1e-3))
    {
      return fp;
    }
    up[0] = 0;
    up[1] = dir[2] / n;
    up[2] = -dir[1] / n;
    across[0] = up[1] * dir[2] - up[2] * dir[1];
    across[1] = up[2] * dir[0] - up[0] * dir[2];
    across[2] = up[0] * dir[1] - up[1] * dir[0];
    s = r * d / std::sqrt(std::max(d * d - r * r, 1e-6 * d * d));
  }
  // Clip coordinates by linearity: the center's, and the images of across, up and e_z.
  const double* P = v.ViewToClip;
  double pc[4], pa[4], pu[4];
  for (int i = 0; i < 4; ++i)
  {
    const double* row = P + 4 * i;
    pc[i] = row[0] * c[0] + row[1] * c[1] + row[2] * c[2] + row[3];
    pa[i] = row[0] * across[0] + row[1] * across[1] + row[2] * across[2];
    pu[i] = row[0] * up[0] + row[1] * up[1] + row[2] * up[2];
  }
  if (!SetFrontDepth(v, c, r, fp))
  {
    return fp;
  }
  // The window rectangle of the square c +- s across +- s up around the silhouette.
  double lo[2] = { HUGE_VAL, HUGE_VAL };
  double hi[2] = { -HUGE_VAL, -HUGE_VAL };
  for (int k = 0; k < 4; ++k)
  {
    const double a = (k & 1) ? s : -s;
    const double b = (k & 2) ? s : -s;
    const double w = pc[3] + a * pa[3] + b * pu[3];
    if (!(w > 0))
    {
      return fp; // a corner behind the eye
    }
    const double x = (0.5 * (pc[0] + a * pa[0] + b * pu[0]) / w + 0.5) * v.Width;
    const double y = (0.5 * (pc[1] + a * pa[1] + b * pu[1]) / w + 0.5) * v.Height;
    if (!std::isfinite(x) || !std::isfinite(y))
    {
      return fp;
    }
    lo[0] = std::min(lo[0], x);
    hi[0] = std::max(hi[0], x);
    lo[1] = std::min(lo[1], y);
    hi[1] = std::max(hi[1], y);
  }
  SetRectangle(v, c, r, lo, hi, fp);
  return fp;
}

/// The ray through pixel center (X, Y): start o (near plane) and direction u (to the far plane).
void PixelRay(const SphereCullView& v, double X, double Y, double o[3], double u[3])
{
  for (int a = 0; a < 3; ++a)
  {
    o[a] = v.RayStart[0][a] + X * v.RayStart[1][a] + Y * v.RayStart[2][a];
    u[a] = v.RayDir[0][a] + X * v.RayDir[1][a] + Y * v.RayDir[2][a];
  }
}

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

} // namespace

bool SphereHidden(const SphereCullView& v, const float p[3], float radius)
{
  return FootprintHidden(v, FootprintOf(v, p, radius));
}

SphereFootprint SphereFootprintOf(const SphereCullView& view, const float p[3], float r)
{
  return FootprintOf(view, p, r);
}

namespace
{
/// The ray through pixel (x, y)'s center against footprint fp: the squared distance of the
/// sphere's center from the ray, and where that is at most hitDist2 (<= R^2) the window depth
/// of the ray's first hit on the sphere (else NaN: not computed), the hit moved `nearer` (view
/// units) back along the ray first.
struct PixelRayHit
{
  double Dist2;
  double Depth;
};
PixelRayHit RayHit(const SphereCullView& v, const SphereFootprint& fp, int x, int y,
                   double hitDist2, double nearer = 0)
{
  double o[3], u[3];
  PixelRay(v, x + 0.5, y + 0.5, o, u);
  const double w[3] = { fp.C[0] - o[0], fp.C[1] - o[1], fp.C[2] - o[2] };
  const double wu = Dot(w, u), uu = Dot(u, u), ww = Dot(w, w);
  PixelRayHit h{ ww - wu * wu / uu, NAN };
  if (!(h.Dist2 <= hitDist2))
  {
    return h;
  }
  // |o + t u - c| = R: the first root; disc = wu^2 - uu (ww - R^2) = uu (R^2 - Dist2).
  const double t = (wu - std::sqrt(std::max(wu * wu - uu * (ww - fp.R * fp.R), 0.0))) / uu -
    (nearer > 0 ? nearer / std::sqrt(uu) : 0.0);
  const double hit[3] = { o[0] + t * u[0], o[1] + t * u[1], o[2] + t * u[2] };
  double c[4];
  TransformPoint(v.ViewToClip, hit, c);
  h.Depth = 0.5 * c[2] / c[3] + 0.5;
  return h;
}
} // namespace

bool FootprintHidden(const SphereCullView& v, const SphereFootprint& fp)
{
  if (fp.Kind != SphereFootprint::Pixels)
  {
    return fp.Kind == SphereFootprint::NoPixel;
  }
  const double reach2 = fp.R * fp.R * (1 + 2e-4);
  const double inner2 = fp.R * fp.R * InnerFraction * InnerFraction;
  for (int y = fp.Y0; y <= fp.Y1; ++y)
  {
    const float* row = v.Depth + static_cast<std::int64_t>(y) * v.Width;
    for (int x = fp.X0; x <= fp.X1; ++x)
    {
      if (fp.FrontDepth > row[x])
      {
        continue; // hidden at this pixel, whether the ray meets the sphere or not
      }
      const PixelRayHit h = RayHit(v, fp, x, y, inner2);
      if (h.Dist2 > reach2)
      {
        continue; // the ray misses the sphere
      }
      if (!(h.Dist2 <= inner2))
      {
        return false; // near the rim (or NaN): nearest point not behind the depth, undecided
      }
      // Well inside the silhouette the hit is well conditioned: its own window depth decides.
      if (!(h.Depth > row[x] + HitMargin))
      {
        return false; // the ray's first hit is not behind the depth here
      }
    }
  }
  return true;
}

bool SphereShows(const SphereCullView& v, const float p[3], float radius, double tolerance,
                 double reach)
{
  return FootprintShows(v, FootprintOf(v, p, radius), tolerance, reach);
}

bool FootprintShows(const SphereCullView& v, const SphereFootprint& fp, double tolerance,
                    double reach)
{
  if (fp.Kind != SphereFootprint::Pixels)
  {
    return fp.Kind == SphereFootprint::Undecided;
  }
  // No hit brought reach R nearer is nearer to the camera plane than the nearest point of the
  // sphere grown by reach R.
  SphereFootprint grown;
  const double front = reach > 0
    ? (SetFrontDepth(v, fp.C, fp.R * (1 + reach), grown) ? grown.FrontDepth : -HUGE_VAL)
    : fp.FrontDepth;
  for (int y = fp.Y0; y <= fp.Y1; ++y)
  {
    const float* row = v.Depth + static_cast<std::int64_t>(y) * v.Width;
    for (int x = fp.X0; x <= fp.X1; ++x)
    {
      if (front > row[x] + tolerance)
      {
        continue;
      }
      const PixelRayHit h = RayHit(v, fp, x, y, fp.R * fp.R, reach * fp.R);
      if (h.Dist2 <= fp.R * fp.R && !(h.Depth > row[x] + tolerance))
      {
        return true;
      }
    }
  }
  return false;
}

} // namespace paraviz
