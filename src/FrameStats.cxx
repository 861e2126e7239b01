#include "FrameStats.h"

#include "CompositeTypes.h" // CompositeExchangeName
#include "EnumNames.h"

#include <algorithm>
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
    { Statistic::Exchange, "exchange", StatisticType::Name },
    { Statistic::MaskBytes, "mask_bytes", StatisticType::Integer },
    { Statistic::MaskMessages, "masks_sent", StatisticType::Integer },
    { Statistic::PixelsSent, "pixels_sent", StatisticType::Integer },
    { Statistic::FinalBytes, "final_bytes_received", StatisticType::Integer },
    { Statistic::SpanSeconds, "span_s", StatisticType::Seconds },
    { Statistic::CaptureSeconds, "capture_s", StatisticType::Seconds },
    { Statistic::PixelsRead, "pixels_read", StatisticType::Integer },
    { Statistic::Culled, "culled", StatisticType::Integer },
    { Statistic::Rendered, "rendered", StatisticType::Integer },
    { Statistic::StatisticsSeconds, "statistics_s", StatisticType::Seconds },
    { Statistic::PasteSeconds, "paste_s", StatisticType::Seconds },
    { Statistic::FrameSeconds, "frame_s", StatisticType::Seconds },
    { Statistic::SyncSeconds, "sync_s", StatisticType::Seconds },
    { Statistic::DisplaySeconds, "display_s", StatisticType::Seconds },
    { Statistic::ViewRenderSeconds, "view_render_s", StatisticType::Seconds },
    { Statistic::PixelsPasted, "pixels_pasted", StatisticType::Integer },
    { Statistic::GhostAtoms, "ghost_atoms", StatisticType::Integer },
    { Statistic::GhostExchangeSeconds, "ghost_exchange_s", StatisticType::Seconds },
    { Statistic::Layout, "layout", StatisticType::Name },
    { Statistic::Atoms, "atoms", StatisticType::Integer },
    { Statistic::AtomsMax, "atoms_max", StatisticType::Integer },
    { Statistic::RenderMeanSeconds, "render_mean_s", StatisticType::Seconds },
    { Statistic::Blend, "blend", StatisticType::Integer },
    { Statistic::SpheresDrawn, "spheres_drawn", StatisticType::Integer },
    { Statistic::Hidden, "hidden", StatisticType::Integer },
    { Statistic::HiddenLate, "hidden_late", StatisticType::Integer },
    { Statistic::HiddenWaitSeconds, "hidden_wait_s", StatisticType::Seconds },
    { Statistic::HiddenBytes, "hidden_bytes", StatisticType::Integer },
    { Statistic::RenderSkipped, "render_skipped", StatisticType::Integer },
    { Statistic::InputError, "input_error", StatisticType::Text },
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
  static const EnumName<StatisticType> names[] = { { StatisticType::Integer, "integer" },
                                                   { StatisticType::Seconds, "seconds" },
                                                   { StatisticType::Name, "name" },
                                                   { StatisticType::RankList, "ranks" } };
  return NameIn(names, t, "text");
}

std::size_t FrameRecord::IndexOf(Statistic key) const
{
  std::size_t i = 0;
  while (i < this->Items.size() && this->Items[i].Key != key)
  {
    ++i;
  }
  return i;
}

FrameRecord& FrameRecord::Set(Statistic key, std::string value)
{
  std::replace_if(
    value.begin(), value.end(), [](char c) { return c == '\n' || c == '\r' || c == '\t'; }, ' ');
  const std::size_t i = this->IndexOf(key);
  if (i < this->Items.size())
  {
    this->Items[i].Value = std::move(value);
  }
  else
  {
    this->Items.push_back({ key, std::move(value) });
  }
  return *this;
}

FrameRecord& FrameRecord::Add(Statistic key, const std::vector<int>& ranks)
{
  std::ostringstream text;
  for (size_t i = 0; i < ranks.size(); ++i)
  {
    text << (i ? "," : "") << ranks[i];
  }
  return this->Set(key, text.str());
}

FrameRecord& FrameRecord::Add(const FrameRecord& other)
{
  for (const Entry& entry : other.Items)
  {
    this->Set(entry.Key, entry.Value);
  }
  return *this;
}

bool FrameRecord::Has(Statistic key) const
{
  return this->IndexOf(key) < this->Items.size();
}

std::string FrameRecord::Get(Statistic key) const
{
  const std::size_t i = this->IndexOf(key);
  return i < this->Items.size() ? this->Items[i].Value : std::string();
}

std::string FrameRecord::Write(char separator) const
{
  std::string text;
  for (const bool textKeys : { false, true })
  {
    for (const Entry& entry : this->Items)
    {
      if ((StatisticKeys()[static_cast<size_t>(entry.Key)].Type == StatisticType::Text) != textKeys)
      {
        continue;
      }
      if (!text.empty())
      {
        text += separator;
      }
      text += StatisticName(entry.Key);
      text += '=';
      text += entry.Value;
    }
  }
  return text;
}

