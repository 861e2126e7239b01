// The occlusion test of sphere impostors (src/spheres/SphereCulling.h) against an exact CPU ray
// cast: a sphere the test finds hidden behind a depth buffer must lie strictly behind it at every
// pixel its ray meets, for perspective and parallel cameras, eyes outside and inside the
// spheres' cloud, spheres off the view axis (where the point nearest to the eye is not the one
// nearest to the camera plane), spheres crossing the near plane; and the test must find most
// spheres of a dense cloud hidden (it is not allowed to pass by finding nothing).
#include "SphereCulling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace
{

/// A camera at the view origin looking down -z: OpenGL's perspective (fovy, aspect) or
/// orthographic (half height `scale`) projection, near n, far f, W x H pixels.
struct TestCamera
{
  bool Parallel = false;
  double Fovy = 40, Scale = 1, Near = 0.5, Far = 20;
  int W = 96, H = 72;
  /// Off-center window (as VTK's window center or a tile gives): the view axis meets the
  /// screen at ndc (-OffX, -OffY); P[2], P[6] (perspective) or P[3], P[7] (parallel).
  double OffX = 0, OffY = 0;

  void Projection(double P[16]) const
  {
    std::fill(P, P + 16, 0.0);
    const double aspect = static_cast<double>(W) / H;
    if (this->Parallel)
    {
      P[0] = 1 / (this->Scale * aspect);
      P[5] = 1 / this->Scale;
      P[3] = this->OffX;
      P[7] = this->OffY;
      P[10] = -2 / (this->Far - this->Near);
      P[11] = -(this->Far + this->Near) / (this->Far - this->Near);
      P[15] = 1;
    }
    else
    {
      const double t = std::tan(this->Fovy * M_PI / 360);
      P[0] = 1 / (t * aspect);
      P[5] = 1 / t;
      P[2] = this->OffX;
      P[6] = this->OffY;
      P[10] = -(this->Far + this->Near) / (this->Far - this->Near);
      P[11] = -2 * this->Far * this->Near / (this->Far - this->Near);
      P[14] = -1;
    }
  }

  /// Window depth of view point z (< 0).
  double WindowDepth(double z) const
  {
    double P[16];
    this->Projection(P);
    const double zc = P[10] * z + P[11];
    const double wc = P[14] * z + P[15];
    return 0.5 * zc / wc + 0.5;
  }

  /// The ray through pixel center (i, j): origin o and unit direction u (view coordinates).
  void Ray(int i, int j, double o[3], double u[3]) const
  {
    const double x = 2 * (i + 0.5) / this->W - 1, y = 2 * (j + 0.5) / this->H - 1;
    const double aspect = static_cast<double>(W) / H;
    if (this->Parallel)
    {
      o[0] = (x - this->OffX) * this->Scale * aspect;
      o[1] = (y - this->OffY) * this->Scale;
      o[2] = 0;
      u[0] = 0;
      u[1] = 0;
      u[2] = -1;
      return;
    }
    const double t = std::tan(this->Fovy * M_PI / 360);
    o[0] = o[1] = o[2] = 0;
    const double d[3] = { (x + this->OffX) * t * aspect, (y + this->OffY) * t, -1 };
    const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int a = 0; a < 3; ++a)
    {
      u[a] = d[a] / l;
    }
  }
};

struct Ball
{
  float P[3];
  float R;
};

/// Window depth of the first hit of pixel (i, j)'s ray on ball b between the near and far
/// planes, or NaN when it misses (view = local coordinates here plus `shift` along z).
double HitDepth(const TestCamera& cam, const Ball& b, int i, int j, double shift)
{
  double o[3], u[3];
  cam.Ray(i, j, o, u);
  const double c[3] = { b.P[0] - o[0], b.P[1] - o[1], b.P[2] + shift - o[2] };
  const double cu = c[0] * u[0] + c[1] * u[1] + c[2] * u[2];
  const double disc = cu * cu - (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) + double(b.R) * b.R;
  if (disc < 0)
  {
    return NAN;
  }
  for (double t : { cu - std::sqrt(disc), cu + std::sqrt(disc) })
  {
    const double z = o[2] + t * u[2];
    if (t > 0 && -z >= cam.Near && -z <= cam.Far)
    {
      return cam.WindowDepth(z);
    }
  }
  return NAN;
}

