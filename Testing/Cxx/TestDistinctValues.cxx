// Unit tests of src/spheres/DistinctValues.h: the distinct values of a dense span and the colours
// scattered from them, against a per-value reference, for signed, unsigned and 64-bit extremes.
#include "DistinctValues.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace
{
/// A stand-in for a lookup table: 3 bytes a value, a function of the value alone.
template <typename T>
void ColorOf(T v, unsigned char rgb[3])
{
  const unsigned long long u = static_cast<unsigned long long>(v);
  rgb[0] = static_cast<unsigned char>(u * 37);
  rgb[1] = static_cast<unsigned char>(u >> 3);
  rgb[2] = static_cast<unsigned char>(u ^ 0x5a);
}

template <typename T>
void CheckScatter(const std::vector<T>& values, size_t expectedDistinct)
{
  T lo{};
  std::vector<T> distinct;
  std::vector<std::int32_t> slot;
  ASSERT_TRUE(paraviz::DenseDistinctValues(values.data(), values.size(), 1 << 20, values.size(), lo,
                                           distinct, slot));
  ASSERT_EQ(distinct.size(), expectedDistinct);
  for (size_t k = 1; k < distinct.size(); ++k)
  {
    EXPECT_LT(distinct[k - 1], distinct[k]);
  }
  std::vector<unsigned char> few(3 * distinct.size());
  for (size_t k = 0; k < distinct.size(); ++k)
  {
    ColorOf(distinct[k], &few[3 * k]);
  }
  std::vector<unsigned char> out(3 * values.size());
  paraviz::ScatterColors(values.data(), values.size(), lo, slot, few.data(), 3, out.data());
  for (size_t i = 0; i < values.size(); ++i)
  {
    unsigned char expected[3];
    ColorOf(values[i], expected);
    ASSERT_EQ(out[3 * i], expected[0]) << i;
    ASSERT_EQ(out[3 * i + 1], expected[1]) << i;
    ASSERT_EQ(out[3 * i + 2], expected[2]) << i;
  }
}
} // namespace

TEST(DistinctValues, TypesOfAnAtomSystem)
{
  std::mt19937 random(3);
  std::uniform_int_distribution<int> type(1, 5);
  std::vector<int> values(100000);
  for (int& v : values)
  {
    v = type(random) == 3 ? 7 : type(random); // 1 2 4 5 7 and sometimes 3
  }
  std::vector<bool> seen(8, false);
  for (int v : values)
  {
    seen[v] = true;
  }
  size_t count = 0;
  for (bool s : seen)
  {
    count += s ? 1 : 0;
  }
  CheckScatter(values, count);
}

TEST(DistinctValues, NegativeAndExtremeValues)
{
  CheckScatter(std::vector<int>{ -3, 5, -3, 0, 5, 5, -1 }, 4);
  const long long big = std::numeric_limits<long long>::max();
  CheckScatter(std::vector<long long>{ big, big - 2, big, big - 1 }, 3);
  const long long small = std::numeric_limits<long long>::min();
  CheckScatter(std::vector<long long>{ small, small + 4, small }, 2);
  const unsigned long long top = std::numeric_limits<unsigned long long>::max();
  CheckScatter(std::vector<unsigned long long>{ top, top - 7, top - 7 }, 2);
  CheckScatter(std::vector<unsigned char>{ 0, 255, 128, 0 }, 3);
  CheckScatter(std::vector<int>{ 42 }, 1);
}

TEST(DistinctValues, RefusesWideSpansAndManyValues)
{
  long long lo = 0;
  std::vector<long long> distinct;
  std::vector<std::int32_t> slot;
  // A span of 2^20 + 1 values with a limit of 2^20.
  const std::vector<long long> wide{ 0, 1 << 20 };
  EXPECT_FALSE(
    paraviz::DenseDistinctValues(wide.data(), wide.size(), 1 << 20, 10, lo, distinct, slot));
  const std::vector<long long> extremes{ std::numeric_limits<long long>::min(),
                                         std::numeric_limits<long long>::max() };
  EXPECT_FALSE(paraviz::DenseDistinctValues(extremes.data(), extremes.size(), 1 << 20, 10, lo,
                                            distinct, slot));
  // Ids: every value distinct, more than the limit of distinct values.
  std::vector<long long> ids(1000);
  for (size_t i = 0; i < ids.size(); ++i)
  {
    ids[i] = static_cast<long long>(i) + 1;
  }
  EXPECT_FALSE(
    paraviz::DenseDistinctValues(ids.data(), ids.size(), 1 << 20, 250, lo, distinct, slot));
  EXPECT_TRUE(
    paraviz::DenseDistinctValues(ids.data(), ids.size(), 1 << 20, 1000, lo, distinct, slot));
  EXPECT_EQ(lo, 1);
  EXPECT_FALSE(paraviz::DenseDistinctValues(ids.data(), 0, 1 << 20, 1000, lo, distinct, slot));
}
