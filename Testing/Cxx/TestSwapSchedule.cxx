// Swap schedule (binary swap with folding), coverage masks and Auto's rule: pure functions.
#include "Compositor.h"
#include "CoverageMask.h"
#include "DirectExchange.h"
#include "SwapSchedule.h"

#include <algorithm>

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <sstream>

using paraviz::InterlacedRows;
using paraviz::PixelInterval;
using paraviz::SwapPieceCount;
using paraviz::SwapPlan;
using paraviz::SwapSchedule;
using paraviz::SwapStep;

namespace
{

std::array<int, 3> CoordsOf(const std::array<int, 3>& dims, int b)
{
  return { b % dims[0], (b / dims[0]) % dims[1], b / (dims[0] * dims[1]) };
}

/// The boxes of a group in a step on `axis`: [lo, hi] along it, everything on the axes before,
/// the box's own slab on the axes after.
std::set<int> GroupBoxes(const std::array<int, 3>& dims, const std::array<int, 3>& c, int axis,
                         int lo, int hi)
{
  std::set<int> boxes;
  const int P = dims[0] * dims[1] * dims[2];
  for (int b = 0; b < P; ++b)
  {
    const auto o = CoordsOf(dims, b);
    bool in = o[axis] >= lo && o[axis] <= hi;
    for (int a = axis + 1; a < 3; ++a)
    {
      in = in && o[a] == c[a];
    }
    if (in)
    {
      boxes.insert(b);
    }
  }
  return boxes;
}

/// Checks one step of box b against its partner's matching step; "" when they agree.
std::string CheckPair(const std::array<int, 3>& dims, int b, const SwapStep& s, const SwapStep& q)
{
  std::ostringstream err;
  const auto c = CoordsOf(dims, b), pc = CoordsOf(dims, s.Partner);
  for (int a = 0; a < 3; ++a)
  {
    if (a != s.Axis && c[a] != pc[a])
    {
      err << "partner " << s.Partner << " differs off axis " << s.Axis;
    }
  }
  if (q.Axis != s.Axis || q.Lo != s.PartnerLo || q.Hi != s.PartnerHi || q.PartnerLo != s.Lo ||
      q.PartnerHi != s.Hi)
  {
    err << "the partner's step disagrees on the groups";
  }
  if (s.Hi + 1 != s.PartnerLo && s.PartnerHi + 1 != s.Lo)
  {
    err << "groups [" << s.Lo << "," << s.Hi << "] and [" << s.PartnerLo << "," << s.PartnerHi
        << "] are not adjacent";
  }
  const bool fold = (s.Type == SwapStep::FoldSend && q.Type == SwapStep::FoldReceive) ||
    (s.Type == SwapStep::FoldReceive && q.Type == SwapStep::FoldSend);
  if (!fold && !(s.Type == SwapStep::Exchange && q.Type == SwapStep::Exchange))
  {
    err << "step kinds do not match";
  }
  if (s.Type == SwapStep::Exchange &&
      (s.SendBegin != q.KeepBegin || s.SendEnd != q.KeepEnd || s.KeepBegin != q.SendBegin ||
       s.KeepEnd != q.SendEnd))
  {
    err << "the halves do not swap";
  }
  if (s.Type == SwapStep::FoldSend && (s.SendBegin != q.KeepBegin || s.SendEnd != q.KeepEnd))
  {
    err << "the folded region is not the receiver's";
  }
  return err.str();
}

/**
 * Runs every box's steps, a pair at a time when both are at their matching step (a deadlock
 * shows as boxes left with steps), tracking the set of boxes merged into each box's region:
 * every merge must join exactly the groups its step names (contiguous along one axis), every
 * holder ends with all boxes, and every pixel of [0, pixels) lies in exactly one piece.
 */
std::string CheckGrid(const std::array<int, 3>& dims, int pixels)
{
  const int P = dims[0] * dims[1] * dims[2];
  std::vector<SwapPlan> plans(P);
  for (int b = 0; b < P; ++b)
  {
    plans[b] = SwapSchedule(dims, b, pixels);
  }
  std::vector<std::set<int>> holds(P);
  std::vector<size_t> next(P, 0);
  for (int b = 0; b < P; ++b)
  {
    holds[b].insert(b);
  }
  for (bool progress = true; progress;)
  {
    progress = false;
    for (int b = 0; b < P; ++b)
    {
      if (next[b] >= plans[b].Steps.size())
      {
        continue;
      }
      const SwapStep& s = plans[b].Steps[next[b]];
      const int p = s.Partner;
      if (p < 0 || p >= P || next[p] >= plans[p].Steps.size() ||
          plans[p].Steps[next[p]].Partner != b)
      {
        continue;
      }
      const SwapStep& q = plans[p].Steps[next[p]];
      const std::string err = CheckPair(dims, b, s, q);
      if (!err.empty())
      {
        return "box " + std::to_string(b) + ": " + err;
      }
      if (holds[b] != GroupBoxes(dims, CoordsOf(dims, b), s.Axis, s.Lo, s.Hi) ||
          holds[p] != GroupBoxes(dims, CoordsOf(dims, p), q.Axis, q.Lo, q.Hi))
      {
        return "box " + std::to_string(b) + " does not hold the group its step names";
      }
      std::set<int> merged = holds[b];
      merged.insert(holds[p].begin(), holds[p].end());
      holds[b] = holds[p] = merged;
      ++next[b];
      ++next[p];
      progress = true;
    }
  }
  std::vector<int> owners(pixels, 0);
  for (int b = 0; b < P; ++b)
  {
    if (next[b] != plans[b].Steps.size())
    {
      return "box " + std::to_string(b) + " is stuck (deadlock)";
    }
    const bool folded = !plans[b].Steps.empty() && plans[b].Steps.back().Type == SwapStep::FoldSend;
    if (plans[b].HoldsPiece == folded)
    {
      return "box " + std::to_string(b) + " holds a piece after folding away (or none without)";
    }
    if (plans[b].HoldsPiece)
    {
      if (static_cast<int>(holds[b].size()) != P)
      {
        return "holder " + std::to_string(b) + " misses boxes";
      }
      for (int px = plans[b].PieceBegin; px < plans[b].PieceEnd; ++px)
      {
        ++owners[px];
      }
    }
  }
  for (int px = 0; px < pixels; ++px)
  {
    if (owners[px] != 1)
    {
      return "pixel " + std::to_string(px) + " is in " + std::to_string(owners[px]) + " pieces";
    }
  }
  return "";
}

TEST(SwapSchedule, EveryGridUpTo6x6x6)
{
  for (int px = 1; px <= 6; ++px)
  {
    for (int py = 1; py <= 6; ++py)
    {
      for (int pz = 1; pz <= 6; ++pz)
      {
        for (int pixels : { 0, 3, 1001 })
        {
          EXPECT_EQ(CheckGrid({ px, py, pz }, pixels), "")
            << px << "x" << py << "x" << pz << " over " << pixels << " pixels";
        }
      }
    }
  }
}

TEST(SwapSchedule, PowerOfTwoPiecesAreEqualAndLevelsLogarithmic)
{
  const std::array<int, 3> dims{ 4, 2, 2 };
  for (int b = 0; b < 16; ++b)
  {
    const SwapPlan plan = SwapSchedule(dims, b, 1600);
    ASSERT_TRUE(plan.HoldsPiece);
    EXPECT_EQ(plan.PieceEnd - plan.PieceBegin, 100);
    EXPECT_EQ(plan.Steps.size(), 4u);
  }
}

TEST(SwapSchedule, OddRowFoldsIntoItsNeighbour)
{
  // 5 x 1 x 1: box 1 folds into box 0, then the four groups {0,1}, {2}, {3}, {4} swap.
  const SwapPlan p1 = SwapSchedule({ 5, 1, 1 }, 1, 100);
  ASSERT_EQ(p1.Steps.size(), 1u);
  EXPECT_EQ(p1.Steps[0].Type, SwapStep::FoldSend);
  EXPECT_EQ(p1.Steps[0].Partner, 0);
  EXPECT_FALSE(p1.HoldsPiece);
  const SwapPlan p0 = SwapSchedule({ 5, 1, 1 }, 0, 100);
  ASSERT_EQ(p0.Steps.size(), 3u);
  EXPECT_EQ(p0.Steps[0].Type, SwapStep::FoldReceive);
  EXPECT_EQ(p0.Steps[1].Partner, 2);
  EXPECT_EQ(p0.Steps[1].Lo, 0);
  EXPECT_EQ(p0.Steps[1].Hi, 1);
  EXPECT_EQ(p0.Steps[2].Partner, 3);
  EXPECT_EQ(p0.Steps[2].PartnerLo, 3);
  EXPECT_EQ(p0.Steps[2].PartnerHi, 4);
}

TEST(SwapSchedule, PieceCountIsTheProductOfPowersOfTwo)
{
  EXPECT_EQ(SwapPieceCount({ 1, 1, 1 }), 1);
  EXPECT_EQ(SwapPieceCount({ 4, 2, 2 }), 16);
  EXPECT_EQ(SwapPieceCount({ 7, 1, 1 }), 4);
  EXPECT_EQ(SwapPieceCount({ 3, 5, 6 }), 2 * 4 * 4);
}

TEST(SwapSchedule, InterlacedRowsArePermutationsThatSpreadEveryHalf)
{
  for (int height : { 1, 2, 7, 48, 54, 768, 1080 })
  {
    for (int pieces : { 1, 2, 4, 16, 64, 1024 })
    {
      const std::vector<int> rows = InterlacedRows(height, pieces);
      ASSERT_EQ(rows.size(), static_cast<size_t>(height));
      std::vector<int> seen(height, 0);
      for (int r : rows)
      {
        ASSERT_GE(r, 0);
        ASSERT_LT(r, height);
        ++seen[r];
      }
      EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), height) << height << " " << pieces;
      if (pieces == 1)
      {
        EXPECT_EQ(rows[height - 1], height - 1);
      }
    }
  }
  // Each half of the interlaced image holds rows from the whole screen: of any band of 64
  // consecutive screen rows, the first interlaced half gets 32 (16 pieces: blocks of 8).
  const std::vector<int> rows = InterlacedRows(768, 16);
  for (int band = 0; band + 64 <= 768; band += 64)
  {
    int first = 0;
    for (int r = band; r < band + 64; ++r)
    {
      first += rows[r] < 384 ? 1 : 0;
    }
    EXPECT_EQ(first, 32) << "band " << band;
  }
}

