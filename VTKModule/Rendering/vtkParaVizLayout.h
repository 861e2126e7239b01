// ParaViz VTK adapters: where the boxes come from.
//
// Internal helper (not a VTK class, not wrapped). Given what each rank holds, decides the
// decomposition and the box of every rank for the compositor, either from ParaViz's decomposition
// metadata (vtkParaVizMetadata.h) or, when that is absent, from the ranks' local bounds. One small
// MPI_Allgather (plus one MPI_Bcast of the cuts in the metadata case) per call: call it when the
// data or its bounds change, not per frame.
#ifndef vtkParaVizLayout_h
#define vtkParaVizLayout_h

#include "Compositor.h"
#include "Decomposition.h"
#include "VisibilityRank.h"

#include <mpi.h>

#include <string>
#include <vector>

class vtkDataObject;
class vtkMultiProcessController;

namespace paraviz
{
namespace layout
{

/// What one rank holds.
struct LocalPiece
{
  bool HasData = false;          ///< at least one point in the visible data
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 }; ///< union of the point bounds (valid if HasData)
  bool HasMetadata = false;      ///< every non-empty visible dataset carries the same metadata
  bool MetadataConflict = false; ///< datasets on this rank carry different metadata / mixed
  Decomposition Metadata;        ///< valid if HasMetadata
  int Box = -1;                  ///< this rank's box in Metadata
  double GhostWidth = 0.0;       ///< largest ghost width of the metadata
};

/// Where the boxes come from, as decided by Resolve().
enum class Source
{
  None,     ///< no valid decomposition
  Metadata, ///< ParaViz decomposition metadata on the data
  Bounds,   ///< inferred from the ranks' local bounds
  Trivial   ///< not spatially ordered (Z-buffer compositing only)
};

const char* SourceName(Source s);

struct Result
{
  bool Valid = false;
  Source From = Source::None;
  std::string Reason; ///< why there is no valid decomposition (empty when Valid)
  Decomposition Boxes;
  CompositeLayout Layout;
};

/// Describes the local visible data: union of point bounds, metadata consistency.
LocalPiece Describe(const std::vector<vtkDataObject*>& data);

/// Collective over comm (every rank must call it). Same result on every rank.
Result Resolve(MPI_Comm comm, const LocalPiece& piece);

/**
 * Pure part of Resolve (no MPI): per-rank packed descriptions -> layout. `rows` has one entry per
 * rank: HasData, Bounds[6], HasMetadata, Box, GhostWidth, MetadataHash, MetadataConflict.
 * `metadata` is the decomposition the metadata ranks agree on (ignored unless some rank has it).
 */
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
Result FromMetadata(const std::vector<RankRow>& rows, const Decomposition& metadata);
Result FromBounds(const std::vector<RankRow>& rows);

/// A layout for Z-buffer compositing of data that is not spatially ordered: any valid grid with
/// one box per rank, identity mapping (the depth test does not depend on the order).
Result Trivial(int ranks);

/// Hash of a decomposition (dims and cuts), exactly representable as a double.
double Hash(const Decomposition& d);

/// Ranks sorted front to back for the viewpoint (ties by rank id), e.g. for statistics.
std::vector<int> FrontToBack(const Result& r, const Viewpoint& v);

} // namespace layout
} // namespace paraviz

#endif
