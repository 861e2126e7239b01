// ParaViz: the occlusion culling of many spheres (see SphereCulling.h): spheres kept or dropped
// in bulk, the groups of nearby spheres and the rounds that open the groups a draw may show.
#include "SphereCulling.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace paraviz
{
namespace
{
/// Keeps the entries i of indices for which keep(p, r) holds, p the sphere's point rounded to
/// float (as a vertex buffer holds it), r its radius (in place, in order).
template <class Real, class Keep>
void KeepIf(const Real* points, const float* radii, float radius,
            std::vector<std::uint32_t>& indices, Keep&& keep)
{
  auto drop = [&](std::uint32_t i)
  {
    const Real* q = points + 3 * static_cast<std::int64_t>(i);
    const float p[3] = { static_cast<float>(q[0]), static_cast<float>(q[1]),
                         static_cast<float>(q[2]) };
    return !keep(p, radii ? radii[i] : radius);
  };
  indices.erase(std::remove_if(indices.begin(), indices.end(), drop), indices.end());
}
} // namespace

namespace
{
template <class Real>
void BuildGroups(const Real* points, const float* radii, float radius, std::int64_t n, int perGroup,
                 SphereGroups& g)
{
  g = SphereGroups();
  perGroup = std::max(perGroup, 1);
  // The grid: about n / perGroup cells over the bounds of the finite centers.
  double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (std::int64_t i = 0; i < n; ++i)
  {
    const Real* p = points + 3 * i;
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], static_cast<double>(p[a]));
        hi[a] = std::max(hi[a], static_cast<double>(p[a]));
      }
    }
  }
  const double cells = std::max(1.0, static_cast<double>(n) / perGroup);
  double extent[3], volume = 1;
  for (int a = 0; a < 3; ++a)
  {
    extent[a] = hi[a] > lo[a] ? hi[a] - lo[a] : 0.0;
  }
  const double largest = std::max({ extent[0], extent[1], extent[2], 1e-30 });
  for (int a = 0; a < 3; ++a)
  {
    volume *= std::max(extent[a], 1e-3 * largest);
  }
  const double edge = std::cbrt(volume / cells);
  std::int64_t dims[3];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = std::max<std::int64_t>(
      1, std::min<std::int64_t>(static_cast<std::int64_t>(extent[a] / edge) + 1, 1 << 20));
  }
  // Cell of every sphere (the last key: centers that are not finite), counting sort.
  const std::int64_t keys = dims[0] * dims[1] * dims[2] + 1;
  std::vector<std::int64_t> key(n);
  std::vector<std::uint32_t> count(keys + 1, 0);
  for (std::int64_t i = 0; i < n; ++i)
  {
    const Real* p = points + 3 * i;
    std::int64_t k = keys - 1;
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      std::int64_t c[3];
      for (int a = 0; a < 3; ++a)
      {
        const double t = extent[a] > 0 ? (p[a] - lo[a]) / extent[a] * dims[a] : 0.0;
        c[a] = std::min<std::int64_t>(std::max<std::int64_t>(static_cast<std::int64_t>(t), 0),
                                      dims[a] - 1);
      }
      k = c[0] + dims[0] * (c[1] + dims[1] * c[2]);
    }
    key[i] = k;
    ++count[k + 1];
  }
  for (std::int64_t k = 0; k < keys; ++k)
  {
    count[k + 1] += count[k];
  }
  g.Order.resize(n);
  {
    std::vector<std::uint32_t> next(count.begin(), count.end() - 1);
    for (std::int64_t i = 0; i < n; ++i)
    {
      g.Order[next[key[i]]++] = static_cast<std::uint32_t>(i);
    }
  }
  // Groups: each cell, cut into runs of at most perGroup; each with its ball.
  for (std::int64_t k = 0; k < keys; ++k)
  {
    for (std::uint32_t b = count[k]; b < count[k + 1]; b += perGroup)
    {
      const std::uint32_t e = std::min<std::uint32_t>(b + perGroup, count[k + 1]);
      double blo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL },
             bhi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
      for (std::uint32_t j = b; j < e; ++j)
      {
        const Real* p = points + 3 * static_cast<std::int64_t>(g.Order[j]);
        for (int a = 0; a < 3; ++a)
        {
          // float, as the culling tests see the points
          const double x = static_cast<float>(p[a]);
          blo[a] = std::min(blo[a], x);
          bhi[a] = std::max(bhi[a], x);
        }
      }
      float center[3];
      for (int a = 0; a < 3; ++a)
      {
        center[a] = static_cast<float>(0.5 * (blo[a] + bhi[a]));
      }
      double reach = 0;
      bool finite = k + 1 < keys;
      for (std::uint32_t j = b; j < e; ++j)
      {
        const std::uint32_t i = g.Order[j];
        const Real* p = points + 3 * static_cast<std::int64_t>(i);
        double d2 = 0;
        for (int a = 0; a < 3; ++a)
        {
          const double d = static_cast<double>(static_cast<float>(p[a])) - center[a];
          d2 += d * d;
        }
        const double ri = radii ? radii[i] : radius;
        finite = finite && std::isfinite(ri);
        reach = std::max(reach, std::sqrt(d2) + ri);
      }
      g.Begin.push_back(b);
      for (int a = 0; a < 3; ++a)
      {
        g.Center.push_back(finite ? center[a] : NAN);
      }
      // Rounded up, so that the float ball still holds every member.
      g.Radius.push_back(finite ? static_cast<float>(reach * (1 + 1e-5) + 1e-30) : NAN);
    }
  }
  g.Begin.push_back(static_cast<std::uint32_t>(n));
}

