// Visibility rank (Table 1), checked geometrically: along every line of sight the boxes it
// passes through must have strictly increasing ranks, i.e. no box can occlude one of lower or
// equal rank. Grids 1x1x1 .. 5x5x5, non-uniform cuts, eyes outside, inside, on every cut plane.
#include "Camera.h"
#include "RayOrder.h"
#include "VisibilityRank.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

using paraviz::Decomposition;
using paraviz::Viewpoint;

namespace
{

/// CheckRayOrder with the grid's visibility rank for `viewer` as the key.
std::string CheckRay(const Decomposition& g, const std::array<int, 3>& viewer,
                     const std::array<double, 3>& o, const std::array<double, 3>& d, double tStart)
{
  return coretest::CheckRayOrder(
    g, [&](int box) { return paraviz::VisibilityRank(g.BoxCoords(box), viewer); }, o, d, tStart);
}

/// CheckRay for one line of sight from `eye` through a random point of every box; the first
/// error, or an empty text.
std::string CheckRaysThroughEveryBox(const Decomposition& g, const std::array<int, 3>& viewer,
                                     const std::array<double, 3>& eye, std::mt19937& rng)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int b = 0; b < g.GetNumberOfBoxes(); ++b)
  {
    const auto bb = g.GetBoxBounds(b);
    std::array<double, 3> d;
    for (int a = 0; a < 3; ++a)
    {
      d[a] = bb[2 * a] + unit(rng) * (bb[2 * a + 1] - bb[2 * a]) - eye[a];
    }
    const std::string err = CheckRay(g, viewer, eye, d, 0.0);
    if (!err.empty())
    {
      return err;
    }
  }
  return std::string();
}

/// Non-uniform cuts over [0,1]^3 scaled per axis, offset by `offset`.
Decomposition MakeGrid(const std::array<int, 3>& dims, std::mt19937& rng, double offset)
{
  std::uniform_real_distribution<double> width(0.3, 1.7);
  std::array<std::vector<double>, 3> cuts;
  for (int a = 0; a < 3; ++a)
  {
    cuts[a].push_back(offset);
    for (int i = 0; i < dims[a]; ++i)
    {
      cuts[a].push_back(cuts[a].back() + width(rng));
    }
  }
  Decomposition g;
  g.SetCuts(cuts);
  return g;
}

/// Sample coordinates on one axis: far outside, just outside, inside every slab, on every cut.
std::vector<double> AxisSamples(const std::vector<double>& c)
{
  std::vector<double> s = { c.front() - 2.5, c.back() + 1.75 };
  for (size_t i = 0; i < c.size(); ++i)
  {
    s.push_back(c[i]);
    if (i + 1 < c.size())
    {
      s.push_back(0.5 * (c[i] + c[i + 1]));
    }
  }
  return s;
}

} // namespace

TEST(VisibilityRank, Table1Example)
{
  Decomposition g;
  ASSERT_TRUE(g.SetUniform({ 3, 3, 1 }, { 0, 3, 0, 3, 0, 1 }));
  Viewpoint v;
  v.Position = { 1.5, -4, 0.5 }; // in front of the middle column, below the grid in y
  EXPECT_EQ(paraviz::ViewerCell(g, v), (std::array<int, 3>{ 1, -1, 0 }));
  EXPECT_EQ(paraviz::VisibilityRank(g, g.BoxIndex({ 1, 0, 0 }), v), 1);
  EXPECT_EQ(paraviz::VisibilityRank(g, g.BoxIndex({ 0, 0, 0 }), v), 2);
  EXPECT_EQ(paraviz::VisibilityRank(g, g.BoxIndex({ 2, 2, 0 }), v), 4);
}

