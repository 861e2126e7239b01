#include "Decomposition.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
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
      msg << "domain bounds on axis "
          << "xyz"[a] << " must be finite with max > min (got [" << lo << ", " << hi << "])";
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
  this->Nodes.clear();
  this->Regions.clear();
  this->CellSet = false;
  this->Valid = true;
  this->Error.clear();
  return true;
}

bool Decomposition::Invalid(const std::string& why)
{
  this->Valid = false;
  this->Error = why;
  this->Nodes.clear();
  this->Regions.clear();
  this->CellSet = false;
  return false;
}

bool Decomposition::SetCell(const std::array<double, 3>& origin,
                            const std::array<std::array<double, 3>, 3>& edges)
{
  if (!this->Valid || !this->IsGrid())
  {
    return this->Invalid("a cell needs a valid grid (SetUniform or SetCuts first)");
  }
  const auto& a = edges[0];
  const auto& b = edges[1];
  const auto& c = edges[2];
  // Columns A, B, C: x = origin + H f. Its inverse by cofactors (rows: B x C, C x A, A x B).
  const std::array<std::array<double, 3>, 3> cross{
    { { b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0] },
      { c[1] * a[2] - c[2] * a[1], c[2] * a[0] - c[0] * a[2], c[0] * a[1] - c[1] * a[0] },
      { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } }
  };
  const double det = a[0] * cross[0][0] + a[1] * cross[0][1] + a[2] * cross[0][2];
  const auto norm = [](const std::array<double, 3>& v)
  { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
  const double scale = norm(a) * norm(b) * norm(c);
  bool finite = std::isfinite(det) && std::isfinite(scale);
  for (int k = 0; k < 3; ++k)
  {
    finite = finite && std::isfinite(origin[k]);
  }
  if (!finite || !(std::fabs(det) > 1e-9 * scale))
  {
    return this->Invalid("the cell's edge vectors are not finite or nearly coplanar");
  }
  this->CellOrigin = origin;
  this->CellEdges = edges;
  for (int r = 0; r < 3; ++r)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Inverse[r][k] = cross[r][k] / det;
    }
    this->InverseRowNorm[r] = norm(this->Inverse[r]);
  }
  this->CellSet = true;
  return true;
}

std::array<double, 3> Decomposition::ToGrid(const double p[3]) const
{
  if (!this->CellSet)
  {
    return { { p[0], p[1], p[2] } };
  }
  const double d[3] = { p[0] - this->CellOrigin[0], p[1] - this->CellOrigin[1],
                        p[2] - this->CellOrigin[2] };
  std::array<double, 3> f{};
  for (int r = 0; r < 3; ++r)
  {
    f[r] = this->Inverse[r][0] * d[0] + this->Inverse[r][1] * d[1] + this->Inverse[r][2] * d[2];
  }
  return f;
}

std::array<double, 3> Decomposition::DirectionToGrid(const std::array<double, 3>& d) const
{
  if (!this->CellSet)
  {
    return d;
  }
  std::array<double, 3> f{};
  for (int r = 0; r < 3; ++r)
  {
    f[r] = this->Inverse[r][0] * d[0] + this->Inverse[r][1] * d[1] + this->Inverse[r][2] * d[2];
  }
  return f;
}

namespace
{
/// The Cartesian bounds of the grid-coordinate box `g` mapped through the cell (8 corners).
std::array<double, 6> CellBounds(const std::array<double, 6>& g, const std::array<double, 3>& o,
                                 const std::array<std::array<double, 3>, 3>& e)
{
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 6> b{ { inf, -inf, inf, -inf, inf, -inf } };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double f[3] = { g[(corner & 1) ? 1 : 0], g[(corner & 2) ? 3 : 2],
                          g[(corner & 4) ? 5 : 4] };
    for (int a = 0; a < 3; ++a)
    {
      const double x = o[a] + f[0] * e[0][a] + f[1] * e[1][a] + f[2] * e[2][a];
      b[2 * a] = std::min(b[2 * a], x);
      b[2 * a + 1] = std::max(b[2 * a + 1], x);
    }
  }
  return b;
}
} // namespace

