// Bisection (k-d tree) decompositions: the tree's regions, its ghost rule, its packing, the
// recognition of a bisection from boxes alone, and its visibility order, checked geometrically
// as the grid's is (TestVisibilityRank): along every line of sight the boxes it passes through
// come in strictly increasing order. Random trees of 1 to 64 leaves (depth up to 6 and beyond,
// uneven splits), eyes outside, inside every box and exactly on every split plane, parallel
// projections along and across the split normals.
#include "BisectionTestSupport.h"
#include "PixelSide.h"
#include "RayOrder.h"
#include "VisibilityRank.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using paraviz::BisectionNode;
using paraviz::Decomposition;
using paraviz::Viewpoint;

namespace
{
const std::array<double, 6> Domain{ { -1.0, 2.0, 0.5, 1.7, 10.0, 12.5 } };

/// The key of CheckRayOrder: each box's position in the order.
std::vector<int> Positions(const std::vector<int>& order)
{
  std::vector<int> at(order.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    at[order[i]] = static_cast<int>(i);
  }
  return at;
}

/// Every split plane's coordinate with its axis (eyes are put exactly on them).
std::vector<std::pair<int, double>> Splits(const Decomposition& d)
{
  std::vector<std::pair<int, double>> s;
  for (const BisectionNode& n : d.GetBisection())
  {
    if (n.Axis >= 0)
    {
      s.emplace_back(n.Axis, n.Split);
    }
  }
  return s;
}
} // namespace

TEST(Bisection, SetBisectionChecksTheTree)
{
  Decomposition d;
  // Root splits x at 0.5: box 1 below, box 0 above.
  std::vector<BisectionNode> nodes(3);
  nodes[0] = { 0, 0.5, 1, 2, -1 };
  nodes[1].Box = 1;
  nodes[2].Box = 0;
  ASSERT_TRUE(d.SetBisection(Domain, nodes)) << d.GetError();
  EXPECT_FALSE(d.IsGrid());
  EXPECT_EQ(d.GetNumberOfBoxes(), 2);
  EXPECT_EQ(d.Describe(), "bisection of 2");
  const double below[3] = { 0.4999, 1, 11 }, on[3] = { 0.5, 1, 11 }, far[3] = { -50, 9, 99 };
  EXPECT_EQ(d.OwnerOf(below), 1);
  EXPECT_EQ(d.OwnerOf(on), 0); // the half-open rule: on the split is above it
  EXPECT_EQ(d.OwnerOf(far), 1);
  const double nan[3] = { std::nan(""), 0, 0 };
  EXPECT_EQ(d.OwnerOf(nan), -1);
  const auto r1 = d.OwnedRegion(1);
  EXPECT_TRUE(std::isinf(r1[0]) && r1[1] == 0.5 && std::isinf(r1[2]) && std::isinf(r1[5]));
  EXPECT_EQ(d.GetBoxBounds(0), (std::array<double, 6>{ 0.5, 2.0, 0.5, 1.7, 10.0, 12.5 }));

  auto bad = nodes;
  bad[0].Split = 2.0; // on the domain's face: not strictly inside
  EXPECT_FALSE(d.SetBisection(Domain, bad));
  EXPECT_FALSE(d.IsValid());
  bad = nodes;
  bad[2].Box = 1; // box 1 twice, box 0 never
  EXPECT_FALSE(d.SetBisection(Domain, bad));
  bad = nodes;
  bad[0].High = 1; // node 1 reached twice
  EXPECT_FALSE(d.SetBisection(Domain, bad));
  bad = nodes;
  bad.push_back(BisectionNode{}); // an orphan
  EXPECT_FALSE(d.SetBisection(Domain, bad));
  bad = nodes;
  bad[0].Axis = 3;
  EXPECT_FALSE(d.SetBisection(Domain, bad));
  // A child's split must lie inside the part its parent leaves it.
  std::vector<BisectionNode> deep(5);
  deep[0] = { 0, 0.5, 1, 2, -1 };
  deep[1] = { 0, 0.7, 3, 4, -1 }; // 0.7 is above the parent's 0.5: outside node 1's part
  deep[2].Box = 0;
  deep[3].Box = 1;
  deep[4].Box = 2;
  EXPECT_FALSE(d.SetBisection(Domain, deep));
  deep[1].Split = 0.1;
  EXPECT_TRUE(d.SetBisection(Domain, deep)) << d.GetError();
}

