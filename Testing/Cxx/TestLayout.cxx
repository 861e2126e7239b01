// Where the boxes come from (src/Layout.h): every source of a partition, without MPI.
#include "Compositor.h"
#include "FrameStats.h"
#include "Layout.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace layout = paraviz::layout;
using layout::RankRow;

namespace
{
/// A rank that holds points in [lo, hi] along every axis.
RankRow Holding(std::array<double, 6> b)
{
  RankRow row;
  row.HasData = true;
  std::copy(b.begin(), b.end(), row.Bounds);
  return row;
}

/// A 2x1x1 decomposition of [0,2]x[0,1]x[0,1], cut at x = 1.
paraviz::Decomposition TwoBoxes(double cut = 1.0)
{
  paraviz::Decomposition d;
  d.SetCuts({ { { 0, cut, 2 }, { 0, 1 }, { 0, 1 } } });
  return d;
}

/// A rank with points inside box `box` of `d` (shrunk by `inset`), carrying d as metadata.
RankRow WithMetadata(const paraviz::Decomposition& d, int box, double inset = 0.1)
{
  const auto b = d.GetBoxBounds(box);
  RankRow row =
    Holding({ b[0] + inset, b[1] - inset, b[2] + inset, b[3] - inset, b[4] + inset, b[5] - inset });
  row.HasMetadata = true;
  row.Box = box;
  row.MetadataHash = layout::Hash(d);
  return row;
}
} // namespace

TEST(Layout, HashTellsDecompositionsApart)
{
  const double h = layout::Hash(TwoBoxes());
  EXPECT_EQ(h, layout::Hash(TwoBoxes()));
  EXPECT_NE(h, layout::Hash(TwoBoxes(1.5)));
  paraviz::Decomposition other;
  other.SetCuts({ { { 0, 2 }, { 0, 0.5, 1 }, { 0, 1 } } });
  EXPECT_NE(h, layout::Hash(other));
  EXPECT_EQ(h, static_cast<double>(static_cast<std::uint32_t>(h))); // exact in a double
}

TEST(Layout, TrivialIsOneBoxPerRankInRankOrder)
{
  const layout::Partition p = layout::Trivial(6);
  ASSERT_TRUE(p.Valid);
  EXPECT_EQ(p.From, layout::Source::Trivial);
  EXPECT_EQ(p.Boxes.GetNumberOfBoxes(), 6);
  EXPECT_EQ(p.BoxOfRank, (std::vector<int>{ 0, 1, 2, 3, 4, 5 }));
  EXPECT_STREQ(layout::SourceName(p.From), "none");
  EXPECT_FALSE(layout::Trivial(0).Valid);
  EXPECT_FALSE(layout::OrdersByVisibility(p));
  EXPECT_TRUE(layout::OrdersByVisibility(layout::Trivial(1)));
}

TEST(Layout, FillEmptyRanksGivesLeftoverBoxesInOrder)
{
  std::string why;
  std::vector<int> boxes{ -1, 2, -1, 0 };
  ASSERT_TRUE(layout::FillEmptyRanks(boxes, 4, why)) << why;
  EXPECT_EQ(boxes, (std::vector<int>{ 1, 2, 3, 0 }));

  std::vector<int> twice{ 1, 1, -1 };
  EXPECT_FALSE(layout::FillEmptyRanks(twice, 3, why));
  EXPECT_NE(why.find("two ranks hold data of box 1"), std::string::npos) << why;

  std::vector<int> tooFew{ 0, -1 };
  EXPECT_FALSE(layout::FillEmptyRanks(tooFew, 3, why));
  EXPECT_NE(why.find("3 boxes for 2 ranks"), std::string::npos) << why;

  std::vector<int> outside{ 5, -1 };
  EXPECT_FALSE(layout::FillEmptyRanks(outside, 2, why));
}

