// Pieces shared by the MPI compositing tests (TestCompositeParity, TestExactStraddle): the
// failure counter and check macro, cameras, the non-uniform test decomposition, a grid option.
#ifndef paraviz_MPITestSupport_h
#define paraviz_MPITestSupport_h

#include "Camera.h"
#include "Decomposition.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

namespace paraviz
{
namespace test
{

/// Failed checks on this rank (the tests count them on the root and broadcast the verdict).
inline int Failures = 0;

#define ROOT_CHECK(cond, ...)                                                                      \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      ++paraviz::test::Failures;                                                                   \
      std::printf("  FAIL [%s:%d] %s: ", __FILE__, __LINE__, #cond);                               \
      std::printf(__VA_ARGS__);                                                                    \
      std::printf("\n");                                                                           \
    }                                                                                              \
  } while (0)

inline std::array<double, 3> Center(const std::array<double, 6>& b)
{
  return { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
}

/// The point at fractions f of the box `b` = {xmin,xmax,...}.
inline std::array<double, 3> FractionPoint(const std::array<double, 6>& b,
                                           const std::array<double, 3>& f)
{
  return { b[0] + f[0] * (b[1] - b[0]), b[2] + f[1] * (b[3] - b[2]), b[4] + f[2] * (b[5] - b[4]) };
}

/// A perspective camera at eye looking at focal, clipping range around bounds.
inline Camera LookAt(const std::array<double, 3>& eye, const std::array<double, 3>& focal,
                     const std::array<double, 3>& up, double angle,
                     const std::array<double, 6>& bounds)
{
  Camera c;
  c.Position = eye;
  c.FocalPoint = focal;
  c.ViewUp = up;
  c.ViewAngle = angle;
  c.ResetClippingRange(bounds);
  return c;
}

/// `count` seeded random perspective views: eyes anywhere in the domain `db` grown by its size on
/// every side (often inside it), looking at a random point of the domain, view angle 40-80
/// degrees, clipping range around `sb`.
inline std::vector<Camera> RandomViews(const std::array<double, 6>& db,
                                       const std::array<double, 6>& sb, int count,
                                       std::uint64_t seed)
{
  std::uint64_t state = 0x9e3779b97f4a7c15ULL * seed;
  auto uniform = [&state]()
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  std::vector<Camera> views;
  for (int k = 0; k < count; ++k)
  {
    std::array<double, 3> eye, look;
    for (int a = 0; a < 3; ++a)
    {
      const double ext = db[2 * a + 1] - db[2 * a];
      eye[a] = db[2 * a] - ext + 3 * ext * uniform();
      look[a] = db[2 * a] + ext * uniform();
    }
    const double angle = 40 + 40 * uniform();
    views.push_back(LookAt(eye, look, { { 0.3, -0.2, 1.0 } }, angle, sb));
  }
  return views;
}

/// Boxes of different sizes (non-uniform cuts) over a domain of roughly 1.6 x 1.2 x 1.0 per box,
/// starting at `offset` on every axis.
inline std::array<std::vector<double>, 3> NonUniformCuts(const std::array<int, 3>& dims,
                                                         double offset)
{
  std::array<std::vector<double>, 3> cuts;
  const double unit[3] = { 1.6, 1.2, 1.0 };
  for (int a = 0; a < 3; ++a)
  {
    double x = offset;
    cuts[a].push_back(x);
    for (int i = 0; i < dims[a]; ++i)
    {
      x += unit[a] * (1.0 + 0.25 * ((i + a) % 3) / 2.0);
      cuts[a].push_back(x);
    }
  }
  return cuts;
}

/// "--grid" value: "auto" (all zero: FactorGrid of the rank count) or AxBxC. False when bad.
inline bool ParseGrid(const char* v, std::array<int, 3>& grid)
{
  if (std::strcmp(v, "auto") == 0)
  {
    grid = { 0, 0, 0 };
    return true;
  }
  return std::sscanf(v, "%dx%dx%d", &grid[0], &grid[1], &grid[2]) == 3 && grid[0] >= 1 &&
    grid[1] >= 1 && grid[2] >= 1;
}

} // namespace test
} // namespace paraviz

#endif
