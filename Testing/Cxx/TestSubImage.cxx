// Sub-image spans and integration (Table 3) and the depth baseline.
#include "SubImage.h"

#include <gtest/gtest.h>

using paraviz::IntegrateByDepth;
using paraviz::IntegrateByRank;
using paraviz::SubImage;

namespace
{
const uint32_t Red = 0xff0000ffu;
const uint32_t Green = 0xff00ff00u;
const uint32_t Blue = 0xffff0000u;

SubImage Make(int w, int h, std::initializer_list<std::pair<int, uint32_t>> pixels, bool depth = false)
{
  SubImage s;
  s.Resize(w, h, depth);
  for (const auto& p : pixels)
  {
    s.Color[p.first] = p.second;
  }
  s.ComputeSpan();
  return s;
}
} // namespace

TEST(SubImage, SpanOfEmptyFullAndSparseImages)
{
  SubImage empty = Make(4, 3, {});
  EXPECT_TRUE(empty.IsEmpty());
  EXPECT_EQ(empty.Begin, 0);
  EXPECT_EQ(empty.End, 0);
  SubImage one = Make(4, 3, { { 5, Red } });
  EXPECT_EQ(one.Begin, 5);
  EXPECT_EQ(one.End, 6);
  SubImage ends = Make(4, 3, { { 0, Red }, { 11, Blue } });
  EXPECT_EQ(ends.Begin, 0);
  EXPECT_EQ(ends.End, 12);
  // Alpha decides emptiness, not color: black opaque is a pixel, colored transparent is not.
  SubImage alpha = Make(4, 3, { { 2, 0x00ffffffu }, { 7, 0xff000000u } });
  EXPECT_EQ(alpha.Begin, 7);
  EXPECT_EQ(alpha.End, 8);
}

TEST(SubImage, FrontLocalKeepsItsPixelsAndFillsHoles)
{
  SubImage local = Make(8, 1, { { 2, Red }, { 3, Red } });
  SubImage recv = Make(8, 1, { { 3, Green }, { 4, Green }, { 6, Green } });
  const int r = IntegrateByRank(local, 1, recv.Color.data() + recv.Begin, recv.Begin, recv.End, 4);
  EXPECT_EQ(r, 1);
  EXPECT_EQ(local.Color[2], Red);
  EXPECT_EQ(local.Color[3], Red); // front wins
  EXPECT_EQ(local.Color[4], Green);
  EXPECT_EQ(local.Color[5], 0u);
  EXPECT_EQ(local.Color[6], Green);
  EXPECT_EQ(local.Begin, 2);
  EXPECT_EQ(local.End, 7);
}

TEST(SubImage, FrontReceivedOverwritesWithOpaquePixelsOnly)
{
  SubImage local = Make(8, 1, { { 2, Red }, { 3, Red } });
  SubImage recv = Make(8, 1, { { 3, Green }, { 5, Green } });
  const int r = IntegrateByRank(local, 5, recv.Color.data() + recv.Begin, recv.Begin, recv.End, 2);
  EXPECT_EQ(r, 2);
  EXPECT_EQ(local.Color[2], Red); // received empty there
  EXPECT_EQ(local.Color[3], Green);
  EXPECT_EQ(local.Color[4], 0u);
  EXPECT_EQ(local.Color[5], Green);
}

TEST(SubImage, DisjointSpansUniteAndEmptyReceiveIsANoOp)
{
  SubImage local = Make(16, 1, { { 12, Red } });
  SubImage recv = Make(16, 1, { { 1, Blue }, { 3, Blue } });
  IntegrateByRank(local, 0, recv.Color.data() + recv.Begin, recv.Begin, recv.End, 1);
  EXPECT_EQ(local.Begin, 1);
  EXPECT_EQ(local.End, 13);
  EXPECT_EQ(local.Color[1], Blue);
  EXPECT_EQ(local.Color[12], Red);
  const SubImage before = local;
  IntegrateByRank(local, 3, nullptr, 0, 0, 1);
  EXPECT_EQ(local.Color, before.Color);
  EXPECT_EQ(local.Begin, before.Begin);
  // Into an empty local image: the span becomes the received one.
  SubImage none = Make(16, 1, {});
  IntegrateByRank(none, 0, recv.Color.data() + recv.Begin, recv.Begin, recv.End, 1);
  EXPECT_EQ(none.Begin, 1);
  EXPECT_EQ(none.End, 4);
}

TEST(SubImage, DepthBaselineNearestWins)
{
  SubImage local = Make(4, 1, { { 0, Red }, { 1, Red } }, true);
  local.Depth[0] = 0.5f;
  local.Depth[1] = 0.2f;
  SubImage recv = Make(4, 1, { { 0, Green }, { 1, Green }, { 2, Green } }, true);
  recv.Depth[0] = 0.4f;
  recv.Depth[1] = 0.2f; // equal depth: local stays
  recv.Depth[2] = 0.9f;
  IntegrateByDepth(local, recv.Color.data() + recv.Begin, recv.Depth.data() + recv.Begin,
    recv.Begin, recv.End);
  EXPECT_EQ(local.Color[0], Green);
  EXPECT_FLOAT_EQ(local.Depth[0], 0.4f);
  EXPECT_EQ(local.Color[1], Red);
  EXPECT_EQ(local.Color[2], Green);
  EXPECT_EQ(local.Color[3], 0u);
  EXPECT_EQ(local.End, 3);
}