TEST(VisibilityRank, PerspectiveNoBoxOccludesALowerOrEqualRank)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long rays = 0;
  for (int px = 1; px <= 5; ++px)
    for (int py = 1; py <= 5; ++py)
      for (int pz = 1; pz <= 5; ++pz)
      {
        const Decomposition g = MakeGrid({ px, py, pz }, rng, -1.0);
        const auto sx = AxisSamples(g.GetCuts(0)), sy = AxisSamples(g.GetCuts(1)),
                   sz = AxisSamples(g.GetCuts(2));
        // Every eye of the full product for small grids; a random third of them for big ones.
        const double keep = px * py * pz <= 27 ? 1.0 : 0.33;
        for (double ex : sx)
          for (double ey : sy)
            for (double ez : sz)
            {
              if (unit(rng) > keep)
              {
                continue;
              }
              Viewpoint v;
              v.Position = { ex, ey, ez };
              const auto viewer = paraviz::ViewerCell(g, v);
              const std::string err = CheckRaysThroughEveryBox(g, viewer, v.Position, rng);
              rays += g.GetNumberOfBoxes();
              ASSERT_TRUE(err.empty()) << "grid " << px << "x" << py << "x" << pz << " eye (" << ex
                                       << "," << ey << "," << ez << "): " << err;
            }
      }
  EXPECT_GT(rays, 100000);
}

TEST(VisibilityRank, ParallelProjectionNoBoxOccludesALowerOrEqualRank)
{
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int px = 1; px <= 5; ++px)
    for (int py = 1; py <= 5; ++py)
      for (int pz = 1; pz <= 5; ++pz)
      {
        const Decomposition g = MakeGrid({ px, py, pz }, rng, 3.0);
        const auto bounds = g.GetBounds();
        for (const auto& dir : coretest::ParallelDirections())
        {
          const double dx = dir[0], dy = dir[1], dz = dir[2];
          Viewpoint v;
          v.Parallel = true;
          v.Direction = { dx, dy, dz };
          const auto viewer = paraviz::ViewerCell(g, v);
          for (int b = 0; b < g.GetNumberOfBoxes(); ++b)
          {
            const auto bb = g.GetBoxBounds(b);
            // A ray with the view direction through a random point of box b, started far
            // behind the domain.
            std::array<double, 3> o;
            for (int a = 0; a < 3; ++a)
            {
              o[a] = bb[2 * a] + unit(rng) * (bb[2 * a + 1] - bb[2 * a]) - 100.0 * v.Direction[a];
            }
            const std::string err = CheckRay(g, viewer, o, v.Direction, 0.0);
            ASSERT_TRUE(err.empty())
              << "grid " << px << "x" << py << "x" << pz << " dir (" << dx << "," << dy << "," << dz
              << "): " << err << " bounds " << bounds[0];
          }
        }
      }
}

TEST(VisibilityRank, FarEyeAndHugeOffsetAgreeWithTheOriginCase)
{
  // The same relative geometry at the origin and 1e7 away, with the eye 1e6 domain sizes away:
  // the viewer cells and so every rank must be identical.
  const double o = 1e7;
  Decomposition near, far;
  ASSERT_TRUE(near.SetUniform({ 4, 3, 5 }, { 0, 4, 0, 3, 0, 5 }));
  ASSERT_TRUE(far.SetUniform({ 4, 3, 5 }, { o, o + 4, o, o + 3, o, o + 5 }));
  const std::array<double, 3> eyes[] = {
    { 2.0, -5e6, 2.5 }, { -5e6, 1.5, 5e6 }, { 1.0, 1.0, 1.0 }, { 2.0, 1.5, 4.9 }, { 4e6, 4e6, -4e6 }
  };
  for (const auto& e : eyes)
  {
    Viewpoint a, b;
    a.Position = e;
    b.Position = { e[0] + o, e[1] + o, e[2] + o };
    EXPECT_EQ(paraviz::ViewerCell(near, a), paraviz::ViewerCell(far, b));
    for (int box = 0; box < near.GetNumberOfBoxes(); ++box)
    {
      EXPECT_EQ(paraviz::VisibilityRank(near, box, a), paraviz::VisibilityRank(far, box, b));
    }
  }
}

