// The geometric check behind the visibility-order tests (TestVisibilityRank, TestBisection):
// along a line of sight the boxes it passes through must come in strictly increasing order, so
// that no box can occlude one earlier in the order.
#ifndef paraviz_RayOrder_h
#define paraviz_RayOrder_h

#include "Decomposition.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace coretest
{

/// Entry/exit parameters of the ray o + t d in box b (slab method); false if it misses.
inline bool ClipRay(const std::array<double, 6>& b, const std::array<double, 3>& o,
                    const std::array<double, 3>& d, double& t0, double& t1)
{
  t0 = -HUGE_VAL;
  t1 = HUGE_VAL;
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0)
    {
      if (o[a] < b[2 * a] || o[a] > b[2 * a + 1])
      {
        return false;
      }
      continue;
    }
    double lo = (b[2 * a] - o[a]) / d[a], hi = (b[2 * a + 1] - o[a]) / d[a];
    if (lo > hi)
    {
      std::swap(lo, hi);
    }
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  return t1 > t0;
}

/**
 * Walks the ray o + t d from t = tStart through the boxes of g and returns an error text if a box
 * whose key (its visibility rank, or its position in the front-to-back order) is lower than or
 * equal to that of a box before it along the ray. Touching a box in a single point or along a
 * face (zero length inside) does not count as passing through it.
 */
inline std::string CheckRayOrder(const paraviz::Decomposition& g,
                                 const std::function<int(int)>& key, const std::array<double, 3>& o,
                                 const std::array<double, 3>& d, double tStart)
{
  struct Hit
  {
    double Enter;
    int Box;
  };
  std::vector<Hit> hits;
  const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const auto bounds = g.GetBounds();
  const double scale =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  for (int b = 0; b < g.GetNumberOfBoxes(); ++b)
  {
    double t0, t1;
    if (!ClipRay(g.GetBoxBounds(b), o, d, t0, t1))
    {
      continue;
    }
    t0 = std::max(t0, tStart);
    if ((t1 - t0) * dl > 1e-9 * scale)
    {
      hits.push_back({ t0, b });
    }
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.Enter < y.Enter; });
  for (size_t h = 1; h < hits.size(); ++h)
  {
    const int front = key(hits[h - 1].Box);
    const int back = key(hits[h].Box);
    if (back <= front)
    {
      std::ostringstream s;
      s << "box " << hits[h].Box << " (order " << back << ") lies behind box " << hits[h - 1].Box
        << " (order " << front << ") along the ray";
      return s.str();
    }
  }
  return std::string();
}

/// View directions for the parallel-projection tests: every combination of the components
/// -1, -0.3, 0, 0.45, 1 but the zero vector (axis-aligned, diagonal and skew ones).
inline std::vector<std::array<double, 3>> ParallelDirections()
{
  const double comps[] = { -1.0, -0.3, 0.0, 0.45, 1.0 };
  std::vector<std::array<double, 3>> dirs;
  for (double dx : comps)
    for (double dy : comps)
      for (double dz : comps)
      {
        if (dx != 0 || dy != 0 || dz != 0)
        {
          dirs.push_back({ dx, dy, dz });
        }
      }
  return dirs;
}

} // namespace coretest

#endif
