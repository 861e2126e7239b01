#include "DirectExchange.h"

#include "CompositeMessage.h"
#include "VisibilityRank.h"

#include <algorithm>
#include <climits>

namespace paraviz
{
namespace
{

/**
 * The exclusive coverage scan of CompositeByDirectSend over the ranks in front-to-back order
 * (`rankAt[v]` is the MPI rank at position v). Input: `own`, this rank's covered intervals.
 * Output: `front`, the union over the positions before `position`. False when a mask was
 * malformed.
 */
bool DirectCoverageScan(MPI_Comm comm, const std::vector<int>& rankAt, int position,
                        const std::vector<PixelInterval>& own, int width, int height,
                        std::vector<PixelInterval>& front, FrameStats& stats)
{
  static thread_local std::vector<uint32_t> scratch, buffer;
  std::vector<PixelInterval> window = own, received, merged;
  front.clear();
  const int P = static_cast<int>(rankAt.size());
  bool ok = true;
  for (int d = 1; d < P; d *= 2)
  {
    ++stats.Steps;
    MPI_Request request = MPI_REQUEST_NULL;
    if (position + d < P)
    {
      message::SendIntervals(comm, rankAt[position + d], window, width, height, scratch, stats,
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

} // namespace

std::vector<int> FrontToBackBoxes(const std::array<int, 3>& dims, const std::array<int, 3>& viewer)
{
  const int P = dims[0] * dims[1] * dims[2];
  std::vector<std::pair<int, int>> keyed(static_cast<size_t>(std::max(P, 0)));
  for (int b = 0; b < P; ++b)
  {
    const std::array<int, 3> ijk{ b % dims[0], (b / dims[0]) % dims[1], b / (dims[0] * dims[1]) };
    keyed[b] = { VisibilityRank(ijk, viewer), b };
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> boxes(keyed.size());
  for (size_t v = 0; v < keyed.size(); ++v)
  {
    boxes[v] = keyed[v].second;
  }
  return boxes;
}

bool CompositeByDirectSend(MPI_Comm comm, const Decomposition& decomposition,
                           const CompositeLayout& layout, const std::array<int, 3>& viewer,
                           const std::vector<char>* activeBoxes, SubImage& image, FrameStats& stats,
                           std::ostringstream& problems)
{
  int me = 0, size = 0;
  MPI_Comm_rank(comm, &me);
  MPI_Comm_size(comm, &size);
  const std::vector<int> rankOfBox = message::RankOfBox(layout.BoxOfRank, size);
  // The ranks that take part, front to back; this rank's position among them (-1: idle).
  std::vector<int> rankAt;
  int position = -1;
  for (int box : FrontToBackBoxes(decomposition.GetDims(), viewer))
  {
    if (activeBoxes && !(*activeBoxes)[box])
    {
      continue;
    }
    position = rankOfBox[box] == me ? static_cast<int>(rankAt.size()) : position;
    rankAt.push_back(rankOfBox[box]);
  }
  if (position < 0 && me != layout.Root)
  {
    return true; // idle this frame: nothing to show, nothing to mask
  }

  std::vector<PixelInterval> own, front;
  bool ok = true;
  if (position >= 0)
  {
    CoveredIntervals(image.Color.data(), image.Begin, image.End, own);
    ok = DirectCoverageScan(comm, rankAt, position, own, image.Width, image.Height, front, stats);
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
