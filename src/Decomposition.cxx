#include "Decomposition.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace paraviz
{

std::array<int, 3> FactorGrid(int P)
{
  if (P < 1)
  {
    return { 0, 0, 0 };
  }
  // Prime factors, largest first.
  std::vector<int> factors;
  int n = P;
  for (int f = 2; f * f <= n; ++f)
  {
    while (n % f == 0)
    {
      factors.push_back(f);
      n /= f;
    }
  }
  if (n > 1)
  {
    factors.push_back(n);
  }
  std::sort(factors.rbegin(), factors.rend());
  std::array<int, 3> dims{ { 1, 1, 1 } };
  for (int f : factors)
  {
    // The smallest axis grows; ties go to width (x), then depth (y), then height (z).
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
      if (dims[a] < dims[axis])
      {
        axis = a;
      }
    }
    dims[axis] *= f;
  }
  return dims;
}

bool Decomposition::SetUniform(const std::array<int, 3>& dims, const std::array<double, 6>& bounds)
{
  std::array<std::vector<double>, 3> cuts;
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] < 1)
    {
      this->Valid = false;
      this->Error = "grid dimensions must be >= 1 on every axis";
      return false;
    }
    const double lo = bounds[2 * a], hi = bounds[2 * a + 1];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
    {
      std::ostringstream msg;
      msg << "domain bounds on axis " << "xyz"[a] << " must be finite with max > min (got [" << lo
          << ", " << hi << "])";
      this->Valid = false;
      this->Error = msg.str();
      return false;
    }
    cuts[a].resize(dims[a] + 1);
    for (int i = 0; i <= dims[a]; ++i)
    {
      // Interpolate from both ends so the last cut is exactly hi.
      const double t = static_cast<double>(i) / dims[a];
      cuts[a][i] = (i == dims[a]) ? hi : lo + t * (hi - lo);
    }
  }
  return this->SetCuts(cuts);
}

bool Decomposition::SetCuts(const std::array<std::vector<double>, 3>& cuts)
{
  for (int a = 0; a < 3; ++a)
  {
    const auto& c = cuts[a];
    if (c.size() < 2)
    {
      this->Valid = false;
      this->Error = std::string("axis ") + "xyz"[a] + " needs at least two cut positions";
      return false;
    }
    for (size_t i = 0; i < c.size(); ++i)
    {
      if (!std::isfinite(c[i]) || (i > 0 && !(c[i] > c[i - 1])))
      {
        this->Valid = false;
        this->Error = std::string("cut positions on axis ") + "xyz"[a] +
          " must be finite and strictly increasing";
        return false;
      }
    }
  }
  this->Cuts = cuts;
  for (int a = 0; a < 3; ++a)
  {
    this->Dims[a] = static_cast<int>(cuts[a].size()) - 1;
  }
  this->Valid = true;
  this->Error.clear();
  return true;
}

std::array<double, 6> Decomposition::GetBounds() const
{
  std::array<double, 6> b{};
  for (int a = 0; a < 3; ++a)
  {
    b[2 * a] = this->Cuts[a].front();
    b[2 * a + 1] = this->Cuts[a].back();
  }
  return b;
}

std::array<double, 6> Decomposition::GetBoxBounds(int box) const
{
  const auto ijk = this->BoxCoords(box);
  std::array<double, 6> b{};
  for (int a = 0; a < 3; ++a)
  {
    b[2 * a] = this->Cuts[a][ijk[a]];
    b[2 * a + 1] = this->Cuts[a][ijk[a] + 1];
  }
  return b;
}

int Decomposition::SlabOf(int axis, double x) const
{
  const auto& c = this->Cuts[axis];
  // Number of cuts <= x, minus one: -1 below c[0], Dims at or above c.back(). Pure comparisons,
  // so a coordinate exactly on a cut is never misplaced by rounding.
  const auto it = std::upper_bound(c.begin(), c.end(), x);
  return static_cast<int>(it - c.begin()) - 1;
}

int Decomposition::OwnerOf(const double p[3]) const
{
  std::array<int, 3> ijk{};
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(p[a]))
    {
      return -1;
    }
    ijk[a] = std::min(std::max(this->SlabOf(a, p[a]), 0), this->Dims[a] - 1);
  }
  return this->BoxIndex(ijk);
}

std::array<double, 6> Decomposition::OwnedRegion(int box) const
{
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 6> region{ { inf, -inf, inf, -inf, inf, -inf } };
  if (!this->Valid || box < 0 || box >= this->GetNumberOfBoxes())
  {
    return region;
  }
  const auto ijk = this->BoxCoords(box);
  for (int a = 0; a < 3; ++a)
  {
    region[2 * a] = ijk[a] == 0 ? -inf : this->Cuts[a][ijk[a]];
    region[2 * a + 1] = ijk[a] == this->Dims[a] - 1 ? inf : this->Cuts[a][ijk[a] + 1];
  }
  return region;
}

} // namespace paraviz
