// paraviz::LocalOrigin (src/spheres/LocalOrigin.h): the local origin that both ParaViz mappers use.
#include "LocalOrigin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
using Point = std::array<double, 3>;
const Point Zero{ { 0, 0, 0 } };
} // namespace

TEST(LocalOrigin, ZeroNearTheOrigin)
{
  // Q = 512 for a distance of 88: a focal point within Q/2 of the origin keeps O = 0.
  EXPECT_EQ(paraviz::LocalOrigin({ { 15, 15, 15 } }, 88.0), Zero);
  EXPECT_EQ(paraviz::LocalOrigin({ { -255, 255, 0 } }, 88.0), Zero);
}

TEST(LocalOrigin, FarFocalPointIsRoundedToAMultipleOfQ)
{
  for (double distance : { 0.5, 88.0, 150.0, 3.0e4 })
  {
    const double q = std::ldexp(1.0, std::ilogb(distance) + 3);
    EXPECT_GE(q, 4 * distance);
    EXPECT_LE(q, 8 * distance);
    for (double shift : { 1e6, -1e6, 1e9, 123456789.125 })
    {
      const Point focal{ { shift + 15, shift - 7, 15 } };
      const Point o = paraviz::LocalOrigin(focal, distance);
      for (int a = 0; a < 3; ++a)
      {
        EXPECT_EQ(std::fmod(o[a], q), 0.0) << "distance " << distance << " shift " << shift;
        EXPECT_LE(std::abs(focal[a] - o[a]), q / 2) << "distance " << distance;
      }
    }
  }
}

TEST(LocalOrigin, StableUnderSmallPans)
{
  // The origin changes only when the focal point moves by about Q: a 1 A pan at 1e9 keeps it.
  const Point a = paraviz::LocalOrigin({ { 1e9 + 15, 1e9 + 15, 1e9 + 15 } }, 88.0);
  const Point b = paraviz::LocalOrigin({ { 1e9 + 16, 1e9 + 14, 1e9 + 15 } }, 88.0);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, Zero);
}

TEST(LocalOrigin, ZeroForADistanceThatIsNotPositiveAndFinite)
{
  const Point focal{ { 1e9, 1e9, 1e9 } };
  EXPECT_EQ(paraviz::LocalOrigin(focal, 0.0), Zero);
  EXPECT_EQ(paraviz::LocalOrigin(focal, -1.0), Zero);
  EXPECT_EQ(paraviz::LocalOrigin(focal, std::numeric_limits<double>::quiet_NaN()), Zero);
  EXPECT_EQ(paraviz::LocalOrigin(focal, std::numeric_limits<double>::infinity()), Zero);
}
