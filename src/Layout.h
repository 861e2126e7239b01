// ParaViz core: where the boxes come from. Given what each rank holds, decides the
// decomposition and the box every rank renders, either from ParaViz's decomposition metadata or,
// when that is absent, from the ranks' local point bounds. MPI only, no VTK: the VTK adapters
// describe their data as a LocalPiece (VTKModule/Rendering/vtkParaVizCoreAdapters.h) and call
// Resolve() when the data or its bounds change, not per frame.
#ifndef paraviz_Layout_h
#define paraviz_Layout_h

#include "Decomposition.h"
#include "VisibilityRank.h"

#include <mpi.h>

#include <array>
#include <string>
#include <vector>

namespace paraviz
{
namespace layout
{

/// What one rank holds.
struct LocalPiece
{
  bool HasData = false;                       ///< at least one point in the visible data
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 }; ///< union of the point bounds (valid if HasData)
  bool HasMetadata = false;      ///< every non-empty visible dataset carries the same metadata
  bool MetadataConflict = false; ///< datasets on this rank carry different metadata / mixed
  Decomposition Metadata;        ///< valid if HasMetadata
  int Box = -1;                  ///< this rank's box in Metadata
  double GhostWidth = 0.0;       ///< largest ghost width of the metadata
  /// Why the producer of the data could give no decomposition metadata (ParaViz's in situ
  /// adaptor: a tilted box, sub-domains that are no grid); the same on every rank. It leads
  /// the reason of a partition that is not valid.
  std::string NotPartitioned;
};

/// What Resolve() gathers about one rank: a LocalPiece with the metadata reduced to its Hash().
struct RankRow
{
  bool HasData = false;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  bool HasMetadata = false;
  int Box = -1;
  double GhostWidth = 0;
  double MetadataHash = 0;
  bool MetadataConflict = false;
};

/// Where the boxes come from.
enum class Source
{
  None,      ///< no valid decomposition
  Metadata,  ///< ParaViz decomposition metadata on the data
  Bounds,    ///< inferred from the ranks' local bounds
  Trivial,   ///< not spatially ordered (Z-buffer compositing only)
  Subdomains ///< the sub-domains a simulation gives its ranks (FromSubdomains)
};

/// "metadata", "bounds", "subdomains", "none" (Trivial) or "invalid" (None): the `partition`
/// statistic.
const char* SourceName(Source s);

/**
 * The decomposition and the box of every rank. Valid: BoxOfRank is a one-to-one map of the
 * ranks onto the Boxes (rank r renders box BoxOfRank[r]). Not valid: Reason says why.
 */
struct Partition
{
  bool Valid = false;
  Source From = Source::None;
  std::string Reason;
  Decomposition Boxes;
  std::vector<int> BoxOfRank;
};

/// The `layout` statistic (one word): "2x2x1" for a grid, "2x2x1-cell" for a parallelepiped
/// grid, "bisection" for a k-d tree, "none" for the trivial partition and one that is not valid.
std::string LayoutName(const Partition& p);

/// "metadata 2x2x1", "bounds 3x1x1", "subdomains bisection of 7" (source and
/// Decomposition::Describe) or "invalid: <reason>".
std::string Status(const Partition& p);

/**
 * Collective over comm (every rank calls it with its own piece): one MPI_Allgather of 13
 * doubles per rank, plus one MPI_Bcast of the cuts when some rank has metadata. Returns the same
 * partition on every rank: FromMetadata() when the metadata is usable, otherwise FromBounds()
 * (with both reasons when neither is valid).
 */
Partition Resolve(MPI_Comm comm, const LocalPiece& piece);

/**
 * Input: one row per rank and the decomposition the metadata ranks agree on. Output: that
 * decomposition with each rank with data on its own metadata box and the empty ranks on the
 * boxes left over (FillEmptyRanks). Not valid when a rank has a conflict, data without
 * metadata, a different decomposition, or points beyond its box grown by its ghost width.
 */
Partition FromMetadata(const std::vector<RankRow>& rows, const Decomposition& metadata);

/**
 * Input: one row per rank. Output: per axis the ranks' point intervals merged into slabs, cuts
 * half-way between slabs; valid when the slabs form a grid with one rank with data per box
 * (empty ranks take the boxes left over). Otherwise the ranks' bounds recognised as the leaves
 * of a bisection (RecogniseBisection, strict: separated by a gap, splits half-way), the ranks
 * without data on leaves of their own beyond the domain: what ParaView's RedistributeDataSet
 * (a k-d tree) leaves. No rank with data: the trivial grid, From Bounds.
 */
Partition FromBounds(const std::vector<RankRow>& rows);

/**
 * Input: subdomains[r] = {xlo, xhi, ylo, yhi, zlo, zhi}, the region a simulation gives rank r
 * (LAMMPS's sublo/subhi, one allgather). Output: the grid they form, its cuts (per axis the
 * distinct lower faces and the largest upper face) and the box of every rank. Faces are compared
 * exactly: a simulation computes a face shared by two ranks with the same expression on both.
 * Not valid, with a reason naming the first offending rank, when a region is empty or not
 * finite, when an upper face is not the next cut, or when two ranks share a box or a box has
 * no rank. Regions that are no grid but a recursive bisection (LAMMPS `comm_style tiled` with
 * `balance rcb`) give a bisection with the shared faces as its splits; overlapping or
 * interlocking regions are not valid, with both reasons.
 */
Partition FromSubdomains(const std::vector<std::array<double, 6>>& subdomains);

/**
 * A partition for Z-buffer compositing of data that is not spatially ordered: any valid grid
 * with one box per rank (FactorGrid over the unit cube), identity mapping (the depth test does
 * not depend on the order). Not valid for ranks < 1.
 */
Partition Trivial(int ranks);

/**
 * Input: boxOfRank[r] the box of rank r, or -1 for a rank without data. Output: the boxes no
 * rank holds, in increasing order, given to the ranks without data in increasing order. Returns
 * false with a reason when boxes differs from the number of ranks or two ranks hold one box.
 */
bool FillEmptyRanks(std::vector<int>& boxOfRank, int boxes, std::string& reason);

/// Hash of a decomposition (dims and cuts, FNV-1a folded to 32 bits): exact in a double.
double Hash(const Decomposition& d);

/// Ranks sorted front to back for the viewpoint (ties by rank id); the identity for a
/// partition that is not valid or Trivial. The `order` statistic.
std::vector<int> FrontToBack(const Partition& p, const Viewpoint& v);

/**
 * The compositing fallback, decided here only: the partition a compositor uses over `ranks`
 * ranks is `p` when it is valid for that many ranks, otherwise Trivial(ranks). Call it when the
 * partition or the rank count changes, not per frame.
 */
Partition ForCompositing(const Partition& p, int ranks);

/// Whether compositing by visibility rank with `p` (as ForCompositing returns it) gives a
/// correct image: a spatial partition, or a single rank.
bool OrdersByVisibility(const Partition& p);

} // namespace layout
} // namespace paraviz

#endif