bool Decomposition::SetBisection(const std::array<double, 6>& bounds,
                                 const std::vector<BisectionNode>& nodes)
{
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(bounds[2 * a]) || !std::isfinite(bounds[2 * a + 1]) ||
        !(bounds[2 * a + 1] > bounds[2 * a]))
    {
      return this->Invalid("a bisection needs finite domain bounds with max > min on every axis");
    }
  }
  if (nodes.empty())
  {
    return this->Invalid("a bisection needs at least one node");
  }
  const int n = static_cast<int>(nodes.size());
  const int leaves = (n + 1) / 2;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::array<double, 6>> regions(static_cast<size_t>(leaves));
  std::vector<char> seenNode(n, 0), seenBox(leaves, 0);
  // Walk from the root with each node's part of the domain; a node reached twice is no tree.
  struct Visit
  {
    int Node;
    std::array<double, 6> Part;
  };
  std::vector<Visit> stack{ { 0, bounds } };
  while (!stack.empty())
  {
    const Visit v = stack.back();
    stack.pop_back();
    if (v.Node < 0 || v.Node >= n || seenNode[v.Node])
    {
      return this->Invalid("the bisection's nodes do not form a tree rooted at node 0");
    }
    seenNode[v.Node] = 1;
    const BisectionNode& node = nodes[v.Node];
    if (node.Axis < 0)
    {
      if (node.Box < 0 || node.Box >= leaves || seenBox[node.Box])
      {
        return this->Invalid("the bisection's leaves must hold the boxes 0..N-1 once each");
      }
      seenBox[node.Box] = 1;
      std::array<double, 6> region = v.Part;
      for (int a = 0; a < 6; ++a)
      {
        // Faces on the domain's boundary reach to infinity (as a grid's OwnedRegion).
        if (region[a] == bounds[a])
        {
          region[a] = a % 2 == 0 ? -inf : inf;
        }
      }
      regions[node.Box] = region;
      continue;
    }
    if (node.Axis > 2 || !std::isfinite(node.Split) || !(node.Split > v.Part[2 * node.Axis]) ||
        !(node.Split < v.Part[2 * node.Axis + 1]))
    {
      std::ostringstream why;
      why << "split " << v.Node << " of the bisection is not a plane strictly inside its part of "
          << "the domain (axis " << node.Axis << ", at " << node.Split << ")";
      return this->Invalid(why.str());
    }
    Visit low{ node.Low, v.Part }, high{ node.High, v.Part };
    low.Part[2 * node.Axis + 1] = node.Split;
    high.Part[2 * node.Axis] = node.Split;
    stack.push_back(high);
    stack.push_back(low);
  }
  if (std::find(seenNode.begin(), seenNode.end(), 0) != seenNode.end() || n % 2 == 0)
  {
    return this->Invalid("the bisection has nodes outside its tree");
  }
  this->Nodes = nodes;
  this->CellSet = false;
  this->TreeBounds = bounds;
  this->Regions = std::move(regions);
  this->Dims = { { 0, 0, 0 } };
  for (auto& c : this->Cuts)
  {
    c.clear();
  }
  this->Valid = true;
  this->Error.clear();
  return true;
}

int Decomposition::GetNumberOfBoxes() const
{
  return this->IsGrid() ? this->Dims[0] * this->Dims[1] * this->Dims[2]
                        : static_cast<int>(this->Regions.size());
}

std::string Decomposition::Describe() const
{
  std::ostringstream s;
  if (this->IsGrid())
  {
    s << this->Dims[0] << "x" << this->Dims[1] << "x" << this->Dims[2]
      << (this->CellSet ? " cell" : "");
  }
  else
  {
    s << "bisection of " << this->GetNumberOfBoxes();
  }
  return s.str();
}

