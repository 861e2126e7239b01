// ParaViz core: the Table-2 reduction tree (see TreeExchange.h).
#include "TreeExchange.h"

#include "CompositeMessage.h"
#include "ReductionSchedule.h"

#include <algorithm>
#include <mpi.h>

namespace paraviz
{
namespace
{
/**
 * Where, along `axis`, the tree's receiver group ends when the box at `coords` sends to it: the
 * nearest lower index whose box (x stage), row (y stage) or plane (z stage) has an active box
 * (every index is a member without `active`). The receiver has merged every member from itself
 * up to that one.
 */
int PreviousMemberIndex(const std::array<int, 3>& dims, const std::vector<char>* active,
                        const std::array<int, 3>& coords, int axis)
{
  for (int c = coords[axis] - 1; c > 0; --c)
  {
    if (!active)
    {
      return c;
    }
    for (size_t b = 0; b < active->size(); ++b)
    {
      const int i = static_cast<int>(b);
      const std::array<int, 3> o{ i % dims[0], (i / dims[0]) % dims[1], i / (dims[0] * dims[1]) };
      bool member = (*active)[b] != 0 && o[axis] == c;
      for (int a = axis + 1; a < 3; ++a)
      {
        member = member && o[a] == coords[a];
      }
      if (member)
      {
        return c;
      }
    }
  }
  return 0;
}

} // namespace

//------------------------------------------------------------------------------
bool CompositeByTree(CompositeMode mode, MPI_Comm comm, const Decomposition& decomposition,
                     const CompositeLayout& layout, const std::array<int, 3>& viewer,
                     const std::vector<char>* activeMask, SubImage& image, FrameStats& stats,
                     std::ostringstream& problems)
{
  const message::ExchangeRanks ranks = message::RanksOf(comm, layout.BoxOfRank);
  const std::vector<int>& rankOfBox = ranks.RankOfBox;
  const int myBox = ranks.MyBox;
  const bool withDepth = mode == CompositeMode::ZBuffer;
  const bool masks = layout.OcclusionMasks && !withDepth;
  const auto& dims = decomposition.GetDims();
  const auto coords = decomposition.BoxCoords(myBox);
  const int N = image.NumberOfPixels();
  // The group this rank holds: along the current axis it spans [coords[axis], hullEnd].
  int axis = 0;
  int hullEnd = coords[0];

  // Message buffers, kept between frames (no page faults for fresh allocations every frame).
  static thread_local std::vector<uint32_t> buffer, scratch;
  std::vector<PixelInterval> covered;
  bool ok = true;
  for (const ReductionStep& step : ReductionSchedule(dims, myBox, activeMask))
  {
    ++stats.Steps;
    const int partner = rankOfBox[step.Partner];
    if (step.Axis != axis)
    {
      axis = step.Axis;
      hullEnd = coords[axis];
    }
    const int R = message::GroupRank(dims, viewer, coords, axis, hullEnd);
    if (step.Type == ReductionStep::Send)
    {
      // The receiver's group ends at the member of this stage just before this box.
      const auto pc = decomposition.BoxCoords(step.Partner);
      const int receiverEnd = PreviousMemberIndex(dims, activeMask, coords, axis);
      const bool receiverFront = R > message::GroupRank(dims, viewer, pc, axis, receiverEnd);
      covered.clear();
      if (masks && receiverFront &&
          !message::ReceiveCoverage(comm, partner, buffer, covered, stats))
      {
        ok = false;
        problems << "rank " << partner << " sent a malformed coverage mask; ";
      }
      const double t = MPI_Wtime();
      message::PixelMessage what{ R, hullEnd, withDepth, static_cast<int>(layout.Encoding) };
      message::SendPixels(comm, partner, message::ReduceTag, image, 0, N,
                          covered.empty() ? nullptr : &covered, what, scratch, stats);
      stats.ExchangeSeconds += MPI_Wtime() - t;
      continue;
    }
    if (masks)
    {
      // The sender's group starts at its box along the axis; with it below the viewer's slab
      // its rank does not depend on where the group ends, and above it the sender is in front
      // whatever its extent, so the sender's own box gives the same comparison.
      const auto pc = decomposition.BoxCoords(step.Partner);
      if (R < message::GroupRank(dims, viewer, pc, axis, pc[axis]))
      {
        message::SendCoverage(comm, partner, image, 0, N, true, scratch, stats);
      }
    }
    int senderHull = hullEnd;
    if (!message::ReceiveAndIntegrate(comm, partner, message::ReduceTag, image, withDepth, R,
                                      buffer, stats, &senderHull))
    {
      ok = false;
      problems << "rank " << partner << " sent a sub-image that does not match this rank's "
               << image.Width << "x" << image.Height << " image; ";
      continue;
    }
    hullEnd = std::max(hullEnd, senderHull);
  }

  // The merged image ends on the first active box; hand it to the root if that is elsewhere.
  return message::HandOffToRoot(comm, ReductionRoot(dims, activeMask), rankOfBox, layout.Root,
                                withDepth, static_cast<int>(layout.Encoding), image, buffer,
                                scratch, stats, problems) &&
    ok;
}

} // namespace paraviz
