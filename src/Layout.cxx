// ParaViz core: where the boxes come from (see Layout.h).
#include "Layout.h"

#include "EnumNames.h"
#include "GhostRule.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>

namespace paraviz
{
namespace layout
{
namespace
{
/// Doubles per rank in Resolve()'s MPI_Allgather (RankRow, padded).
constexpr int RowDoubles = 13;

void PackRow(const LocalPiece& piece, double row[RowDoubles])
{
  row[0] = piece.HasData ? 1.0 : 0.0;
  std::copy(piece.Bounds, piece.Bounds + 6, row + 1);
  row[7] = piece.HasMetadata ? 1.0 : 0.0;
  row[8] = static_cast<double>(piece.Box);
  row[9] = piece.GhostWidth;
  row[10] = piece.HasMetadata ? Hash(piece.Metadata) : 0.0;
  row[11] = piece.MetadataConflict ? 1.0 : 0.0;
  row[12] = 0.0;
}

RankRow UnpackRow(const double* v)
{
  RankRow row;
  row.HasData = v[0] != 0;
  std::copy(v + 1, v + 7, row.Bounds);
  row.HasMetadata = v[7] != 0;
  row.Box = static_cast<int>(v[8]);
  row.GhostWidth = v[9];
  row.MetadataHash = v[10];
  row.MetadataConflict = v[11] != 0;
  return row;
}

/**
 * Collective: every rank gets the decomposition of rank `root` (Decomposition::Pack, one
 * MPI_Bcast of the count and one of the values). Returns false when what arrives is not a valid
 * decomposition.
 */
bool BroadcastDecomposition(MPI_Comm comm, int root, const Decomposition& mine, Decomposition& d)
{
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::vector<double> packed;
  if (rank == root)
  {
    packed = mine.Pack();
  }
  int count = static_cast<int>(packed.size());
  MPI_Bcast(&count, 1, MPI_INT, root, comm);
  packed.resize(count);
  MPI_Bcast(packed.data(), count, MPI_DOUBLE, root, comm);
  return d.Unpack(packed);
}

/// Why a rank with data cannot use the metadata (empty when it can).
std::string MetadataProblem(const RankRow& row, int rank, bool haveHash, double hash)
{
  std::ostringstream s;
  if (row.MetadataConflict)
  {
    s << "rank " << rank << " holds datasets with different or missing decomposition metadata";
  }
  else if (row.HasData && !row.HasMetadata)
  {
    s << "rank " << rank << " has data without decomposition metadata";
  }
  else if (row.HasData && haveHash && row.MetadataHash != hash)
  {
    s << "ranks carry different decompositions";
  }
  return s.str();
}

/// Why some rank's points reach beyond its box grown by its ghost width (empty when none do).
std::string PointsOutsideBoxes(const std::vector<RankRow>& rows, const Decomposition& metadata)
{
  const auto all = metadata.GetBounds();
  double diag = 0;
  for (int a = 0; a < 3; ++a)
  {
    diag += (all[2 * a + 1] - all[2 * a]) * (all[2 * a + 1] - all[2 * a]);
  }
  const double eps = 1e-6 * std::sqrt(diag); // a rounding margin
  for (size_t i = 0; i < rows.size(); ++i)
  {
    if (!rows[i].HasData)
    {
      continue;
    }
    // Where its ghosts may lie: within the ghost rule's reach of each face (of a parallelepiped
    // too).
    const auto box = metadata.GetReachBounds(rows[i].Box, GhostReach(rows[i].GhostWidth) + eps);
    for (int a = 0; a < 3; ++a)
    {
      if (rows[i].Bounds[2 * a] < box[2 * a] || rows[i].Bounds[2 * a + 1] > box[2 * a + 1])
      {
        std::ostringstream s;
        s << "rank " << i << "'s data reaches beyond its box " << rows[i].Box
          << " by more than the ghost width " << rows[i].GhostWidth << " along axis "
          << "xyz"[a];
        return s.str();
      }
    }
  }
  return std::string();
}

/**
 * One axis of FromBounds: the intervals [lo, hi] of the ranks `withData` merged into slabs.
 * Output: the cuts (domain padded at both ends, half-way between slabs) and slab[i][axis] for
 * every rank i with data.
 */
std::vector<double> SlabsAlong(int axis, const std::vector<RankRow>& rows,
                               const std::vector<int>& withData,
                               std::vector<std::array<int, 3>>& slab)
{
  std::vector<int> order = withData;
  std::sort(order.begin(), order.end(),
            [&](int x, int y) { return rows[x].Bounds[2 * axis] < rows[y].Bounds[2 * axis]; });
  double hi = rows[order[0]].Bounds[2 * axis + 1];
  const double domainLo = rows[order[0]].Bounds[2 * axis];
  double domainHi = hi;
  for (int i : order)
  {
    domainHi = std::max(domainHi, rows[i].Bounds[2 * axis + 1]);
  }
  const double pad = std::max(1e-9 * (domainHi - domainLo), 1e-12 * (1 + std::fabs(domainHi)));
  std::vector<double> cuts{ domainLo - pad };
  int s = 0;
  for (int i : order)
  {
    const double ilo = rows[i].Bounds[2 * axis];
    const double ihi = rows[i].Bounds[2 * axis + 1];
    if (ilo > hi)
    {
      cuts.push_back(0.5 * (hi + ilo)); // a gap: a cut between the two slabs
      ++s;
      hi = ihi;
    }
    else
    {
      hi = std::max(hi, ihi);
    }
    slab[i][axis] = s;
  }
  cuts.push_back(domainHi + pad);
  return cuts;
}

/// A valid partition: `boxes`, rank r on box boxOfRank[r], from `from`.
Partition Accepted(Source from, const Decomposition& boxes, std::vector<int> boxOfRank)
{
  Partition p;
  p.Valid = true;
  p.From = from;
  p.Boxes = boxes;
  p.BoxOfRank = std::move(boxOfRank);
  return p;
}
/**
 * A bisection partition (RecogniseBisection) of the boxes boxes[k] held by the ranks members[k];
 * the other ranks of the n (without data) get leaves of their own beyond the domain's upper x
 * face, split off one after the other, where no point lies. Not valid with the recogniser's
 * reason when the boxes are no bisection.
 */
Partition BisectionOf(const std::vector<std::array<double, 6>>& boxes,
                      const std::vector<int>& members, int n, bool strict, Source from)
{
  Partition r;
  std::vector<BisectionNode> tree;
  std::array<double, 6> bounds{};
  if (!RecogniseBisection(boxes, strict, tree, bounds, r.Reason))
  {
    return r;
  }
  const int M = static_cast<int>(members.size());
  const int E = n - M;
  std::vector<int> boxOfRank(n, -1);
  for (int k = 0; k < M; ++k)
  {
    boxOfRank[members[k]] = k;
  }
  std::vector<BisectionNode> nodes(static_cast<size_t>(2 * E));
  const double hi = bounds[1];
  const double pad = std::max(1e-6 * (bounds[1] - bounds[0]), 1e-9 * (1 + std::fabs(hi)));
  for (int j = 0; j < E; ++j)
  {
    // Chain node j splits off empty leaf E-1-j at hi + (E-j) pads, above everything before it.
    nodes[j].Axis = 0;
    nodes[j].Split = hi + (E - j) * pad;
    nodes[j].Low = j + 1 < E ? j + 1 : 2 * E;
    nodes[j].High = E + (E - 1 - j);
    nodes[E + j].Box = M + j;
  }
  for (BisectionNode node : tree)
  {
    node.Low += node.Axis >= 0 ? 2 * E : 0;
    node.High += node.Axis >= 0 ? 2 * E : 0;
    nodes.push_back(node);
  }
  bounds[1] = E > 0 ? hi + (E + 1) * pad : hi;
  int next = M;
  for (int i = 0; i < n; ++i)
  {
    boxOfRank[i] = boxOfRank[i] < 0 ? next++ : boxOfRank[i];
  }
  Decomposition d;
  if (!d.SetBisection(bounds, nodes))
  {
    r.Reason = "the recognised bisection is invalid: " + d.GetError();
    return r;
  }
  return Accepted(from, d, std::move(boxOfRank));
}
} // namespace

const char* SourceName(Source s)
{
  static const EnumName<Source> names[] = { { Source::Metadata, "metadata" },
                                            { Source::Bounds, "bounds" },
                                            { Source::Trivial, "none" },
                                            { Source::Subdomains, "subdomains" } };
  return NameIn(names, s, "invalid");
}

std::string LayoutName(const Partition& p)
{
  if (!p.Valid || p.From == Source::Trivial)
  {
    return "none";
  }
  if (!p.Boxes.IsGrid())
  {
    return "bisection";
  }
  // Describe()'s "2x2x1" or "2x2x1 cell", as one word.
  std::string name = p.Boxes.Describe();
  std::replace(name.begin(), name.end(), ' ', '-');
  return name;
}

std::string Status(const Partition& p)
{
  if (!p.Valid)
  {
    return "invalid: " + p.Reason;
  }
  return std::string(SourceName(p.From)) + " " + p.Boxes.Describe();
}

double Hash(const Decomposition& d)
{
  // FNV-1a over the packed decomposition, folded to 32 bits (exact in a double).
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](const void* p, size_t n)
  {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i)
    {
      h ^= c[i];
      h *= 1099511628211ULL;
    }
  };
  for (double v : d.Pack())
  {
    mix(&v, sizeof(v));
  }
  return static_cast<double>(static_cast<std::uint32_t>(h ^ (h >> 32)));
}