/// The sphere of points[3 i ...] rounded to float (as a vertex buffer holds it) and its radius.
template <class Real>
SphereFootprint FootprintOfSphere(const SphereCullView& view, const Real* points,
                                  const float* radii, float radius, std::uint32_t i)
{
  const Real* q = points + 3 * static_cast<std::int64_t>(i);
  const float p[3] = { static_cast<float>(q[0]), static_cast<float>(q[1]),
                       static_cast<float>(q[2]) };
  SphereFootprint fp = SphereFootprintOf(view, p, radii ? radii[i] : radius);
  fp.Index = i;
  return fp;
}

/// Group g's spheres with skip[i] == 0 that are not hidden, appended to `visible`.
template <class Real>
void OpenGroup(const SphereCullView& view, const SphereGroups& g, const Real* points,
               const float* radii, float radius, const std::vector<char>& skip, std::uint32_t k,
               std::vector<SphereFootprint>& visible)
{
  for (std::uint32_t j = g.Begin[k]; j < g.Begin[k + 1]; ++j)
  {
    const std::uint32_t i = g.Order[j];
    if (!skip[i])
    {
      const SphereFootprint fp = FootprintOfSphere(view, points, radii, radius, i);
      if (!FootprintHidden(view, fp))
      {
        visible.push_back(fp);
      }
    }
  }
}

template <class Real>
void CollectUnhidden(const SphereCullView& view, const SphereGroups& g, const Real* points,
                     const float* radii, float radius, const std::vector<char>& skip,
                     std::vector<SphereFootprint>& visible)
{
  std::vector<SphereFootprint> balls;
  CollectUnhiddenGroups(view, g, skip, balls);
  for (const SphereFootprint& ball : balls)
  {
    OpenGroup(view, g, points, radii, radius, skip, ball.Index, visible);
  }
}

/// How many spheres candidate fp stands for (a group's ball: its group's size).
std::size_t CandidateWeight(const SphereGroups& g, const SphereFootprint& fp)
{
  return fp.Group ? g.Begin[fp.Index + 1] - g.Begin[fp.Index] : 1;
}

template <class Real>
bool CullRound(const SphereCullView& view, const SphereGroups& g, const Real* points,
               const float* radii, float radius, const std::vector<char>& skip,
               const CullRoundRule& rule, SphereCullRounds& rounds,
               std::vector<std::uint32_t>& draw)
{
  draw.clear();
  std::vector<SphereFootprint>& left = rounds.Left;
  if (rounds.Round++ == 0)
  {
    left.clear();
    CollectUnhiddenGroups(view, g, skip, left);
  }
  else
  {
    KeepUnhiddenFootprints(view, left);
  }
  std::size_t weight = 0;
  for (const SphereFootprint& fp : left)
  {
    weight += CandidateWeight(g, fp);
  }
  // The nearest candidates standing for about max(weight / Fraction, MinRound) spheres.
  const std::size_t want =
    std::max(weight / std::max<std::size_t>(rule.Fraction, 1), rule.MinRound);
  std::size_t take = left.size();
  if (rounds.Round < rule.MaxRounds && want < weight)
  {
    take = std::max<std::size_t>(
      1, static_cast<std::size_t>(static_cast<double>(left.size()) * want / weight));
    std::nth_element(left.begin(), left.begin() + take, left.end(),
                     [](const SphereFootprint& a, const SphereFootprint& b)
                     { return a.FrontDepth < b.FrontDepth; });
  }
  const std::size_t opened = rounds.Taken.size();
  for (std::size_t c = 0; c < take; ++c)
  {
    if (left[c].Group)
    {
      OpenGroup(view, g, points, radii, radius, skip, left[c].Index, rounds.Taken);
    }
    else
    {
      rounds.Taken.push_back(left[c]);
    }
  }
  for (std::size_t c = opened; c < rounds.Taken.size(); ++c)
  {
    draw.push_back(rounds.Taken[c].Index);
  }
  left.erase(left.begin(), left.begin() + take);
  return !left.empty();
}
} // namespace

void BuildSphereGroups(const float* points, const float* radii, float radius, std::int64_t n,
                       int perGroup, SphereGroups& groups)
{
  BuildGroups(points, radii, radius, n, perGroup, groups);
}

