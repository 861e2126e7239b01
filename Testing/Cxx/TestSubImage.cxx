// Sub-image spans and integration (Table 3) and the depth baseline.
#include "SubImage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using paraviz::IntegrateByDepth;
using paraviz::IntegrateByRank;
using paraviz::SubImage;

namespace
{
const uint32_t Red = 0xff0000ffu;
const uint32_t Green = 0xff00ff00u;
const uint32_t Blue = 0xffff0000u;

SubImage Make(int w, int h, std::initializer_list<std::pair<int, uint32_t>> pixels,
              bool depth = false)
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

TEST(SubImage, OverPixelRoundsEveryChannelToNearest)
{
  // Every front alpha, a spread of back values: each channel is front + round(back * (255 -
  // alpha) / 255), computed here in double; an empty front gives back, an opaque one front.
  for (uint32_t a = 0; a <= 255; ++a)
  {
    for (uint32_t b = 0; b <= 255; b += 3)
    {
      const uint32_t cf = a / 2; // premultiplied: a colour never exceeds its alpha
      const uint32_t front = (a << 24) | (cf << 16) | (cf << 8) | (a / 3);
      const uint32_t back = (b << 24) | (b / 2 << 16) | (b << 8) | (b / 4);
      const uint32_t out = paraviz::OverPixel(front, back);
      for (int c = 0; c < 4; ++c)
      {
        const double f = (front >> (8 * c)) & 0xffu, k = (back >> (8 * c)) & 0xffu;
        const double want = std::min(255.0, f + std::floor(k * (255.0 - a) / 255.0 + 0.5));
        ASSERT_EQ((out >> (8 * c)) & 0xffu, static_cast<uint32_t>(want))
          << "alpha " << a << " back " << b << " channel " << c;
      }
    }
  }
  EXPECT_EQ(paraviz::OverPixel(0u, Green), Green);
  EXPECT_EQ(paraviz::OverPixel(Red, Green), Red);
  // Saturation instead of a carry into the next channel for colours above their alpha.
  EXPECT_EQ(paraviz::OverPixel(0x80ff0000u, 0xffff0000u), 0xffff0000u);
}

TEST(SubImage, BlendIntegratesByOverInRankOrder)
{
  const uint32_t halfRed = 0x8000007fu; // alpha 128, premultiplied red 127
  SubImage local = Make(4, 1, { { 0, halfRed }, { 1, Red } });
  local.Blend = true;
  SubImage recv = Make(4, 1, { { 0, Green }, { 1, Green }, { 2, halfRed } });
  // Local in front: half red over green, opaque red stays, the hole takes the received pixel.
  IntegrateByRank(local, 0, recv.Color.data() + recv.Begin, recv.Begin, recv.End, 1);
  EXPECT_EQ(local.Color[0], paraviz::OverPixel(halfRed, Green));
  EXPECT_EQ(local.Color[0], 0xff007f7fu); // R 127, G and A from green: round(255 * 127 / 255)
  EXPECT_EQ(local.Color[1], Red);
  EXPECT_EQ(local.Color[2], halfRed);
  // Received in front: it goes over what is there.
  SubImage back = Make(4, 1, { { 0, Green } });
  back.Blend = true;
  IntegrateByRank(back, 3, &halfRed, 0, 1, 2);
  EXPECT_EQ(back.Color[0], paraviz::OverPixel(halfRed, Green));
  // Hiding: only alpha 255 with Blend, any pixel without.
  EXPECT_EQ(back.HidingAlpha(), 255u);
  const uint32_t row[4] = { halfRed, Red, 0u, halfRed };
  EXPECT_EQ(paraviz::NextPixelOfKind(row, 0, 4, true, back.HidingAlpha()), 1);
  EXPECT_EQ(paraviz::NextPixelOfKind(row, 0, 4, true), 0);
  EXPECT_EQ(paraviz::NextPixelOfKind(row, 1, 4, false, back.HidingAlpha()), 2);
}
