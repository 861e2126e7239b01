#include "Balance.h"

#include "EnumNames.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace paraviz
{
namespace balance
{

const char* BalanceName(Balance b)
{
  static const EnumName<Balance> names[] = { { Balance::Uniform, "Uniform" },
                                             { Balance::Slabs, "Slabs" },
                                             { Balance::Bisection, "Bisection" },
                                             { Balance::Keep, "Keep" } };
  return NameIn(names, b, "Uniform");
}

namespace
{
/// Valid bounds for a decomposition: finite, max > min on every axis.
bool UsableBounds(const std::array<double, 6>& b)
{
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(b[2 * a]) || !std::isfinite(b[2 * a + 1]) || !(b[2 * a + 1] > b[2 * a]))
    {
      return false;
    }
  }
  return true;
}

/// The plane at fraction t of [lo, hi] (used where the points give no quantile).
double Proportional(double lo, double hi, double t)
{
  return lo + t * (hi - lo);
}

/**
 * The split at the k-th of the sorted coordinates `c` (0 < k < c.size()): half-way between
 * c[k-1] and c[k], or c[k] itself when they are equal (those points then go above).
 */
double QuantileSplit(const std::vector<double>& c, size_t k)
{
  return c[k - 1] == c[k] ? c[k] : 0.5 * (c[k - 1] + c[k]);
}

struct BisectionBuilder
{
  const std::vector<double>& Sample;
  std::vector<BisectionNode> Nodes;
  int NextBox = 0;

  /// Node `at` covers `part` with `leaves` leaves and the sample points `points`.
  void Build(int at, int leaves, const std::array<double, 6>& part, std::vector<int>& points)
  {
    if (leaves == 1)
    {
      this->Nodes[at].Box = this->NextBox++;
      return;
    }
    const int lowLeaves = leaves / 2;
    const double share = static_cast<double>(lowLeaves) / leaves;
    // The longest extent of the points (of the part when there are none), lower axis on ties.
    std::array<double, 6> extent = part;
    if (!points.empty())
    {
      extent = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
      for (int p : points)
      {
        for (int a = 0; a < 3; ++a)
        {
          extent[2 * a] = std::min(extent[2 * a], this->Sample[3 * p + a]);
          extent[2 * a + 1] = std::max(extent[2 * a + 1], this->Sample[3 * p + a]);
        }
      }
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
      if (extent[2 * a + 1] - extent[2 * a] > extent[2 * axis + 1] - extent[2 * axis])
      {
        axis = a;
      }
    }
    const double lo = part[2 * axis], hi = part[2 * axis + 1];
    double split = Proportional(lo, hi, share);
    const size_t k = static_cast<size_t>(std::llround(share * static_cast<double>(points.size())));
    if (k > 0 && k < points.size())
    {
      std::vector<double> c(points.size());
      for (size_t i = 0; i < points.size(); ++i)
      {
        c[i] = this->Sample[3 * points[i] + axis];
      }
      std::sort(c.begin(), c.end());
      const double q = QuantileSplit(c, k);
      split = q > lo && q < hi ? q : split;
    }
    std::vector<int> below, above;
    for (int p : points)
    {
      (this->Sample[3 * p + axis] < split ? below : above).push_back(p);
    }
    points.clear();
    points.shrink_to_fit();
    const int first = static_cast<int>(this->Nodes.size());
    this->Nodes.resize(this->Nodes.size() + 2);
    this->Nodes[at].Axis = axis;
    this->Nodes[at].Split = split;
    this->Nodes[at].Low = first;
    this->Nodes[at].High = first + 1;
    std::array<double, 6> lowPart = part, highPart = part;
    lowPart[2 * axis + 1] = split;
    highPart[2 * axis] = split;
    this->Build(first, lowLeaves, lowPart, below);
    this->Build(first + 1, leaves - lowLeaves, highPart, above);
  }
};
} // namespace

bool BalancedSlabs(const std::vector<double>& sample, const std::array<int, 3>& dims,
                   const std::array<double, 6>& bounds, Decomposition& d)
{
  if (!UsableBounds(bounds) || dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    return d.SetUniform(dims, bounds);
  }
  const size_t n = sample.size() / 3;
  std::array<std::vector<double>, 3> cuts;
  for (int a = 0; a < 3; ++a)
  {
    const double lo = bounds[2 * a], hi = bounds[2 * a + 1];
    std::vector<double> c(n);
    for (size_t i = 0; i < n; ++i)
    {
      c[i] = sample[3 * i + a];
    }
    std::sort(c.begin(), c.end());
    cuts[a].push_back(lo);
    for (int i = 1; i < dims[a]; ++i)
    {
      const size_t k = static_cast<size_t>(std::llround(static_cast<double>(n) * i / dims[a]));
      cuts[a].push_back(k > 0 && k < n ? QuantileSplit(c, k) : -HUGE_VAL);
    }
    cuts[a].push_back(hi);
    bool increasing = true;
    for (size_t i = 1; i < cuts[a].size(); ++i)
    {
      increasing = increasing && cuts[a][i] > cuts[a][i - 1];
    }
    if (!increasing)
    {
      for (int i = 1; i < dims[a]; ++i)
      {
        cuts[a][i] = Proportional(lo, hi, static_cast<double>(i) / dims[a]);
      }
    }
  }
  return d.SetCuts(cuts);
}

bool BalancedBisection(const std::vector<double>& sample, int leaves,
                       const std::array<double, 6>& bounds, Decomposition& d)
{
  if (leaves < 1 || !UsableBounds(bounds))
  {
    return d.SetBisection(bounds, {}); // invalid, with SetBisection's reason
  }
  BisectionBuilder builder{ sample, std::vector<BisectionNode>(1), 0 };
  std::vector<int> points(sample.size() / 3);
  std::iota(points.begin(), points.end(), 0);
  builder.Build(0, leaves, bounds, points);
  return d.SetBisection(bounds, builder.Nodes);
}

long long SampleStride(long long globalCount, long long cap)
{
  if (cap < 1 || globalCount <= cap)
  {
    return 1;
  }
  return (globalCount + cap - 1) / cap;
}

std::vector<double> GatherSample(MPI_Comm comm, const std::vector<double>& local)
{
  int size = 1;
  MPI_Comm_size(comm, &size);
  const int mine = static_cast<int>(local.size());
  std::vector<int> counts(size), offsets(size, 0);
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < size; ++r)
  {
    offsets[r] = offsets[r - 1] + counts[r - 1];
  }
  std::vector<double> all(static_cast<size_t>(offsets[size - 1] + counts[size - 1]));
  MPI_Allgatherv(local.data(), mine, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, comm);
  return all;
}

} // namespace balance
} // namespace paraviz