/// The cull view of cam; local coordinates are view coordinates shifted by `shift` along z.
paraviz::SphereCullView ViewOf(const TestCamera& cam, double shift, const std::vector<float>& d)
{
  paraviz::SphereCullView v;
  std::fill(v.LocalToView, v.LocalToView + 16, 0.0);
  v.LocalToView[0] = v.LocalToView[5] = v.LocalToView[10] = v.LocalToView[15] = 1;
  v.LocalToView[11] = shift;
  cam.Projection(v.ViewToClip);
  v.Parallel = cam.Parallel;
  v.Width = cam.W;
  v.Height = cam.H;
  v.Depth = d.data();
  EXPECT_TRUE(paraviz::PrepareSphereCullView(v));
  return v;
}

/// The depth buffer of the balls (1 where none is hit) and the index of the first hit.
void Cast(const TestCamera& cam, const std::vector<Ball>& balls, double shift,
          std::vector<float>& depth, std::vector<int>& first)
{
  depth.assign(cam.W * cam.H, 1.0f);
  first.assign(cam.W * cam.H, -1);
  for (int j = 0; j < cam.H; ++j)
  {
    for (int i = 0; i < cam.W; ++i)
    {
      double best = 1;
      for (std::size_t k = 0; k < balls.size(); ++k)
      {
        const double h = HitDepth(cam, balls[k], i, j, shift);
        if (h < best)
        {
          best = h;
          first[j * cam.W + i] = static_cast<int>(k);
        }
      }
      depth[j * cam.W + i] = static_cast<float>(best);
    }
  }
}

/// Overlapping balls in a cube of side `side` centred at `center` (local coordinates).
std::vector<Ball> Cloud(int n, double side, const double center[3], double rmin, double rmax,
                        unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5), ur(rmin, rmax);
  std::vector<Ball> balls(n);
  for (Ball& b : balls)
  {
    for (int a = 0; a < 3; ++a)
    {
      b.P[a] = static_cast<float>(center[a] + side * u(rng));
    }
    b.R = static_cast<float>(ur(rng));
  }
  return balls;
}

/// Every ball SphereHidden finds hidden behind `depth` is strictly behind it wherever its ray
/// meets it. Returns the number found hidden.
int CheckHiddenIsBehind(const TestCamera& cam, const std::vector<Ball>& balls, double shift,
                        const std::vector<float>& depth)
{
  const paraviz::SphereCullView v = ViewOf(cam, shift, depth);
  int hidden = 0;
  for (const Ball& b : balls)
  {
    if (!paraviz::SphereHidden(v, b.P, b.R))
    {
      continue;
    }
    ++hidden;
    for (int j = 0; j < cam.H; ++j)
    {
      for (int i = 0; i < cam.W; ++i)
      {
        const double h = HitDepth(cam, b, i, j, shift);
        if (!std::isnan(h))
        {
          EXPECT_GT(h, depth[j * cam.W + i])
            << "hidden ball (" << b.P[0] << ", " << b.P[1] << ", " << b.P[2] << ") r " << b.R
            << " shows at pixel " << i << " " << j;
        }
      }
    }
  }
  return hidden;
}

} // namespace

// Dense clouds in front of perspective and parallel cameras: against the cloud's own depth,
// hidden balls are never first hits, and most balls are found hidden.
TEST(SphereCulling, HiddenBallsAreBehindTheDepthAndMostAreFound)
{
  for (bool parallel : { false, true })
  {
    TestCamera cam;
    cam.Parallel = parallel;
    cam.Scale = 2.5;
    const double center[3] = { 0.3, -0.2, -6 };
    const std::vector<Ball> balls = Cloud(1500, 4, center, 0.15, 0.4, parallel ? 7 : 3);
    std::vector<float> depth;
    std::vector<int> first;
    Cast(cam, balls, 0, depth, first);
    const int hidden = CheckHiddenIsBehind(cam, balls, 0, depth);
    std::vector<char> shows(balls.size(), 0);
    for (int k : first)
    {
      if (k >= 0)
      {
        shows[k] = 1;
      }
    }
    const int visible = static_cast<int>(std::count(shows.begin(), shows.end(), 1));
    EXPECT_GT(hidden, static_cast<int>(balls.size()) / 2) << (parallel ? "parallel" : "persp");
    EXPECT_LE(hidden + visible, static_cast<int>(balls.size()));
    // Every ball that is a first hit somewhere shows (the guess that picks next frame's first
    // draw), with the depth cast in double.
    const paraviz::SphereCullView v = ViewOf(cam, 0, depth);
    for (std::size_t k = 0; k < balls.size(); ++k)
    {
      if (shows[k])
      {
        EXPECT_TRUE(paraviz::SphereShows(v, balls[k].P, balls[k].R, 1e-6, 0)) << k;
      }
    }
  }
}