void Decomposition::BoxesWithinReach(const double p[3], double reach, std::vector<int>& boxes) const
{
  if (!this->Valid || !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
  {
    return;
  }
  if (!this->IsGrid())
  {
    // Down the tree: a side is taken when p lies within reach of its half-space (closed).
    const size_t first = boxes.size();
    std::vector<int> stack{ 0 };
    while (!stack.empty())
    {
      const BisectionNode& node = this->Nodes[stack.back()];
      stack.pop_back();
      if (node.Axis < 0)
      {
        boxes.push_back(node.Box);
        continue;
      }
      if (p[node.Axis] >= node.Split - reach)
      {
        stack.push_back(node.High);
      }
      if (p[node.Axis] <= node.Split + reach)
      {
        stack.push_back(node.Low);
      }
    }
    std::sort(boxes.begin() + static_cast<std::ptrdiff_t>(first), boxes.end());
    return;
  }
  const double inf = std::numeric_limits<double>::infinity();
  // In grid coordinates; a parallelepiped's faces are as far from a point as its grid
  // coordinate's distance over GridReach (the inverse cell's row norm).
  const std::array<double, 3> g = this->ToGrid(p);
  std::array<int, 3> first{}, last{};
  for (int a = 0; a < 3; ++a)
  {
    const std::vector<double>& c = this->Cuts[a];
    const int n = this->Dims[a];
    const double r = reach * this->GridReach(a);
    // Candidates: SlabOf brackets the slabs (clamped: the end slabs reach to infinity); one
    // below covers a point exactly at reach. Each is then checked exactly.
    const int lo = std::min(std::max(this->SlabOf(a, g[a] - r) - 1, 0), n - 1);
    const int hi = std::min(std::max(this->SlabOf(a, g[a] + r), 0), n - 1);
    first[a] = n;
    last[a] = -1;
    for (int i = lo; i <= hi; ++i)
    {
      const double slabLo = i == 0 ? -inf : c[i];
      const double slabHi = i == n - 1 ? inf : c[i + 1];
      if (g[a] >= slabLo - r && g[a] <= slabHi + r)
      {
        first[a] = std::min(first[a], i);
        last[a] = std::max(last[a], i);
      }
    }
  }
  for (int k = first[2]; k <= last[2]; ++k)
  {
    for (int j = first[1]; j <= last[1]; ++j)
    {
      for (int i = first[0]; i <= last[0]; ++i)
      {
        boxes.push_back(this->BoxIndex({ { i, j, k } }));
      }
    }
  }
}

std::vector<double> Decomposition::Pack() const
{
  std::vector<double> packed;
  if (!this->Valid)
  {
    return packed;
  }
  if (this->IsGrid())
  {
    packed.push_back(this->CellSet ? 2.0 : 0.0);
    for (int a = 0; a < 3; ++a)
    {
      packed.push_back(this->Dims[a]);
    }
    for (int a = 0; a < 3; ++a)
    {
      packed.insert(packed.end(), this->Cuts[a].begin(), this->Cuts[a].end());
    }
    if (this->CellSet)
    {
      packed.insert(packed.end(), this->CellOrigin.begin(), this->CellOrigin.end());
      for (const auto& e : this->CellEdges)
      {
        packed.insert(packed.end(), e.begin(), e.end());
      }
    }
    return packed;
  }
  packed.push_back(1.0);
  packed.insert(packed.end(), this->TreeBounds.begin(), this->TreeBounds.end());
  for (const BisectionNode& n : this->Nodes)
  {
    packed.insert(packed.end(),
                  { static_cast<double>(n.Axis), n.Split, static_cast<double>(n.Low),
                    static_cast<double>(n.High), static_cast<double>(n.Box) });
  }
  return packed;
}

bool Decomposition::Unpack(const std::vector<double>& v)
{
  const auto whole = [](double x)
  { return std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e9; };
  if (v.size() >= 4 && (v[0] == 0.0 || v[0] == 2.0))
  {
    const bool cell = v[0] == 2.0;
    std::array<std::vector<double>, 3> cuts;
    size_t at = 4;
    for (int a = 0; a < 3; ++a)
    {
      if (!whole(v[1 + a]) || v[1 + a] < 1 || at + static_cast<size_t>(v[1 + a]) + 1 > v.size())
      {
        return this->Invalid("a packed grid is malformed");
      }
      const size_t m = static_cast<size_t>(v[1 + a]) + 1;
      cuts[a].assign(v.begin() + static_cast<std::ptrdiff_t>(at),
                     v.begin() + static_cast<std::ptrdiff_t>(at + m));
      at += m;
    }
    if (at + (cell ? 12 : 0) != v.size() || !this->SetCuts(cuts))
    {
      return this->Invalid("a packed grid is malformed");
    }
    if (!cell)
    {
      return true;
    }
    std::array<double, 3> origin;
    std::array<std::array<double, 3>, 3> edges;
    std::copy(v.begin() + static_cast<std::ptrdiff_t>(at),
              v.begin() + static_cast<std::ptrdiff_t>(at + 3), origin.begin());
    for (int e = 0; e < 3; ++e)
    {
      std::copy(v.begin() + static_cast<std::ptrdiff_t>(at + 3 + 3 * e),
                v.begin() + static_cast<std::ptrdiff_t>(at + 6 + 3 * e), edges[e].begin());
    }
    return this->SetCell(origin, edges);
  }
  if (v.size() >= 12 && v[0] == 1.0 && (v.size() - 7) % 5 == 0)
  {
    std::array<double, 6> bounds;
    std::copy(v.begin() + 1, v.begin() + 7, bounds.begin());
    std::vector<BisectionNode> nodes((v.size() - 7) / 5);
    for (size_t i = 0; i < nodes.size(); ++i)
    {
      const double* f = &v[7 + 5 * i];
      if (!whole(f[0]) || !whole(f[2]) || !whole(f[3]) || !whole(f[4]))
      {
        return this->Invalid("a packed bisection is malformed");
      }
      nodes[i] = { static_cast<int>(f[0]), f[1], static_cast<int>(f[2]), static_cast<int>(f[3]),
                   static_cast<int>(f[4]) };
    }
    return this->SetBisection(bounds, nodes);
  }
  return this->Invalid("not a packed decomposition");
}

std::array<double, 6> Decomposition::GetBounds() const
{
  if (!this->IsGrid())
  {
    return this->TreeBounds;
  }
  std::array<double, 6> b{};
  for (int a = 0; a < 3; ++a)
  {
    b[2 * a] = this->Cuts[a].front();
    b[2 * a + 1] = this->Cuts[a].back();
  }
  return this->CellSet ? CellBounds(b, this->CellOrigin, this->CellEdges) : b;
}

std::array<double, 6> Decomposition::GetBoxBounds(int box) const
{
  if (!this->IsGrid())
  {
    std::array<double, 6> b = this->OwnedRegion(box);
    for (int a = 0; a < 6; ++a)
    {
      b[a] = std::isinf(b[a]) ? this->TreeBounds[a] : b[a];
    }
    return b;
  }
  const auto ijk = this->BoxCoords(box);
  std::array<double, 6> b{};
  for (int a = 0; a < 3; ++a)
  {
    b[2 * a] = this->Cuts[a][ijk[a]];
    b[2 * a + 1] = this->Cuts[a][ijk[a] + 1];
  }
  return this->CellSet ? CellBounds(b, this->CellOrigin, this->CellEdges) : b;
}

std::array<double, 6> Decomposition::GetReachBounds(int box, double reach) const
{
  if (!this->CellSet)
  {
    std::array<double, 6> b = this->GetBoxBounds(box);
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] -= reach;
      b[2 * a + 1] += reach;
    }
    return b;
  }
  const auto ijk = this->BoxCoords(box);
  std::array<double, 6> g{};
  for (int a = 0; a < 3; ++a)
  {
    g[2 * a] = this->Cuts[a][ijk[a]] - reach * this->GridReach(a);
    g[2 * a + 1] = this->Cuts[a][ijk[a] + 1] + reach * this->GridReach(a);
  }
  return CellBounds(g, this->CellOrigin, this->CellEdges);
}