namespace
{
/// FromSubdomains for a grid only (not valid: the reason).
Partition GridFromSubdomains(const std::vector<std::array<double, 6>>& subdomains)
{
  Partition r;
  const int n = static_cast<int>(subdomains.size());
  std::ostringstream why;
  for (int i = 0; i < n; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double lo = subdomains[i][2 * a], hi = subdomains[i][2 * a + 1];
      if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
      {
        why << "rank " << i << "'s sub-domain is empty or not finite along "
            << "xyz"[a];
        r.Reason = why.str();
        return r;
      }
    }
  }
  if (n == 0)
  {
    r.Reason = "no ranks";
    return r;
  }
  // Per axis: the distinct lower faces, then the largest upper face, as the cuts.
  std::array<std::vector<double>, 3> cuts;
  std::vector<std::array<int, 3>> slab(n);
  for (int a = 0; a < 3; ++a)
  {
    double top = -std::numeric_limits<double>::infinity();
    for (const auto& s : subdomains)
    {
      cuts[a].push_back(s[2 * a]);
      top = std::max(top, s[2 * a + 1]);
    }
    std::sort(cuts[a].begin(), cuts[a].end());
    cuts[a].erase(std::unique(cuts[a].begin(), cuts[a].end()), cuts[a].end());
    cuts[a].push_back(top);
    for (int i = 0; i < n; ++i)
    {
      const auto it = std::lower_bound(cuts[a].begin(), cuts[a].end(), subdomains[i][2 * a]);
      const int k = static_cast<int>(it - cuts[a].begin());
      slab[i][a] = k;
      if (cuts[a][k + 1] != subdomains[i][2 * a + 1])
      {
        why << "rank " << i << "'s sub-domain ends at " << subdomains[i][2 * a + 1] << " along "
            << "xyz"[a] << ", not at the next cut " << cuts[a][k + 1]
            << ": the sub-domains are not a grid (a recursive bisection such as LAMMPS "
               "comm_style tiled, or overlapping regions)";
        r.Reason = why.str();
        return r;
      }
    }
  }
  Decomposition d;
  if (!d.SetCuts(cuts))
  {
    r.Reason = "the sub-domains' cuts are invalid: " + d.GetError();
    return r;
  }
  std::vector<int> boxOfRank(n);
  for (int i = 0; i < n; ++i)
  {
    boxOfRank[i] = d.BoxIndex(slab[i]);
  }
  // Every rank holds a box: FillEmptyRanks only checks that the map is one-to-one and onto.
  std::string reason;
  if (!FillEmptyRanks(boxOfRank, d.GetNumberOfBoxes(), reason))
  {
    why << "the ranks do not each hold one box of the " << d.GetDims()[0] << "x" << d.GetDims()[1]
        << "x" << d.GetDims()[2]
        << " grid the sub-domains span (they share boxes or leave some out: " << reason
        << "): they are not a grid (a recursive bisection such as LAMMPS comm_style tiled?)";
    r.Reason = why.str();
    return r;
  }
  return Accepted(Source::Subdomains, d, std::move(boxOfRank));
}
} // namespace

