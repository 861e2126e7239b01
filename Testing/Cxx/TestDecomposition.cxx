// Decomposition: factorisation, cuts, slab lookup on and around cut planes.
#include "Decomposition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using paraviz::Decomposition;
using paraviz::FactorGrid;

TEST(FactorGrid, ProductIsPForEveryP)
{
  for (int P = 1; P <= 1024; ++P)
  {
    const auto d = FactorGrid(P);
    EXPECT_EQ(d[0] * d[1] * d[2], P) << "P=" << P;
    EXPECT_GE(std::min({ d[0], d[1], d[2] }), 1);
  }
  EXPECT_EQ(FactorGrid(0)[0], 0);
  EXPECT_EQ(FactorGrid(-3)[0], 0);
}

TEST(FactorGrid, PowersOfTwoGrowWidthDepthHeightCyclically)
{
  // The paper's weak-scaling sequence: width, then depth, then height doubles.
  const std::array<int, 3> expected[] = { { 1, 1, 1 }, { 2, 1, 1 }, { 2, 2, 1 }, { 2, 2, 2 },
                                          { 4, 2, 2 }, { 4, 4, 2 }, { 4, 4, 4 }, { 8, 4, 4 },
                                          { 8, 8, 4 }, { 8, 8, 8 }, { 16, 8, 8 } };
  for (int n = 0; n <= 10; ++n)
  {
    EXPECT_EQ(FactorGrid(1 << n), expected[n]) << "P=" << (1 << n);
  }
}

TEST(FactorGrid, PrimesAndComposites)
{
  EXPECT_EQ(FactorGrid(7), (std::array<int, 3>{ 7, 1, 1 }));
  EXPECT_EQ(FactorGrid(13), (std::array<int, 3>{ 13, 1, 1 }));
  EXPECT_EQ(FactorGrid(6), (std::array<int, 3>{ 3, 2, 1 }));
  EXPECT_EQ(FactorGrid(12), (std::array<int, 3>{ 3, 2, 2 }));
  EXPECT_EQ(FactorGrid(27), (std::array<int, 3>{ 3, 3, 3 }));
  EXPECT_EQ(FactorGrid(1000), (std::array<int, 3>{ 10, 10, 10 }));
  // Near-cubic for smooth numbers: the longest side is at most 2x the shortest times the
  // largest prime factor's excess.
  const auto d = FactorGrid(720); // 2^4 3^2 5
  EXPECT_LE(*std::max_element(d.begin(), d.end()), 3 * *std::min_element(d.begin(), d.end()));
}

TEST(Decomposition, UniformCutsAndBoxes)
{
  Decomposition d;
  ASSERT_TRUE(d.SetUniform({ 3, 2, 1 }, { 0, 3, -1, 1, 5, 6 })) << d.GetError();
  EXPECT_EQ(d.GetNumberOfBoxes(), 6);
  EXPECT_DOUBLE_EQ(d.GetCuts(0)[1], 1.0);
  EXPECT_DOUBLE_EQ(d.GetCuts(0)[3], 3.0);
  EXPECT_DOUBLE_EQ(d.GetCuts(1)[1], 0.0);
  for (int b = 0; b < 6; ++b)
  {
    EXPECT_EQ(d.BoxIndex(d.BoxCoords(b)), b);
  }
  EXPECT_EQ(d.BoxCoords(5), (std::array<int, 3>{ 2, 1, 0 }));
  const auto bb = d.GetBoxBounds(4);
  EXPECT_DOUBLE_EQ(bb[0], 1.0);
  EXPECT_DOUBLE_EQ(bb[1], 2.0);
  EXPECT_DOUBLE_EQ(bb[2], 0.0);
  EXPECT_DOUBLE_EQ(bb[3], 1.0);
}

TEST(Decomposition, RejectsBadInput)
{
  Decomposition d;
  EXPECT_FALSE(d.SetUniform({ 0, 1, 1 }, { 0, 1, 0, 1, 0, 1 }));
  EXPECT_FALSE(d.IsValid());
  EXPECT_FALSE(d.GetError().empty());
  EXPECT_FALSE(d.SetUniform({ 1, 1, 1 }, { 0, 0, 0, 1, 0, 1 }));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(d.SetUniform({ 1, 1, 1 }, { 0, nan, 0, 1, 0, 1 }));
  EXPECT_FALSE(d.SetCuts({ std::vector<double>{ 0, 2, 1 }, { 0, 1 }, { 0, 1 } }));
  EXPECT_FALSE(d.SetCuts({ std::vector<double>{ 0 }, { 0, 1 }, { 0, 1 } }));
  EXPECT_TRUE(d.SetCuts({ std::vector<double>{ 0, 0.1, 5 }, { 0, 1 }, { -2, 0, 7, 8 } }));
  EXPECT_EQ(d.GetDims(), (std::array<int, 3>{ 2, 1, 3 }));
}

TEST(Decomposition, SlabTieRuleOnCutsAndOutside)
{
  Decomposition d;
  ASSERT_TRUE(d.SetCuts({ std::vector<double>{ 0, 0.1, 5 }, { 0, 1 }, { -2, 0, 7, 8 } }));
  EXPECT_EQ(d.SlabOf(0, -1e300), -1);
  EXPECT_EQ(d.SlabOf(0, -1e-300), -1);
  EXPECT_EQ(d.SlabOf(0, 0.0), 0); // on the lower domain face: inside
  EXPECT_EQ(d.SlabOf(0, 0.1), 1); // exactly on an interior cut: the slab above
  EXPECT_EQ(d.SlabOf(0, std::nextafter(0.1, 0.0)), 0);
  EXPECT_EQ(d.SlabOf(0, 5.0), 2); // on the upper face: above the grid
  EXPECT_EQ(d.SlabOf(0, 1e300), 2);
  EXPECT_EQ(d.SlabOf(2, 0.0), 1);
  EXPECT_EQ(d.SlabOf(2, 7.0), 2);
  const double p[3] = { 7, -3, 7.5 };
  EXPECT_EQ(d.OwnerOf(p), d.BoxIndex({ 1, 0, 2 })); // clamped into the grid
  const double q[3] = { 0.05, std::numeric_limits<double>::quiet_NaN(), 0 };
  EXPECT_EQ(d.OwnerOf(q), -1);
}

TEST(Decomposition, HugeOffsetKeepsCutsExact)
{
  // A domain 1e7 from the origin: interior cuts are still strictly ordered, the last cut is the
  // exact upper bound, and points on cuts fall in the slab above.
  Decomposition d;
  const double o = 1e7;
  ASSERT_TRUE(d.SetUniform({ 7, 3, 5 }, { o, o + 7, o, o + 3, -o - 5, -o })) << d.GetError();
  EXPECT_EQ(d.GetCuts(0).back(), o + 7);
  for (int i = 0; i < 7; ++i)
  {
    EXPECT_EQ(d.SlabOf(0, d.GetCuts(0)[i]), i);
    EXPECT_EQ(d.SlabOf(0, std::nextafter(d.GetCuts(0)[i + 1], 0.0)), i);
  }
  EXPECT_EQ(d.SlabOf(2, -o - 5), 0);
  EXPECT_EQ(d.SlabOf(2, -o), 5);
}
