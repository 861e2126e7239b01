#include "DirectExchange.h"

#include "CompositeMessage.h"
#include "VisibilityRank.h"

#include <algorithm>
#include <climits>

namespace paraviz
{
namespace
{

/// A covered rectangle in pixels: columns X0..X1, rows Y0..Y1 (inclusive); X0 > X1 when empty.
struct DirectRectangle
{
  int X0 = 1, X1 = 0, Y0 = 1, Y1 = 0;
  bool IsEmpty() const { return this->X0 > this->X1; }
};
static_assert(sizeof(DirectRectangle) == 4 * sizeof(int), "gathered as 4 MPI_INT");

/// The bounding rectangle of `covered` (sorted intervals of pixel indices, rows of `width`).
DirectRectangle DirectCoveredRectangle(const std::vector<PixelInterval>& covered, int width)
{
  DirectRectangle r;
  if (covered.empty() || width <= 0)
  {
    return r;
  }
  r.X0 = width - 1;
  r.X1 = 0;
  r.Y0 = covered.front().first / width;
  r.Y1 = (covered.back().second - 1) / width;
  for (const PixelInterval& u : covered)
  {
    const int ya = u.first / width, yb = (u.second - 1) / width;
    r.X0 = std::min(r.X0, ya == yb ? u.first % width : 0);
    r.X1 = std::max(r.X1, ya == yb ? (u.second - 1) % width : width - 1);
  }
  return r;
}

/**
 * The rows the masks of a round may be cut to: for every row, the hull [lo, hi] of the columns
 * of `rects` that hold it (lo > hi: none). Input: the rectangles of the positions that can still
 * use the mask.
 */
struct DirectRowHull
{
  int Width = 0;
  std::vector<std::pair<int, int>> Rows;

  void Build(const std::vector<DirectRectangle>& rects, size_t from, int width, int height)
  {
    this->Width = width;
    this->Rows.assign(static_cast<size_t>(std::max(height, 0)), { width, -1 });
    for (size_t v = from; v < rects.size(); ++v)
    {
      const DirectRectangle& r = rects[v];
      for (int y = std::max(r.Y0, 0); !r.IsEmpty() && y <= r.Y1 && y < height; ++y)
      {
        this->Rows[y].first = std::min(this->Rows[y].first, r.X0);
        this->Rows[y].second = std::max(this->Rows[y].second, r.X1);
      }
    }
  }

