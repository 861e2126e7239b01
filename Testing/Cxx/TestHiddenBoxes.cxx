// The hidden-box test's pure parts (src/composite/HiddenBoxes.h): the union test of rectangles
// against a pixel raster, the coverage messages of a rectangle against the pixels they came
// from, and the plan's candidates and sources.
#include "HiddenBoxes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

using paraviz::PixelRectangle;

namespace
{
PixelRectangle Rect(int x0, int y0, int x1, int y1)
{
  PixelRectangle r;
  r.X0 = x0;
  r.Y0 = y0;
  r.X1 = x1;
  r.Y1 = y1;
  return r;
}

PixelRectangle RandomRect(std::mt19937& rng, int w, int h)
{
  std::uniform_int_distribution<int> x(0, w), y(0, h);
  int x0 = x(rng), x1 = x(rng), y0 = y(rng), y1 = y(rng);
  return Rect(std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1));
}

/// The union test by painting the pixels.
bool InUnionByPixels(const PixelRectangle& r, const std::vector<PixelRectangle>& others)
{
  for (int y = r.Y0; y < r.Y1; ++y)
  {
    for (int x = r.X0; x < r.X1; ++x)
    {
      bool in = false;
      for (const PixelRectangle& o : others)
      {
        in = in || (o.X0 <= x && x < o.X1 && o.Y0 <= y && y < o.Y1);
      }
      if (!in)
      {
        return false;
      }
    }
  }
  return true;
}
} // namespace

TEST(HiddenBoxes, UnionOfRectanglesMatchesThePixels)
{
  EXPECT_TRUE(paraviz::RectangleInUnion(Rect(2, 2, 2, 5), {})); // empty
  EXPECT_FALSE(paraviz::RectangleInUnion(Rect(0, 0, 4, 4), {}));
  // Two halves hold it; a one-pixel gap between them does not.
  EXPECT_TRUE(paraviz::RectangleInUnion(Rect(0, 0, 4, 4), { Rect(0, 0, 2, 4), Rect(2, 0, 9, 9) }));
  EXPECT_FALSE(paraviz::RectangleInUnion(Rect(0, 0, 4, 4), { Rect(0, 0, 2, 4), Rect(3, 0, 9, 9) }));
  // Four quadrants around a missing centre pixel.
  EXPECT_FALSE(paraviz::RectangleInUnion(
    Rect(0, 0, 3, 3), { Rect(0, 0, 1, 3), Rect(2, 0, 3, 3), Rect(0, 0, 3, 1), Rect(0, 2, 3, 3) }));
  std::mt19937 rng(7);
  int inside = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    const PixelRectangle r = RandomRect(rng, 12, 9);
    std::vector<PixelRectangle> others;
    const int n = static_cast<int>(rng() % 7);
    for (int i = 0; i < n; ++i)
    {
      others.push_back(RandomRect(rng, 12, 9));
    }
    const bool expected = InUnionByPixels(r, others);
    inside += expected && !r.IsEmpty() ? 1 : 0;
    ASSERT_EQ(paraviz::RectangleInUnion(r, others), expected) << "trial " << trial;
  }
  EXPECT_GT(inside, 50); // the random cases hold both answers
}