int Decomposition::SlabOf(int axis, double x) const
{
  const auto& c = this->Cuts[axis];
  // Number of cuts <= x, minus one: -1 below c[0], Dims at or above c.back(). Pure comparisons,
  // so a coordinate exactly on a cut is never misplaced by rounding.
  const auto it = std::upper_bound(c.begin(), c.end(), x);
  return static_cast<int>(it - c.begin()) - 1;
}

int Decomposition::OwnerOf(const double p[3], double reach, bool& alone) const
{
  alone = false;
  if (!this->Valid || !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
  {
    return -1;
  }
  bool near = false;
  if (!this->IsGrid())
  {
    // BoxesWithinReach takes the other side of a node when p lies within reach of its split.
    int at = 0;
    while (this->Nodes[at].Axis >= 0)
    {
      const BisectionNode& node = this->Nodes[at];
      const double x = p[node.Axis];
      const bool low = x < node.Split;
      near = near || (low ? x >= node.Split - reach : x <= node.Split + reach);
      at = low ? node.Low : node.High;
    }
    alone = !near;
    return this->Nodes[at].Box;
  }
  const std::array<double, 3> g = this->ToGrid(p);
  std::array<int, 3> ijk{};
  for (int a = 0; a < 3; ++a)
  {
    const std::vector<double>& c = this->Cuts[a];
    const int n = this->Dims[a];
    const int s = std::min(std::max(this->SlabOf(a, g[a]), 0), n - 1);
    ijk[a] = s;
    // BoxesWithinReach's test of the slabs beside the owner's (those further away pass it
    // only if these do).
    const double r = reach * this->GridReach(a);
    near = near || (s + 1 < n && g[a] >= c[s + 1] - r) || (s > 0 && g[a] <= c[s] + r);
  }
  alone = !near;
  return this->BoxIndex(ijk);
}

int Decomposition::OwnerOf(const double p[3]) const
{
  if (!this->IsGrid())
  {
    if (!this->Valid || !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return -1;
    }
    int at = 0;
    while (this->Nodes[at].Axis >= 0)
    {
      const BisectionNode& node = this->Nodes[at];
      at = p[node.Axis] < node.Split ? node.Low : node.High;
    }
    return this->Nodes[at].Box;
  }
  std::array<int, 3> ijk{};
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(p[a]))
    {
      return -1;
    }
  }
  const std::array<double, 3> g = this->ToGrid(p);
  for (int a = 0; a < 3; ++a)
  {
    ijk[a] = std::min(std::max(this->SlabOf(a, g[a]), 0), this->Dims[a] - 1);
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
  if (!this->IsGrid())
  {
    return this->Regions[box];
  }
  const auto ijk = this->BoxCoords(box);
  for (int a = 0; a < 3; ++a)
  {
    region[2 * a] = ijk[a] == 0 ? -inf : this->Cuts[a][ijk[a]];
    region[2 * a + 1] = ijk[a] == this->Dims[a] - 1 ? inf : this->Cuts[a][ijk[a] + 1];
  }
  return region;
}