void FrameStats::ResetCompositor()
{
  FrameStats fresh;
  fresh.RenderSeconds = this->RenderSeconds;
  fresh.WaitSeconds = this->WaitSeconds;
  fresh.CaptureSeconds = this->CaptureSeconds;
  fresh.PixelsRead = this->PixelsRead;
  fresh.Culled = this->Culled;
  fresh.Rendered = this->Rendered;
  fresh.GhostAtoms = this->GhostAtoms;
  fresh.GhostExchangeSeconds = this->GhostExchangeSeconds;
  fresh.Atoms = this->Atoms;
  fresh.SpheresDrawn = this->SpheresDrawn;
  fresh.Hidden = this->Hidden;
  fresh.HiddenLate = this->HiddenLate;
  fresh.HiddenWaitSeconds = this->HiddenWaitSeconds;
  fresh.HiddenBytes = this->HiddenBytes;
  *this = fresh;
}

//------------------------------------------------------------------------------
void FrameStats::Write(FrameRecord& line) const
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

void FrameStats::WriteDetails(FrameRecord& line) const
{
  line
    .Add(Statistic::Exchange, CompositeExchangeName(static_cast<CompositeExchange>(this->Exchange)))
    .Add(Statistic::MaskBytes, this->MaskBytesSent)
    .Add(Statistic::MaskMessages, this->MaskMessagesSent)
    .Add(Statistic::PixelsSent, this->PixelsSent)
    .Add(Statistic::FinalBytes, this->FinalBytesReceived)
    .Add(Statistic::SpanSeconds, this->SpanSeconds)
    .Add(Statistic::CaptureSeconds, this->CaptureSeconds)
    .Add(Statistic::PixelsRead, this->PixelsRead)
    .Add(Statistic::Culled, this->Culled)
    .Add(Statistic::Rendered, this->Rendered)
    .Add(Statistic::GhostAtoms, this->GhostAtoms)
    .Add(Statistic::GhostExchangeSeconds, this->GhostExchangeSeconds)
    .Add(Statistic::Atoms, this->Atoms)
    .Add(Statistic::SpheresDrawn, this->SpheresDrawn)
    .Add(Statistic::Hidden, this->Hidden)
    .Add(Statistic::HiddenLate, this->HiddenLate)
    .Add(Statistic::HiddenWaitSeconds, this->HiddenWaitSeconds)
    .Add(Statistic::HiddenBytes, this->HiddenBytes)
    .Add(Statistic::RenderSkipped, this->Culled + this->Hidden);
}

void GlobalFrameStats::Write(FrameRecord& line) const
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

void GlobalFrameStats::WriteDetails(FrameRecord& line) const
{
  line
    .Add(Statistic::Exchange, CompositeExchangeName(static_cast<CompositeExchange>(this->Exchange)))
    .Add(Statistic::MaskBytes, this->MaskBytesSentTotal)
    .Add(Statistic::MaskMessages, this->MaskMessagesTotal)
    .Add(Statistic::PixelsSent, this->PixelsSentTotal)
    .Add(Statistic::FinalBytes, this->FinalBytesReceivedMax)
    .Add(Statistic::SpanSeconds, this->SpanSecondsMax)
    .Add(Statistic::CaptureSeconds, this->CaptureSecondsMax)
    .Add(Statistic::PixelsRead, this->PixelsReadTotal)
    .Add(Statistic::Culled, this->CulledRanks)
    .Add(Statistic::Rendered, this->RenderedRanks)
    .Add(Statistic::GhostAtoms, this->GhostAtomsTotal)
    .Add(Statistic::GhostExchangeSeconds, this->GhostExchangeSecondsMax)
    .Add(Statistic::Atoms, this->AtomsTotal)
    .Add(Statistic::AtomsMax, this->AtomsMax)
    .Add(Statistic::RenderMeanSeconds, this->RenderSecondsMean)
    .Add(Statistic::SpheresDrawn, this->SpheresDrawnTotal)
    .Add(Statistic::Hidden, this->HiddenRanks)
    .Add(Statistic::HiddenLate, this->HiddenLateRanks)
    .Add(Statistic::HiddenWaitSeconds, this->HiddenWaitSecondsMax)
    .Add(Statistic::HiddenBytes, this->HiddenBytesTotal)
    .Add(Statistic::RenderSkipped, this->CulledRanks + this->HiddenRanks);
}

std::string GlobalFrameStats::ToString() const
{
  FrameRecord line;
  line.Add(Statistic::Ranks, this->Ranks);
  this->Write(line);
  return line.str();
}

