// ParaViz VTK adapters: where the boxes come from (see vtkParaVizLayout.h).
#include "vtkParaVizLayout.h"

#include "vtkParaVizMetadata.h"

#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataSet.h>
#include <vtkMPI.h>
#include <vtkMPICommunicator.h>
#include <vtkMPIController.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <sstream>

namespace paraviz
{
namespace layout
{
namespace
{
constexpr int RowDoubles = 13;

void AddBounds(LocalPiece& piece, const double b[6])
{
  if (!piece.HasData)
  {
    std::copy(b, b + 6, piece.Bounds);
    piece.HasData = true;
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    piece.Bounds[2 * a] = std::min(piece.Bounds[2 * a], b[2 * a]);
    piece.Bounds[2 * a + 1] = std::max(piece.Bounds[2 * a + 1], b[2 * a + 1]);
  }
}

// One leaf or plain dataset. `inherited` is metadata found on an enclosing composite dataset.
struct MetadataState
{
  bool Any = false;       // some non-empty dataset had metadata
  bool Missing = false;   // some non-empty dataset had none
  bool Conflict = false;  // two datasets disagree
  Decomposition D;
  int Box = -1;
  double Ghost = 0;
  double HashValue = 0;
};

void Note(MetadataState& st, bool has, const Decomposition& d, int box, double ghost)
{
  if (!has)
  {
    st.Missing = true;
    return;
  }
  const double h = Hash(d);
  if (!st.Any)
  {
    st.Any = true;
    st.D = d;
    st.Box = box;
    st.Ghost = ghost;
    st.HashValue = h;
    return;
  }
  if (h != st.HashValue || box != st.Box)
  {
    st.Conflict = true;
  }
  st.Ghost = std::max(st.Ghost, ghost);
}

void VisitDataSet(vtkDataSet* ds, LocalPiece& piece, MetadataState& st, bool inheritedHas,
  const Decomposition& inherited, int inheritedBox, double inheritedGhost)
{
  if (!ds || ds->GetNumberOfPoints() == 0)
  {
    return;
  }
  double b[6];
  ds->GetBounds(b);
  AddBounds(piece, b);
  Decomposition d;
  int box = -1;
  double ghost = 0;
  if (metadata::Read(ds, d, box, &ghost))
  {
    Note(st, true, d, box, ghost);
  }
  else
  {
    Note(st, inheritedHas, inherited, inheritedBox, inheritedGhost);
  }
}
} // namespace

const char* SourceName(Source s)
{
  switch (s)
  {
    case Source::Metadata:
      return "metadata";
    case Source::Bounds:
      return "bounds";
    case Source::Trivial:
      return "none";
    default:
      return "invalid";
  }
}

double Hash(const Decomposition& d)
{
  // FNV-1a over dims and cut values, folded to 32 bits (exact in a double).
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](const void* p, size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i)
    {
      h ^= c[i];
      h *= 1099511628211ULL;
    }
  };
  for (int a = 0; a < 3; ++a)
  {
    const int n = d.GetDims()[a];
    mix(&n, sizeof(n));
    for (double v : d.GetCuts(a))
    {
      mix(&v, sizeof(v));
    }
  }
  return static_cast<double>(static_cast<std::uint32_t>(h ^ (h >> 32)));
}

LocalPiece Describe(const std::vector<vtkDataObject*>& data)
{
  LocalPiece piece;
  MetadataState st;
  for (vtkDataObject* obj : data)
  {
    if (!obj)
    {
      continue;
    }
    Decomposition outer;
    int outerBox = -1;
    double outerGhost = 0;
    const bool outerHas = metadata::Read(obj, outer, outerBox, &outerGhost);
    if (auto* ds = vtkDataSet::SafeDownCast(obj))
    {
      VisitDataSet(ds, piece, st, false, outer, outerBox, outerGhost);
    }
    else if (auto* cds = vtkCompositeDataSet::SafeDownCast(obj))
    {
      vtkSmartPointer<vtkCompositeDataIterator> it;
      it.TakeReference(cds->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      {
        VisitDataSet(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()), piece, st, outerHas,
          outer, outerBox, outerGhost);
      }
    }
  }
  piece.HasMetadata = st.Any && !st.Missing && !st.Conflict;
  piece.MetadataConflict = st.Conflict || (st.Any && st.Missing);
  if (st.Any)
  {
    piece.Metadata = st.D;
    piece.Box = st.Box;
    piece.GhostWidth = st.Ghost;
  }
  return piece;
}