TEST(Bisection, RegionsTileSpaceAndOwnerOfAgrees)
{
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int leaves = 1; leaves <= 40; ++leaves)
  {
    const Decomposition d = coretest::RandomBisection(leaves, Domain, rng);
    ASSERT_TRUE(d.IsValid()) << d.GetError();
    ASSERT_EQ(d.GetNumberOfBoxes(), leaves);
    for (int k = 0; k < 400; ++k)
    {
      double p[3];
      for (int a = 0; a < 3; ++a)
      {
        p[a] = Domain[2 * a] + u(rng) * (Domain[2 * a + 1] - Domain[2 * a]);
      }
      // On a split plane now and then: the half-open rule must agree with the regions.
      const auto s = Splits(d);
      if (!s.empty() && k % 5 == 0)
      {
        const auto& pick = s[rng() % s.size()];
        p[pick.first] = pick.second;
      }
      int inside = 0, owner = -1;
      for (int b = 0; b < leaves; ++b)
      {
        const auto r = d.OwnedRegion(b);
        bool in = true;
        for (int a = 0; a < 3; ++a)
        {
          in = in && r[2 * a] <= p[a] && p[a] < r[2 * a + 1];
        }
        inside += in ? 1 : 0;
        owner = in ? b : owner;
      }
      ASSERT_EQ(inside, 1) << "a point must lie in exactly one region";
      ASSERT_EQ(d.OwnerOf(p), owner);
    }
  }
}

TEST(Bisection, BoxesWithinReachIsTheRegionTest)
{
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.2, 1.2), reach(0.0, 0.8);
  for (int leaves : { 1, 2, 3, 7, 16, 33 })
  {
    const Decomposition d = coretest::RandomBisection(leaves, Domain, rng);
    for (int k = 0; k < 500; ++k)
    {
      double p[3];
      for (int a = 0; a < 3; ++a)
      {
        p[a] = Domain[2 * a] + u(rng) * (Domain[2 * a + 1] - Domain[2 * a]);
      }
      const double w = k % 7 == 0 ? 0.0 : reach(rng);
      std::vector<int> got, want;
      d.BoxesWithinReach(p, w, got);
      for (int b = 0; b < leaves; ++b)
      {
        const auto r = d.OwnedRegion(b);
        bool in = true;
        for (int a = 0; a < 3; ++a)
        {
          in = in && p[a] >= r[2 * a] - w && p[a] <= r[2 * a + 1] + w;
        }
        if (in)
        {
          want.push_back(b);
        }
      }
      ASSERT_EQ(got, want) << leaves << " leaves, reach " << w;
    }
  }
  // The grid answers the same question the same way.
  Decomposition g;
  ASSERT_TRUE(g.SetUniform({ 3, 2, 2 }, Domain));
  const double p[3] = { 0.0, 1.1, 11.25 };
  std::vector<int> got;
  g.BoxesWithinReach(p, 0.05, got);
  EXPECT_EQ(got, (std::vector<int>{ 0, 1, 3, 4, 6, 7, 9, 10 }));
}