namespace
{
/// The numbers of one rank that ReduceFrameStats gathers, in the order of the two halves:
/// the first NumberOfMaxima are reduced by max, the rest by sum. Counts travel as doubles
/// (exact below 2^53).
constexpr int NumberOfMaxima = 10;
constexpr int NumberOfValues = 27;

std::vector<double> Pack(const FrameStats& s)
{
  return { s.RenderSeconds,
           s.CompositeSeconds,
           s.ExchangeSeconds,
           s.MergeSeconds,
           s.SpanSeconds,
           s.CaptureSeconds,
           static_cast<double>(s.FinalBytesReceived),
           s.GhostExchangeSeconds,
           static_cast<double>(s.Atoms),
           s.HiddenWaitSeconds,
           static_cast<double>(s.BytesSent),
           static_cast<double>(s.BytesReceived),
           static_cast<double>(s.MessagesSent),
           static_cast<double>(s.PixelsMerged),
           static_cast<double>(s.MaskBytesSent),
           static_cast<double>(s.MaskMessagesSent),
           static_cast<double>(s.PixelsSent),
           static_cast<double>(s.PixelsRead),
           static_cast<double>(s.Culled),
           static_cast<double>(s.GhostAtoms),
           static_cast<double>(s.Rendered),
           static_cast<double>(s.Atoms),
           s.RenderSeconds,
           static_cast<double>(s.SpheresDrawn),
           static_cast<double>(s.Hidden),
           static_cast<double>(s.HiddenLate),
           static_cast<double>(s.HiddenBytes) };
}
} // namespace

GlobalFrameStats ReduceFrameStats(MPI_Comm comm, const FrameStats& local, int root)
{
  // One collective per frame: every rank's values onto the root, reduced there.
  int ranks = 1, rank = 0;
  MPI_Comm_size(comm, &ranks);
  MPI_Comm_rank(comm, &rank);
  const std::vector<double> mine = Pack(local);
  std::vector<double> all(rank == root ? static_cast<size_t>(ranks) * NumberOfValues : 0);
  MPI_Gather(mine.data(), NumberOfValues, MPI_DOUBLE, all.data(), NumberOfValues, MPI_DOUBLE, root,
             comm);
  std::vector<double> v(NumberOfValues, 0.0);
  std::vector<double> bytesMax(2, 0.0); // the maxima of BytesSent and BytesReceived
  for (int r = 0; r < (rank == root ? ranks : 0); ++r)
  {
    const double* row = all.data() + static_cast<size_t>(r) * NumberOfValues;
    for (int i = 0; i < NumberOfValues; ++i)
    {
      v[i] = i < NumberOfMaxima ? std::max(v[i], row[i]) : v[i] + row[i];
    }
    bytesMax[0] = std::max(bytesMax[0], row[NumberOfMaxima]);
    bytesMax[1] = std::max(bytesMax[1], row[NumberOfMaxima + 1]);
  }
  const auto count = [](double x) { return static_cast<std::uint64_t>(x + 0.5); };
  GlobalFrameStats g;
  g.Ranks = ranks;
  g.RenderSecondsMax = v[0];
  g.CompositeSecondsMax = v[1];
  g.ExchangeSecondsMax = v[2];
  g.MergeSecondsMax = v[3];
  g.SpanSecondsMax = v[4];
  g.CaptureSecondsMax = v[5];
  g.FinalBytesReceivedMax = count(v[6]);
  g.GhostExchangeSecondsMax = v[7];
  g.AtomsMax = count(v[8]);
  g.BytesSentTotal = count(v[10]);
  g.BytesReceivedTotal = count(v[11]);
  g.MessagesTotal = count(v[12]);
  g.PixelsMergedTotal = count(v[13]);
  g.MaskBytesSentTotal = count(v[14]);
  g.MaskMessagesTotal = count(v[15]);
  g.PixelsSentTotal = count(v[16]);
  g.PixelsReadTotal = count(v[17]);
  g.CulledRanks = static_cast<int>(count(v[18]));
  g.GhostAtomsTotal = count(v[19]);
  g.RenderedRanks = static_cast<int>(count(v[20]));
  g.AtomsTotal = count(v[21]);
  g.RenderSecondsMean = v[22] / ranks;
  g.SpheresDrawnTotal = count(v[23]);
  g.HiddenWaitSecondsMax = v[9];
  g.HiddenRanks = static_cast<int>(count(v[24]));
  g.HiddenLateRanks = static_cast<int>(count(v[25]));
  g.HiddenBytesTotal = count(v[26]);
  g.BytesSentMax = count(bytesMax[0]);
  g.BytesReceivedMax = count(bytesMax[1]);
  g.Exchange = local.Exchange;
  return g;
}

} // namespace paraviz