Partition FromSubdomains(const std::vector<std::array<double, 6>>& subdomains)
{
  Partition grid = GridFromSubdomains(subdomains);
  if (grid.Valid || subdomains.empty() ||
      grid.Reason.find("empty or not finite") != std::string::npos)
  {
    return grid;
  }
  // Not a grid: a recursive bisection (LAMMPS comm_style tiled) still orders by visibility.
  std::vector<int> members(subdomains.size());
  std::iota(members.begin(), members.end(), 0);
  const int n = static_cast<int>(subdomains.size());
  Partition tree = BisectionOf(subdomains, members, n, false, Source::Subdomains);
  if (!tree.Valid)
  {
    tree.Reason = "the sub-domains are neither a grid (" + grid.Reason +
      ") nor a recursive bisection (" + tree.Reason + ")";
  }
  return tree;
}

Partition Trivial(int ranks)
{
  Partition r;
  if (ranks < 1)
  {
    r.Reason = "no ranks";
    return r;
  }
  r.Boxes.SetUniform(FactorGrid(ranks), { { 0, 1, 0, 1, 0, 1 } });
  r.BoxOfRank.resize(ranks);
  std::iota(r.BoxOfRank.begin(), r.BoxOfRank.end(), 0);
  r.Valid = r.Boxes.IsValid();
  r.From = Source::Trivial;
  return r;
}