Result Trivial(int ranks)
{
  Result r;
  if (ranks < 1)
  {
    r.Reason = "no ranks";
    return r;
  }
  r.Boxes.SetUniform(FactorGrid(ranks), { { 0, 1, 0, 1, 0, 1 } });
  r.Layout.BoxOfRank.resize(ranks);
  std::iota(r.Layout.BoxOfRank.begin(), r.Layout.BoxOfRank.end(), 0);
  r.Valid = r.Boxes.IsValid();
  r.From = Source::Trivial;
  return r;
}

// Assigns the boxes not taken by ranks with data to the empty ranks, in order.
static bool FillEmptyRanks(std::vector<int>& boxOfRank, int boxes, std::string& reason)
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
    if (boxOfRank[r] >= 0)
    {
      if (used[boxOfRank[r]])
      {
        std::ostringstream s;
        s << "two ranks hold data of box " << boxOfRank[r];
        reason = s.str();
        return false;
      }
      used[boxOfRank[r]] = 1;
    }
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

Result FromMetadata(const std::vector<RankRow>& rows, const Decomposition& metadata)
{
  Result r;
  const int n = static_cast<int>(rows.size());
  double hash = 0;
  bool haveHash = false;
  std::vector<int> boxOfRank(n, -1);
  for (int i = 0; i < n; ++i)
  {
    const RankRow& row = rows[i];
    if (row.MetadataConflict)
    {
      std::ostringstream s;
      s << "rank " << i << " holds datasets with different or missing decomposition metadata";
      r.Reason = s.str();
      return r;
    }
    if (!row.HasData)
    {
      continue;
    }
    if (!row.HasMetadata)
    {
      std::ostringstream s;
      s << "rank " << i << " has data without decomposition metadata";
      r.Reason = s.str();
      return r;
    }
    if (haveHash && row.MetadataHash != hash)
    {
      r.Reason = "ranks carry different decompositions";
      return r;
    }
    hash = row.MetadataHash;
    haveHash = true;
    boxOfRank[i] = row.Box;
  }
  if (!haveHash || !metadata.IsValid())
  {
    r.Reason = "no decomposition metadata";
    return r;
  }
  // Every rank's points must lie in its box (grown by the ghost width and a rounding margin).
  const auto all = metadata.GetBounds();
  double diag = 0;
  for (int a = 0; a < 3; ++a)
  {
    diag += (all[2 * a + 1] - all[2 * a]) * (all[2 * a + 1] - all[2 * a]);
  }
  const double eps = 1e-6 * std::sqrt(diag);
  for (int i = 0; i < n; ++i)
  {
    if (!rows[i].HasData)
    {
      continue;
    }
    const auto box = metadata.GetBoxBounds(rows[i].Box);
    const double tol = rows[i].GhostWidth + eps;
    for (int a = 0; a < 3; ++a)
    {
      if (rows[i].Bounds[2 * a] < box[2 * a] - tol ||
        rows[i].Bounds[2 * a + 1] > box[2 * a + 1] + tol)
      {
        std::ostringstream s;
        s << "rank " << i << "'s data reaches beyond its box " << rows[i].Box
          << " by more than the ghost width " << rows[i].GhostWidth << " along axis " << "xyz"[a];
        r.Reason = s.str();
        return r;
      }
    }
  }
  if (!FillEmptyRanks(boxOfRank, metadata.GetNumberOfBoxes(), r.Reason))
  {
    return r;
  }
  r.Boxes = metadata;
  r.Layout.BoxOfRank = boxOfRank;
  r.From = Source::Metadata;
  r.Valid = true;
  return r;
}

Result FromBounds(const std::vector<RankRow>& rows)
{
  Result r;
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
    // Merge overlapping [lo, hi] intervals of the ranks' point bounds into slabs.
    std::vector<int> order = withData;
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return rows[x].Bounds[2 * a] < rows[y].Bounds[2 * a];
    });
    double hi = rows[order[0]].Bounds[2 * a + 1];
    const double domainLo = rows[order[0]].Bounds[2 * a];
    double domainHi = hi;
    for (int i : order)
    {
      domainHi = std::max(domainHi, rows[i].Bounds[2 * a + 1]);
    }
    const double pad = std::max(1e-9 * (domainHi - domainLo), 1e-12 * (1 + std::fabs(domainHi)));
    std::vector<double> c{ domainLo - pad };
    int s = 0;
    for (int i : order)
    {
      const double ilo = rows[i].Bounds[2 * a];
      const double ihi = rows[i].Bounds[2 * a + 1];
      if (ilo > hi)
      {
        c.push_back(0.5 * (hi + ilo)); // a gap: a cut between the two slabs
        ++s;
        hi = ihi;
      }
      else
      {
        hi = std::max(hi, ihi);
      }
      slab[i][a] = s;
    }
    c.push_back(domainHi + pad);
    cuts[a] = c;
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
    std::ostringstream s;
    s << "the ranks' local bounds do not form a grid of disjoint boxes, one per rank ("
      << d.GetDims()[0] << "x" << d.GetDims()[1] << "x" << d.GetDims()[2]
      << " slabs found: " << r.Reason << ")";
    r.Reason = s.str();
    return r;
  }
  r.Boxes = d;
  r.Layout.BoxOfRank = boxOfRank;
  r.From = Source::Bounds;
  r.Valid = true;
  return r;
}