TEST(CoverageMask, IntervalsUniteEncodeAndDecode)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial)
  {
    const int n = 1 + static_cast<int>(rng() % 300);
    std::vector<uint32_t> a(n), b(n);
    for (int p = 0; p < n; ++p)
    {
      a[p] = rng() % 3 == 0 ? 0xff000000u : 0u;
      b[p] = rng() % 4 == 0 ? 0xff000000u : 0u;
    }
    std::vector<PixelInterval> ia, ib, both;
    paraviz::CoveredIntervals(a.data(), 0, n, ia);
    paraviz::CoveredIntervals(b.data(), 0, n, ib);
    paraviz::UniteIntervals(ia, ib, both);
    // The union covers exactly the pixels covered in a or b, as sorted, separated intervals.
    std::vector<char> covered(n, 0);
    for (size_t i = 0; i < both.size(); ++i)
    {
      ASSERT_LT(both[i].first, both[i].second);
      if (i > 0)
      {
        ASSERT_LT(both[i - 1].second, both[i].first);
      }
      std::fill(covered.begin() + both[i].first, covered.begin() + both[i].second, 1);
    }
    for (int p = 0; p < n; ++p)
    {
      ASSERT_EQ(covered[p] != 0, (a[p] | b[p]) != 0) << "pixel " << p;
    }
    // EncodeIntervals gives the runs DecodeCoverage reads back over [first, last).
    std::vector<uint32_t> runs;
    paraviz::EncodeIntervals(both, runs);
    std::vector<PixelInterval> back;
    const int begin = both.empty() ? 0 : both.front().first;
    const int end = both.empty() ? 0 : both.back().second;
    ASSERT_TRUE(paraviz::DecodeCoverage(runs.data(), runs.size(), begin, end, back));
    EXPECT_EQ(back, both);
  }
}