bool FillEmptyRanks(std::vector<int>& boxOfRank, int boxes, std::string& reason)
{
  const int n = static_cast<int>(boxOfRank.size());
  if (boxes != n)
  {
    std::ostringstream s;
    s << "the decomposition has " << boxes << " boxes for " << n << " ranks";
    reason = s.str();
    return false;
  }
  std::vector<char> used(boxes, 0);
  for (int r = 0; r < n; ++r)
  {
    if (boxOfRank[r] < 0)
    {
      continue;
    }
    if (boxOfRank[r] >= boxes || used[boxOfRank[r]])
    {
      std::ostringstream s;
      s << (boxOfRank[r] >= boxes ? "a rank holds data of box " : "two ranks hold data of box ")
        << boxOfRank[r];
      reason = s.str();
      return false;
    }
    used[boxOfRank[r]] = 1;
  }
  int next = 0;
  for (int r = 0; r < n; ++r)
  {
    if (boxOfRank[r] < 0)
    {
      while (used[next])
      {
        ++next;
      }
      boxOfRank[r] = next;
      used[next] = 1;
    }
  }
  return true;
}

Partition FromMetadata(const std::vector<RankRow>& rows, const Decomposition& metadata)
{
  Partition r;
  const int n = static_cast<int>(rows.size());
  double hash = 0;
  bool haveHash = false;
  std::vector<int> boxOfRank(n, -1);
  for (int i = 0; i < n; ++i)
  {
    r.Reason = MetadataProblem(rows[i], i, haveHash, hash);
    if (!r.Reason.empty())
    {
      return r;
    }
    if (rows[i].HasData)
    {
      hash = rows[i].MetadataHash;
      haveHash = true;
      boxOfRank[i] = rows[i].Box;
    }
  }
  if (!haveHash || !metadata.IsValid())
  {
    r.Reason = "no decomposition metadata";
    return r;
  }
  r.Reason = PointsOutsideBoxes(rows, metadata);
  if (!r.Reason.empty() || !FillEmptyRanks(boxOfRank, metadata.GetNumberOfBoxes(), r.Reason))
  {
    return r;
  }
  return Accepted(Source::Metadata, metadata, std::move(boxOfRank));
}

Partition FromBounds(const std::vector<RankRow>& rows)
{
  Partition r;
  const int n = static_cast<int>(rows.size());
  std::vector<int> withData;
  for (int i = 0; i < n; ++i)
  {
    if (rows[i].HasData)
    {
      withData.push_back(i);
    }
  }
  if (withData.empty())
  {
    r = Trivial(n);
    r.From = Source::Bounds;
    return r;
  }
  std::array<std::vector<double>, 3> cuts;
  std::vector<std::array<int, 3>> slab(n, { { -1, -1, -1 } });
  for (int a = 0; a < 3; ++a)
  {
    cuts[a] = SlabsAlong(a, rows, withData, slab);
  }
  Decomposition d;
  if (!d.SetCuts(cuts))
  {
    r.Reason = "the inferred cuts are invalid: " + d.GetError();
    return r;
  }
  std::vector<int> boxOfRank(n, -1);
  for (int i : withData)
  {
    boxOfRank[i] = d.BoxIndex(slab[i]);
  }
  if (!FillEmptyRanks(boxOfRank, d.GetNumberOfBoxes(), r.Reason))
  {
    // Not a grid: the boxes may still be the leaves of a bisection (a k-d tree, RCB).
    std::vector<std::array<double, 6>> boxes;
    for (int i : withData)
    {
      boxes.push_back({ { rows[i].Bounds[0], rows[i].Bounds[1], rows[i].Bounds[2],
                          rows[i].Bounds[3], rows[i].Bounds[4], rows[i].Bounds[5] } });
    }
    Partition tree = BisectionOf(boxes, withData, n, true, Source::Bounds);
    if (tree.Valid)
    {
      return tree;
    }
    std::ostringstream s;
    s << "the ranks' local bounds form neither a grid of disjoint boxes, one per rank ("
      << d.GetDims()[0] << "x" << d.GetDims()[1] << "x" << d.GetDims()[2]
      << " slabs found: " << r.Reason << "), nor a recursive bisection (" << tree.Reason << ")";
    r.Reason = s.str();
    return r;
  }
  return Accepted(Source::Bounds, d, std::move(boxOfRank));
}