TEST(Bisection, PackAndUnpackRoundTrip)
{
  std::mt19937 rng(2);
  const Decomposition d = coretest::RandomBisection(13, Domain, rng);
  Decomposition e;
  ASSERT_TRUE(e.Unpack(d.Pack())) << e.GetError();
  EXPECT_EQ(e.Pack(), d.Pack());
  EXPECT_EQ(e.Describe(), "bisection of 13");
  Decomposition g;
  ASSERT_TRUE(g.SetUniform({ 2, 3, 1 }, Domain));
  ASSERT_TRUE(e.Unpack(g.Pack()));
  EXPECT_TRUE(e.IsGrid());
  EXPECT_EQ(e.GetDims(), (std::array<int, 3>{ 2, 3, 1 }));
  std::vector<double> broken = d.Pack();
  broken.pop_back();
  EXPECT_FALSE(e.Unpack(broken));
  broken = d.Pack();
  broken[7 + 2] = 0.5; // a child index that is not an integer
  EXPECT_FALSE(e.Unpack(broken));
  EXPECT_FALSE(e.Unpack({}));
}

TEST(Bisection, RecognisesEveryRandomTreeFromItsBoxes)
{
  std::mt19937 rng(21);
  for (int leaves = 1; leaves <= 64; ++leaves)
  {
    const Decomposition d = coretest::RandomBisection(leaves, Domain, rng);
    std::vector<std::array<double, 6>> boxes(leaves);
    std::vector<std::array<double, 6>> shrunk(leaves);
    for (int b = 0; b < leaves; ++b)
    {
      boxes[b] = d.GetBoxBounds(b);
      shrunk[b] = boxes[b];
      for (int a = 0; a < 3; ++a)
      {
        // Point bounds: the atoms stop short of the faces.
        const double w = boxes[b][2 * a + 1] - boxes[b][2 * a];
        shrunk[b][2 * a] += 0.01 * w;
        shrunk[b][2 * a + 1] -= 0.01 * w;
      }
    }
    for (bool strict : { false, true })
    {
      std::vector<BisectionNode> nodes;
      std::array<double, 6> bounds;
      std::string why;
      ASSERT_TRUE(paraviz::RecogniseBisection(strict ? shrunk : boxes, strict, nodes, bounds, why))
        << leaves << " leaves: " << why;
      Decomposition r;
      ASSERT_TRUE(r.SetBisection(bounds, nodes)) << r.GetError();
      // Each input box lies in its own leaf's region.
      for (int b = 0; b < leaves; ++b)
      {
        const auto box = strict ? shrunk[b] : boxes[b];
        const double centre[3] = { 0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3]),
                                   0.5 * (box[4] + box[5]) };
        ASSERT_EQ(r.OwnerOf(centre), b);
        const auto region = r.OwnedRegion(b);
        for (int a = 0; a < 3; ++a)
        {
          ASSERT_LE(region[2 * a], box[2 * a]);
          ASSERT_GE(region[2 * a + 1], box[2 * a + 1]);
        }
      }
    }
  }
}

TEST(Bisection, RefusesOverlappingAndInterlockingBoxes)
{
  std::vector<BisectionNode> nodes;
  std::array<double, 6> bounds;
  std::string why;
  // Two boxes that overlap.
  EXPECT_FALSE(paraviz::RecogniseBisection({ { { 0, 2, 0, 1, 0, 1 } }, { { 1, 3, 0, 1, 0, 1 } } },
                                           false, nodes, bounds, why));
  EXPECT_NE(why.find("not a recursive bisection"), std::string::npos) << why;
  // A pinwheel: four boxes around a hole tile a square, but no line splits them.
  const std::vector<std::array<double, 6>> pinwheel{ { { 0, 2, 0, 1, 0, 1 } },
                                                     { { 2, 3, 0, 2, 0, 1 } },
                                                     { { 1, 3, 2, 3, 0, 1 } },
                                                     { { 0, 1, 1, 3, 0, 1 } },
                                                     { { 1, 2, 1, 2, 0, 1 } } };
  EXPECT_FALSE(paraviz::RecogniseBisection(pinwheel, false, nodes, bounds, why));
  EXPECT_NE(why.find("5 boxes"), std::string::npos) << why;
  // Touching faces are no gap for point bounds (strict), but a split for sub-domains.
  const std::vector<std::array<double, 6>> touching{ { { 0, 1, 0, 1, 0, 1 } },
                                                     { { 1, 2, 0, 1, 0, 1 } } };
  EXPECT_FALSE(paraviz::RecogniseBisection(touching, true, nodes, bounds, why));
  EXPECT_TRUE(paraviz::RecogniseBisection(touching, false, nodes, bounds, why));
  ASSERT_EQ(nodes.size(), 3u);
  EXPECT_EQ(nodes[0].Split, 1.0);
  EXPECT_FALSE(paraviz::RecogniseBisection({ { { 0, std::nan(""), 0, 1, 0, 1 } } }, false, nodes,
                                           bounds, why));
}