// Images made of runs (1 to 100 pixels, alpha 1 to 255 where non-empty), so that the 16-pixel
// blocks of NextPixelOfKind are often all of one kind and often mixed: the block scan, the
// coverage intervals built on it and SubtractIntervals agree with a pixel-by-pixel reading.
TEST(CoverageMask, BlockScanAndSubtractionMatchPixelByPixel)
{
  std::mt19937 rng(11);
  auto runsImage = [&rng](int n)
  {
    std::vector<uint32_t> c(n, 0);
    bool on = rng() % 2 == 0;
    for (int p = 0; p < n;)
    {
      const int len = 1 + static_cast<int>(rng() % 100);
      for (int k = p; k < std::min(n, p + len); ++k)
      {
        c[k] = on ? ((1 + rng() % 255) << 24) | (rng() & 0xffffffu) : (rng() & 0xffffffu);
      }
      p += len;
      on = !on;
    }
    return c;
  };
  for (int trial = 0; trial < 300; ++trial)
  {
    const int n = 1 + static_cast<int>(rng() % 3000);
    const std::vector<uint32_t> a = runsImage(n), b = runsImage(n);
    for (int probe = 0; probe < 20; ++probe)
    {
      const int p = static_cast<int>(rng() % n);
      const int end = p + static_cast<int>(rng() % (n - p + 1));
      for (bool nonEmpty : { true, false })
      {
        int q = p;
        while (q < end && paraviz::IsEmptyPixel(a[q]) == nonEmpty)
        {
          ++q;
        }
        ASSERT_EQ(paraviz::NextPixelOfKind(a.data(), p, end, nonEmpty), q) << p << " " << end;
      }
    }
    const int begin = static_cast<int>(rng() % n);
    std::vector<PixelInterval> ia, ib, diff;
    paraviz::CoveredIntervals(a.data(), begin, n, ia);
    paraviz::CoveredIntervals(b.data(), 0, n, ib);
    paraviz::SubtractIntervals(ia, ib, diff);
    std::vector<char> inA(n, 0), inDiff(n, 0);
    for (const PixelInterval& u : ia)
    {
      ASSERT_LT(u.first, u.second);
      std::fill(inA.begin() + u.first, inA.begin() + u.second, 1);
    }
    for (size_t i = 0; i < diff.size(); ++i)
    {
      ASSERT_LT(diff[i].first, diff[i].second);
      if (i > 0)
      {
        ASSERT_LE(diff[i - 1].second, diff[i].first);
      }
      std::fill(inDiff.begin() + diff[i].first, inDiff.begin() + diff[i].second, 1);
    }
    for (int p = 0; p < n; ++p)
    {
      ASSERT_EQ(inA[p] != 0, p >= begin && !paraviz::IsEmptyPixel(a[p])) << "pixel " << p;
      ASSERT_EQ(inDiff[p] != 0, inA[p] && paraviz::IsEmptyPixel(b[p])) << "pixel " << p;
    }
  }
}

