// ParaViz core: the tree exchange of a bisection layout (siblings merged near side first).
#ifndef paraviz_BisectionExchange_h
#define paraviz_BisectionExchange_h

#include "CompositeTypes.h"
#include "Decomposition.h"
#include "FrameStats.h"
#include "SubImage.h"
#include "VisibilityRank.h"

#include <mpi.h>

#include <sstream>
#include <vector>

namespace paraviz
{

/**
 * Composites one frame over the tree of a bisection decomposition (Composite calls it for the
 * tree and swap exchanges when the decomposition is no grid, after validating the layout and
 * computing the span).
 *
 * Every split of the tree merges its two sides: the holder of the far side's merged image sends
 * it to the holder of the near side's, bottom up, so each merge joins two groups that are
 * contiguous in FrontToBackBoxes order and the group in front is the one whose first box comes
 * first (the groups' "ranks" are those positions: exact, never tied). The holder of a side is
 * the holder of its low child, or of its high child when the low child has no active box; a
 * side without an active box (with `active`) takes no part. With layout.OcclusionMasks (ParaViz
 * mode) a receiver in front first sends the sender its coverage and the sender leaves the
 * covered pixels out. The merged image then goes from the root split's holder to layout.Root.
 *
 * Input: decomposition is a valid bisection with one box per rank; frontToBack is
 * FrontToBackBoxes of the frame's viewpoint; active (nullptr: all) one flag per box.
 * Output: on layout.Root the final image; elsewhere `image` is unspecified. stats counts every
 * message; stats.Steps the merges this rank took part in. False with a note in problems when a
 * message did not fit.
 */
bool CompositeByBisection(CompositeMode mode, MPI_Comm comm, const Decomposition& decomposition,
                          const CompositeLayout& layout, const std::vector<int>& frontToBack,
                          const std::vector<char>* active, SubImage& image, FrameStats& stats,
                          std::ostringstream& problems);

} // namespace paraviz

#endif