TEST(Layout, FromMetadataUsesTheBoxesOfTheMetadata)
{
  const paraviz::Decomposition d = TwoBoxes();
  // Rank 0 renders box 1, rank 1 box 0: the metadata's mapping, not the rank order.
  const layout::Partition p = layout::FromMetadata({ WithMetadata(d, 1), WithMetadata(d, 0) }, d);
  ASSERT_TRUE(p.Valid) << p.Reason;
  EXPECT_EQ(p.From, layout::Source::Metadata);
  EXPECT_EQ(p.BoxOfRank, (std::vector<int>{ 1, 0 }));
  EXPECT_EQ(layout::Status(p), "metadata 2x1x1");
}

TEST(Layout, FromMetadataGivesEmptyRanksTheBoxesLeftOver)
{
  paraviz::Decomposition d;
  d.SetCuts({ { { 0, 1, 2, 3 }, { 0, 1 }, { 0, 1 } } });
  const layout::Partition p = layout::FromMetadata({ RankRow(), WithMetadata(d, 0), RankRow() }, d);
  ASSERT_TRUE(p.Valid) << p.Reason;
  EXPECT_EQ(p.BoxOfRank, (std::vector<int>{ 1, 0, 2 }));
}

TEST(Layout, FromMetadataRefusesConflictsAndStrayPoints)
{
  const paraviz::Decomposition d = TwoBoxes();
  RankRow conflict = WithMetadata(d, 1);
  conflict.MetadataConflict = true;
  layout::Partition p = layout::FromMetadata({ WithMetadata(d, 0), conflict }, d);
  EXPECT_FALSE(p.Valid);
  EXPECT_NE(p.Reason.find("rank 1 holds datasets with different"), std::string::npos) << p.Reason;

  p = layout::FromMetadata({ WithMetadata(d, 0), Holding({ 1.1, 1.9, 0, 1, 0, 1 }) }, d);
  EXPECT_FALSE(p.Valid);
  EXPECT_NE(p.Reason.find("rank 1 has data without decomposition metadata"), std::string::npos);

  RankRow otherGrid = WithMetadata(d, 1);
  otherGrid.MetadataHash = layout::Hash(TwoBoxes(1.5));
  p = layout::FromMetadata({ WithMetadata(d, 0), otherGrid }, d);
  EXPECT_FALSE(p.Valid);
  EXPECT_NE(p.Reason.find("different decompositions"), std::string::npos) << p.Reason;

  p = layout::FromMetadata({ WithMetadata(d, 0), WithMetadata(d, 0) }, d);
  EXPECT_FALSE(p.Valid);
  EXPECT_NE(p.Reason.find("two ranks hold data of box 0"), std::string::npos) << p.Reason;

  // Points 0.2 beyond box 0 along x: refused without ghosts, accepted with a ghost width 0.25.
  RankRow stray = WithMetadata(d, 0);
  stray.Bounds[1] = 1.2;
  p = layout::FromMetadata({ stray, WithMetadata(d, 1) }, d);
  EXPECT_FALSE(p.Valid);
  EXPECT_NE(p.Reason.find("beyond its box 0"), std::string::npos) << p.Reason;
  stray.GhostWidth = 0.25;
  EXPECT_TRUE(layout::FromMetadata({ stray, WithMetadata(d, 1) }, d).Valid);

  EXPECT_FALSE(layout::FromMetadata({ RankRow(), RankRow() }, d).Valid); // no metadata at all
}

TEST(Layout, FromBoundsFindsTheGridOfTheRanks)
{
  // Four ranks in a 2x2x1 arrangement, listed in a scrambled order.
  const layout::Partition p =
    layout::FromBounds({ Holding({ 1.1, 2, 0, 0.9, 0, 1 }), Holding({ 0, 0.9, 1.1, 2, 0, 1 }),
                         Holding({ 0, 0.9, 0, 0.9, 0, 1 }), Holding({ 1.1, 2, 1.1, 2, 0, 1 }) });
  ASSERT_TRUE(p.Valid) << p.Reason;
  EXPECT_EQ(p.From, layout::Source::Bounds);
  EXPECT_EQ(layout::Status(p), "bounds 2x2x1");
  EXPECT_EQ(p.BoxOfRank, (std::vector<int>{ 1, 2, 0, 3 }));
  EXPECT_DOUBLE_EQ(p.Boxes.GetCuts(0)[1], 1.0); // half-way between the slabs
}