// Against flat depth buffers at random depths, balls far off the view axis and near the
// camera: hidden means strictly behind at every pixel (the point nearest to the eye lies
// behind the camera-plane-nearest point off axis; a test using it would fail here).
TEST(SphereCulling, FlatDepthsOffAxis)
{
  TestCamera cam;
  cam.Fovy = 80;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int hidden = 0, total = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    const double center[3] = { 0, 0, -2.5 };
    const std::vector<Ball> balls = Cloud(40, 3.5, center, 0.3, 0.9, 100 + trial);
    const float level = static_cast<float>(cam.WindowDepth(-(1.0 + 3.0 * u(rng))));
    const std::vector<float> depth(cam.W * cam.H, level);
    hidden += CheckHiddenIsBehind(cam, balls, 0, depth);
    total += static_cast<int>(balls.size());
  }
  EXPECT_GT(hidden, total / 10);
}

// SphereShows' reach (in radii): a ball behind a flat wall of depth, its nearest point d radii
// behind it (on the view axis and off it, perspective and parallel), shows with a reach above
// about d + 1 (its first hit on the axis is d radii behind, off the axis up to d + 1) and not with
// a reach below d; with reach 0 it does not show, and the wall never hides it for SphereHidden's
// purposes alone (nothing about the image depends on the reach).
TEST(SphereCulling, ShowsReachCountsTheSpheresJustBehind)
{
  for (bool parallel : { false, true })
  {
    TestCamera cam;
    cam.Parallel = parallel;
    cam.Scale = 2.5;
    const double wall = -3;
    const std::vector<float> depth(cam.W * cam.H, static_cast<float>(cam.WindowDepth(wall)));
    const paraviz::SphereCullView v = ViewOf(cam, 0, depth);
    for (double x : { 0.0, 0.8 })
    {
      for (double d : { 0.5, 2.0, 4.0 })
      {
        const float r = 0.1f;
        const Ball b = { { static_cast<float>(x), 0.0f, static_cast<float>(wall - (d + 1) * r) },
                         r };
        EXPECT_FALSE(paraviz::SphereShows(v, b.P, b.R, 1e-6, 0)) << d;
        EXPECT_FALSE(paraviz::SphereShows(v, b.P, b.R, 1e-6, 0.9 * d)) << d;
        EXPECT_TRUE(paraviz::SphereShows(v, b.P, b.R, 1e-6, d + 1.1)) << d;
        EXPECT_TRUE(paraviz::SphereHidden(v, b.P, b.R)) << d;
      }
    }
  }
}

// The eye inside the cloud (balls around and behind it, some containing the eye or crossing
// the near plane): never a wrong "hidden", against the cloud's depth and against a depth of
// only part of the cloud (as culling rounds see it).
TEST(SphereCulling, EyeInsideTheCloudAndPartialDepths)
{
  TestCamera cam;
  cam.Near = 0.05;
  const double center[3] = { 0, 0, 0 };
  const std::vector<Ball> balls = Cloud(1200, 6, center, 0.1, 0.35, 5);
  std::vector<float> depth;
  std::vector<int> first;
  Cast(cam, balls, 0, depth, first);
  EXPECT_GT(CheckHiddenIsBehind(cam, balls, 0, depth), 100);
  const std::vector<Ball> part(balls.begin(), balls.begin() + balls.size() / 3);
  Cast(cam, part, 0, depth, first);
  EXPECT_GT(CheckHiddenIsBehind(cam, balls, 0, depth), 10);
}