TEST(HiddenBoxes, CoverageMessagesCarryTheOpaquePixelsOfTheirRectangle)
{
  const int w = 23, h = 17;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial)
  {
    std::vector<uint32_t> image(static_cast<size_t>(w) * h);
    const int density = static_cast<int>(rng() % 4); // 0: empty ... 3: nearly full
    for (uint32_t& p : image)
    {
      const unsigned roll = rng() % 4;
      p = roll < static_cast<unsigned>(density) ? 0xff102030u : (roll == 3 ? 0x80102030u : 0u);
    }
    const PixelRectangle target = RandomRect(rng, w, h);
    const PixelRectangle r = target.Intersect(RandomRect(rng, w, h));
    std::vector<uint8_t> message;
    paraviz::EncodeRectangleCoverage(image.data(), w, r, 255u, message);
    paraviz::RectangleCoverage coverage;
    coverage.Reset(r);
    ASSERT_TRUE(coverage.Add(message.data(), message.size(), r));
    bool all = true;
    for (int y = r.Y0; y < r.Y1; ++y)
    {
      for (int x = r.X0; x < r.X1; ++x)
      {
        all = all && (image[static_cast<size_t>(y) * w + x] >> 24) == 255u;
      }
    }
    EXPECT_EQ(coverage.CoversTarget(), all) << "trial " << trial;
    // Each pixel alone: the message of a one-pixel rectangle says what the pixel is.
    for (int y = r.Y0; y < r.Y1; y += 3)
    {
      for (int x = r.X0; x < r.X1; x += 2)
      {
        const PixelRectangle one = Rect(x, y, x + 1, y + 1);
        std::vector<uint8_t> m;
        paraviz::EncodeRectangleCoverage(image.data(), w, one, 255u, m);
        paraviz::RectangleCoverage c;
        c.Reset(one);
        ASSERT_TRUE(c.Add(m.data(), m.size(), one));
        EXPECT_EQ(c.CoversTarget(), (image[static_cast<size_t>(y) * w + x] >> 24) == 255u);
      }
    }
  }
}

TEST(HiddenBoxes, CoverageOfSeveralSourcesAddsUpAndRejectsBrokenMessages)
{
  const int w = 8, h = 4;
  std::vector<uint32_t> left(w * h, 0u), right(w * h, 0u);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      (x < 4 ? left : right)[y * w + x] = 0xff000000u;
    }
  }
  const PixelRectangle all = Rect(0, 0, w, h);
  std::vector<uint8_t> a, b;
  paraviz::EncodeRectangleCoverage(left.data(), w, all, 255u, a);
  paraviz::EncodeRectangleCoverage(right.data(), w, all, 255u, b);
  paraviz::RectangleCoverage coverage;
  coverage.Reset(all);
  ASSERT_TRUE(coverage.Add(a.data(), a.size(), all));
  EXPECT_FALSE(coverage.CoversTarget());
  ASSERT_TRUE(coverage.Add(b.data(), b.size(), all));
  EXPECT_TRUE(coverage.CoversTarget());
  // A truncated message, one for a rectangle outside the target: refused.
  paraviz::RectangleCoverage broken;
  broken.Reset(all);
  EXPECT_FALSE(broken.Add(a.data(), a.size() - 1, all));
  EXPECT_FALSE(broken.Add(a.data(), a.size(), Rect(0, 0, w + 1, h)));
  // An empty message covers nothing and is well formed.
  EXPECT_TRUE(broken.Add(nullptr, 0, all));
}

TEST(HiddenBoxes, PlanNamesCandidatesAndTheirNearerSources)
{
  // Ranks front to back 2, 0, 1, 3: rank 2 is in front and holds everything.
  const std::vector<PixelRectangle> rects = { Rect(0, 0, 5, 5), Rect(5, 0, 10, 5),
                                              Rect(0, 0, 10, 10), Rect(2, 2, 8, 4) };
  const paraviz::HiddenPlan plan = paraviz::PlanHiddenTest(rects, { 2, 0, 1, 3 });
  EXPECT_FALSE(plan.IsCandidate(2)); // nearest: nothing before it
  EXPECT_EQ(plan.SourcesOf[0], std::vector<int>({ 2 }));
  EXPECT_EQ(plan.SourcesOf[1], std::vector<int>({ 2 })); // rank 0 does not meet it
  EXPECT_EQ(plan.SourcesOf[3], std::vector<int>({ 0, 1, 2 }));
  EXPECT_EQ(plan.NumberOfCandidates(), 3);
  EXPECT_EQ(plan.TargetsOf(2), std::vector<int>({ 0, 1, 3 }));
  EXPECT_EQ(plan.TargetsOf(3), std::vector<int>());
  // Rank 3 in front: rank 2 is not held by the union of what is before it.
  const paraviz::HiddenPlan other = paraviz::PlanHiddenTest(rects, { 3, 0, 1, 2 });
  EXPECT_FALSE(other.IsCandidate(2));
  EXPECT_FALSE(other.IsCandidate(3));
  EXPECT_FALSE(other.IsCandidate(0)); // (0,0)-(5,5) is not inside (2,2)-(8,4)
  // An empty rectangle (a culled rank) is never a candidate.
  const paraviz::HiddenPlan culled =
    paraviz::PlanHiddenTest({ Rect(0, 0, 4, 4), PixelRectangle() }, { 0, 1 });
  EXPECT_EQ(culled.NumberOfCandidates(), 0);
}