TEST(Layout, FromBoundsRefusesOverlapsAndFillsEmptyRanks)
{
  // Overlapping along x and nothing else apart: one slab for two ranks.
  layout::Partition p =
    layout::FromBounds({ Holding({ 0, 1.2, 0, 1, 0, 1 }), Holding({ 0.8, 2, 0, 1, 0, 1 }) });
  EXPECT_FALSE(p.Valid);
  EXPECT_NE(p.Reason.find("form neither a grid"), std::string::npos) << p.Reason;
  EXPECT_NE(p.Reason.find("not a recursive bisection"), std::string::npos) << p.Reason;
  EXPECT_EQ(layout::Status(p).rfind("invalid: ", 0), 0u);

  // Two ranks with data in two slabs, one empty rank: 2 grid boxes for 3 ranks, so a
  // bisection whose third leaf (the empty rank's) lies beyond the data.
  p = layout::FromBounds(
    { Holding({ 0, 0.9, 0, 1, 0, 1 }), RankRow(), Holding({ 1.1, 2, 0, 1, 0, 1 }) });
  ASSERT_TRUE(p.Valid) << p.Reason;
  EXPECT_EQ(layout::Status(p), "bounds bisection of 3");
  EXPECT_EQ(p.BoxOfRank, (std::vector<int>{ 0, 2, 1 }));
  EXPECT_GT(p.Boxes.OwnedRegion(2)[0], 2.0);
  const double right[3] = { 1.95, 0.5, 0.5 }, left[3] = { 0.1, 0.5, 0.5 };
  EXPECT_EQ(p.Boxes.OwnerOf(right), 1);
  EXPECT_EQ(p.Boxes.OwnerOf(left), 0);

  // No rank has data: the trivial grid, from the bounds.
  p = layout::FromBounds({ RankRow(), RankRow(), RankRow() });
  ASSERT_TRUE(p.Valid);
  EXPECT_EQ(p.From, layout::Source::Bounds);
  EXPECT_EQ(p.Boxes.GetNumberOfBoxes(), 3);
}

TEST(Layout, FrontToBackFollowsTheViewer)
{
  const paraviz::Decomposition d = TwoBoxes();
  const layout::Partition p = layout::FromMetadata({ WithMetadata(d, 1), WithMetadata(d, 0) }, d);
  ASSERT_TRUE(p.Valid);
  paraviz::Viewpoint right; // beyond box 1 (+x): rank 0 (box 1) is in front
  right.Position = { { 5, 0.5, 0.5 } };
  EXPECT_EQ(layout::FrontToBack(p, right), (std::vector<int>{ 0, 1 }));
  paraviz::Viewpoint left;
  left.Position = { { -5, 0.5, 0.5 } };
  EXPECT_EQ(layout::FrontToBack(p, left), (std::vector<int>{ 1, 0 }));
  EXPECT_EQ(layout::FrontToBack(layout::Trivial(3), right), (std::vector<int>{ 0, 1, 2 }));
}

TEST(Layout, ForCompositingFallsBackToTheTrivialPartition)
{
  const paraviz::Decomposition d = TwoBoxes();
  const layout::Partition valid =
    layout::FromMetadata({ WithMetadata(d, 1), WithMetadata(d, 0) }, d);
  EXPECT_EQ(layout::ForCompositing(valid, 2).BoxOfRank, valid.BoxOfRank);
  EXPECT_TRUE(layout::OrdersByVisibility(layout::ForCompositing(valid, 2)));
  // Not valid, or valid for another rank count: trivial.
  EXPECT_EQ(layout::ForCompositing(valid, 3).From, layout::Source::Trivial);
  EXPECT_EQ(layout::ForCompositing(layout::Partition(), 2).From, layout::Source::Trivial);
  EXPECT_FALSE(layout::OrdersByVisibility(layout::ForCompositing(layout::Partition(), 2)));
}