  /// Whether interval u meets the hull (conservative for intervals across rows).
  bool Meets(const PixelInterval& u) const
  {
    const int ya = u.first / this->Width, yb = (u.second - 1) / this->Width;
    if (ya == yb)
    {
      const auto& h = this->Rows[ya];
      return u.first % this->Width <= h.second && (u.second - 1) % this->Width >= h.first;
    }
    for (int y = ya; y <= yb; ++y)
    {
      if (this->Rows[y].first <= this->Rows[y].second)
      {
        return true;
      }
    }
    return false;
  }
};

/**
 * The exclusive coverage scan of CompositeByDirectSend over the ranks in front-to-back order
 * (`rankAt[v]` is the MPI rank at position v). Input: `own`, this rank's covered intervals.
 * Output: `front`, the union over the positions before `position`. False when a mask was
 * malformed.
 */
bool DirectCoverageScan(MPI_Comm comm, const std::vector<int>& rankAt, int position,
                        const std::vector<PixelInterval>& own, int width, int height,
                        const std::vector<DirectRectangle>* rects,
                        std::vector<PixelInterval>& front, FrameStats& stats)
{
  static thread_local std::vector<uint32_t> scratch, buffer;
  std::vector<PixelInterval> window = own, received, merged, cut;
  DirectRowHull hull;
  front.clear();
  const int P = static_cast<int>(rankAt.size());
  bool ok = true;
  for (int d = 1; d < P; d *= 2)
  {
    ++stats.Steps;
    MPI_Request request = MPI_REQUEST_NULL;
    if (position + d < P)
    {
      const std::vector<PixelInterval>* mask = &window;
      if (rects)
      {
        // Only positions >= position + d use this mask (directly or forwarded).
        hull.Build(*rects, static_cast<size_t>(position + d), width, height);
        cut.clear();
        for (const PixelInterval& u : window)
        {
          if (hull.Meets(u))
          {
            cut.push_back(u);
          }
        }
        mask = &cut;
      }
      message::SendIntervals(comm, rankAt[position + d], *mask, width, height, scratch, stats,
                             &request);
    }
    if (position - d >= 0)
    {
      ok = message::ReceiveCoverage(comm, rankAt[position - d], buffer, received, stats) && ok;
      UniteIntervals(front, received, merged);
      front.swap(merged);
      // The send above travels from its own encoding in scratch: window may change now.
      UniteIntervals(window, received, merged);
      window.swap(merged);
    }
    const double t = MPI_Wtime();
    MPI_Wait(&request, MPI_STATUS_IGNORE);
    stats.ExchangeSeconds += MPI_Wtime() - t;
  }
  return ok;
}

/**
 * The root's side of the direct exchange with SubImage::Blend: the shown pixels of different
 * ranks overlap now (a translucent pixel lets the ones behind it through), and "over" needs
 * them in order. Input: rankAt, the ranks that take part front to back; image, the root's own
 * rendering. The root takes the messages rank by rank in that order (its own pixels at its own
 * position), each behind all it holds. Output: the final image in `image`.
 */
bool DirectBlendAtRoot(MPI_Comm comm, const std::vector<int>& rankAt, int me, SubImage& image,
                       FrameStats& stats, std::ostringstream& problems)
{
  static thread_local std::vector<uint32_t> buffer, mine;
  const int begin = image.Begin, end = image.End;
  mine.assign(image.Color.begin() + begin, image.Color.begin() + end);
  image.Clear();
  bool ok = true;
  for (size_t v = 0; v < rankAt.size(); ++v)
  {
    if (rankAt[v] == me)
    {
      const double t = MPI_Wtime();
      IntegrateByRank(image, -1, mine.data(), begin, end, static_cast<int>(v));
      stats.MergeSeconds += MPI_Wtime() - t;
      stats.PixelsMerged += static_cast<std::uint64_t>(end - begin);
    }
    else if (!message::ReceiveAndIntegrate(comm, rankAt[v], message::FinalTag, image, false, -1,
                                           buffer, stats, nullptr, true))
    {
      ok = false;
      problems << "a message of the direct exchange did not fit; ";
    }
  }
  return ok;
}

} // namespace

bool CompositeByDirectSend(MPI_Comm comm, const std::vector<int>& frontToBack,
                           const CompositeLayout& layout, bool skipEmpty, SubImage& image,
                           FrameStats& stats, std::ostringstream& problems)
{
  int me = 0, size = 0;
  MPI_Comm_rank(comm, &me);
  MPI_Comm_size(comm, &size);
  const std::vector<int> rankOfBox = message::RankOfBox(layout.BoxOfRank, size);
  // own: what this rank may show (its non-empty pixels); hides: what hides the ranks behind
  // it (the same pixels, or with Blend only its pixels of alpha 255).
  std::vector<PixelInterval> own, front, hides;
  CoveredIntervals(image.Color.data(), image.Begin, image.End, own);
  if (image.Blend)
  {
    CoveredIntervals(image.Color.data(), image.Begin, image.End, hides, image.HidingAlpha());
  }
  // With skipEmpty: every rank's covered rectangle (one collective, counted as one message of
  // 16 bytes to each other rank); an empty one marks an idle rank.
  std::vector<DirectRectangle> rectOfRank;
  if (skipEmpty)
  {
    const double t = MPI_Wtime();
    const DirectRectangle mine = DirectCoveredRectangle(own, image.Width);
    rectOfRank.resize(static_cast<size_t>(size));
    MPI_Allgather(&mine, 4, MPI_INT, rectOfRank.data(), 4, MPI_INT, comm);
    stats.ExchangeSeconds += MPI_Wtime() - t;
    stats.MessagesSent += 1;
    stats.BytesSent += static_cast<std::uint64_t>(size - 1) * sizeof(DirectRectangle);
    stats.BytesReceived += static_cast<std::uint64_t>(size - 1) * sizeof(DirectRectangle);
  }
  // The ranks that take part, front to back, their rectangles; this rank's position (-1: idle).
  std::vector<int> rankAt;
  std::vector<DirectRectangle> rectAt;
  int position = -1;
  for (int box : frontToBack)
  {
    const int rank = rankOfBox[box];
    if (skipEmpty && rectOfRank[rank].IsEmpty())
    {
      continue;
    }
    position = rank == me ? static_cast<int>(rankAt.size()) : position;
    rankAt.push_back(rank);
    if (skipEmpty)
    {
      rectAt.push_back(rectOfRank[rank]);
    }
  }
  if (position < 0 && me != layout.Root)
  {
    return true; // idle this frame: nothing to show, nothing to mask
  }

  bool ok = true;
  if (position >= 0)
  {
    ok = DirectCoverageScan(comm, rankAt, position, image.Blend ? hides : own, image.Width,
                            image.Height, skipEmpty ? &rectAt : nullptr, front, stats);
  }
  if (!ok)
  {
    problems << "a coverage mask of the direct exchange did not fit; ";
  }

  static thread_local std::vector<uint32_t> scratch, buffer;
  if (me != layout.Root)
  {
    const double t = MPI_Wtime();
    // What this rank shows: its non-empty runs outside the front coverage (no second scan).
    std::vector<PixelInterval> shown;
    SubtractIntervals(own, front, shown);
    const message::PixelMessage what{ position, 0, false, 1 };
    message::SendPixelRuns(comm, layout.Root, message::FinalTag, image, shown, what, scratch,
                           stats);
    stats.ExchangeSeconds += MPI_Wtime() - t;
    return ok;
  }
  if (image.Blend)
  {
    return DirectBlendAtRoot(comm, rankAt, me, image, stats, problems) && ok;
  }
  // The root (active or not) hears from every other rank that takes part.
  const int senders = static_cast<int>(rankAt.size()) - (position >= 0 ? 1 : 0);
  for (int p = 0; p < senders; ++p)
  {
    if (!message::ReceiveAndIntegrate(comm, MPI_ANY_SOURCE, message::FinalTag, image, false,
                                      position >= 0 ? position : INT_MAX, buffer, stats, nullptr,
                                      true))
    {
      ok = false;
      problems << "a message of the direct exchange did not fit; ";
    }
  }
  return ok;
}

} // namespace paraviz