TEST(Bisection, PerspectiveNoBoxOccludesOneEarlierInTheOrder)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long rays = 0;
  for (int trial = 0; trial < 120; ++trial)
  {
    const int leaves = 1 + trial % 64;
    const Decomposition d = coretest::RandomBisection(leaves, Domain, rng);
    // Eyes: outside on every side, inside random boxes, and exactly on split planes.
    std::vector<std::array<double, 3>> eyes{
      { -3.0, 1.1, 11.0 }, { 4.0, -2.0, 15.0 }, { 0.5, 1.1, 8.0 }, { 0.2, 3.5, 11.2 }
    };
    for (int k = 0; k < 6; ++k)
    {
      const auto bb = d.GetBoxBounds(static_cast<int>(rng() % static_cast<unsigned>(leaves)));
      eyes.push_back({ bb[0] + unit(rng) * (bb[1] - bb[0]), bb[2] + unit(rng) * (bb[3] - bb[2]),
                       bb[4] + unit(rng) * (bb[5] - bb[4]) });
    }
    for (const auto& s : Splits(d))
    {
      std::array<double, 3> e{ 0.5, 1.1, 11.25 };
      e[s.first] = s.second;
      eyes.push_back(e);
    }
    for (const auto& eye : eyes)
    {
      Viewpoint v;
      v.Position = eye;
      const std::vector<int> at = Positions(paraviz::FrontToBackBoxes(d, v));
      for (int b = 0; b < leaves; ++b)
      {
        const auto bb = d.GetBoxBounds(b);
        std::array<double, 3> dir;
        for (int a = 0; a < 3; ++a)
        {
          dir[a] = bb[2 * a] + unit(rng) * (bb[2 * a + 1] - bb[2 * a]) - eye[a];
        }
        const std::string err = coretest::CheckRayOrder(
          d, [&](int box) { return at[box]; }, eye, dir, 0.0);
        ++rays;
        ASSERT_TRUE(err.empty()) << leaves << " leaves, eye (" << eye[0] << "," << eye[1] << ","
                                 << eye[2] << "): " << err;
      }
    }
  }
  EXPECT_GT(rays, 20000);
}

TEST(Bisection, ParallelProjectionNoBoxOccludesOneEarlierInTheOrder)
{
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial)
  {
    const int leaves = 2 + (trial * 7) % 50;
    const Decomposition d = coretest::RandomBisection(leaves, Domain, rng);
    for (const auto& dir : coretest::ParallelDirections())
    {
      const double dx = dir[0], dy = dir[1], dz = dir[2];
      Viewpoint v;
      v.Parallel = true;
      v.Direction = { dx, dy, dz };
      const std::vector<int> at = Positions(paraviz::FrontToBackBoxes(d, v));
      for (int b = 0; b < leaves; ++b)
      {
        const auto bb = d.GetBoxBounds(b);
        std::array<double, 3> o;
        for (int a = 0; a < 3; ++a)
        {
          o[a] = bb[2 * a] + unit(rng) * (bb[2 * a + 1] - bb[2 * a]) - 100.0 * v.Direction[a];
        }
        const std::string err = coretest::CheckRayOrder(
          d, [&](int box) { return at[box]; }, o, v.Direction, 0.0);
        ASSERT_TRUE(err.empty()) << leaves << " leaves, dir (" << dx << "," << dy << "," << dz
                                 << "): " << err;
      }
    }
  }
}