TEST(Vocabulary, CompositeModeNamesParseBack)
{
  for (int i = 0; i < paraviz::NumberOfCompositeModes; ++i)
  {
    const auto mode = static_cast<paraviz::CompositeMode>(i);
    paraviz::CompositeMode parsed = paraviz::CompositeMode::ZBuffer;
    EXPECT_TRUE(paraviz::ParseCompositeMode(paraviz::CompositeModeName(mode), parsed));
    EXPECT_EQ(parsed, mode);
  }
  paraviz::CompositeMode untouched = paraviz::CompositeMode::ZBuffer;
  EXPECT_FALSE(paraviz::ParseCompositeMode("IceT", untouched));
  EXPECT_EQ(untouched, paraviz::CompositeMode::ZBuffer);
}

TEST(Vocabulary, StatisticKeysFollowTheEnumAndAreUnique)
{
  const auto& keys = paraviz::StatisticKeys();
  for (size_t i = 0; i < keys.size(); ++i)
  {
    EXPECT_EQ(static_cast<size_t>(keys[i].Id), i) << keys[i].Name;
    for (size_t j = 0; j < i; ++j)
    {
      EXPECT_STRNE(keys[i].Name, keys[j].Name);
    }
  }
  EXPECT_EQ(keys.back().Type, paraviz::StatisticType::Text); // free text only at the end
}

TEST(Vocabulary, FrameRecordsUseTheKeys)
{
  paraviz::GlobalFrameStats g;
  g.Ranks = 3;
  g.MessagesTotal = 4;
  g.BytesSentTotal = 10;
  paraviz::FrameRecord line;
  line.Add(paraviz::Statistic::Frame, 2).Add(paraviz::Statistic::Compositor, "ParaViz");
  g.Write(line);
  line.Add(paraviz::Statistic::Order, std::vector<int>{ 2, 0, 1 });
  EXPECT_EQ(
    line.str(),
    "frame=2 compositor=ParaViz render_s=0 composite_s=0 exchange_s=0 merge_s=0 bytes_sent=10 "
    "bytes_received=0 messages=4 pixels_merged=0 order=2,0,1");
  EXPECT_EQ(g.ToString().rfind("ranks=3 render_s=0 ", 0), 0u) << g.ToString();
}

TEST(Vocabulary, FrameRecordSetsEachKeyOnceAndWritesTextKeysLast)
{
  // Stages set their own keys in any order; a key set again replaces its value in place, and
  // the text keys are written last whatever their order (paraviz.ParseStatistics reads a text
  // value up to the next text key), with line breaks inside them turned into spaces.
  paraviz::FrameRecord record;
  record.Add(paraviz::Statistic::Reason, "not\npartitioned")
    .Add(paraviz::Statistic::Compositor, "IceT")
    .Add(paraviz::Statistic::InputError, "bad line 3")
    .Add(paraviz::Statistic::Frame, 1);
  paraviz::FrameRecord later;
  later.Add(paraviz::Statistic::Frame, 2).Add(paraviz::Statistic::PasteSeconds, 0.5);
  record.Add(later);
  EXPECT_EQ(record.str(),
            "compositor=IceT frame=2 paste_s=0.5 reason=not partitioned input_error=bad line 3");
  EXPECT_EQ(record.Lines(),
            "compositor=IceT\nframe=2\npaste_s=0.5\nreason=not partitioned\n"
            "input_error=bad line 3");
  EXPECT_TRUE(record.Has(paraviz::Statistic::PasteSeconds));
  EXPECT_FALSE(record.Has(paraviz::Statistic::Ranks));
  EXPECT_EQ(record.Get(paraviz::Statistic::Frame), "2");
  EXPECT_EQ(record.Get(paraviz::Statistic::Ranks), "");
  EXPECT_EQ(record.Entries().size(), 5u);
  record.Clear();
  EXPECT_TRUE(record.Empty());
  EXPECT_EQ(record.str(), "");
}