TEST(DirectExchange, FrontToBackOrderPutsEveryOccluderFirst)
{
  // For every viewer cell of a 3 x 2 x 4 grid (inside and outside), a box that lies between the
  // viewer and another box along every axis (so it can hide it) comes first.
  const std::array<int, 3> dims{ 3, 2, 4 };
  auto between = [](int e, int x, int c) { return (e <= x && x <= c) || (c <= x && x <= e); };
  for (int vx = -1; vx <= 3; ++vx)
    for (int vy = -1; vy <= 2; ++vy)
      for (int vz = -1; vz <= 4; ++vz)
      {
        const std::array<int, 3> viewer{ vx, vy, vz };
        const std::vector<int> order = paraviz::FrontToBackBoxes(dims, viewer);
        ASSERT_EQ(order.size(), 24u);
        std::vector<int> position(24, -1);
        for (int v = 0; v < 24; ++v)
        {
          position[order[v]] = v;
        }
        ASSERT_EQ(std::count(position.begin(), position.end(), -1), 0);
        for (int b = 0; b < 24; ++b)
          for (int c = 0; c < 24; ++c)
          {
            const std::array<int, 3> pb{ b % 3, (b / 3) % 2, b / 6 },
              pc{ c % 3, (c / 3) % 2, c / 6 };
            bool nearer = b != c;
            for (int a = 0; a < 3; ++a)
            {
              nearer = nearer && between(viewer[a], pb[a], pc[a]);
            }
            if (nearer)
            {
              EXPECT_LT(position[b], position[c]) << b << " before " << c;
            }
          }
      }
}

