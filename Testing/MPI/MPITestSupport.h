// Pieces shared by the MPI compositing tests (TestCompositeParity, TestExactStraddle): the
// failure counter and check macro, cameras, the non-uniform test decomposition, a grid option.
#ifndef paraviz_MPITestSupport_h
#define paraviz_MPITestSupport_h

#include "Camera.h"
#include "Decomposition.h"

#include <array>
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

/// A perspective camera at eye looking at focal, clipping range around bounds.
inline Camera LookAt(const std::array<double, 3>& eye,
  const std::array<double, 3>& focal,
  const std::array<double, 3>& up,
  double angle,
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

/// Boxes of different sizes (non-uniform cuts) over a domain of roughly 1.6 x 1.2 x 1.0 per box,
/// starting at `offset` on every axis.
inline std::array<std::vector<double>, 3> NonUniformCuts(
  const std::array<int, 3>& dims, double offset)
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
