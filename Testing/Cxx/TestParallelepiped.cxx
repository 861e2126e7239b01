// Parallelepiped grids (Decomposition::SetCell): a grid in the fractional coordinates of a
// tilted cell, as LAMMPS decomposes a triclinic box. Checked geometrically as the axis-aligned
// grid is (TestVisibilityRank): along every line of sight the boxes come in strictly increasing
// visibility rank; cells tilted up to 45 degrees, eyes outside, inside and on the faces, parallel
// projections; the ghost rule holds every box a sphere reaches; OwnerOf, packing.
#include "RayOrder.h"
#include "VisibilityRank.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using paraviz::Decomposition;
using paraviz::Viewpoint;

namespace
{
/// A dims grid with uneven cuts over [0, 1]^3 in the fractional coordinates of a cell with edge
/// lengths 3..6 and tilts up to `tilt` (radians) off the axes.
Decomposition TiltedGrid(const std::array<int, 3>& dims, double tilt, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0, 1);
  std::array<std::vector<double>, 3> cuts;
  for (int a = 0; a < 3; ++a)
  {
    cuts[a].push_back(0.0);
    for (int i = 1; i < dims[a]; ++i)
    {
      cuts[a].push_back((i + 0.3 * (u(rng) - 0.5)) / dims[a]);
    }
    cuts[a].push_back(1.0);
  }
  Decomposition d;
  d.SetCuts(cuts);
  std::array<std::array<double, 3>, 3> edges{};
  for (int e = 0; e < 3; ++e)
  {
    const double len = 3.0 + 3.0 * u(rng);
    std::array<double, 3> dir{ 0, 0, 0 };
    dir[e] = 1.0;
    // Tilt the edge towards the next axes by up to `tilt`.
    dir[(e + 1) % 3] = std::tan(tilt * u(rng));
    dir[(e + 2) % 3] = std::tan(tilt * u(rng) * 0.5);
    const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    for (int k = 0; k < 3; ++k)
    {
      edges[e][k] = len * dir[k] / n;
    }
  }
  d.SetCell({ { 1.5, -2.0, 0.25 } }, edges);
  return d;
}

/// The same grid without the cell: grid coordinates as model coordinates.
Decomposition Untilted(const Decomposition& d)
{
  Decomposition g;
  g.SetCuts({ { d.GetCuts(0), d.GetCuts(1), d.GetCuts(2) } });
  return g;
}

/// A Cartesian point of the cell at fractional f.
std::array<double, 3> AtFraction(const Decomposition& d, const std::array<double, 3>& f)
{
  std::array<double, 3> x = d.GetCellOrigin();
  for (int e = 0; e < 3; ++e)
  {
    for (int k = 0; k < 3; ++k)
    {
      x[k] += f[e] * d.GetCellEdges()[e][k];
    }
  }
  return x;
}
} // namespace

TEST(Parallelepiped, SetCellChecksTheCell)
{
  Decomposition d;
  ASSERT_TRUE(d.SetUniform({ 2, 1, 1 }, { 0, 1, 0, 1, 0, 1 }));
  EXPECT_FALSE(d.SetCell({ 0, 0, 0 }, { { { 1, 0, 0 }, { 2, 0, 0 }, { 0, 0, 1 } } }));
  EXPECT_FALSE(d.IsValid()); // coplanar edges
  ASSERT_TRUE(d.SetUniform({ 2, 1, 1 }, { 0, 1, 0, 1, 0, 1 }));
  ASSERT_TRUE(d.SetCell({ 0, 0, 0 }, { { { 4, 0, 0 }, { 2, 3, 0 }, { 0, 0, 5 } } }));
  EXPECT_TRUE(d.HasCell());
  EXPECT_EQ(d.Describe(), "2x1x1 cell");
  // The xy tilt of 2: the point (3, 1.5, 1) is at fraction (0.5, 0.5, 0.2): box 1's lower
  // corner region begins at fraction 0.5, so x = 3 at y = 1.5 lies on the cut.
  const double on[3] = { 0.5 * 4 + 0.5 * 2, 1.5, 1.0 };
  const auto g = d.ToGrid(on);
  EXPECT_NEAR(g[0], 0.5, 1e-15);
  EXPECT_NEAR(g[1], 0.5, 1e-15);
  EXPECT_NEAR(g[2], 0.2, 1e-15);
  const double left[3] = { 2.9, 1.5, 1.0 }, right[3] = { 3.1, 1.5, 1.0 };
  EXPECT_EQ(d.OwnerOf(left), 0);
  EXPECT_EQ(d.OwnerOf(right), 1);
  // Box 1 spans fractions [0.5, 1] x [0, 1] x [0, 1]: x from 2 to 6.
  EXPECT_EQ(d.GetBoxBounds(1), (std::array<double, 6>{ 2, 6, 0, 3, 0, 5 }));
  EXPECT_EQ(d.GetBounds(), (std::array<double, 6>{ 0, 6, 0, 3, 0, 5 }));
  Decomposition e;
  ASSERT_TRUE(e.Unpack(d.Pack())) << e.GetError();
  EXPECT_TRUE(e.HasCell());
  EXPECT_EQ(e.Pack(), d.Pack());
  // A bisection takes no cell.
  std::vector<paraviz::BisectionNode> leaf(1);
  leaf[0].Box = 0;
  ASSERT_TRUE(e.SetBisection({ 0, 1, 0, 1, 0, 1 }, leaf));
  EXPECT_FALSE(e.SetCell({ 0, 0, 0 }, { { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } }));
}