void BuildSphereGroups(const double* points, const float* radii, float radius, std::int64_t n,
                       int perGroup, SphereGroups& groups)
{
  BuildGroups(points, radii, radius, n, perGroup, groups);
}

void CollectUnhiddenSpheres(const SphereCullView& view, const SphereGroups& groups,
                            const float* points, const float* radii, float radius,
                            const std::vector<char>& skip, std::vector<SphereFootprint>& visible)
{
  CollectUnhidden(view, groups, points, radii, radius, skip, visible);
}

void CollectUnhiddenSpheres(const SphereCullView& view, const SphereGroups& groups,
                            const double* points, const float* radii, float radius,
                            const std::vector<char>& skip, std::vector<SphereFootprint>& visible)
{
  CollectUnhidden(view, groups, points, radii, radius, skip, visible);
}

void CollectUnhiddenGroups(const SphereCullView& view, const SphereGroups& g,
                           const std::vector<char>& skip, std::vector<SphereFootprint>& balls)
{
  for (std::uint32_t k = 0; k < g.Size(); ++k)
  {
    bool open = false;
    for (std::uint32_t j = g.Begin[k]; j < g.Begin[k + 1] && !open; ++j)
    {
      open = !skip[g.Order[j]];
    }
    if (!open)
    {
      continue;
    }
    SphereFootprint ball = SphereFootprintOf(view, &g.Center[3 * k], g.Radius[k]);
    if (!FootprintHidden(view, ball))
    {
      ball.Index = k;
      ball.Group = true;
      balls.push_back(ball);
    }
  }
}

bool NextCullRound(const SphereCullView& view, const SphereGroups& groups, const float* points,
                   const float* radii, float radius, const std::vector<char>& skip,
                   const CullRoundRule& rule, SphereCullRounds& rounds,
                   std::vector<std::uint32_t>& draw)
{
  return CullRound(view, groups, points, radii, radius, skip, rule, rounds, draw);
}

bool NextCullRound(const SphereCullView& view, const SphereGroups& groups, const double* points,
                   const float* radii, float radius, const std::vector<char>& skip,
                   const CullRoundRule& rule, SphereCullRounds& rounds,
                   std::vector<std::uint32_t>& draw)
{
  return CullRound(view, groups, points, radii, radius, skip, rule, rounds, draw);
}

void RemainingCullSpheres(const SphereGroups& g, const std::vector<char>& skip,
                          const SphereCullRounds& rounds, std::vector<std::uint32_t>& out)
{
  if (rounds.Round == 0)
  {
    for (std::size_t i = 0; i < skip.size(); ++i)
    {
      if (!skip[i])
      {
        out.push_back(static_cast<std::uint32_t>(i));
      }
    }
    return;
  }
  for (const SphereFootprint& fp : rounds.Left)
  {
    if (!fp.Group)
    {
      out.push_back(fp.Index);
      continue;
    }
    for (std::uint32_t j = g.Begin[fp.Index]; j < g.Begin[fp.Index + 1]; ++j)
    {
      if (!skip[g.Order[j]])
      {
        out.push_back(g.Order[j]);
      }
    }
  }
}

void KeepShowingFootprints(const SphereCullView& view, double tolerance, double reach,
                           std::vector<SphereFootprint>& footprints)
{
  footprints.erase(std::remove_if(footprints.begin(), footprints.end(),
                                  [&](const SphereFootprint& fp)
                                  { return !FootprintShows(view, fp, tolerance, reach); }),
                   footprints.end());
}

void KeepUnhiddenFootprints(const SphereCullView& view, std::vector<SphereFootprint>& footprints)
{
  footprints.erase(std::remove_if(footprints.begin(), footprints.end(),
                                  [&](const SphereFootprint& fp)
                                  { return FootprintHidden(view, fp); }),
                   footprints.end());
}

void KeepShowingSpheres(const SphereCullView& view, const float* points, const float* radii,
                        float radius, double tolerance, double reach,
                        std::vector<std::uint32_t>& indices)
{
  KeepIf(points, radii, radius, indices,
         [&](const float* p, float r) { return SphereShows(view, p, r, tolerance, reach); });
}

void KeepShowingSpheres(const SphereCullView& view, const double* points, const float* radii,
                        float radius, double tolerance, double reach,
                        std::vector<std::uint32_t>& indices)
{
  KeepIf(points, radii, radius, indices,
         [&](const float* p, float r) { return SphereShows(view, p, r, tolerance, reach); });
}

void KeepUnhiddenSpheres(const SphereCullView& view, const float* points, const float* radii,
                         float radius, std::vector<std::uint32_t>& indices)
{
  KeepIf(points, radii, radius, indices,
         [&](const float* p, float r) { return !SphereHidden(view, p, r); });
}

void KeepUnhiddenSpheres(const SphereCullView& view, const double* points, const float* radii,
                         float radius, std::vector<std::uint32_t>& indices)
{
  KeepIf(points, radii, radius, indices,
         [&](const float* p, float r) { return !SphereHidden(view, p, r); });
}

} // namespace paraviz