TEST(Bisection, FarEyeAndHugeOffsetGiveTheSameOrder)
{
  std::mt19937 rng(5);
  const Decomposition d = coretest::RandomBisection(23, Domain, rng);
  // The same tree 1e7 away: every split and the domain shifted.
  const double O = 1e7;
  std::array<double, 6> shifted = Domain;
  for (double& x : shifted)
  {
    x += O;
  }
  std::vector<BisectionNode> nodes = d.GetBisection();
  for (auto& n : nodes)
  {
    n.Split += n.Axis >= 0 ? O : 0;
  }
  Decomposition far;
  ASSERT_TRUE(far.SetBisection(shifted, nodes)) << far.GetError();
  Viewpoint v, vFar;
  v.Position = { 3e6, -2e6, 5e6 };
  vFar.Position = { 3e6 + O, -2e6 + O, 5e6 + O };
  EXPECT_EQ(paraviz::FrontToBackBoxes(d, v), paraviz::FrontToBackBoxes(far, vFar));
}

TEST(Bisection, FacesSeenEdgeOnAreDecidedByThePixel)
{
  // A toy camera: window 64 x 48 at (10, 20); NDC (x, y) at depth 0 unprojects to the model
  // point E + (x, y, -1) (perspective, eye E) or O + (2x, 3y, 0) (parallel along -z).
  const std::array<double, 6> region{ { 1.0, 2.0, -HUGE_VAL, 5.0, 0.0, 3.0 } };
  const std::array<double, 4> viewport{ { 10, 20, 64, 48 } };
  const auto ndcOf = [&](double wx, double wy)
  {
    return std::array<double, 2>{ 2 * (wx - viewport[0]) / viewport[2] - 1,
                                  2 * (wy - viewport[1]) / viewport[3] - 1 };
  };
  Viewpoint v;
  v.Position = { 1.0, 0.3, 7.0 }; // on the x = 1 face only
  const std::array<double, 3>& e = v.Position;
  const std::array<std::array<double, 3>, 3> persp{
    { { e[0], e[1], e[2] - 1 }, { e[0] + 1, e[1], e[2] - 1 }, { e[0], e[1] + 1, e[2] - 1 } }
  };
  auto faces = paraviz::PixelSideFaces(v, region, persp, viewport);
  for (int f = 0; f < 6; ++f)
  {
    EXPECT_EQ(faces[f].ByPixel, f == 0) << "face " << f;
  }
  for (double wx = 10.5; wx < 74; wx += 1.0)
  {
    const double dirX = ndcOf(wx, 30.5)[0]; // the ray's direction along x
    const double side = faces[0].A * wx + faces[0].B * 30.5 + faces[0].C;
    EXPECT_NEAR(side, dirX, 1e-12);
  }
  // Parallel along -z: every face of x and y is seen edge-on, z's are not.
  v.Parallel = true;
  v.Direction = { 0, 0, -1 };
  const std::array<double, 3> o{ { 1.5, 4.0, 9.0 } };
  const std::array<std::array<double, 3>, 3> flat{
    { o, { o[0] + 2, o[1], o[2] }, { o[0], o[1] + 3, o[2] } }
  };
  faces = paraviz::PixelSideFaces(v, region, flat, viewport);
  EXPECT_TRUE(faces[0].ByPixel && faces[1].ByPixel && faces[3].ByPixel);
  EXPECT_FALSE(faces[2].ByPixel); // infinite
  EXPECT_FALSE(faces[4].ByPixel || faces[5].ByPixel);
  const double wx = 40.5, wy = 33.5;
  const auto n = ndcOf(wx, wy);
  EXPECT_NEAR(faces[1].A * wx + faces[1].B * wy + faces[1].C, o[0] + 2 * n[0] - region[1], 1e-12);
  EXPECT_NEAR(faces[3].A * wx + faces[3].B * wy + faces[3].C, o[1] + 3 * n[1] - region[3], 1e-12);
}

