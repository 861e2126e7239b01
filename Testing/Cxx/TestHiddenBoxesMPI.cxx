// paraviz::HiddenBoxTest (src/composite/HiddenBoxes.h) under mpirun at any rank count up to
// MaxHiddenSources + 1: random frames of random rectangles and images (opaque, translucent and
// empty pixels), a random visibility order, some ranks testing before "drawing" (the guess),
// hidden ones sending nothing. Every rank computes every rank's image, so each checks its own
// answer against the pixels: hidden exactly when every pixel of its rectangle has an opaque
// pixel of a rank before it. Prints "hidden boxes MPI test: all ranks passed" on rank 0.
#include "HiddenBoxes.h"
#include "MPIGTestMain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

using paraviz::PixelRectangle;
using paraviz_test::MPIRank;
using paraviz_test::MPISize;

namespace
{
const int W = 40, H = 30;

struct Frame
{
  std::vector<PixelRectangle> Rects;
  std::vector<std::vector<uint32_t>> Images;
  std::vector<int> Order;
  std::vector<char> Guess;
};

/// The same frame on every rank (seeded by the frame number): ranks mostly over one middle
/// region, so that the ranks behind are often held and sometimes hidden.
Frame MakeFrame(int f, int P)
{
  std::mt19937 rng(1000 + f);
  Frame frame;
  frame.Order.resize(P);
  std::iota(frame.Order.begin(), frame.Order.end(), 0);
  std::shuffle(frame.Order.begin(), frame.Order.end(), rng);
  const int holes = static_cast<int>(rng() % 3); // 0: none, 1: a few, 2: many
  for (int r = 0; r < P; ++r)
  {
    PixelRectangle rect;
    const unsigned kind = rng() % 6;
    if (kind == 0)
    {
      rect = PixelRectangle(); // culled
    }
    else if (kind < 3)
    {
      rect.X0 = 0, rect.Y0 = 0, rect.X1 = W, rect.Y1 = H; // the whole view
    }
    else
    {
      rect.X0 = static_cast<int>(rng() % 12);
      rect.Y0 = static_cast<int>(rng() % 9);
      rect.X1 = W - static_cast<int>(rng() % 12);
      rect.Y1 = H - static_cast<int>(rng() % 9);
    }
    std::vector<uint32_t> image(static_cast<size_t>(W) * H, 0u);
    for (int y = rect.Y0; y < rect.Y1; ++y)
    {
      for (int x = rect.X0; x < rect.X1; ++x)
      {
        const unsigned roll = rng() % 100;
        uint32_t p = 0xff336699u;
        if ((holes == 1 && roll < 1) || (holes == 2 && roll < 20))
        {
          p = roll % 2 ? 0u : 0x7f336699u; // empty or translucent: hides nothing
        }
        image[static_cast<size_t>(y) * W + x] = p;
      }
    }
    frame.Rects.push_back(rect);
    frame.Images.push_back(image);
    frame.Guess.push_back(static_cast<char>(rng() % 2));
  }
  return frame;
}

/// Whether every pixel of rank s's rectangle has an opaque pixel of a rank before it.
bool HiddenByPixels(const Frame& frame, int s)
{
  const PixelRectangle& r = frame.Rects[s];
  if (r.IsEmpty())
  {
    return false;
  }
  const auto at = std::find(frame.Order.begin(), frame.Order.end(), s);
  for (int y = r.Y0; y < r.Y1; ++y)
  {
    for (int x = r.X0; x < r.X1; ++x)
    {
      bool hidden = false;
      for (auto q = frame.Order.begin(); q != at && !hidden; ++q)
      {
        hidden = (frame.Images[*q][static_cast<size_t>(y) * W + x] >> 24) == 255u;
      }
      if (!hidden)
      {
        return false;
      }
    }
  }
  return true;
}
} // namespace

TEST(HiddenBoxesMPI, AnswersMatchThePixelsWhateverTheGuess)
{
  const int P = MPISize();
  const int me = MPIRank();
  ASSERT_LE(P, paraviz::MaxHiddenSources + 1) << "the pixel check assumes no source cap";
  MPI_Comm comm;
  MPI_Comm_dup(MPI_COMM_WORLD, &comm);
  paraviz::HiddenBoxTest test;
  int hiddenSeen = 0, shownSeen = 0, candidatesSeen = 0;
  for (int f = 0; f < 60; ++f)
  {
    const Frame frame = MakeFrame(f, P);
    const bool any = test.Begin(comm, frame.Rects[me], frame.Order);
    // This rank's part of the plan is the whole plan's; it takes part when it is a candidate
    // or a source of one.
    const paraviz::HiddenPlan whole = paraviz::PlanHiddenTest(frame.Rects, frame.Order);
    EXPECT_EQ(test.Plan().Sources, whole.SourcesOf[me]) << "frame " << f;
    EXPECT_EQ(test.Plan().Targets, whole.TargetsOf(me)) << "frame " << f;
    EXPECT_EQ(any, whole.IsCandidate(me) || !whole.TargetsOf(me).empty()) << "frame " << f;
    const bool expected = HiddenByPixels(frame, me);
    // Complete without a cap: hidden by the pixels makes a candidate.
    EXPECT_TRUE(!expected || test.IsCandidate()) << "frame " << f;
    bool answer = false;
    if (any && test.IsCandidate() && frame.Guess[me])
    {
      answer = test.Test(); // before drawing
    }
    if (answer)
    {
      test.SendNothing(); // hidden: drew nothing
    }
    else
    {
      test.SendCoverage(frame.Images[me].data(), W);
    }
    if (any && test.IsCandidate())
    {
      answer = test.Test(); // after drawing (or the kept answer)
      ++candidatesSeen;
    }
    test.End();
    EXPECT_EQ(answer, expected) << "frame " << f << " rank " << me;
    hiddenSeen += expected ? 1 : 0;
    shownSeen += !test.Plan().Sources.empty() && !expected ? 1 : 0;
  }
  MPI_Comm_free(&comm);
  int counts[3] = { hiddenSeen, shownSeen, candidatesSeen };
  MPI_Allreduce(MPI_IN_PLACE, counts, 3, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (P > 1)
  {
    EXPECT_GT(counts[0], 0) << "no frame hid a rank: the cases test nothing";
    EXPECT_GT(counts[1], 0) << "every candidate was hidden: the cases test nothing";
  }
}

int main(int argc, char** argv)
{
  return paraviz_test::RunMPIGTests(argc, argv, "hidden boxes MPI test");
}