TEST(HiddenBoxes, PlanKeepsTheLargestOverlapsUpToTheCap)
{
  std::vector<int> order;
  for (int i = 0; i <= 20; ++i)
  {
    order.push_back(i);
  }
  // Strips that touch: 20 of them hold a 20-pixel target, but the cap keeps 16.
  std::vector<PixelRectangle> touching;
  for (int i = 0; i < 20; ++i)
  {
    touching.push_back(Rect(i, 0, i + 1, 4));
  }
  touching.push_back(Rect(0, 0, 20, 4));
  EXPECT_FALSE(paraviz::PlanHiddenTest(touching, order).IsCandidate(20));
  touching.back() = Rect(0, 0, 16, 4); // 16 strips of one pixel: all kept
  const paraviz::HiddenPlan held = paraviz::PlanHiddenTest(touching, order);
  ASSERT_TRUE(held.IsCandidate(20));
  EXPECT_EQ(held.SourcesOf[20].size(), static_cast<size_t>(paraviz::MaxHiddenSources));
}

TEST(HiddenBoxes, RankPlanEqualsTheWholePlan)
{
  // Each rank's part (PlanHiddenTestOf, a grid search) against the whole plan (every pair
  // compared) on random layouts: small and large rectangles, empty ones,
  // copies, rectangles sharing edges, a few that cover everything, any order.
  std::mt19937 random(7);
  for (int trial = 0; trial < 400; ++trial)
  {
    const int ranks = 1 + static_cast<int>(random() % (trial < 300 ? 40 : 300));
    const int w = 1 + static_cast<int>(random() % 300);
    const int h = 1 + static_cast<int>(random() % 200);
    const int scale = 1 + static_cast<int>(random() % 4); // 1: small ... 4: up to the whole image
    std::vector<PixelRectangle> rects;
    for (int r = 0; r < ranks; ++r)
    {
      const int kind = static_cast<int>(random() % 20);
      if (kind == 0)
      {
        rects.push_back(PixelRectangle()); // culled
      }
      else if (kind == 1)
      {
        rects.push_back(Rect(0, 0, w, h)); // everything
      }
      else if (kind == 2 && r > 0)
      {
        rects.push_back(rects[random() % r]); // a copy
      }
      else
      {
        const int x0 = static_cast<int>(random() % w);
        const int y0 = static_cast<int>(random() % h);
        const int dx = 1 + static_cast<int>(random() % std::max(1, w * scale / 8));
        const int dy = 1 + static_cast<int>(random() % std::max(1, h * scale / 8));
        rects.push_back(Rect(x0, y0, std::min(w, x0 + dx), std::min(h, y0 + dy)));
      }
    }
    std::vector<int> order(ranks);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), random);
    const paraviz::HiddenPlan whole = paraviz::PlanHiddenTest(rects, order);
    for (int r = 0; r < ranks; ++r)
    {
      const paraviz::HiddenRankPlan mine = paraviz::PlanHiddenTestOf(r, rects, order);
      ASSERT_EQ(mine.Sources, whole.SourcesOf[r])
        << "trial " << trial << ", " << ranks << " ranks, rank " << r;
      ASSERT_EQ(mine.Targets, whole.TargetsOf(r))
        << "trial " << trial << ", " << ranks << " ranks, rank " << r;
    }
  }
}
