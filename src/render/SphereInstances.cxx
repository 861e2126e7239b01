// ParaViz: the sphere instances of a draw (see SphereInstances.h).
#include "SphereInstances.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paraviz
{
namespace render
{
namespace
{
/// out[0..3] = the four values as floats (an instance's attribute, vec4 in the shaders).
void PutFloats(float out[4], double a, double b, double c, double d)
{
  out[0] = static_cast<float>(a);
  out[1] = static_cast<float>(b);
  out[2] = static_cast<float>(c);
  out[3] = static_cast<float>(d);
}

/// Range of x/d over the disk of center (ex, dc) and radius r in the (x, d) plane, cut to d >= n.
/// False when that part of the disk is empty.
bool PerspectiveRange(double ex, double dc, double r, double n, double& lo, double& hi)
{
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  bool any = false;
  auto take = [&](double x, double d)
  {
    const double g = x / d;
    lo = std::min(lo, g);
    hi = std::max(hi, g);
    any = true;
  };
  // Critical points of x/d on the circle: ex cos(t) + dc sin(t) = -r.
  const double rho = std::hypot(ex, dc);
  if (rho > r)
  {
    const double phi = std::atan2(dc, ex);
    const double alpha = std::acos(-r / rho);
    for (double t : { phi + alpha, phi - alpha })
    {
      const double d = dc + r * std::sin(t);
      if (d >= n)
      {
        take(ex + r * std::cos(t), d);
      }
    }
  }
  // End points of the chord cut by the near plane.
  const double dz = n - dc;
  if (std::abs(dz) <= r)
  {
    const double h = std::sqrt(std::max(r * r - dz * dz, 0.0));
    take(ex - h, n);
    take(ex + h, n);
  }
  return any;
}

} // namespace

//------------------------------------------------------------------------------------------------
bool MakeViewFrame(const Camera& camera, int width, int height, ViewFrame& v, std::string& error)
{
  // Camera frame, VTK conventions: F towards the focal point, U the orthogonalised view up,
  // R = F x U; eye space is (R, U, -F).
  v.F = Sub(camera.FocalPoint, camera.Position);
  v.FocalDistance = std::sqrt(Dot(v.F, v.F));
  v.U = Vec3{ camera.ViewUp[0], camera.ViewUp[1], camera.ViewUp[2] };
  v.Near = camera.ClippingRange[0];
  v.Far = camera.ClippingRange[1];
  bool valid = Normalize(v.F);
  if (valid)
  {
    const double k = Dot(v.U, v.F);
    v.U = { v.U.X - k * v.F.X, v.U.Y - k * v.F.Y, v.U.Z - k * v.F.Z };
    valid = Normalize(v.U);
  }
  if (!valid)
  {
    error = "invalid camera: focal point equals position, or view up parallel to the view";
    return false;
  }
  if (!(v.Far > v.Near) || !std::isfinite(v.Far) || !std::isfinite(v.Near) ||
      (!camera.Parallel && !(v.Near > 0)))
  {
    error = "invalid camera clipping range (need 0 < near < far; near may be <= 0 only "
            "for a parallel projection)";
    return false;
  }
  if (camera.Parallel ? !(camera.ParallelScale > 0 && std::isfinite(camera.ParallelScale))
                      : !(camera.ViewAngle > 0 && camera.ViewAngle < 180))
  {
    error = "invalid camera: need 0 < ViewAngle < 180 (perspective) or ParallelScale > 0";
    return false;
  }
  v.R = Cross(v.F, v.U);
  v.Width = width;
  v.Height = height;
  // Perspective: tangent of the angle per pixel; parallel: world units per pixel (square pixels).
  v.Pixel = camera.Parallel
    ? 2.0 * camera.ParallelScale / height
    : 2.0 * std::tan(0.5 * camera.ViewAngle * 3.14159265358979323846 / 180.0) / height;
  v.EyeToNear = v.FocalDistance - v.Near; // focal point's depth minus near, in double
  return true;
}

//------------------------------------------------------------------------------------------------
void MakeInstances(const Camera& camera, const ViewFrame& v, const Atoms& atoms,
                   double maxPointSize, std::vector<Instance>& points, std::vector<Instance>& quads)
{
  const Vec3& R = v.R;
  const Vec3& U = v.U;
  const Vec3& F = v.F;
  const double focalDistance = v.FocalDistance;
  const double nearD = v.Near;
  const double farD = v.Far;
  const double pixel = v.Pixel;
  const double eyeToNear = v.EyeToNear;
  const int W = v.Width;
  const int H = v.Height;
  const double halfW = 0.5 * W;
  const double halfH = 0.5 * H;
  const std::size_t n = atoms.Size();
  points.clear();
  quads.clear();
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec3 p{ atoms.Positions[3 * i] - camera.FocalPoint[0],
                  atoms.Positions[3 * i + 1] - camera.FocalPoint[1],
                  atoms.Positions[3 * i + 2] - camera.FocalPoint[2] };
    const double r = atoms.Radii[i];
    if (!(r > 0) || !std::isfinite(r) || !std::isfinite(p.X + p.Y + p.Z))
    {
      continue; // nothing to draw; deterministic
    }
    const double ex = Dot(R, p);
    const double ey = Dot(U, p);
    const double dfz = Dot(F, p);          // depth relative to the focal point
    const double dc = focalDistance + dfz; // depth of the center
    const double dcn = eyeToNear + dfz;    // depth of the center beyond the near plane
    if (dcn + r < 0 || dc - r > farD)
    {
      continue;
    }
    double x0, x1, y0, y1, pcx, pcy, dr, qz;
    if (camera.Parallel)
    {
      pcx = halfW + ex / pixel;
      pcy = halfH + ey / pixel;
      const double rp = r / pixel;
      x0 = pcx - rp;
      x1 = pcx + rp;
      y0 = pcy - rp;
      y1 = pcy + rp;
      dr = 1;
      qz = 0;
    }
    else
    {
      double glo, ghi, hlo, hhi;
      if (!PerspectiveRange(ex, dc, r, nearD, glo, ghi) ||
          !PerspectiveRange(ey, dc, r, nearD, hlo, hhi))
      {
        continue;
      }
      x0 = halfW + glo / pixel;
      x1 = halfW + ghi / pixel;
      y0 = halfH + hlo / pixel;
      y1 = halfH + hhi / pixel;
      dr = std::max(dc, nearD);
      qz = dc - dr;
      pcx = halfW + ex / (dr * pixel);
      pcy = halfH + ey / (dr * pixel);
    }
    // One pixel of slack (the fragment shader decides coverage), then clip to the image.
    x0 -= 1;
    y0 -= 1;
    x1 += 1;
    y1 += 1;
    if (x1 < 0 || y1 < 0 || x0 > W || y0 > H)
    {
      continue;
    }
    // A point sprite is cheaper for llvmpipe than two triangles, but points are clipped by their
    // center and limited in size: only small rectangles wholly inside the image become points.
    // Which group an atom joins depends on that atom and the camera only, so a serial render and
    // a per-box render still draw the atoms of a box in the same relative order.
    const bool point = maxPointSize > 0 && x0 >= 0 && y0 >= 0 && x1 <= W && y1 <= H &&
      std::max(x1 - x0, y1 - y0) + 1 <= maxPointSize;
    x0 = std::max(x0, -1.0);
    y0 = std::max(y0, -1.0);
    x1 = std::min(x1, W + 1.0);
    y1 = std::min(y1, H + 1.0);

    std::vector<Instance>& group = point ? points : quads;
    group.emplace_back();
    Instance& inst = group.back();
    PutFloats(inst.Rect, x0, y0, x1, y1);
    PutFloats(inst.Geo, pcx, pcy, dr, qz);
    PutFloats(inst.Depth, dcn, dc, r, dfz);
    inst.Color[0] = atoms.Colors[3 * i];
    inst.Color[1] = atoms.Colors[3 * i + 1];
    inst.Color[2] = atoms.Colors[3 * i + 2];
    inst.Color[3] = 255;
  }
}

} // namespace render
} // namespace paraviz