namespace
{
/**
 * RecogniseBisection's search for one split: input the boxes `set` (indices into `boxes`, at least
 * two); output the axis, the plane and the members below it, the most even split over all axes
 * (ties: lower axis, then lower plane). False when no plane separates the set.
 */
bool BisectionSplitOf(const std::vector<std::array<double, 6>>& boxes, const std::vector<int>& set,
                      bool strict, int& axis, double& plane, std::vector<int>& below)
{
  const size_t n = set.size();
  size_t best = n; // |below - above| of the best split so far
  std::vector<int> sorted = set;
  for (int a = 0; a < 3; ++a)
  {
    std::sort(sorted.begin(), sorted.end(),
              [&](int x, int y) {
                return boxes[x][2 * a] < boxes[y][2 * a] ||
                  (boxes[x][2 * a] == boxes[y][2 * a] && x < y);
              });
    double reach = -std::numeric_limits<double>::infinity(); // max upper face of the prefix
    for (size_t k = 1; k < n; ++k)
    {
      reach = std::max(reach, boxes[sorted[k - 1]][2 * a + 1]);
      const double next = boxes[sorted[k]][2 * a];
      const bool separates = strict ? reach < next : reach <= next;
      const size_t uneven = k > n - k ? 2 * k - n : n - 2 * k;
      if (separates && uneven < best)
      {
        best = uneven;
        axis = a;
        plane = reach == next ? next : 0.5 * (reach + next);
        below.assign(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k));
      }
    }
  }
  return best < n;
}
} // namespace