// Far from the view origin in local coordinates (the view matrix carries the offset): the same.
TEST(SphereCulling, LocalOffsetInTheViewMatrix)
{
  TestCamera cam;
  const double shift = -6;
  const double center[3] = { 0, 0, 0 };
  const std::vector<Ball> balls = Cloud(800, 3, center, 0.2, 0.4, 9);
  std::vector<float> depth;
  std::vector<int> first;
  Cast(cam, balls, shift, depth, first);
  EXPECT_GT(CheckHiddenIsBehind(cam, balls, shift, depth), 200);
}

// Groups: one hidden ball drops a whole group, and the groups find exactly the balls the
// per-ball test finds (a member is dropped only if its group's ball, which holds it, is).
TEST(SphereCulling, GroupsFindTheSameBalls)
{
  TestCamera cam;
  const double center[3] = { 0, 0, -6 };
  const std::vector<Ball> balls = Cloud(3000, 4, center, 0.1, 0.3, 21);
  std::vector<float> depth;
  std::vector<int> first;
  Cast(cam, balls, 0, depth, first);
  const paraviz::SphereCullView v = ViewOf(cam, 0, depth);
  std::vector<float> points, radii;
  for (const Ball& b : balls)
  {
    points.insert(points.end(), b.P, b.P + 3);
    radii.push_back(b.R);
  }
  const std::int64_t n = static_cast<std::int64_t>(balls.size());
  std::vector<std::uint32_t> each(n);
  for (std::int64_t i = 0; i < n; ++i)
  {
    each[i] = static_cast<std::uint32_t>(i);
  }
  paraviz::KeepUnhiddenSpheres(v, points.data(), radii.data(), 0, each);
  paraviz::SphereGroups groups;
  paraviz::BuildSphereGroups(points.data(), radii.data(), 0, n, 64, groups);
  ASSERT_EQ(groups.Begin.size(), groups.Size() + 1);
  std::vector<std::uint32_t> order = groups.Order;
  std::sort(order.begin(), order.end());
  for (std::int64_t i = 0; i < n; ++i)
  {
    ASSERT_EQ(order[i], static_cast<std::uint32_t>(i)) << "every ball in exactly one group";
  }
  std::vector<char> skip(n, 0);
  skip[0] = 1; // skipped balls are left out
  std::vector<paraviz::SphereFootprint> footprints;
  paraviz::CollectUnhiddenSpheres(v, groups, points.data(), radii.data(), 0, skip, footprints);
  std::vector<std::uint32_t> collected;
  for (const paraviz::SphereFootprint& fp : footprints)
  {
    collected.push_back(fp.Index);
    // The footprint is the sphere's own, and still not hidden.
    const paraviz::SphereFootprint again =
      paraviz::SphereFootprintOf(v, &points[3 * fp.Index], radii[fp.Index]);
    EXPECT_EQ(again.FrontDepth, fp.FrontDepth);
    EXPECT_FALSE(paraviz::FootprintHidden(v, fp));
  }
  std::sort(collected.begin(), collected.end());
  each.erase(std::remove(each.begin(), each.end(), 0u), each.end());
  EXPECT_EQ(collected, each);
  EXPECT_LT(each.size(), balls.size() / 2);
}

