#include "FrameStats.h"

#include <sstream>

namespace paraviz
{

std::string GlobalFrameStats::ToString() const
{
  std::ostringstream s;
  s << "ranks=" << this->Ranks << " render_s_max=" << this->RenderSecondsMax
    << " composite_s_max=" << this->CompositeSecondsMax
    << " exchange_s_max=" << this->ExchangeSecondsMax << " merge_s_max=" << this->MergeSecondsMax
    << " span_s_max=" << this->SpanSecondsMax << " bytes_sent_max=" << this->BytesSentMax
    << " bytes_sent_total=" << this->BytesSentTotal << " bytes_recv_max=" << this->BytesReceivedMax
    << " bytes_recv_total=" << this->BytesReceivedTotal << " messages=" << this->MessagesTotal
    << " pixels_merged=" << this->PixelsMergedTotal;
  return s.str();
}

GlobalFrameStats ReduceFrameStats(MPI_Comm comm, const FrameStats& local, int root)
{
  const double times[5] = { local.RenderSeconds, local.CompositeSeconds, local.ExchangeSeconds,
    local.MergeSeconds, local.SpanSeconds };
  double timesMax[5] = { 0, 0, 0, 0, 0 };
  MPI_Reduce(times, timesMax, 5, MPI_DOUBLE, MPI_MAX, root, comm);

  const unsigned long long counts[4] = { local.BytesSent, local.BytesReceived, local.MessagesSent,
    local.PixelsMerged };
  unsigned long long countsMax[4] = { 0, 0, 0, 0 }, countsSum[4] = { 0, 0, 0, 0 };
  MPI_Reduce(counts, countsMax, 4, MPI_UNSIGNED_LONG_LONG, MPI_MAX, root, comm);
  MPI_Reduce(counts, countsSum, 4, MPI_UNSIGNED_LONG_LONG, MPI_SUM, root, comm);

  GlobalFrameStats g;
  MPI_Comm_size(comm, &g.Ranks);
  g.RenderSecondsMax = timesMax[0];
  g.CompositeSecondsMax = timesMax[1];
  g.ExchangeSecondsMax = timesMax[2];
  g.MergeSecondsMax = timesMax[3];
  g.SpanSecondsMax = timesMax[4];
  g.BytesSentMax = countsMax[0];
  g.BytesSentTotal = countsSum[0];
  g.BytesReceivedMax = countsMax[1];
  g.BytesReceivedTotal = countsSum[1];
  g.MessagesTotal = countsSum[2];
  g.PixelsMergedTotal = countsSum[3];

  const unsigned long long exchange[4] = { local.MaskBytesSent, local.MaskMessagesSent,
    local.PixelsSent, local.FinalBytesReceived };
  unsigned long long exchangeMax[4] = { 0, 0, 0, 0 }, exchangeSum[4] = { 0, 0, 0, 0 };
  MPI_Reduce(exchange, exchangeMax, 4, MPI_UNSIGNED_LONG_LONG, MPI_MAX, root, comm);
  MPI_Reduce(exchange, exchangeSum, 4, MPI_UNSIGNED_LONG_LONG, MPI_SUM, root, comm);
  g.Exchange = local.Exchange;
  g.MaskBytesSentTotal = exchangeSum[0];
  g.MaskMessagesTotal = exchangeSum[1];
  g.PixelsSentTotal = exchangeSum[2];
  g.FinalBytesReceivedMax = exchangeMax[3];
  return g;
}

} // namespace paraviz