TEST(CoverageMask, RoundTripOnRandomImages)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial)
  {
    const int n = 1 + static_cast<int>(rng() % 300);
    std::vector<uint32_t> color(n);
    const unsigned density = rng() % 5;
    for (auto& c : color)
    {
      c = (rng() % 5) < density ? 0xff000000u | (rng() & 0xffffffu) : 0u;
    }
    const int begin = static_cast<int>(rng() % n),
              end = begin + static_cast<int>(rng() % (n - begin + 1));
    std::vector<uint32_t> runs;
    paraviz::EncodeCoverage(color.data(), begin, end, runs);
    ASSERT_EQ(runs.size() % 2, 0u);
    std::vector<PixelInterval> covered;
    ASSERT_TRUE(paraviz::DecodeCoverage(runs.data(), runs.size(), begin, end, covered));
    std::vector<char> isCovered(n, 0);
    for (const auto& c : covered)
    {
      for (int p = c.first; p < c.second; ++p)
      {
        isCovered[p] = 1;
      }
    }
    for (const auto& u : paraviz::UncoveredIntervals(begin, end, covered))
    {
      for (int p = u.first; p < u.second; ++p)
      {
        EXPECT_FALSE(isCovered[p]);
        isCovered[p] = 2;
      }
    }
    for (int p = 0; p < n; ++p)
    {
      const bool inside = p >= begin && p < end;
      const bool full = (color[p] >> 24) != 0;
      EXPECT_EQ(isCovered[p], !inside ? 0 : (full ? 1 : 2)) << "pixel " << p;
    }
  }
}

TEST(CoverageMask, DenseIsTwoWordsEmptyIsNone)
{
  std::vector<uint32_t> dense(1000, 0xff112233u), empty(1000, 0u), runs;
  paraviz::EncodeCoverage(dense.data(), 10, 990, runs);
  EXPECT_EQ(runs, (std::vector<uint32_t>{ 0, 980 }));
  runs.clear();
  paraviz::EncodeCoverage(empty.data(), 0, 1000, runs);
  EXPECT_TRUE(runs.empty());
}

TEST(CoverageMask, VarintsRoundTripAndRefuseTruncation)
{
  const std::vector<uint32_t> values{ 0,     1,       127,     128,       300,       16383,
                                      16384, 2097151, 2097152, 268435455, 268435456, 0xffffffffu };
  std::vector<uint8_t> bytes;
  paraviz::PackVarints(values.data(), values.size(), bytes);
  // 1 byte below 2^7, 2 below 2^14, 3 below 2^21, 4 below 2^28, else 5.
  EXPECT_EQ(bytes.size(), 3u * 1 + 3 * 2 + 2 * 3 + 2 * 4 + 2 * 5);
  std::vector<uint32_t> back;
  ASSERT_TRUE(paraviz::UnpackVarints(bytes.data(), bytes.size(), back));
  EXPECT_EQ(back, values);
  EXPECT_FALSE(paraviz::UnpackVarints(bytes.data(), bytes.size() - 1, back));
  const std::vector<uint8_t> tooLong{ 0xff, 0xff, 0xff, 0xff, 0xff, 0x01 };
  EXPECT_FALSE(paraviz::UnpackVarints(tooLong.data(), tooLong.size(), back));
  const std::vector<uint8_t> tooBig{ 0xff, 0xff, 0xff, 0xff, 0x7f };
  EXPECT_FALSE(paraviz::UnpackVarints(tooBig.data(), tooBig.size(), back));
}