// The closed-form rectangles of OpenGL's frustum and orthographic projections (StandardForm),
// centered and off-center (the window center of a tile), both projections: the same nearest
// point as the geometry shader's construction (the general path); every pixel center whose ray
// passes within r (1 + 1e-4) of the center lies in the rectangle even with no margin (checked on
// the whole viewport: a ball just off screen has none); the rectangle exceeds the general one by
// at most a pixel (the 1e-4 growth) and is smaller for many perspective balls (the general
// square around the silhouette circle is loose off axis); and what it finds hidden is behind
// the ray-cast depth, at least as many balls as the general one finds.
TEST(SphereCulling, ClosedFormRectanglesHoldEveryPixelTheRayMeets)
{
  for (int c = 0; c < 4; ++c)
  {
    TestCamera cam;
    cam.Parallel = c % 2 == 1;
    cam.Scale = 2.5;
    cam.Fovy = 60;
    cam.OffX = c >= 2 ? 0.6 : 0;
    cam.OffY = c >= 2 ? -0.35 : 0;
    const double center[3] = { 0.5, -0.4, -5 };
    const std::vector<Ball> balls = Cloud(1200, 4, center, 0.1, 0.45, 31 + c);
    std::vector<float> depth;
    std::vector<int> first;
    Cast(cam, balls, 0, depth, first);
    paraviz::SphereCullView closed = ViewOf(cam, 0, depth);
    ASSERT_TRUE(closed.StandardForm) << c;
    paraviz::SphereCullView general = closed;
    general.StandardForm = false;
    paraviz::SphereCullView tight = closed;
    tight.Margin = 0;
    int hiddenClosed = 0, hiddenGeneral = 0, smaller = 0, met = 0;
    for (const Ball& b : balls)
    {
      const paraviz::SphereFootprint fc = paraviz::SphereFootprintOf(closed, b.P, b.R);
      const paraviz::SphereFootprint fg = paraviz::SphereFootprintOf(general, b.P, b.R);
      const paraviz::SphereFootprint ft = paraviz::SphereFootprintOf(tight, b.P, b.R);
      EXPECT_NEAR(fc.FrontDepth, fg.FrontDepth, 1e-12);
      if (fc.Kind == paraviz::SphereFootprint::Pixels &&
          fg.Kind == paraviz::SphereFootprint::Pixels)
      {
        EXPECT_GE(fc.X0, fg.X0 - 1);
        EXPECT_LE(fc.X1, fg.X1 + 1);
        EXPECT_GE(fc.Y0, fg.Y0 - 1);
        EXPECT_LE(fc.Y1, fg.Y1 + 1);
        smaller += (fc.X1 - fc.X0) * (fc.Y1 - fc.Y0) < (fg.X1 - fg.X0) * (fg.Y1 - fg.Y0);
      }
      if (ft.Kind != paraviz::SphereFootprint::Undecided)
      {
        // Slightly inside r (1 + 1e-4): a pixel center on the grown silhouette is a tie.
        const double reach = double(b.R) * (1 + 0.999e-4);
        for (int j = 0; j < cam.H; ++j)
        {
          for (int i = 0; i < cam.W; ++i)
          {
            double o[3], u[3];
            cam.Ray(i, j, o, u);
            const double q[3] = { b.P[0] - o[0], b.P[1] - o[1], b.P[2] - o[2] };
            const double t = q[0] * u[0] + q[1] * u[1] + q[2] * u[2];
            const double d2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] - t * t;
            if (t > 0 && d2 <= reach * reach)
            {
              ++met;
              const bool in = ft.Kind == paraviz::SphereFootprint::Pixels && i >= ft.X0 &&
                i <= ft.X1 && j >= ft.Y0 && j <= ft.Y1;
              ASSERT_TRUE(in) << "case " << c << ": pixel " << i << " " << j << " outside " << ft.X0
                              << ".." << ft.X1 << " x " << ft.Y0 << ".." << ft.Y1;
            }
          }
        }
      }
      hiddenClosed += paraviz::FootprintHidden(closed, fc);
      hiddenGeneral += paraviz::FootprintHidden(general, fg);
    }
    EXPECT_GT(met, 10000) << c;
    if (!cam.Parallel)
    {
      EXPECT_GT(smaller, static_cast<int>(balls.size()) / 10) << c;
    }
    EXPECT_GT(hiddenGeneral, static_cast<int>(balls.size()) / 3) << c;
    EXPECT_GE(hiddenClosed, hiddenGeneral) << c;
    EXPECT_EQ(CheckHiddenIsBehind(cam, balls, 0, depth), hiddenClosed) << c;
  }
}

