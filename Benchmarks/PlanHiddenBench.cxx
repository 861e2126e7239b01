// paraviz-plan-bench: the time of one frame's plan of the hidden-box test on a rank
// (paraviz::PlanHiddenTestOf, src/composite/HiddenBoxes.h: this rank's part) against the whole
// plan (PlanHiddenTest, every pair of ranks compared: what every rank computed before), for
// k x k x k grids of boxes seen from outside and from inside, at 1024 x 768. Every rank makes
// its plan every frame.
//
// The rectangles: each box's 8 corners projected through the camera, their bounding pixel box
// cut to the image (empty when the box is behind the eye, the whole image when it reaches
// behind the eye's plane); the order: the boxes by
// the distance of their centres from the eye (not the visibility order; both plans get the
// same). Prints one table row per grid and camera: ranks, candidates, the median and the
// slowest of 64 ranks' plans (each the median over the repetitions), the whole plan's time, and
// whether every rank's part equals the whole plan's (it must: the exit status is 1 otherwise).
//
// Usage: paraviz-plan-bench [--max-k K (default 16)] [--repeat N (default 5)]
#include "Camera.h"
#include "HiddenBoxes.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <vector>

namespace
{
using paraviz::PixelRectangle;
using Vec = std::array<double, 3>;

double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// The bounding pixel rectangle of the box [lo, hi] in a width x height perspective image.
PixelRectangle PlanBenchRectangle(const paraviz::Camera& camera, const Vec& lo, const Vec& hi,
                                  int width, int height)
{
  Vec forward, right, up;
  camera.GetFrame(forward, right, up);
  const double t = std::tan(camera.ViewAngle * M_PI / 360.0);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  int behind = 0;
  for (int c = 0; c < 8; ++c)
  {
    const Vec p = { (c & 1 ? hi : lo)[0] - camera.Position[0],
                    (c & 2 ? hi : lo)[1] - camera.Position[1],
                    (c & 4 ? hi : lo)[2] - camera.Position[2] };
    const double depth = Dot(p, forward);
    if (depth <= 1e-9)
    {
      ++behind;
      continue;
    }
    const double x = 0.5 * width + Dot(p, right) / (depth * t) * 0.5 * height;
    const double y = 0.5 * height + Dot(p, up) / (depth * t) * 0.5 * height;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  if (behind == 8)
  {
    return PixelRectangle(); // behind the eye: culled
  }
  if (behind > 0)
  {
    return PixelRectangle{ 0, 0, width, height }; // around the eye's plane: anywhere
  }
  PixelRectangle r;
  r.X0 = static_cast<int>(std::max(0.0, std::floor(x0)));
  r.Y0 = static_cast<int>(std::max(0.0, std::floor(y0)));
  r.X1 = static_cast<int>(std::min(static_cast<double>(width), std::ceil(x1)));
  r.Y1 = static_cast<int>(std::min(static_cast<double>(height), std::ceil(y1)));
  return r;
}

template <typename Plan, typename Out>
double PlanBenchSeconds(Plan plan, int repeat, Out& out)
{
  std::vector<double> t;
  for (int i = 0; i < repeat; ++i)
  {
    const auto t0 = std::chrono::steady_clock::now();
    out = plan();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
} // namespace

int main(int argc, char** argv)
{
  int maxK = 16;
  int repeat = 5;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--max-k"))
    {
      maxK = std::atoi(argv[i + 1]);
    }
    else if (!std::strcmp(argv[i], "--repeat"))
    {
      repeat = std::max(1, std::atoi(argv[i + 1]));
    }
  }
  const int width = 1024, height = 768;
  std::printf("| grid | ranks | camera | candidates | a rank's part: median (s) | slowest (s) | "
              "whole plan (s) | median / whole | same plan |\n"
              "|---|---|---|---|---|---|---|---|---|\n");
  bool allSame = true;
  for (int k : { 2, 4, 8, 10, 16, 20, 24 })
  {
    if (k > maxK)
    {
      continue;
    }
    for (const bool inside : { false, true })
    {
      // The domain [0, k]^3, one box per unit cube; outside: the orbit's eye (elevation 20,
      // azimuth 30, 2.5 domain sizes away); inside: at the centre, looking along +x.
      paraviz::Camera camera;
      const double c = 0.5 * k;
      camera.FocalPoint = { c, c, c };
      if (inside)
      {
        camera.Position = { c + 0.1, c + 0.13, c + 0.17 };
        camera.FocalPoint = { c + 1.1, c + 0.13, c + 0.17 };
        camera.ViewAngle = 60;
      }
      else
      {
        const double d = 2.5 * k;
        const double e = 20 * M_PI / 180, a = 30 * M_PI / 180;
        camera.Position = { c + d * std::cos(e) * std::sin(a), c + d * std::sin(e),
                            c + d * std::cos(e) * std::cos(a) };
      }
      std::vector<PixelRectangle> rects;
      std::vector<double> distance;
      for (int z = 0; z < k; ++z)
      {
        for (int y = 0; y < k; ++y)
        {
          for (int x = 0; x < k; ++x)
          {
            const Vec lo = { double(x), double(y), double(z) };
            const Vec hi = { x + 1.0, y + 1.0, z + 1.0 };
            rects.push_back(PlanBenchRectangle(camera, lo, hi, width, height));
            const Vec m = { x + 0.5 - camera.Position[0], y + 0.5 - camera.Position[1],
                            z + 0.5 - camera.Position[2] };
            distance.push_back(Dot(m, m));
          }
        }
      }
      std::vector<int> order(rects.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return distance[a] < distance[b]; });
      paraviz::HiddenPlan whole;
      const double tw =
        PlanBenchSeconds([&] { return paraviz::PlanHiddenTest(rects, order); }, repeat, whole);
      // Every rank plans its own part: the median and the slowest of 64 ranks spread over the
      // grid (all of them below 64), each checked against the whole plan.
      std::vector<double> perRank;
      bool same = true;
      const int n = static_cast<int>(rects.size());
      const int step = std::max(1, n / 64);
      for (int rank = 0; rank < n; rank += step)
      {
        paraviz::HiddenRankPlan mine;
        perRank.push_back(PlanBenchSeconds(
          [&] { return paraviz::PlanHiddenTestOf(rank, rects, order); }, repeat, mine));
        same =
          same && mine.Sources == whole.SourcesOf[rank] && mine.Targets == whole.TargetsOf(rank);
      }
      std::sort(perRank.begin(), perRank.end());
      const double median = perRank[perRank.size() / 2];
      allSame = allSame && same;
      std::printf("| %dx%dx%d | %d | %s | %d | %.3g | %.3g | %.3g | %.4f | %s |\n", k, k, k, n,
                  inside ? "inside" : "outside", whole.NumberOfCandidates(), median, perRank.back(),
                  tw, median / tw, same ? "yes" : "NO");
    }
  }
  return allSame ? 0 : 1;
}