TEST(Parallelepiped, OwnerOfIsTheGridOfTheFractions)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int trial = 0; trial < 30; ++trial)
  {
    const Decomposition d =
      TiltedGrid({ 1 + trial % 4, 1 + (trial / 4) % 3, 1 + trial % 2 }, 0.25 * M_PI, rng);
    ASSERT_TRUE(d.IsValid()) << d.GetError();
    const Decomposition g = Untilted(d);
    for (int k = 0; k < 200; ++k)
    {
      const std::array<double, 3> f{ { u(rng), u(rng), u(rng) } };
      const std::array<double, 3> x = AtFraction(d, f);
      const auto back = d.ToGrid(x.data());
      ASSERT_EQ(d.OwnerOf(x.data()), g.OwnerOf(back.data()));
      for (int a = 0; a < 3; ++a)
      {
        ASSERT_NEAR(back[a], f[a], 1e-12);
      }
    }
  }
}

TEST(Parallelepiped, EveryBoxASphereReachesIsAGhostBox)
{
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.1, 1.1), s(-1, 1);
  for (int trial = 0; trial < 20; ++trial)
  {
    const Decomposition d = TiltedGrid({ 3, 2, 2 }, 0.25 * M_PI, rng);
    for (int k = 0; k < 100; ++k)
    {
      const std::array<double, 3> c = AtFraction(d, { { u(rng), u(rng), u(rng) } });
      const double r = 0.2 + 0.8 * std::fabs(s(rng));
      std::vector<int> boxes;
      d.BoxesWithinReach(c.data(), r, boxes);
      // Points of the ball: their owners must all be listed.
      for (int q = 0; q < 200; ++q)
      {
        double p[3];
        double n = 2;
        std::array<double, 3> v{};
        while (n > 1)
        {
          v = { s(rng), s(rng), s(rng) };
          n = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        }
        for (int a = 0; a < 3; ++a)
        {
          p[a] = c[a] + r * v[a];
        }
        const int owner = d.OwnerOf(p);
        ASSERT_NE(std::find(boxes.begin(), boxes.end(), owner), boxes.end())
          << "a sphere of radius " << r << " reaches box " << owner << " but is no ghost there";
      }
    }
  }
}

TEST(Parallelepiped, PerspectiveNoBoxOccludesALowerOrEqualRank)
{
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long rays = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    const std::array<int, 3> dims{ { 1 + trial % 4, 1 + (trial / 4) % 4, 1 + (trial / 16) % 3 } };
    const Decomposition d = TiltedGrid(dims, (trial % 4) * 0.25 * M_PI / 3, rng);
    const Decomposition g = Untilted(d);
    // Eyes at fractions: outside, inside, and on every interior cut (a face plane).
    std::vector<std::array<double, 3>> fractions{
      { -0.8, 0.4, 0.5 }, { 1.7, -0.5, 2.0 }, { 0.3, 0.6, 0.45 }, { 0.5, 1.9, -1.2 }
    };
    for (int a = 0; a < 3; ++a)
    {
      for (size_t i = 1; i + 1 < d.GetCuts(a).size(); ++i)
      {
        std::array<double, 3> f{ { 0.37, 0.61, 0.52 } };
        f[a] = d.GetCuts(a)[i];
        fractions.push_back(f);
      }
    }
    for (const auto& f : fractions)
    {
      Viewpoint v;
      v.Position = AtFraction(d, f);
      const auto viewer = paraviz::ViewerCell(d, v);
      const auto key = [&](int box) { return paraviz::VisibilityRank(g.BoxCoords(box), viewer); };
      // Rays through every box, in grid coordinates (an affine map keeps rays rays).
      const auto eye = d.ToGrid(v.Position.data());
      for (int b = 0; b < g.GetNumberOfBoxes(); ++b)
      {
        const auto bb = g.GetBoxBounds(b);
        std::array<double, 3> dir;
        for (int a = 0; a < 3; ++a)
        {
          dir[a] = bb[2 * a] + unit(rng) * (bb[2 * a + 1] - bb[2 * a]) - eye[a];
        }
        const std::string err = coretest::CheckRayOrder(g, key, eye, dir, 0.0);
        ++rays;
        ASSERT_TRUE(err.empty()) << "grid " << dims[0] << "x" << dims[1] << "x" << dims[2]
                                 << " eye at fraction (" << f[0] << "," << f[1] << "," << f[2]
                                 << "): " << err;
      }
    }
  }
  EXPECT_GT(rays, 3000);
}

TEST(Parallelepiped, ParallelProjectionNoBoxOccludesALowerOrEqualRank)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial)
  {
    const Decomposition d = TiltedGrid({ 1 + trial % 3, 2, 1 + trial % 2 }, 0.25 * M_PI, rng);
    const Decomposition g = Untilted(d);
    for (const auto& dir : coretest::ParallelDirections())
    {
      Viewpoint v;
      v.Parallel = true;
      v.Direction = dir;
      const auto viewer = paraviz::ViewerCell(d, v);
      const auto key = [&](int box) { return paraviz::VisibilityRank(g.BoxCoords(box), viewer); };
      const auto gd = d.DirectionToGrid(dir);
      for (int b = 0; b < g.GetNumberOfBoxes(); ++b)
      {
        const auto bb = g.GetBoxBounds(b);
        std::array<double, 3> o;
        for (int a = 0; a < 3; ++a)
        {
          o[a] = bb[2 * a] + unit(rng) * (bb[2 * a + 1] - bb[2 * a]) - 100.0 * gd[a];
        }
        const std::string err = coretest::CheckRayOrder(g, key, o, gd, 0.0);
        ASSERT_TRUE(err.empty()) << "dir (" << dir[0] << "," << dir[1] << "," << dir[2]
                                 << "): " << err;
      }
    }
  }
}
