#include "FrameStats.h"

#include <sstream>

namespace paraviz
{

const std::vector<StatisticKey>& StatisticKeys()
{
  static const std::vector<StatisticKey> keys = {
    { Statistic::Frame, "frame", StatisticType::Integer },
    { Statistic::Compositor, "compositor", StatisticType::Name },
    { Statistic::Requested, "requested", StatisticType::Name },
    { Statistic::Rank, "rank", StatisticType::Integer },
    { Statistic::Ranks, "ranks", StatisticType::Integer },
    { Statistic::Width, "width", StatisticType::Integer },
    { Statistic::Height, "height", StatisticType::Integer },
    { Statistic::Partition, "partition", StatisticType::Name },
    { Statistic::RenderSeconds, "render_s", StatisticType::Seconds },
    { Statistic::WaitSeconds, "wait_s", StatisticType::Seconds },
    { Statistic::CompositeSeconds, "composite_s", StatisticType::Seconds },
    { Statistic::ExchangeSeconds, "exchange_s", StatisticType::Seconds },
    { Statistic::MergeSeconds, "merge_s", StatisticType::Seconds },
    { Statistic::BytesSent, "bytes_sent", StatisticType::Integer },
    { Statistic::BytesReceived, "bytes_received", StatisticType::Integer },
    { Statistic::Messages, "messages", StatisticType::Integer },
    { Statistic::PixelsMerged, "pixels_merged", StatisticType::Integer },
    { Statistic::VisibilityRank, "visibility_rank", StatisticType::Integer },
    { Statistic::Order, "order", StatisticType::RankList },
    { Statistic::Reason, "reason", StatisticType::Text },
  };
  return keys;
}

const char* StatisticName(Statistic s)
{
  return StatisticKeys()[static_cast<size_t>(s)].Name;
}

const char* StatisticTypeName(StatisticType t)
{
  switch (t)
  {
    case StatisticType::Integer:
      return "integer";
    case StatisticType::Seconds:
      return "seconds";
    case StatisticType::Name:
      return "name";
    case StatisticType::RankList:
      return "ranks";
    default:
      return "text";
  }
}

std::ostream& StatisticsLine::Key(Statistic key)
{
  if (this->Stream.tellp() > 0)
  {
    this->Stream << ' ';
  }
  this->Stream << StatisticName(key) << '=';
  return this->Stream;
}

StatisticsLine& StatisticsLine::Add(Statistic key, const std::vector<int>& ranks)
{
  std::ostream& s = this->Key(key);
  for (size_t i = 0; i < ranks.size(); ++i)
  {
    s << (i ? "," : "") << ranks[i];
  }
  return *this;
}

void FrameStats::Write(StatisticsLine& line) const
{
  line.Add(Statistic::RenderSeconds, this->RenderSeconds)
    .Add(Statistic::WaitSeconds, this->WaitSeconds)
    .Add(Statistic::CompositeSeconds, this->CompositeSeconds)
    .Add(Statistic::ExchangeSeconds, this->ExchangeSeconds)
    .Add(Statistic::MergeSeconds, this->MergeSeconds)
    .Add(Statistic::BytesSent, this->BytesSent)
    .Add(Statistic::BytesReceived, this->BytesReceived)
    .Add(Statistic::Messages, this->MessagesSent)
    .Add(Statistic::PixelsMerged, this->PixelsMerged)
    .Add(Statistic::VisibilityRank, this->VisibilityRank);
}

void GlobalFrameStats::Write(StatisticsLine& line) const
{
  line.Add(Statistic::RenderSeconds, this->RenderSecondsMax)
    .Add(Statistic::CompositeSeconds, this->CompositeSecondsMax)
    .Add(Statistic::ExchangeSeconds, this->ExchangeSecondsMax)
    .Add(Statistic::MergeSeconds, this->MergeSecondsMax)
    .Add(Statistic::BytesSent, this->BytesSentTotal)
    .Add(Statistic::BytesReceived, this->BytesReceivedTotal)
    .Add(Statistic::Messages, this->MessagesTotal)
    .Add(Statistic::PixelsMerged, this->PixelsMergedTotal);
}

std::string GlobalFrameStats::ToString() const
{
  StatisticsLine line;
  line.Add(Statistic::Ranks, this->Ranks);
  this->Write(line);
  return line.str();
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
