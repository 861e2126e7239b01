// ParaViz benchmarks: a cost model of the two tree compositors (ParaViz and the global Z-buffer)
// and of ParaViz's swap and direct exchanges,
// calibrated from measured per-message, per-byte and per-pixel costs, to project the paper's
// scaling curves to rank counts this machine cannot run. Everything here is labelled a model.
#ifndef paraviz_bench_CostModel_h
#define paraviz_bench_CostModel_h

#include "BenchScene.h"
#include "SubImage.h"

#include <mpi.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace paraviz
{
namespace bench
{

/// Measured unit costs (seconds). One-way message time = Latency + Byte * bytes.
struct UnitCosts
{
  double Latency = 0;    ///< per message
  double Byte = 0;       ///< per byte
  double MergeRank = 0;  ///< IntegrateByRank, per received pixel
  double MergeDepth = 0; ///< IntegrateByDepth, per received pixel
  double SpanScan = 0;   ///< SubImage::ComputeSpan, per pixel scanned
  /// The measured one-way times (bytes, seconds), increasing sizes: MessageSeconds interpolates
  /// them linearly (and extends the last segment), because shared-memory MPI is not one line
  /// from 1 KiB to 8 MiB. Latency/Byte are the least-squares line, kept for reference.
  std::vector<std::pair<double, double>> PingPong;
  std::string Source; ///< how they were measured

  double MessageSeconds(double bytes) const;

  bool Write(const std::string& fileName, std::string* error) const;
  bool Read(const std::string& fileName, std::string* error);
};

/**
 * Collective over comm (at least 2 ranks; ranks 0 and 1 measure, the others wait): ping-pong
 * between ranks 0 and 1 for message sizes from 0 to 8 MiB (least-squares line through the
 * one-way times, the fastest of 40 round trips each), and on rank 0 the core's merge loops
 * (IntegrateByRank, IntegrateByDepth) merging the rendered sub-image `back` (with depth) into
 * `front`, per received pixel, and its span scan per pixel. front/back are only read on rank 0.
 * Valid on rank 0.
 */
UnitCosts Calibrate(MPI_Comm comm, const SubImage* front, const SubImage* back);

/// Projected counts and times of one compositor for one frame.
struct ModelFrame
{
  double IntegrationSeconds = 0;  ///< messages and merges along the critical path
  std::uint64_t BytesSentMax = 0; ///< the busiest sender's bytes
  std::uint64_t BytesSentTotal = 0;
  std::uint64_t BytesReceivedMax = 0; ///< the busiest receiver's bytes
  std::uint64_t Messages = 0;
  std::uint64_t PixelsMerged = 0; ///< pixels merged over all ranks
  int ActiveBoxes = 0;            ///< boxes with a non-empty span
  std::uint64_t RootReceived = 0; ///< bytes rank 0 (the root) received
};

/**
 * Runs the reduction schedule of Table 2 (the core's ReductionSchedule, idle boxes skipped as
 * the core does) on projected sub-image spans: the span of a box is the one of the screen
 * rectangle its spheres' bounding box projects to (an upper bound of the rendered span). Message
 * and merge costs follow the core's compositor: a 32-byte header plus 4 (ParaViz) or 8 (ZBuffer)
 * bytes per span pixel, one merge per received pixel; every rank first scans its image for its
 * span and joins a one-byte allgather (costed as Latency * ceil(log2 P)). A receive starts when
 * both partners are ready; the time is that of the critical path to box 0.
 */
ModelFrame ModelComposite(const Setup& setup, const Camera& camera, int width, int height,
                          bool zbuffer, const UnitCosts& costs);

/**
 * The visibility-ordered binary swap (the core's SwapSchedule, folding included) on the same
 * projected spans, ParaViz mode: in every step a box sends the part of its accumulated span
 * (the union of its group's spans, cut to the region it still holds) that lies in the half it
 * gives away, as a 32-byte header plus 4 bytes per pixel, and merges what it receives; partners
 * meet when both are ready. Then every holder sends its piece's share of its span to rank 0
 * (the final gather). Occlusion masks are not modelled (the spans carry no coverage).
 */
ModelFrame ModelSwapComposite(const Setup& setup, const Camera& camera, int width, int height,
                              const UnitCosts& costs);

/**
 * The direct exchange (DirectExchange.h) on the projected rectangles, each box taken as dense
 * (its rectangle fully covered, so the coverage masks are one run per row and occlusion is
 * what the rectangles give: an optimistic bound for sparse boxes): the coverage scan in
 * front-to-back order (32 bytes + 8 per run per mask, partners meet when both are ready), then
 * every box but box 0 sends rank 0 its rectangle less the front coverage (32 + 8 per run + 4
 * per pixel); rank 0 takes them in order of arrival, copying each pixel once.
 */
ModelFrame ModelDirectComposite(const Setup& setup, const Camera& camera, int width, int height,
                                const UnitCosts& costs);

} // namespace bench
} // namespace paraviz

#endif