TEST(VisibilityRank, EyeOneUlpBesideACutAt1e9)
{
  // A 3x2x2 grid of 15 A boxes 1e9 A from the origin (one axis at -1e9): an eye one ulp
  // (1.2e-7 A) below, on, and one ulp above every interior cut must land in the right slab,
  // and no line of sight from it may pass a box of lower or equal rank behind another.
  const double o = 1e9;
  Decomposition g;
  ASSERT_TRUE(g.SetUniform({ 3, 2, 2 }, { o, o + 45, o, o + 30, -o - 30, -o }));
  EXPECT_EQ(g.GetCuts(0)[1], o + 15);
  EXPECT_EQ(g.GetCuts(2)[1], -o - 15);
  std::mt19937 rng(7);
  const std::array<double, 3> middle{ { o + 22.5, o + 15, -o - 15 } };
  const std::array<double, 3> outside{ { o - 40, o + 70, -o + 25 } };
  int eyes = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const auto& cuts = g.GetCuts(axis);
    for (size_t i = 1; i + 1 < cuts.size(); ++i)
    {
      const double c = cuts[i];
      const double beside[3] = { std::nextafter(c, -HUGE_VAL), c, std::nextafter(c, HUGE_VAL) };
      const int slab[3] = { static_cast<int>(i) - 1, static_cast<int>(i), static_cast<int>(i) };
      ASSERT_TRUE(beside[0] < c && c < beside[2] && beside[2] - beside[0] < 1e-6);
      for (const auto& base : { middle, outside })
        for (int k = 0; k < 3; ++k)
        {
          Viewpoint v;
          v.Position = base;
          v.Position[axis] = beside[k];
          const auto viewer = paraviz::ViewerCell(g, v);
          EXPECT_EQ(viewer[axis], slab[k]) << "axis " << axis << " cut " << c << " eye " << k;
          const std::string err = CheckRaysThroughEveryBox(g, viewer, v.Position, rng);
          ASSERT_TRUE(err.empty()) << "axis " << axis << " eye " << k << ": " << err;
          ++eyes;
        }
    }
  }
  EXPECT_EQ(eyes, 2 * 3 * (2 + 1 + 1));
}

TEST(VisibilityRank, CameraGivesEyeOrDirection)
{
  paraviz::Camera c;
  c.Position = { 1, 2, 3 };
  c.FocalPoint = { 1, 2, -7 };
  Viewpoint v = c.GetViewpoint();
  EXPECT_FALSE(v.Parallel);
  EXPECT_DOUBLE_EQ(v.Direction[2], -1.0);
  c.Parallel = true;
  v = c.GetViewpoint();
  EXPECT_TRUE(v.Parallel);
  Decomposition g;
  ASSERT_TRUE(g.SetUniform({ 2, 2, 2 }, { 0, 1, 0, 1, 0, 1 }));
  // Looking down -z: the top layer (k = 1) is in front.
  EXPECT_EQ(paraviz::ViewerCell(g, v), (std::array<int, 3>{ -1, -1, 2 }));
  EXPECT_LT(paraviz::VisibilityRank(g, g.BoxIndex({ 0, 0, 1 }), v),
            paraviz::VisibilityRank(g, g.BoxIndex({ 0, 0, 0 }), v));
}

TEST(Camera, ClippingRangeEnclosesBounds)
{
  paraviz::Camera c;
  c.Position = { 0, 0, 10 };
  c.FocalPoint = { 0, 0, 0 };
  c.ResetClippingRange({ -1, 1, -1, 1, -1, 1 });
  EXPECT_LE(c.ClippingRange[0], 9.0);
  EXPECT_GE(c.ClippingRange[1], 11.0);
  EXPECT_GT(c.ClippingRange[0], 0.0);
  // Eye inside the bounds: near is clamped to a small positive fraction of far.
  c.Position = { 0, 0, 0.5 };
  c.ResetClippingRange({ -1, 1, -1, 1, -1, 1 });
  EXPECT_GT(c.ClippingRange[0], 0.0);
  EXPECT_GE(c.ClippingRange[1], 1.5);
}
