// ParaViz core: the visible-pixel direct send (a coverage scan in visibility order, then every
// rank sends the root only the pixels it shows in the final image).
#ifndef paraviz_DirectExchange_h
#define paraviz_DirectExchange_h

#include "Compositor.h"

#include <array>
#include <sstream>
#include <vector>

namespace paraviz
{

/**
 * The front-to-back order of the boxes for a viewer cell: box indices sorted by (visibility
 * rank, box index). Boxes of equal visibility rank never cover the same pixel (no ray passes
 * through two boxes that are not ordered along every axis), so any order among them is exact.
 */
std::vector<int> FrontToBackBoxes(const std::array<int, 3>& dims, const std::array<int, 3>& viewer);

/**
 * Composites one frame by the direct exchange (Composite calls it for CompositeExchange::Direct
 * in ParaViz mode, after validating the layout and computing the span).
 *
 * 1. Order: position v of this rank's box in FrontToBackBoxes.
 * 2. Coverage scan (Hillis-Steele, exclusive): in rounds d = 1, 2, 4, ... < P the rank at
 *    position v sends the union of the coverage it holds for positions [v-d+1, v] to position
 *    v+d and receives that of [v-2d+1, v-d] from position v-d. After ceil(log2 P) rounds each
 *    rank knows `front`, the union of the non-empty pixels of every box before it.
 * 3. Direct send: every rank but the root sends the root, as one message, its non-empty pixels
 *    outside `front`: exactly the pixels it shows in the final image. The root integrates them
 *    by Table 3 with the positions as ranks (the pixels of different senders are disjoint).
 *
 * Each final pixel travels once (none when the root shows it); the root receives about one
 * image; the masks are the only other traffic (at most ceil(log2 P) per rank, tiny for dense
 * images, larger for sparse ones). With `activeBoxes` (SkipEmpty: the boxes whose sub-image is
 * non-empty this frame, by box index) only active boxes take part in the scan and the send; an
 * idle rank sends nothing (the root still receives, from every active rank but itself).
 *
 * Input: the span of `image` is computed; viewer is ViewerCell of the frame's viewpoint.
 * Output: on layout.Root the final image with its span; elsewhere `image` is unchanged.
 * stats counts everything sent and received (masks in their own fields too). Returns false with
 * a note in problems when a message did not fit.
 */
bool CompositeByDirectSend(MPI_Comm comm, const Decomposition& decomposition,
  const CompositeLayout& layout, const std::array<int, 3>& viewer,
  const std::vector<char>* activeBoxes, SubImage& image, FrameStats& stats,
  std::ostringstream& problems);

} // namespace paraviz

#endif
