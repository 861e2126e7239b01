// ParaViz core: the Table-2 reduction tree (the paper's exchange: along x, then y, then z, each
// step one sender and one receiver, the group with the lower visibility rank in front), with
// occlusion masks.
#ifndef paraviz_TreeExchange_h
#define paraviz_TreeExchange_h

#include "CompositeTypes.h"
#include "Decomposition.h"
#include "FrameStats.h"
#include "SubImage.h"
#include "VisibilityRank.h"

#include <mpi.h>

#include <array>
#include <sstream>
#include <vector>

namespace paraviz
{

/**
 * The Table-2 tree (ReductionSchedule.h), with occlusion masks when `masks`: before a step in
 * which the receiver is in front it sends the sender its coverage, and the sender leaves the
 * covered pixels out (both sides know the two groups, so no message says which is in front).
 * Inputs as Composite's (Composite calls it for CompositeExchange::Tree after validating the
 * layout), plus the active boxes (nullptr: all) and the viewer cell.
 * Output: the final image on layout.Root; false with a note in problems when a message did not
 * fit.
 */
bool CompositeByTree(CompositeMode mode, MPI_Comm comm, const Decomposition& decomposition,
                     const CompositeLayout& layout, const std::array<int, 3>& viewer,
                     const std::vector<char>* activeMask, SubImage& image, FrameStats& stats,
                     std::ostringstream& problems);

} // namespace paraviz

#endif