// The rounds of one frame (NextCullRound), replayed on the CPU: each round's spheres are "drawn"
// into the ray-cast depth; the depth after the last round equals the depth of all balls, every
// ball is drawn at most once, the skipped ones never, and most balls are never drawn.
TEST(SphereCulling, CullRoundsGiveTheImageOfAllBalls)
{
  for (bool parallel : { false, true })
  {
    TestCamera cam;
    cam.Parallel = parallel;
    cam.Scale = 2.5;
    const double center[3] = { 0.3, -0.2, -6 };
    const std::vector<Ball> balls = Cloud(2500, 4, center, 0.15, 0.4, parallel ? 41 : 43);
    std::vector<float> points, radii;
    for (const Ball& b : balls)
    {
      points.insert(points.end(), b.P, b.P + 3);
      radii.push_back(b.R);
    }
    const std::int64_t n = static_cast<std::int64_t>(balls.size());
    paraviz::SphereGroups groups;
    paraviz::BuildSphereGroups(points.data(), radii.data(), 0, n, 16, groups);
    // "Drawn before the rounds": a few balls, skipped by the rounds.
    std::vector<char> skip(n, 0);
    std::vector<Ball> drawn;
    for (std::int64_t i = 0; i < n; i += 7)
    {
      skip[i] = 1;
      drawn.push_back(balls[i]);
    }
    std::vector<float> depth, all;
    std::vector<int> first;
    Cast(cam, balls, 0, all, first);
    paraviz::CullRoundRule rule;
    rule.MinRound = 64;
    paraviz::SphereCullRounds rounds;
    std::vector<std::uint32_t> draw;
    std::vector<int> times(n, 0);
    int calls = 0;
    for (bool more = true; more; ++calls)
    {
      Cast(cam, drawn, 0, depth, first);
      paraviz::SphereCullView v = ViewOf(cam, 0, depth);
      more =
        paraviz::NextCullRound(v, groups, points.data(), radii.data(), 0, skip, rule, rounds, draw);
      for (std::uint32_t i : draw)
      {
        ++times[i];
        drawn.push_back(balls[i]);
      }
      ASSERT_LE(calls, rule.MaxRounds);
    }
    Cast(cam, drawn, 0, depth, first);
    EXPECT_EQ(depth, all) << (parallel ? "parallel" : "perspective");
    int once = 0;
    for (std::int64_t i = 0; i < n; ++i)
    {
      EXPECT_LE(times[i], skip[i] ? 0 : 1) << i;
      once += times[i];
    }
    EXPECT_EQ(static_cast<std::size_t>(once), rounds.Taken.size());
    EXPECT_LT(once, static_cast<int>(n) / 2);
    std::vector<std::uint32_t> rest;
    paraviz::RemainingCullSpheres(groups, skip, rounds, rest);
    EXPECT_TRUE(rest.empty());
  }
}

// What the test cannot decide counts as not hidden: a ball holding the eye, a ball crossing
// the near plane, NaN; a ball outside the viewport or wholly behind the eye or in front of the
// near plane is hidden (it makes no fragment).
TEST(SphereCulling, UndecidedIsNotHidden)
{
  TestCamera cam;
  const std::vector<float> depth(cam.W * cam.H, 0.0f); // everything hidden, if anything is
  const paraviz::SphereCullView v = ViewOf(cam, 0, depth);
  const float eye[3] = { 0.1f, 0, 0 }, nearPlane[3] = { 0, 0, -0.6f }, behind[3] = { 0, 0, 3 },
              nan[3] = { NAN, 0, -3 }, outside[3] = { 100, 0, -3 }, ahead[3] = { 0, 0, -3 };
  EXPECT_FALSE(paraviz::SphereHidden(v, eye, 0.5f));
  EXPECT_FALSE(paraviz::SphereHidden(v, nearPlane, 0.2f));
  EXPECT_TRUE(paraviz::SphereHidden(v, behind, 0.5f));
  const float betweenEyeAndNear[3] = { 0, 0, -0.3f };
  EXPECT_TRUE(paraviz::SphereHidden(v, betweenEyeAndNear, 0.1f));
  EXPECT_FALSE(paraviz::SphereHidden(v, betweenEyeAndNear, 0.25f)); // reaches past the near plane
  EXPECT_FALSE(paraviz::SphereHidden(v, nan, 0.5f));
  EXPECT_TRUE(paraviz::SphereHidden(v, outside, 0.2f));
  EXPECT_TRUE(paraviz::SphereHidden(v, ahead, 0.2f));  // behind depth 0 everywhere
  EXPECT_FALSE(paraviz::SphereHidden(v, ahead, 2.0f)); // too large on screen: not tested
  const std::vector<float> clear(cam.W * cam.H, 1.0f);
  const paraviz::SphereCullView open = ViewOf(cam, 0, clear);
  EXPECT_FALSE(paraviz::SphereHidden(open, ahead, 0.2f));
}
