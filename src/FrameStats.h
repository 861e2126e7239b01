// ParaViz core: per-frame statistics of a compositor, and the one vocabulary of their keys.
#ifndef paraviz_FrameStats_h
#define paraviz_FrameStats_h

#include <mpi.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace paraviz
{

/**
 * The keys of the statistics strings ("key=value" pairs separated by spaces) that the plugin
 * writes (the view's LastFrameStatistics, the render manager's GetLastFrameStatistics) and
 * paraviz.ParseStatistics() reads (Plugin/paraviz/__init__.py mirrors StatisticKeys(); the
 * test paraviz_statistics_keys fails when the two lists differ).
 */
enum class Statistic
{
  Frame,             ///< frames composited so far
  Compositor,        ///< CompositeModeName(), or the view's "IceT" / "none" / "unknown ..."
  Requested,         ///< the compositor the user asked for (IceT fallback)
  Rank,              ///< this rank (per-rank line)
  Ranks,             ///< ranks that composited
  Width,             ///< of the composited image
  Height,            ///< of the composited image
  Partition,         ///< layout::SourceName(), or "valid" / "invalid" (IceT line)
  RenderSeconds,     ///< FrameStats::RenderSeconds (max over ranks in the reduced line)
  WaitSeconds,       ///< FrameStats::WaitSeconds (per-rank line)
  CompositeSeconds,  ///< FrameStats::CompositeSeconds (max over ranks)
  ExchangeSeconds,   ///< FrameStats::ExchangeSeconds (max over ranks)
  MergeSeconds,      ///< FrameStats::MergeSeconds (max over ranks)
  BytesSent,         ///< FrameStats::BytesSent (total over ranks)
  BytesReceived,     ///< FrameStats::BytesReceived (total over ranks)
  Messages,          ///< FrameStats::MessagesSent (total over ranks)
  PixelsMerged,      ///< FrameStats::PixelsMerged (total over ranks)
  VisibilityRank,    ///< FrameStats::VisibilityRank (per-rank line)
  Order,             ///< the ranks front to back, comma separated
  Exchange,          ///< CompositeExchangeName() of the exchange that ran ("Tree", "Swap")
  MaskBytes,         ///< FrameStats::MaskBytesSent (total over ranks)
  MaskMessages,      ///< FrameStats::MaskMessagesSent (total over ranks)
  PixelsSent,        ///< FrameStats::PixelsSent (total over ranks)
  FinalBytes,        ///< FrameStats::FinalBytesReceived (max over ranks: the root's)
  SpanSeconds,       ///< FrameStats::SpanSeconds (max over ranks)
  CaptureSeconds,    ///< FrameStats::CaptureSeconds: reading the sub-image back (max over ranks)
  PixelsRead,        ///< FrameStats::PixelsRead (total over ranks)
  Culled,            ///< ranks with nothing in view (FrameStats::Culled, total over ranks)
  Rendered,          ///< ranks that drew a prop (FrameStats::Rendered, total over ranks)
  StatisticsSeconds, ///< the root's time in ReduceFrameStats (the plugin's frame line)
  PasteSeconds,      ///< the root's time pasting the final image back on screen
  FrameSeconds,      ///< the root's time from the start of rendering to the end of the paste
  SyncSeconds,       ///< the root's time from the view's render call to the start of rendering
  DisplaySeconds,    ///< the root's time from the end of the paste to the end of the view's render
  ViewRenderSeconds, ///< the root's whole render call of the view (sync_s + frame_s + display_s
                     ///< + the end-of-frame wait)
  PixelsPasted,      ///< pixels of the root's paste and FXAA (the final image's non-empty
                     ///< rectangle; the whole image when the plugin pastes it all)
  GhostAtoms,        ///< FrameStats::GhostAtoms: ghost copies drawn (per rank / total over ranks)
  GhostExchangeSeconds, ///< FrameStats::GhostExchangeSeconds (per rank / max over ranks)
  Layout,               ///< the boxes: "2x2x1" (a grid), "bisection" (a k-d tree), "none"
  Atoms,                ///< FrameStats::Atoms: owned atoms drawn (per rank / total over ranks)
  AtomsMax,             ///< the largest FrameStats::Atoms of a rank (reduced line)
  RenderMeanSeconds,    ///< FrameStats::RenderSeconds averaged over the ranks (reduced line)
  Blend,                ///< 1: a translucent frame, blended by "over" (SubImage::Blend); 0: opaque
  SpheresDrawn, ///< FrameStats::SpheresDrawn: spheres drawn after occlusion culling (per rank /
                ///< total over ranks)
  Hidden,       ///< FrameStats::Hidden: ranks that nearer ranks hid, which drew nothing (total)
  HiddenLate,   ///< FrameStats::HiddenLate: ranks that waited for the test and then drew (total)
  HiddenWaitSeconds, ///< FrameStats::HiddenWaitSeconds (per rank / max over ranks)
  HiddenBytes,       ///< FrameStats::HiddenBytes: coverage sent for the hidden test (total)
  RenderSkipped,     ///< ranks that drew nothing: culled + hidden (per rank / total)
  InputError,        ///< why a reader's step is empty (its error); free text
  Reason             ///< why the view fell back to IceT; free text
  // The text keys come last: each runs up to the next text key or the end of the line.
};

/// How a statistic's value is written.
enum class StatisticType
{
  Integer,  ///< decimal integer
  Seconds,  ///< floating point, seconds
  Name,     ///< one word
  RankList, ///< integers separated by commas
  Text      ///< the rest of the line (spaces allowed)
};

struct StatisticKey
{
  Statistic Id;
  const char* Name; ///< the key as written
  StatisticType Type;
};

/// Every statistic, in the order of the enum.
const std::vector<StatisticKey>& StatisticKeys();
/// The key of `s` ("frame", "render_s", ...).
const char* StatisticName(Statistic s);
/// "integer", "seconds", "name", "ranks" or "text".
const char* StatisticTypeName(StatisticType t);

/**
 * One frame's statistics: "key" = value entries in the order they were first set. Each stage of
 * a frame sets its own keys (the compositor the reduced numbers, the paste its seconds, the view
 * the requested compositor and any input error); the text is written from the entries when it is
 * asked for, never parsed back.
 */
class FrameRecord
{
public:
  struct Entry
  {
    Statistic Key;
    std::string Value; ///< as written (no line breaks or tabs: they become spaces)
  };

  /// Sets `key` to `value` as an ostream writes it: replaces the key's entry, or appends one.
  template <typename T>
  FrameRecord& Add(Statistic key, const T& value)
  {
    std::ostringstream text;
    text << value;
    return this->Set(key, text.str());
  }
  /// A RankList value: the integers separated by commas.
  FrameRecord& Add(Statistic key, const std::vector<int>& ranks);
  /// Sets `key` to the text `value` (replaces its entry, or appends one).
  FrameRecord& Set(Statistic key, std::string value);
  /// Sets every entry of `other` (in its order).
  FrameRecord& Add(const FrameRecord& other);

  bool Has(Statistic key) const;
  /// The value of `key` as written, or "" when it is not set.
  std::string Get(Statistic key) const;
  const std::vector<Entry>& Entries() const { return this->Items; }
  bool Empty() const { return this->Items.empty(); }
  void Clear() { this->Items.clear(); }

  /// "key=value" pairs separated by single spaces, the text keys (input_error, reason) after
  /// the others: each runs up to the next text key or the end of the line (how
  /// paraviz.ParseStatistics() reads a value with spaces).
  std::string str() const { return this->Write(' '); }
  /// The same pairs one a line (the view's FrameStatistics panel text).
  std::string Lines() const { return this->Write('\n'); }

private:
  /// The position of `key`'s entry in Items; Items.size() when it is not set.
  std::size_t IndexOf(Statistic key) const;
  std::string Write(char separator) const;
  std::vector<Entry> Items;
};

/**
 * What one rank measured while compositing one frame. Times are wall-clock seconds
 * (MPI_Wtime). Counts are exact: bytes of pixel/depth payload plus the small headers, messages
 * this rank sent, pixels this rank integrated.
 */
struct FrameStats
{
  double RenderSeconds = 0;    ///< filled in by the caller (the compositor does not render)
  double WaitSeconds = 0;      ///< filled in by the caller: waiting for the others to render
  double SpanSeconds = 0;      ///< finding the first/last non-empty pixel
  double ExchangeSeconds = 0;  ///< in MPI send/receive, waiting for partners included
  double MergeSeconds = 0;     ///< Table 3 (or the depth test) over received spans
  double CompositeSeconds = 0; ///< the whole compositing call on this rank
  std::uint64_t BytesSent = 0;
  std::uint64_t BytesReceived = 0;
  std::uint64_t MessagesSent = 0;
  std::uint64_t PixelsMerged = 0;
  int VisibilityRank = -1;              ///< this rank's rank for the frame (ParaViz mode)
  int Steps = 0;                        ///< reduction steps this rank took part in
  int Exchange = 0;                     ///< which exchange ran: 0 tree, 1 swap (CompositeExchange)
  std::uint64_t MaskBytesSent = 0;      ///< coverage masks (also counted in BytesSent)
  std::uint64_t MaskMessagesSent = 0;   ///< coverage masks (also counted in MessagesSent)
  std::uint64_t PixelsSent = 0;         ///< pixel values sent, final image included
  std::uint64_t FinalBytesReceived = 0; ///< of BytesReceived: the final gather / hand-off
  double CaptureSeconds = 0;            ///< filled in by the caller: reading the rendering back
  std::uint64_t PixelsRead = 0;         ///< filled in by the caller: pixels read back this frame
  int Culled = 0; ///< filled in by the caller: 1 when nothing it drew was in view
  /// Filled in by the caller: 1 when its renderer drew at least one prop this frame (0 when the
  /// view frustum culled them all, or when the caller does not tell).
  int Rendered = 0;
  /// Filled in by the caller: ghost atoms in the data this rank drew, and the wall time of the
  /// data update's exchange that brought them (the last time step / radius change, not this
  /// frame; 0 when the data carries no ghost statistics).
  std::uint64_t GhostAtoms = 0;
  double GhostExchangeSeconds = 0;
  /// Filled in by the caller: the atoms this rank draws, ghost copies not counted (the load of
  /// the rank: atoms_max over atoms / ranks is the imbalance of the decomposition).
  std::uint64_t Atoms = 0;
  /// Filled in by the caller: the spheres this rank's sphere mappers drew this frame, after
  /// occlusion culling (ghost copies included; 0 for other representations).
  std::uint64_t SpheresDrawn = 0;
  /// Filled in by the caller (the hidden-box test, HiddenBoxes.h): 1 when the coverage of the
  /// nearer ranks hid every pixel this rank can draw, so it drew and read back nothing; 1 in
  /// HiddenLate when it waited for that coverage before drawing and then had to draw; the time
  /// it waited (before drawing, which RenderSeconds leaves out, or after it for next frame's
  /// guess) and the coverage bytes it sent.
  int Hidden = 0;
  int HiddenLate = 0;
  double HiddenWaitSeconds = 0;
  std::uint64_t HiddenBytes = 0;

  void Reset() { *this = FrameStats(); }
  /**
   * Resets what Composite fills (span, exchange, merge and composite times, bytes, messages,
   * pixels, visibility rank, steps, exchange, masks, final bytes) and keeps every field marked
   * "filled in by the caller", so that each stage of a frame fills its own fields of the one
   * record, in any order.
   */
  void ResetCompositor();

  /// Appends render_s, wait_s, composite_s, exchange_s, merge_s, bytes_sent, bytes_received,
  /// messages, pixels_merged and visibility_rank (this rank's numbers).
  void Write(FrameRecord& line) const;
  /// Appends exchange, mask_bytes, masks_sent, pixels_sent, final_bytes_received, span_s,
  /// capture_s, pixels_read, culled, rendered, ghost_atoms, ghost_exchange_s, atoms,
  /// spheres_drawn, hidden, hidden_late, hidden_wait_s, hidden_bytes and render_skipped (this
  /// rank's numbers).
  void WriteDetails(FrameRecord& line) const;
};

/// Statistics of one frame over all ranks, valid on the root of ReduceFrameStats.
struct GlobalFrameStats
{
  int Ranks = 0;               ///< ranks that took part
  double RenderSecondsMax = 0; ///< the slowest rank's render
  double CompositeSecondsMax = 0;
  double ExchangeSecondsMax = 0; ///< the longest time a rank spent in sends and receives
  double MergeSecondsMax = 0;
  double SpanSecondsMax = 0;      ///< the longest span scan
  std::uint64_t BytesSentMax = 0; ///< the busiest sender's bytes
  std::uint64_t BytesSentTotal = 0;
  std::uint64_t BytesReceivedMax = 0; ///< the busiest receiver's bytes (often the root's)
  std::uint64_t BytesReceivedTotal = 0;
  std::uint64_t MessagesTotal = 0; ///< point-to-point messages, masks included
  std::uint64_t PixelsMergedTotal = 0;
  int Exchange = 0; ///< which exchange ran (same on every rank): 0 tree, 1 swap
  std::uint64_t MaskBytesSentTotal = 0;
  std::uint64_t MaskMessagesTotal = 0;
  std::uint64_t PixelsSentTotal = 0;
  std::uint64_t FinalBytesReceivedMax = 0; ///< what the root received from the final gather
  double CaptureSecondsMax = 0;
  std::uint64_t PixelsReadTotal = 0;
  int CulledRanks = 0;
  int RenderedRanks = 0;
  std::uint64_t GhostAtomsTotal = 0;
  double GhostExchangeSecondsMax = 0;
  std::uint64_t AtomsTotal = 0;
  std::uint64_t AtomsMax = 0;
  double RenderSecondsMean = 0;
  std::uint64_t SpheresDrawnTotal = 0;
  int HiddenRanks = 0;
  int HiddenLateRanks = 0;
  double HiddenWaitSecondsMax = 0;
  std::uint64_t HiddenBytesTotal = 0;

  /// Appends render_s, composite_s, exchange_s, merge_s (maxima over the ranks), bytes_sent,
  /// bytes_received, messages, pixels_merged (totals over the ranks).
  void Write(FrameRecord& line) const;
  /// Appends exchange, mask_bytes, masks_sent, pixels_sent (totals), final_bytes_received,
  /// span_s, capture_s (maxima), pixels_read, culled, rendered, ghost_atoms (totals),
  /// ghost_exchange_s (maximum), atoms (total), atoms_max, render_mean_s, spheres_drawn,
  /// hidden, hidden_late (totals), hidden_wait_s (maximum), hidden_bytes and render_skipped
  /// (culled + hidden ranks; totals).
  void WriteDetails(FrameRecord& line) const;

  /// "ranks=..." then what Write() appends: one line for logs.
  std::string ToString() const;
};

/// Collective over comm: max/total of every rank's stats onto `root` (one MPI_Gather).
GlobalFrameStats ReduceFrameStats(MPI_Comm comm, const FrameStats& local, int root = 0);

} // namespace paraviz

#endif
