#include "SwapExchange.h"

#include "CompositeMessage.h"
#include "SwapSchedule.h"

#include <algorithm>
#include <climits>
#include <type_traits>

namespace paraviz
{
namespace
{

/// What every step of one rank's swap shares.
struct SwapContext
{
  MPI_Comm Comm;
  bool WithDepth;
  bool Masks;
  int Encoding;
  FrameStats& Stats;
  // Message buffers, kept between frames (no page faults for fresh allocations every frame).
  std::vector<uint32_t>& Buffer;
  std::vector<uint32_t>& Scratch;
  std::vector<uint32_t>& MaskScratch;
  std::vector<PixelInterval> Covered;
};

/// The visibility rank of a swap group: [lo, hi] along axis, the whole grid on the axes before,
/// its box's slab on the axes after.
int SwapGroupRank(const std::array<int, 3>& dims, const std::array<int, 3>& viewer,
                  std::array<int, 3> coords, int axis, int lo, int hi)
{
  coords[axis] = lo;
  return message::GroupRank(dims, viewer, coords, axis, hi);
}

/**
 * Sends [begin, end) of image to partner, less what the partner covers when `masked` (the
 * partner's mask arrives first). request: as SendPixels. False when the mask was malformed.
 */
bool SwapSendPixels(SwapContext& c, int partner, const SubImage& image, int begin, int end,
                    int rank, bool masked, MPI_Request* request)
{
  c.Covered.clear();
  const bool ok =
    !masked || message::ReceiveCoverage(c.Comm, partner, c.Buffer, c.Covered, c.Stats);
  const double t = MPI_Wtime();
  const message::PixelMessage what{ rank, 0, c.WithDepth, c.Encoding };
  message::SendPixels(c.Comm, partner, message::ReduceTag, image, begin, end,
                      c.Covered.empty() ? nullptr : &c.Covered, what, c.Scratch, c.Stats, request);
  c.Stats.ExchangeSeconds += MPI_Wtime() - t;
  return ok;
}

/**
 * One step of the swap for this rank (rank R, partner's group rank Rp): a fold send, a fold
 * receive, or a pairwise exchange of halves. With masks the front group of the pair sends its
 * coverage of the region it keeps before the back group sends its pixels of it.
 */
bool RunSwapStep(SwapContext& c, const SwapStep& step, int partner, int R, int Rp, SubImage& image)
{
  const bool front = R < Rp;
  if (step.Type == SwapStep::FoldSend)
  {
    return SwapSendPixels(c, partner, image, step.SendBegin, step.SendEnd, R, c.Masks && !front,
                          nullptr);
  }
  if (c.Masks && front)
  {
    message::SendCoverage(c.Comm, partner, image, step.KeepBegin, step.KeepEnd, true, c.MaskScratch,
                          c.Stats);
  }
  bool ok = true;
  MPI_Request request = MPI_REQUEST_NULL;
  if (step.Type == SwapStep::Exchange)
  {
    ok = SwapSendPixels(c, partner, image, step.SendBegin, step.SendEnd, R, c.Masks && !front,
                        &request);
  }
  ok = message::ReceiveAndIntegrate(c.Comm, partner, message::ReduceTag, image, c.WithDepth, R,
                                    c.Buffer, c.Stats) &&
    ok;
  const double t = MPI_Wtime();
  MPI_Wait(&request, MPI_STATUS_IGNORE);
  c.Stats.ExchangeSeconds += MPI_Wtime() - t;
  return ok;
}

/**
 * Moves row r of image to row rows[r] (toInterlaced) or row rows[r] back to row r, through
 * scratch (color, then depth when present), and recomputes the span. The image's buffers stay
 * the same vectors (the plugin captures into them).
 */
void SwapPermuteRows(SubImage& image, const std::vector<int>& rows, bool toInterlaced,
                     std::vector<uint32_t>& scratch)
{
  const size_t w = static_cast<size_t>(image.Width);
  auto permute = [&](auto* data)
  {
    using T = std::remove_pointer_t<decltype(data)>;
    static_assert(sizeof(T) == sizeof(uint32_t), "4-byte pixels");
    scratch.resize(image.Color.size());
    T* copy = reinterpret_cast<T*>(scratch.data());
    std::copy(data, data + image.Color.size(), copy);
    for (size_t r = 0; r < rows.size(); ++r)
    {
      const size_t from = toInterlaced ? r : static_cast<size_t>(rows[r]);
      const size_t to = toInterlaced ? static_cast<size_t>(rows[r]) : r;
      std::copy(copy + from * w, copy + (from + 1) * w, data + to * w);
    }
  };
  permute(image.Color.data());
  if (image.HasDepth())
  {
    permute(image.Depth.data());
  }
  image.ComputeSpan();
}

/// Empties every pixel of image outside [begin, end) (depth back to 1).
void ClearOutside(SubImage& image, int begin, int end)
{
  std::fill(image.Color.begin(), image.Color.begin() + begin, 0u);
  std::fill(image.Color.begin() + end, image.Color.end(), 0u);
  if (image.HasDepth())
  {
    std::fill(image.Depth.begin(), image.Depth.begin() + begin, 1.0f);
    std::fill(image.Depth.begin() + end, image.Depth.end(), 1.0f);
  }
}

/**
 * The gather: every piece holder but the root sends its piece to the root; the root empties
 * everything outside its own piece (all of it when it holds none) and takes what arrives.
 * There are prod_a (largest power of two <= dims[a]) pieces.
 */
bool GatherPieces(SwapContext& c, const std::array<int, 3>& dims, const SwapPlan& plan, int root,
                  SubImage& image)
{
  int me = 0;
  MPI_Comm_rank(c.Comm, &me);
  if (me != root)
  {
    if (plan.HoldsPiece)
    {
      const double t = MPI_Wtime();
      const message::PixelMessage what{ 0, 0, c.WithDepth, c.Encoding };
      message::SendPixels(c.Comm, root, message::FinalTag, image, plan.PieceBegin, plan.PieceEnd,
                          nullptr, what, c.Scratch, c.Stats);
      c.Stats.ExchangeSeconds += MPI_Wtime() - t;
    }
    return true;
  }
  int pieces = SwapPieceCount(dims);
  if (plan.HoldsPiece)
  {
    ClearOutside(image, plan.PieceBegin, plan.PieceEnd);
    --pieces;
  }
  else
  {
    image.Clear();
  }
  bool ok = true;
  for (int p = 0; p < pieces; ++p)
  {
    ok = message::ReceiveAndIntegrate(c.Comm, MPI_ANY_SOURCE, message::FinalTag, image, c.WithDepth,
                                      INT_MAX, c.Buffer, c.Stats, nullptr, true) &&
      ok;
  }
  image.ComputeSpan();
  return ok;
}

} // namespace

bool CompositeBySwap(CompositeMode mode, MPI_Comm comm, const Decomposition& decomposition,
                     const CompositeLayout& layout, const std::array<int, 3>& viewer,
                     SubImage& image, FrameStats& stats, std::ostringstream& problems)
{
  int me = 0, size = 0;
  MPI_Comm_rank(comm, &me);
  MPI_Comm_size(comm, &size);
  const std::vector<int> rankOfBox = message::RankOfBox(layout.BoxOfRank, size);
  const int myBox = layout.BoxOfRank.empty() ? me : layout.BoxOfRank[me];
  const auto& dims = decomposition.GetDims();
  const auto coords = decomposition.BoxCoords(myBox);
  const bool withDepth = mode == CompositeMode::ZBuffer;

  static thread_local std::vector<uint32_t> buffer, scratch, maskScratch;
  SwapContext c{ comm,
                 withDepth,
                 layout.OcclusionMasks && !withDepth,
                 static_cast<int>(layout.Encoding),
                 stats,
                 buffer,
                 scratch,
                 maskScratch,
                 {} };
  const SwapPlan plan = SwapSchedule(dims, myBox, image.NumberOfPixels());
  // Interlacing pays only where empty pixels cost nothing (runs); a span would grow to the
  // whole image.
  const bool interlace = layout.Interlace && layout.Encoding == SpanEncoding::Runs &&
    !plan.Steps.empty() && image.Height > 1;
  static thread_local std::vector<int> rows;
  static thread_local int rowsPieces = 0;
  if (interlace)
  {
    const int pieces = SwapPieceCount(dims);
    if (rows.size() != static_cast<size_t>(image.Height) || rowsPieces != pieces)
    {
      rows = InterlacedRows(image.Height, pieces);
      rowsPieces = pieces;
    }
    SwapPermuteRows(image, rows, true, scratch);
  }
  bool ok = true;
  for (const SwapStep& step : plan.Steps)
  {
    ++stats.Steps;
    const int R = SwapGroupRank(dims, viewer, coords, step.Axis, step.Lo, step.Hi);
    const int Rp = SwapGroupRank(dims, viewer, coords, step.Axis, step.PartnerLo, step.PartnerHi);
    const int partner = rankOfBox[step.Partner];
    if (!RunSwapStep(c, step, partner, R, Rp, image))
    {
      ok = false;
      problems << "rank " << partner << " sent a swap message that does not fit; ";
    }
  }
  if (!GatherPieces(c, dims, plan, layout.Root, image))
  {
    ok = false;
    problems << "a piece of the final image did not fit; ";
  }
  if (interlace && me == layout.Root)
  {
    SwapPermuteRows(image, rows, false, scratch);
  }
  return ok;
}

} // namespace paraviz