TEST(Bisection, OwnerAloneIsBoxesWithinReachAlone)
{
  // OwnerOf(p, reach, alone) against OwnerOf(p) and BoxesWithinReach(p, reach) on bisection
  // trees, uniform and uneven grids and a tilted cell; points anywhere, on cuts and exactly at
  // reach from a cut (BoxesWithinReach's ties).
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.2, 1.2), reach(0.0, 0.8);
  std::vector<Decomposition> all;
  for (int leaves : { 1, 2, 5, 16, 33 })
  {
    all.push_back(coretest::RandomBisection(leaves, Domain, rng));
  }
  for (const std::array<int, 3>& dims :
       { std::array<int, 3>{ 1, 1, 1 }, std::array<int, 3>{ 3, 2, 2 },
         std::array<int, 3>{ 4, 1, 3 } })
  {
    Decomposition g;
    ASSERT_TRUE(g.SetUniform(dims, Domain));
    all.push_back(g);
  }
  Decomposition uneven;
  ASSERT_TRUE(
    uneven.SetCuts({ std::vector<double>{ 0.0, 0.1, 0.15, 3.0 }, std::vector<double>{ -1.0, 2.0 },
                     std::vector<double>{ 10.0, 10.5, 11.0, 11.25, 12.0 } }));
  all.push_back(uneven);
  Decomposition tilted;
  ASSERT_TRUE(tilted.SetUniform({ 2, 2, 2 }, { 0, 1, 0, 1, 0, 1 }));
  ASSERT_TRUE(tilted.SetCell({ 0.0, 0.0, 0.0 },
                             { { { 3.0, 0.0, 0.0 }, { 1.0, 2.5, 0.0 }, { -0.5, 0.4, 2.0 } } }));
  all.push_back(tilted);
  int alone = 0, near = 0;
  for (const Decomposition& d : all)
  {
    for (int k = 0; k < 2000; ++k)
    {
      double p[3];
      for (int a = 0; a < 3; ++a)
      {
        p[a] = Domain[2 * a] + u(rng) * (Domain[2 * a + 1] - Domain[2 * a]);
      }
      const double w = k % 7 == 0 ? 0.0 : reach(rng);
      if (d.IsGrid() && !d.HasCell() && k % 3 == 0)
      {
        // On a cut, or exactly at reach from one.
        const int a = k % 2;
        const std::vector<double>& c = d.GetCuts(a);
        const double cut = c[static_cast<size_t>(k / 3) % c.size()];
        p[a] = k % 4 == 0 ? cut : (k % 4 == 1 ? cut - w : cut + w);
      }
      bool only = false;
      const int owner = d.OwnerOf(p, w, only);
      ASSERT_EQ(owner, d.OwnerOf(p));
      std::vector<int> boxes;
      d.BoxesWithinReach(p, w, boxes);
      ASSERT_EQ(only, boxes == std::vector<int>{ owner })
        << d.GetNumberOfBoxes() << " boxes, reach " << w << ", point " << p[0] << " " << p[1] << " "
        << p[2];
      alone += only ? 1 : 0;
      near += only ? 0 : 1;
    }
  }
  EXPECT_GT(alone, 1000);
  EXPECT_GT(near, 1000);
  const double nan[3] = { std::nan(""), 0.0, 0.0 };
  bool only = true;
  EXPECT_EQ(all[0].OwnerOf(nan, 0.1, only), -1);
  EXPECT_FALSE(only);
}
