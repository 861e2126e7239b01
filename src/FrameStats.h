// ParaViz core: per-frame statistics of a compositor.
#ifndef paraviz_FrameStats_h
#define paraviz_FrameStats_h

#include <mpi.h>

#include <cstdint>
#include <string>

namespace paraviz
{

/**
 * What one rank measured while compositing one frame. Times are wall-clock seconds
 * (MPI_Wtime). Counts are exact: bytes of pixel/depth payload plus the small headers, messages
 * this rank sent, pixels this rank integrated.
 */
struct FrameStats
{
  double RenderSeconds = 0;    ///< filled in by the caller (the compositor does not render)
  double SpanSeconds = 0;      ///< finding the first/last non-empty pixel
  double ExchangeSeconds = 0;  ///< in MPI send/receive, waiting for partners included
  double MergeSeconds = 0;     ///< Table 3 (or the depth test) over received spans
  double CompositeSeconds = 0; ///< the whole compositing call on this rank
  std::uint64_t BytesSent = 0;
  std::uint64_t BytesReceived = 0;
  std::uint64_t MessagesSent = 0;
  std::uint64_t PixelsMerged = 0;
  int VisibilityRank = -1; ///< this rank's rank for the frame (ParaViz mode)
  int Steps = 0;           ///< reduction steps this rank took part in
  int Exchange = 0;        ///< which exchange ran: 0 tree, 1 swap (CompositeExchange)
  std::uint64_t MaskBytesSent = 0;      ///< coverage masks (also counted in BytesSent)
  std::uint64_t MaskMessagesSent = 0;   ///< coverage masks (also counted in MessagesSent)
  std::uint64_t PixelsSent = 0;         ///< pixel values sent, final image included
  std::uint64_t FinalBytesReceived = 0; ///< of BytesReceived: the final gather / hand-off

  void Reset() { *this = FrameStats(); }
};

/// Statistics of one frame over all ranks, valid on the root of ReduceFrameStats.
struct GlobalFrameStats
{
  int Ranks = 0;
  double RenderSecondsMax = 0;
  double CompositeSecondsMax = 0;
  double ExchangeSecondsMax = 0;
  double MergeSecondsMax = 0;
  double SpanSecondsMax = 0;
  std::uint64_t BytesSentMax = 0;
  std::uint64_t BytesSentTotal = 0;
  std::uint64_t BytesReceivedMax = 0;
  std::uint64_t BytesReceivedTotal = 0;
  std::uint64_t MessagesTotal = 0;
  std::uint64_t PixelsMergedTotal = 0;
  int Exchange = 0; ///< which exchange ran (same on every rank): 0 tree, 1 swap
  std::uint64_t MaskBytesSentTotal = 0;
  std::uint64_t MaskMessagesTotal = 0;
  std::uint64_t PixelsSentTotal = 0;
  std::uint64_t FinalBytesReceivedMax = 0; ///< what the root received from the final gather

  /// One line, "key=value" pairs, for logs.
  std::string ToString() const;
};

/// Collective over comm: max/total of every rank's stats onto `root`.
GlobalFrameStats ReduceFrameStats(MPI_Comm comm, const FrameStats& local, int root = 0);

} // namespace paraviz

#endif