namespace
{
/// The sub-domains of a 3x2x1 grid with uneven cuts (as after LAMMPS `balance ... shift`),
/// listed in LAMMPS `processors ... map cart` order: rank r is not box r.
std::vector<std::array<double, 6>> ShuffledGrid(std::vector<int>& boxOfRank)
{
  const std::array<std::vector<double>, 3> cuts{
    { { -1.5, 0.25, 0.3, 7 }, { 0, 0.1 + 0.2, 2 }, { -3, 3 } }
  };
  const std::vector<int> order{ 4, 0, 5, 2, 1, 3 }; // rank -> box
  std::vector<std::array<double, 6>> sub;
  for (int box : order)
  {
    const int i = box % 3, j = box / 3;
    sub.push_back({ cuts[0][i], cuts[0][i + 1], cuts[1][j], cuts[1][j + 1], -3, 3 });
  }
  boxOfRank = order;
  return sub;
}
} // namespace

TEST(Vocabulary, ResetCompositorKeepsWhatTheCallerFilled)
{
  // One record a frame: the caller's fields survive the compositor's reset, the compositor's go.
  paraviz::FrameStats stats;
  stats.RenderSeconds = 1;        // the render pass
  stats.WaitSeconds = 2;          // the barrier before compositing
  stats.CaptureSeconds = 3;       // the capture (readback) ...
  stats.PixelsRead = 4;           // ... and what it read
  stats.Culled = 1;               // the frustum culler
  stats.Rendered = 1;             // the renderer
  stats.GhostAtoms = 5;           // the data's ghost statistics ...
  stats.GhostExchangeSeconds = 6; // ... of its last update
  stats.Atoms = 7;                // the data's owned atoms
  stats.BytesSent = 8;            // Composite's own fields from here on
  stats.CompositeSeconds = 9;
  stats.VisibilityRank = 3;
  stats.Exchange = 3;
  stats.ResetCompositor();
  EXPECT_EQ(stats.RenderSeconds, 1);
  EXPECT_EQ(stats.WaitSeconds, 2);
  EXPECT_EQ(stats.CaptureSeconds, 3);
  EXPECT_EQ(stats.PixelsRead, 4u);
  EXPECT_EQ(stats.Culled, 1);
  EXPECT_EQ(stats.Rendered, 1);
  EXPECT_EQ(stats.GhostAtoms, 5u);
  EXPECT_EQ(stats.GhostExchangeSeconds, 6);
  EXPECT_EQ(stats.Atoms, 7u);
  EXPECT_EQ(stats.BytesSent, 0u);
  EXPECT_EQ(stats.CompositeSeconds, 0);
  EXPECT_EQ(stats.VisibilityRank, -1);
  EXPECT_EQ(stats.Exchange, 0);
}

TEST(Layout, FromSubdomainsGivesTheGridAndTheBoxOfEveryRank)
{
  std::vector<int> expected;
  const auto sub = ShuffledGrid(expected);
  const layout::Partition p = layout::FromSubdomains(sub);
  ASSERT_TRUE(p.Valid) << p.Reason;
  EXPECT_EQ(p.From, layout::Source::Subdomains);
  EXPECT_EQ(p.Boxes.GetDims(), (std::array<int, 3>{ { 3, 2, 1 } }));
  EXPECT_EQ(p.BoxOfRank, expected);
  EXPECT_EQ(p.Boxes.GetCuts(0), (std::vector<double>{ -1.5, 0.25, 0.3, 7 }));
  EXPECT_EQ(p.Boxes.GetCuts(1), (std::vector<double>{ 0, 0.1 + 0.2, 2 }));
  for (int r = 0; r < 6; ++r)
  {
    const auto b = p.Boxes.GetBoxBounds(p.BoxOfRank[r]);
    for (int k = 0; k < 6; ++k)
    {
      EXPECT_EQ(b[k], sub[r][k]) << "rank " << r << " bound " << k;
    }
  }
  // One rank: one box.
  const layout::Partition one = layout::FromSubdomains({ { 0, 1, 0, 1, 0, 1 } });
  ASSERT_TRUE(one.Valid) << one.Reason;
  EXPECT_EQ(one.Boxes.GetNumberOfBoxes(), 1);
  // A prime count along one axis (5x1x1).
  std::vector<std::array<double, 6>> flat;
  for (int i = 0; i < 5; ++i)
  {
    flat.push_back({ 0.1 * i, 0.1 * (i + 1), 0, 1, 0, 1 });
  }
  const layout::Partition five = layout::FromSubdomains(flat);
  ASSERT_TRUE(five.Valid) << five.Reason;
  EXPECT_EQ(five.Boxes.GetDims(), (std::array<int, 3>{ { 5, 1, 1 } }));
}

