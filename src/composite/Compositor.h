// ParaViz core: the two compositors, ParaViz (Tables 2-3) and the global Z-buffer baseline: the
// one entry point Composite, which validates the layout, chooses the exchange (ChooseExchange) and
// dispatches to it (TreeExchange.h, SwapExchange.h, DirectExchange.h, BisectionExchange.h); the
// words they share are CompositeTypes.h.
#ifndef paraviz_Compositor_h
#define paraviz_Compositor_h

#include "CompositeTypes.h"
#include "Decomposition.h"
#include "FrameStats.h"
#include "SubImage.h"
#include "VisibilityRank.h"

#include <mpi.h>

#include <string>
#include <vector>

namespace paraviz
{

/**
 * Auto's rule, the same on every rank. Below 4 ranks: Tree (its root receives at most two
 * partial images). From 4 ranks on:
 *   ParaViz mode: Direct (each final pixel travels at most once; it had the lowest busiest
 *     sender, total and root bytes of all exchanges at P = 8, 16, 32 in both benchmark scenes,
 *     docs/benchmarks.md; idle ranks cost it one header-sized mask per round);
 *   ZBuffer mode: Swap when activeRanks == ranks (with SkipEmpty the tree leaves idle ranks
 *     out, the swap does not, so any idle rank keeps the tree: activeRanks is the number of
 *     non-empty sub-images, or ranks when unknown) and pixels >= 4096 * ranks (each rank's piece at
 * least 4096 pixels, so that the swap's P log P messages are not latency-bound where the tree sends
 * P - 1); Tree otherwise.
 */
CompositeExchange ChooseExchange(CompositeMode mode, int ranks, int activeRanks, long long pixels);

/**
 * Composites one frame, by the tree or the swap exchange (layout.Exchange; stats.Exchange says
 * which ran), with or without occlusion masks (layout.OcclusionMasks).
 *
 * comm should be private to the compositor (MPI_Comm_dup it once, not per frame): its messages
 * use three fixed tags and must not mix with the application's traffic.
 *
 * Input: on every rank of comm, `image` holds that rank's sub-image (rendered with the common
 * camera; Depth filled for ZBuffer mode), `viewpoint` is the same everywhere. image.Blend
 * (translucent frames, ParaViz mode only; the same on every rank) composites premultiplied
 * pixels front to back by "over" in every exchange (SubImage.h); off, Table 3 as the paper.
 * Output: on layout.Root `image` holds the final image (its span set; empty pixels have alpha 0);
 * on other ranks `image` is left in an unspecified state. `stats` gets this rank's counts and
 * timings (the fields the caller fills are kept: FrameStats::ResetCompositor). Returns false with a
 * message in *error (on every rank, before any communication) when the layout does not fit the
 * communicator or the image sizes/depth do not fit the mode. The span of `image` is computed here
 * (the one scan of the frame): callers leave Begin/End alone.
 */
bool Composite(CompositeMode mode, MPI_Comm comm, const Decomposition& decomposition,
               const CompositeLayout& layout, const Viewpoint& viewpoint, SubImage& image,
               FrameStats& stats, std::string* error = nullptr);

} // namespace paraviz

#endif