Partition Resolve(MPI_Comm comm, const LocalPiece& piece)
{
  int size = 1;
  MPI_Comm_size(comm, &size);
  double mine[RowDoubles];
  PackRow(piece, mine);
  std::vector<double> all(static_cast<size_t>(RowDoubles) * size);
  MPI_Allgather(mine, RowDoubles, MPI_DOUBLE, all.data(), RowDoubles, MPI_DOUBLE, comm);
  std::vector<RankRow> rows(size);
  int metadataRoot = -1;
  bool anyMetadata = false;
  for (int i = 0; i < size; ++i)
  {
    rows[i] = UnpackRow(&all[static_cast<size_t>(RowDoubles) * i]);
    if (rows[i].HasMetadata && metadataRoot < 0)
    {
      metadataRoot = i;
    }
    anyMetadata = anyMetadata || rows[i].HasMetadata || rows[i].MetadataConflict;
  }
  std::string metadataReason;
  if (metadataRoot >= 0)
  {
    // Every rank needs the cuts: broadcast them from the first rank that has metadata.
    Decomposition d;
    if (BroadcastDecomposition(comm, metadataRoot, piece.Metadata, d))
    {
      Partition fromMeta = FromMetadata(rows, d);
      if (fromMeta.Valid)
      {
        return fromMeta;
      }
      metadataReason = fromMeta.Reason;
    }
    else
    {
      metadataReason = "the decomposition metadata is malformed";
    }
  }
  else if (anyMetadata)
  {
    metadataReason = "datasets on some rank carry different or partial decomposition metadata";
  }
  Partition fromBounds = FromBounds(rows);
  if (!fromBounds.Valid && !metadataReason.empty())
  {
    fromBounds.Reason = "decomposition metadata unusable (" + metadataReason +
      "); local bounds unusable (" + fromBounds.Reason + ")";
  }
  if (!fromBounds.Valid && !piece.NotPartitioned.empty())
  {
    // The producer's own reason (the same on every rank) comes first: it knows why.
    fromBounds.Reason = piece.NotPartitioned + "; " + fromBounds.Reason;
  }
  return fromBounds;
}

std::vector<int> FrontToBack(const Partition& p, const Viewpoint& v)
{
  const int n = static_cast<int>(p.BoxOfRank.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (!p.Valid || p.From == Source::Trivial)
  {
    return order;
  }
  // Position of every box in the one visibility order; ranks sorted by it (ties by rank id).
  const std::vector<int> boxes = FrontToBackBoxes(p.Boxes, v);
  std::vector<int> key(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i)
  {
    key[boxes[i]] = p.Boxes.IsGrid() ? VisibilityRank(p.Boxes, boxes[i], v) : static_cast<int>(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return key[p.BoxOfRank[a]] < key[p.BoxOfRank[b]]; });
  return order;
}

Partition ForCompositing(const Partition& p, int ranks)
{
  if (p.Valid && static_cast<int>(p.BoxOfRank.size()) == ranks)
  {
    return p;
  }
  // No partition known (e.g. the owner never set one): Z-buffer compositing needs none.
  return Trivial(ranks);
}

bool OrdersByVisibility(const Partition& p)
{
  return p.Valid && (p.From != Source::Trivial || p.BoxOfRank.size() <= 1);
}

} // namespace layout
} // namespace paraviz