TEST(Layout, FromSubdomainsGivesABisectionForWhatIsNoGrid)
{
  // A recursive bisection (LAMMPS comm_style tiled): x cut at 1, then each half cut in y at a
  // different place. Four regions, no 2x2 grid: a bisection with the shared faces as splits.
  const std::vector<std::array<double, 6>> rcb{
    { 0, 1, 0, 0.4, 0, 1 }, { 0, 1, 0.4, 1, 0, 1 }, { 1, 2, 0, 0.7, 0, 1 }, { 1, 2, 0.7, 1, 0, 1 }
  };
  const layout::Partition p = layout::FromSubdomains(rcb);
  ASSERT_TRUE(p.Valid) << p.Reason;
  EXPECT_EQ(layout::Status(p), "subdomains bisection of 4");
  EXPECT_EQ(p.BoxOfRank, (std::vector<int>{ 0, 1, 2, 3 }));
  for (int r = 0; r < 4; ++r)
  {
    EXPECT_EQ(p.Boxes.GetBoxBounds(r), rcb[r]) << "rank " << r;
  }
  // An eye left of x = 1 and above y = 0.7 sees the left half first, its upper box first.
  paraviz::Viewpoint v;
  v.Position = { 0.5, 0.9, 5 };
  EXPECT_EQ(layout::FrontToBack(p, v), (std::vector<int>{ 1, 0, 3, 2 }));
}

TEST(Layout, FromSubdomainsRefusesWhatIsNoGridNorBisection)
{
  // A pinwheel: four regions around a central one, no plane splits them.
  const std::vector<std::array<double, 6>> pinwheel{ { 0, 2, 0, 1, 0, 1 },
                                                     { 2, 3, 0, 2, 0, 1 },
                                                     { 1, 3, 2, 3, 0, 1 },
                                                     { 0, 1, 1, 3, 0, 1 },
                                                     { 1, 2, 1, 2, 0, 1 } };
  const layout::Partition p = layout::FromSubdomains(pinwheel);
  EXPECT_FALSE(p.Valid);
  EXPECT_NE(p.Reason.find("neither a grid"), std::string::npos) << p.Reason;
  EXPECT_NE(p.Reason.find("not a recursive bisection"), std::string::npos) << p.Reason;
  // Two ranks on one region.
  const layout::Partition twice =
    layout::FromSubdomains({ { 0, 1, 0, 1, 0, 1 }, { 0, 1, 0, 1, 0, 1 } });
  EXPECT_FALSE(twice.Valid);
  EXPECT_NE(twice.Reason.find("share box"), std::string::npos) << twice.Reason;
  // Overlapping regions.
  const layout::Partition overlap =
    layout::FromSubdomains({ { 0, 1.2, 0, 1, 0, 1 }, { 1, 2, 0, 1, 0, 1 } });
  EXPECT_FALSE(overlap.Valid);
  // An empty or NaN region.
  EXPECT_FALSE(layout::FromSubdomains({ { 0, 0, 0, 1, 0, 1 } }).Valid);
  EXPECT_FALSE(layout::FromSubdomains({ { 0, std::nan(""), 0, 1, 0, 1 } }).Valid);
  EXPECT_FALSE(layout::FromSubdomains({}).Valid);
}
