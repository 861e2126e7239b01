// Balanced decompositions (src/Balance.h): equal atoms per leaf (Bisection) and per slab (Slabs)
// on systems with vacuum, lattices with repeated coordinates, empty samples and prime counts.
#include "Balance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using paraviz::Decomposition;
namespace balance = paraviz::balance;

namespace
{
const std::array<double, 6> Box{ { 0, 10, 0, 10, 0, 10 } };

/// n points uniformly in a ball of radius r at (cx, cy, cz): a nanoparticle in vacuum.
std::vector<double> Nanoparticle(int n, double r, double cx, double cy, double cz, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> s;
  while (static_cast<int>(s.size()) < 3 * n)
  {
    const double x = u(rng), y = u(rng), z = u(rng);
    if (x * x + y * y + z * z <= 1)
    {
      s.insert(s.end(), { cx + r * x, cy + r * y, cz + r * z });
    }
  }
  return s;
}

/// Sample points per box of d.
std::vector<int> Counts(const Decomposition& d, const std::vector<double>& s)
{
  std::vector<int> c(d.GetNumberOfBoxes(), 0);
  for (size_t i = 0; i < s.size() / 3; ++i)
  {
    ++c[d.OwnerOf(&s[3 * i])];
  }
  return c;
}

double MaxOverMean(const std::vector<int>& c, size_t n)
{
  return *std::max_element(c.begin(), c.end()) / (static_cast<double>(n) / c.size());
}
} // namespace

TEST(Balance, BisectionGivesEveryLeafItsShareAtEveryCount)
{
  const std::vector<double> s = Nanoparticle(20000, 2.0, 3.0, 6.5, 4.0, 1);
  for (int P = 1; P <= 17; ++P)
  {
    Decomposition d;
    ASSERT_TRUE(balance::BalancedBisection(s, P, Box, d)) << P << ": " << d.GetError();
    ASSERT_EQ(d.GetNumberOfBoxes(), P);
    EXPECT_EQ(d.IsGrid(), false);
    const std::vector<int> c = Counts(d, s);
    const double share = 20000.0 / P;
    const int depth = static_cast<int>(std::ceil(std::log2(P)));
    for (int b = 0; b < P; ++b)
    {
      EXPECT_NEAR(c[b], share, depth + 1) << P << " leaves, box " << b;
    }
    // Deterministic: the same sample gives the same tree.
    Decomposition again;
    ASSERT_TRUE(balance::BalancedBisection(s, P, Box, again));
    EXPECT_EQ(again.Pack(), d.Pack());
  }
}

TEST(Balance, VacuumLeavesUniformRanksIdleButNotBisection)
{
  // A particle in one corner of its box: a uniform 2x2x2 grid gives one rank everything.
  const std::vector<double> s = Nanoparticle(8000, 1.5, 2.0, 2.0, 2.0, 2);
  Decomposition uniform, slabs, tree;
  ASSERT_TRUE(uniform.SetUniform({ 2, 2, 2 }, Box));
  ASSERT_TRUE(balance::BalancedSlabs(s, { 2, 2, 2 }, Box, slabs));
  ASSERT_TRUE(balance::BalancedBisection(s, 8, Box, tree));
  EXPECT_DOUBLE_EQ(MaxOverMean(Counts(uniform, s), 8000), 8.0);
  // Slabs cut each axis at the particle's median: the octants of a ball, equal by symmetry
  // up to sampling noise.
  EXPECT_LT(MaxOverMean(Counts(slabs, s), 8000), 1.15);
  EXPECT_LT(MaxOverMean(Counts(tree, s), 8000), 1.001);
}

TEST(Balance, SlabsHaveEqualAtomsAlongEveryAxis)
{
  std::mt19937 rng(3);
  std::exponential_distribution<double> e(1.0);
  std::vector<double> s;
  for (int i = 0; i < 9000; ++i)
  {
    // Dense near the origin along x, uniform along y, all points in a thin z layer.
    s.insert(s.end(), { std::min(e(rng), 9.9), 10.0 * (i % 1000) / 1000.0, 4.5 + 1e-4 * (i % 7) });
  }
  Decomposition d;
  ASSERT_TRUE(balance::BalancedSlabs(s, { 3, 5, 1 }, Box, d));
  ASSERT_TRUE(d.IsGrid());
  EXPECT_EQ(d.GetCuts(0).front(), 0.0);
  EXPECT_EQ(d.GetCuts(0).back(), 10.0);
  for (int a = 0; a < 2; ++a)
  {
    const int n = d.GetDims()[a];
    std::vector<int> perSlab(n, 0);
    for (size_t i = 0; i < s.size() / 3; ++i)
    {
      ++perSlab[std::min(std::max(d.SlabOf(a, s[3 * i + a]), 0), n - 1)];
    }
    for (int k = 0; k < n; ++k)
    {
      EXPECT_NEAR(perSlab[k], 9000.0 / n, 2) << "axis " << a << " slab " << k;
    }
  }
}

TEST(Balance, RepeatedCoordinatesAndEmptySamplesStayValid)
{
  // A simple cubic lattice: only 4 distinct coordinates per axis, 64 points, 7 leaves.
  std::vector<double> lattice;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
      {
        lattice.insert(lattice.end(), { 1.0 + 2 * i, 1.0 + 2 * j, 1.0 + 2 * k });
      }
  Decomposition d;
  ASSERT_TRUE(balance::BalancedBisection(lattice, 7, Box, d)) << d.GetError();
  const std::vector<int> c = Counts(d, lattice);
  EXPECT_EQ(std::accumulate(c.begin(), c.end(), 0), 64);
  ASSERT_TRUE(balance::BalancedSlabs(lattice, { 8, 1, 1 }, Box, d)) << d.GetError();
  EXPECT_TRUE(d.IsValid());
  // No points at all: the part is split in proportion; every leaf still has a region.
  ASSERT_TRUE(balance::BalancedBisection({}, 5, Box, d)) << d.GetError();
  EXPECT_EQ(d.GetNumberOfBoxes(), 5);
  ASSERT_TRUE(balance::BalancedSlabs({}, { 2, 2, 1 }, Box, d));
  EXPECT_EQ(d.GetCuts(0)[1], 5.0);
  // Bad input is refused.
  EXPECT_FALSE(balance::BalancedBisection(lattice, 0, Box, d));
  EXPECT_FALSE(balance::BalancedBisection(lattice, 3, { 0, 0, 0, 1, 0, 1 }, d));
}

TEST(Balance, SampleStrideKeepsTheSampleUnderTheCap)
{
  EXPECT_EQ(balance::SampleStride(1000, balance::MaxSample), 1);
  EXPECT_EQ(balance::SampleStride(balance::MaxSample, balance::MaxSample), 1);
  EXPECT_EQ(balance::SampleStride(balance::MaxSample + 1, balance::MaxSample), 2);
  const long long n = 16777216;
  const long long stride = balance::SampleStride(n, balance::MaxSample);
  EXPECT_LE((n + stride - 1) / stride, balance::MaxSample);
}