Result Resolve(MPI_Comm comm, const LocalPiece& piece)
{
  int size = 1, rank = 0;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  double mine[RowDoubles] = { piece.HasData ? 1.0 : 0.0, piece.Bounds[0], piece.Bounds[1],
    piece.Bounds[2], piece.Bounds[3], piece.Bounds[4], piece.Bounds[5],
    piece.HasMetadata ? 1.0 : 0.0, static_cast<double>(piece.Box), piece.GhostWidth,
    piece.HasMetadata ? Hash(piece.Metadata) : 0.0, piece.MetadataConflict ? 1.0 : 0.0, 0.0 };
  std::vector<double> all(static_cast<size_t>(RowDoubles) * size);
  MPI_Allgather(mine, RowDoubles, MPI_DOUBLE, all.data(), RowDoubles, MPI_DOUBLE, comm);
  std::vector<RankRow> rows(size);
  int metadataRoot = -1;
  bool anyMetadata = false;
  for (int i = 0; i < size; ++i)
  {
    const double* v = &all[static_cast<size_t>(RowDoubles) * i];
    RankRow& row = rows[i];
    row.HasData = v[0] != 0;
    std::copy(v + 1, v + 7, row.Bounds);
    row.HasMetadata = v[7] != 0;
    row.Box = static_cast<int>(v[8]);
    row.GhostWidth = v[9];
    row.MetadataHash = v[10];
    row.MetadataConflict = v[11] != 0;
    if (row.HasMetadata && metadataRoot < 0)
    {
      metadataRoot = i;
    }
    anyMetadata = anyMetadata || row.HasMetadata || row.MetadataConflict;
  }
  std::string metadataReason;
  if (metadataRoot >= 0)
  {
    // Every rank needs the cuts: broadcast them from the first rank that has metadata.
    std::vector<double> packed;
    if (rank == metadataRoot)
    {
      for (int a = 0; a < 3; ++a)
      {
        packed.push_back(piece.Metadata.GetDims()[a]);
      }
      for (int a = 0; a < 3; ++a)
      {
        const auto& c = piece.Metadata.GetCuts(a);
        packed.insert(packed.end(), c.begin(), c.end());
      }
    }
    int count = static_cast<int>(packed.size());
    MPI_Bcast(&count, 1, MPI_INT, metadataRoot, comm);
    packed.resize(count);
    MPI_Bcast(packed.data(), count, MPI_DOUBLE, metadataRoot, comm);
    std::array<std::vector<double>, 3> cuts;
    size_t at = 3;
    bool ok = count >= 3;
    for (int a = 0; a < 3 && ok; ++a)
    {
      const size_t m = static_cast<size_t>(packed[a]) + 1;
      ok = at + m <= packed.size();
      if (ok)
      {
        cuts[a].assign(packed.begin() + at, packed.begin() + at + m);
        at += m;
      }
    }
    Decomposition d;
    if (ok && d.SetCuts(cuts))
    {
      Result fromMeta = FromMetadata(rows, d);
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
  Result fromBounds = FromBounds(rows);
  if (!fromBounds.Valid && !metadataReason.empty())
  {
    fromBounds.Reason = "decomposition metadata unusable (" + metadataReason +
      "); local bounds unusable (" + fromBounds.Reason + ")";
  }
  return fromBounds;
}

std::vector<int> FrontToBack(const Result& r, const Viewpoint& v)
{
  const int n = static_cast<int>(r.Layout.BoxOfRank.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (!r.Valid || r.From == Source::Trivial)
  {
    return order;
  }
  std::vector<int> vr(n);
  for (int i = 0; i < n; ++i)
  {
    vr[i] = VisibilityRank(r.Boxes, r.Layout.BoxOfRank[i], v);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return vr[a] < vr[b]; });
  return order;
}

} // namespace layout
} // namespace paraviz
