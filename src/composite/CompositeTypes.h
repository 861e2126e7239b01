// ParaViz core: the words of compositing that the dispatcher (Compositor.h), every exchange and
// the statistics share: the compositing mode, how a sub-image travels (span encoding), which
// exchange runs, and how the boxes map onto the ranks (CompositeLayout).
#ifndef paraviz_CompositeTypes_h
#define paraviz_CompositeTypes_h

#include <string>
#include <vector>

namespace paraviz
{

/**
 * The compositors of the core, the one compositor vocabulary of ParaViz: the plugin's view and
 * render manager, the benchmarks and the tests all use it (the view adds ParaView's IceT as the
 * value NumberOfCompositeModes). The values are those of the view's Compositor property.
 */
enum class CompositeMode
{
  ParaViz = 0, ///< color only, ordered by visibility rank (Tables 2-3)
  ZBuffer = 1  ///< color + float depth per pixel, nearer wins (the paper's baseline)
};

/// Number of CompositeMode values (0 .. NumberOfCompositeModes - 1).
constexpr int NumberOfCompositeModes = 2;

/// "ParaViz" or "ZBuffer": the `compositor` statistic and the view's enumeration text.
const char* CompositeModeName(CompositeMode mode);

/// The mode that CompositeModeName() names `name`; false (mode unchanged) when none does.
bool ParseCompositeMode(const std::string& name, CompositeMode& mode);

/**
 * How a sub-image travels. Span is the paper's: every pixel between the first and last
 * non-empty one. Runs also leaves out the empty pixels inside the span (the left and right
 * margins of every image row, the gaps between atoms): runs of non-empty pixels, each with the
 * count of empty pixels before it. Both give the same image.
 */
enum class SpanEncoding
{
  Span = 0,
  Runs = 1
};

const char* SpanEncodingName(SpanEncoding encoding);

/**
 * How the partial images meet. Tree is Table 2: log P steps funnel everything into box 0, then
 * one hand-off to the root. Swap is a visibility-ordered binary swap over the same contiguous
 * groups (SwapSchedule.h): every rank ends with about 1/P of the final image, then one gather
 * to the root. Direct (DirectExchange.h, ParaViz mode only; ZBuffer runs Swap instead) first
 * scans the coverage masks in visibility order, then every rank sends the root only the pixels
 * it shows in the final image: each final pixel travels once. Auto picks one per frame with
 * ChooseExchange; FrameStats::Exchange says which ran.
 */
enum class CompositeExchange
{
  Tree = 0,
  Swap = 1,
  Auto = 2,
  Direct = 3
};

/// Number of CompositeExchange values (0 .. NumberOfCompositeExchanges - 1): what an integer
/// property that holds one (the view's Exchange) accepts.
constexpr int NumberOfCompositeExchanges = 4;

/// "tree", "swap", "auto" or "direct".
const char* CompositeExchangeName(CompositeExchange exchange);

/**
 * How the boxes of a Decomposition map onto the ranks of a communicator.
 *
 * BoxOfRank[r] is the box (i + Px*(j + Py*k)) that MPI rank r renders; empty means identity
 * (rank r renders box r). It must be a bijection between the ranks of the communicator and the
 * boxes of the grid. Root is the rank that receives the final image.
 * SkipEmpty leaves ranks whose sub-image is empty this frame out of the exchange (one
 * MPI_Allgather of a byte per rank tells every rank who is active; the direct exchange gathers
 * each rank's covered rectangle instead, 16 bytes, and cuts its masks to them); without it every
 * box takes part exactly as in Table 2 (the swap exchange always keeps every rank in; SkipEmpty
 * then only informs Auto's choice). Encoding says what of a span is sent (see SpanEncoding).
 */
struct CompositeLayout
{
  std::vector<int> BoxOfRank;
  int Root = 0;
  bool SkipEmpty = true;
  SpanEncoding Encoding = SpanEncoding::Runs;
  /// Tree (the default), Swap, or Auto (ChooseExchange per frame).
  CompositeExchange Exchange = CompositeExchange::Tree;
  /// Occlusion-aware sending (ParaViz mode; ignored for ZBuffer): before a back group sends to
  /// a front group the front group sends its coverage of those pixels (CoverageMask.h) and the
  /// back group sends only the pixels it leaves uncovered. Same image, fewer pixels travel.
  bool OcclusionMasks = false;
  /// Swap with Runs encoding: exchange the rows in InterlacedRows order (SwapSchedule.h), so
  /// every half and piece holds rows from all over the screen and the sends are balanced.
  bool Interlace = true;
};

} // namespace paraviz

#endif