TEST(CoverageMask, MalformedRunsAreRefused)
{
  std::vector<PixelInterval> covered;
  const uint32_t odd[] = { 1, 2, 3 };
  EXPECT_FALSE(paraviz::DecodeCoverage(odd, 3, 0, 100, covered));
  const uint32_t past[] = { 10, 95 };
  EXPECT_FALSE(paraviz::DecodeCoverage(past, 2, 0, 100, covered));
  const uint32_t zeroRun[] = { 0, 5, 0, 5 };
  EXPECT_FALSE(paraviz::DecodeCoverage(zeroRun, 4, 0, 100, covered));
  const uint32_t emptyCovered[] = { 3, 0 };
  EXPECT_FALSE(paraviz::DecodeCoverage(emptyCovered, 2, 0, 100, covered));
  const uint32_t fine[] = { 0, 5, 3, 2 };
  EXPECT_TRUE(paraviz::DecodeCoverage(fine, 4, 20, 100, covered));
  EXPECT_EQ(covered, (std::vector<PixelInterval>{ { 20, 25 }, { 28, 30 } }));
}

TEST(ChooseExchange, DocumentedRule)
{
  using paraviz::ChooseExchange;
  using paraviz::CompositeExchange;
  using paraviz::CompositeMode;
  const long long image = 1024LL * 768;
  const CompositeMode Z = CompositeMode::ZBuffer, V = CompositeMode::ParaViz;
  EXPECT_EQ(ChooseExchange(Z, 1, 1, image), CompositeExchange::Tree);
  EXPECT_EQ(ChooseExchange(Z, 3, 3, image), CompositeExchange::Tree);
  EXPECT_EQ(ChooseExchange(Z, 4, 4, image), CompositeExchange::Swap);
  EXPECT_EQ(ChooseExchange(Z, 8, 8, image), CompositeExchange::Swap);
  EXPECT_EQ(ChooseExchange(Z, 8, 7, image), CompositeExchange::Tree); // an idle rank: the tree
  EXPECT_EQ(ChooseExchange(Z, 8, 3, image), CompositeExchange::Tree);
  EXPECT_EQ(ChooseExchange(Z, 8, 8, 4096LL * 8), CompositeExchange::Swap);
  EXPECT_EQ(ChooseExchange(Z, 8, 8, 4096LL * 8 - 1), CompositeExchange::Tree);
  EXPECT_EQ(ChooseExchange(Z, 256, 256, image), CompositeExchange::Tree);
  // ParaViz mode: the direct exchange from 4 ranks on, whatever the activity and image size.
  EXPECT_EQ(ChooseExchange(V, 1, 1, image), CompositeExchange::Tree);
  EXPECT_EQ(ChooseExchange(V, 3, 3, image), CompositeExchange::Tree);
  EXPECT_EQ(ChooseExchange(V, 4, 4, image), CompositeExchange::Direct);
  EXPECT_EQ(ChooseExchange(V, 8, 1, 4096), CompositeExchange::Direct);
  EXPECT_EQ(ChooseExchange(V, 1024, 1024, image), CompositeExchange::Direct);
  EXPECT_STREQ(paraviz::CompositeExchangeName(CompositeExchange::Direct), "direct");
  EXPECT_STREQ(paraviz::CompositeExchangeName(CompositeExchange::Swap), "swap");
  EXPECT_STREQ(paraviz::CompositeExchangeName(CompositeExchange::Tree), "tree");
  EXPECT_STREQ(paraviz::CompositeExchangeName(CompositeExchange::Auto), "auto");
}

} // namespace
