// ParaViz core: the visible-pixel direct send (a coverage scan in visibility order, then every
// rank sends the root only the pixels it shows in the final image).
#ifndef paraviz_DirectExchange_h
#define paraviz_DirectExchange_h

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
 * Composites one frame by the direct exchange (Composite calls it for CompositeExchange::Direct
 * in ParaViz mode, after validating the layout and computing the span).
 *
 * 0. Coverage: this rank's non-empty pixels as intervals (one scan of its span). With
 *    `skipEmpty` (CompositeLayout::SkipEmpty, P > 1) one MPI_Allgather gives every rank every
 *    rank's covered rectangle (the bounding box of those intervals; empty for an idle rank):
 *    only ranks with pixels take part below, and the masks are cut to the rectangles of the
 *    ranks that can still use them.
 * 1. Order: position v of this rank's box in `frontToBack` (of the active boxes).
 * 2. Coverage scan (Hillis-Steele, exclusive): in rounds d = 1, 2, 4, ... < P the rank at
 *    position v sends the union of the coverage it holds for positions [v-d+1, v] to position
 *    v+d and receives that of [v-2d+1, v-d] from position v-d. After ceil(log2 P) rounds each
 *    rank knows `front`, the union of the non-empty pixels of every box before it. Only
 *    positions >= v+d ever use what v sends in round d (v+d itself and, forwarded, the later
 *    ones), so with the rectangles the mask leaves out the intervals that meet no row span of
 *    theirs (per row the hull of their rectangles: a superset, so nothing needed is left out).
 * 3. Direct send: every rank but the root sends the root, as one message, its non-empty pixels
 *    outside `front`: exactly the pixels it shows in the final image. The root integrates them
 *    by Table 3 with the positions as ranks (the pixels of different senders are disjoint).
 *
 * With SubImage::Blend (translucent frames) `front` holds only the pixels of alpha 255 before
 * this rank, the shown pixels of different ranks may overlap, and the root takes the messages
 * in visibility order, each behind what it holds ("over"); a pixel behind an opaque pixel of a
 * nearer rank still stays home.
 *
 * Each final pixel travels once (none when the root shows it); the root receives about one
 * image; the masks and the rectangles (16 bytes a rank) are the only other traffic. An idle
 * rank sends nothing but its empty rectangle (the root still receives, from every active rank
 * but itself).
 *
 * Input: the span of `image` is computed; frontToBack is FrontToBackBoxes of the frame's
 * viewpoint (any decomposition: it needs only the order).
 * Output: on layout.Root the final image with its span; elsewhere `image` is unchanged.
 * stats counts everything sent and received (masks in their own fields too; the gather of the
 * rectangles as one message, as Composite's activity flags are). Returns false with a note in
 * problems when a message did not fit.
 */
bool CompositeByDirectSend(MPI_Comm comm, const std::vector<int>& frontToBack,
                           const CompositeLayout& layout, bool skipEmpty, SubImage& image,
                           FrameStats& stats, std::ostringstream& problems);

} // namespace paraviz

#endif
