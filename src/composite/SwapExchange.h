// ParaViz core: the visibility-ordered swap exchange (binary swap with folding, then a gather).
#ifndef paraviz_SwapExchange_h
#define paraviz_SwapExchange_h

#include "CompositeTypes.h"
#include "Decomposition.h"
#include "FrameStats.h"
#include "SubImage.h"
#include "VisibilityRank.h"

#include <mpi.h>

#include <array>
#include <sstream>

namespace paraviz
{

/**
 * Composites one frame by the swap exchange of SwapSchedule.h (Composite calls it for
 * CompositeExchange::Swap, after validating the layout and computing the span).
 *
 * Every rank takes part, empty ones included (SkipEmpty does not apply). In each step the two
 * groups' visibility ranks (from their index intervals, exact, never tied) say which is in front;
 * with layout.OcclusionMasks (ParaViz mode) the front one first sends its coverage of the half it
 * keeps and the back one leaves the covered pixels out. ZBuffer mode swaps colors and depths and
 * takes the nearer pixel. Afterwards every piece holder sends its piece (layout.Encoding) to
 * layout.Root, which so receives about one image. With layout.Interlace and Runs encoding the
 * rows are exchanged in InterlacedRows order (every rank permutes its image before the first
 * step, the root permutes the final image back), which balances what each rank sends.
 *
 * Input: the span of `image` is computed; viewer is ViewerCell of the frame's viewpoint.
 * Output: on layout.Root the final image with its span; elsewhere `image` is unspecified.
 * stats counts everything sent and received (masks in their own fields too). Returns false
 * with a note in problems when a message did not fit.
 */
bool CompositeBySwap(CompositeMode mode, MPI_Comm comm, const Decomposition& decomposition,
                     const CompositeLayout& layout, const std::array<int, 3>& viewer,
                     SubImage& image, FrameStats& stats, std::ostringstream& problems);

} // namespace paraviz

#endif