bool RecogniseBisection(const std::vector<std::array<double, 6>>& boxes, bool strict,
                        std::vector<BisectionNode>& nodes, std::array<double, 6>& bounds,
                        std::string& why)
{
  nodes.clear();
  why.clear();
  if (boxes.empty())
  {
    why = "no boxes";
    return false;
  }
  const double inf = std::numeric_limits<double>::infinity();
  bounds = { { inf, -inf, inf, -inf, inf, -inf } };
  for (size_t i = 0; i < boxes.size(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double lo = boxes[i][2 * a], hi = boxes[i][2 * a + 1];
      if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
      {
        std::ostringstream s;
        s << "box " << i << " is empty or not finite along "
          << "xyz"[a];
        why = s.str();
        return false;
      }
      bounds[2 * a] = std::min(bounds[2 * a], lo);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], hi);
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    // A flat union (all points in one plane) still needs a domain with volume.
    if (!(bounds[2 * a + 1] > bounds[2 * a]))
    {
      const double pad = 0.5 * (1 + std::fabs(bounds[2 * a]));
      bounds[2 * a] -= pad;
      bounds[2 * a + 1] += pad;
    }
  }
  // Build top-down: node `at` splits `set`; its children are appended.
  std::vector<int> all(boxes.size());
  std::iota(all.begin(), all.end(), 0);
  std::function<bool(int, const std::vector<int>&)> build = [&](int at, const std::vector<int>& set)
  {
    if (set.size() == 1)
    {
      nodes[at].Box = set[0];
      return true;
    }
    int axis = -1;
    double plane = 0;
    std::vector<int> below;
    if (!BisectionSplitOf(boxes, set, strict, axis, plane, below))
    {
      std::ostringstream s;
      s << "no plane separates the " << set.size() << " boxes";
      for (size_t k = 0; k < set.size() && k < 8; ++k)
      {
        s << (k == 0 ? " " : ", ") << set[k];
      }
      s << (set.size() > 8 ? ", ..." : "")
        << " without crossing one (they overlap or interlock): not a recursive bisection";
      why = s.str();
      return false;
    }
    std::vector<char> isBelow(boxes.size(), 0);
    for (int b : below)
    {
      isBelow[b] = 1;
    }
    std::vector<int> above;
    for (int b : set)
    {
      if (!isBelow[b])
      {
        above.push_back(b);
      }
    }
    std::sort(below.begin(), below.end());
    const int low = static_cast<int>(nodes.size());
    nodes.resize(nodes.size() + 2);
    nodes[at].Axis = axis;
    nodes[at].Split = plane;
    nodes[at].Low = low;
    nodes[at].High = low + 1;
    return build(low, below) && build(low + 1, above);
  };
  nodes.resize(1);
  if (!build(0, all))
  {
    nodes.clear();
    return false;
  }
  return true;
}

} // namespace paraviz
