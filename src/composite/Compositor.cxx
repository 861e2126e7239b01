#include "Compositor.h"

#include "BisectionExchange.h"
#include "CompositeMessage.h"
#include "DirectExchange.h"
#include "ReductionSchedule.h"
#include "SwapExchange.h"
#include "TreeExchange.h"

#include <algorithm>
#include <climits>
#include <sstream>

namespace paraviz
{

namespace
{

bool ValidateLayout(MPI_Comm comm, const Decomposition& d, const CompositeLayout& layout,
                    CompositeMode mode, const SubImage& image, std::string& why)
{
  int size = 0;
  MPI_Comm_size(comm, &size);
  std::ostringstream msg;
  if (!d.IsValid())
  {
    msg << "invalid decomposition: " << d.GetError();
  }
  else if (d.GetNumberOfBoxes() != size)
  {
    msg << "the decomposition has " << d.GetNumberOfBoxes() << " boxes (" << d.Describe()
        << ") but the communicator has " << size
        << " ranks; ParaViz needs exactly one box per rank";
  }
  else if (!layout.BoxOfRank.empty() && static_cast<int>(layout.BoxOfRank.size()) != size)
  {
    msg << "BoxOfRank has " << layout.BoxOfRank.size() << " entries for " << size << " ranks";
  }
  else if (layout.Root < 0 || layout.Root >= size)
  {
    msg << "root rank " << layout.Root << " is not in the communicator (size " << size << ")";
  }
  else if (image.Width <= 0 || image.Height <= 0 ||
           static_cast<int>(image.Color.size()) != image.NumberOfPixels())
  {
    msg << "the sub-image is " << image.Width << "x" << image.Height << " with "
        << image.Color.size() << " color values";
  }
  else if (mode == CompositeMode::ZBuffer && image.Depth.size() != image.Color.size())
  {
    msg << "the Z-buffer compositor needs a depth value per pixel";
  }
  else if (mode == CompositeMode::ZBuffer && image.Blend)
  {
    msg << "the Z-buffer compositor cannot blend translucent sub-images (one depth per pixel "
           "does not order the layers behind it); use the ParaViz compositor";
  }
  else if (!layout.BoxOfRank.empty())
  {
    std::vector<char> seen(size, 0);
    for (int r = 0; r < size; ++r)
    {
      const int b = layout.BoxOfRank[r];
      if (b < 0 || b >= size || seen[b])
      {
        msg << "BoxOfRank is not a one-to-one map of ranks onto boxes (rank " << r << " -> box "
            << b << ")";
        break;
      }
      seen[b] = 1;
    }
  }
  why = msg.str();
  return why.empty();
}

/**
 * Who has anything to show this frame (a byte per rank, one MPI_Allgather), by box. Counted as
 * what it delivers: this rank's byte reaches the P-1 others, and P-1 bytes reach it (so totals
 * sent and received agree). One collective, counted as one message.
 */
std::vector<char> GatherActiveBoxes(MPI_Comm comm, const CompositeLayout& layout,
                                    const SubImage& image, FrameStats& stats)
{
  int size = 0;
  MPI_Comm_size(comm, &size);
  const double t = MPI_Wtime();
  std::vector<char> byRank(size), active(size);
  const char mine = image.IsEmpty() ? 0 : 1;
  MPI_Allgather(&mine, 1, MPI_CHAR, byRank.data(), 1, MPI_CHAR, comm);
  for (int r = 0; r < size; ++r)
  {
    active[layout.BoxOfRank.empty() ? r : layout.BoxOfRank[r]] = byRank[r];
  }
  stats.ExchangeSeconds += MPI_Wtime() - t;
  stats.MessagesSent += 1;
  stats.BytesSent += static_cast<std::uint64_t>(size - 1);
  stats.BytesReceived += static_cast<std::uint64_t>(size - 1);
  return active;
}

} // namespace

CompositeExchange ChooseExchange(CompositeMode mode, int ranks, int activeRanks, long long pixels)
{
  if (ranks < 4)
  {
    return CompositeExchange::Tree;
  }
  if (mode == CompositeMode::ParaViz)
  {
    return CompositeExchange::Direct;
  }
  const bool allActive = activeRanks >= ranks;
  const bool bigPieces = pixels >= 4096LL * ranks;
  return allActive && bigPieces ? CompositeExchange::Swap : CompositeExchange::Tree;
}

bool Composite(CompositeMode mode, MPI_Comm comm, const Decomposition& decomposition,
               const CompositeLayout& layout, const Viewpoint& viewpoint, SubImage& image,
               FrameStats& stats, std::string* error)
{
  const double start = MPI_Wtime();
  stats.ResetCompositor();

  std::string why;
  if (!ValidateLayout(comm, decomposition, layout, mode, image, why))
  {
    if (error)
    {
      *error = "ParaViz compositor: " + why;
    }
    return false;
  }

  int me = 0, size = 0;
  MPI_Comm_rank(comm, &me);
  MPI_Comm_size(comm, &size);
  const int myBox = layout.BoxOfRank.empty() ? me : layout.BoxOfRank[me];

  double t = MPI_Wtime();
  image.ComputeSpan();
  stats.SpanSeconds = MPI_Wtime() - t;

  // A bisection has no grid lines to fold along: its tree exchange (BisectionExchange.h)
  // serves Tree and Swap; the direct exchange needs only the order.
  const bool grid = decomposition.IsGrid();
  const auto onGrid = [grid](CompositeExchange e)
  { return !grid && e == CompositeExchange::Swap ? CompositeExchange::Tree : e; };
  CompositeExchange exchange = layout.Exchange;
  if (exchange == CompositeExchange::Direct && mode == CompositeMode::ZBuffer)
  {
    exchange = CompositeExchange::Swap; // depth images cannot be masked by coverage
  }
  if (exchange == CompositeExchange::Auto && mode == CompositeMode::ParaViz)
  {
    // The rule does not look at the active ranks in ParaViz mode: decide now, so that the
    // direct exchange can gather the activity itself (with each rank's covered rectangle).
    exchange = ChooseExchange(mode, size, size, image.NumberOfPixels());
  }
  exchange = onGrid(exchange);
  // Who has anything to show this frame, so that idle ranks stay out of the tree and the direct
  // exchange (the swap keeps them in, so it needs the flags only to choose). The direct
  // exchange gathers it itself, with the rectangles its masks are cut to.
  std::vector<char> active;
  const bool skipEmpty = layout.SkipEmpty && size > 1;
  if (skipEmpty && exchange != CompositeExchange::Swap && exchange != CompositeExchange::Direct)
  {
    active = GatherActiveBoxes(comm, layout, image, stats);
  }
  const long long activeCount =
    active.empty() ? size : std::count(active.begin(), active.end(), static_cast<char>(1));
  if (exchange == CompositeExchange::Auto)
  {
    exchange =
      onGrid(ChooseExchange(mode, size, static_cast<int>(activeCount), image.NumberOfPixels()));
  }
  stats.Exchange = static_cast<int>(exchange);

  // The box order, for what needs it: the direct exchange and a bisection (the grid's tree and
  // swap use the viewer cell).
  const std::vector<int> frontToBack = !grid || exchange == CompositeExchange::Direct
    ? FrontToBackBoxes(decomposition, viewpoint)
    : std::vector<int>();
  const std::array<int, 3> viewer =
    grid ? ViewerCell(decomposition, viewpoint) : std::array<int, 3>{};
  stats.VisibilityRank = grid
    ? VisibilityRank(decomposition.BoxCoords(myBox), viewer)
    : static_cast<int>(std::find(frontToBack.begin(), frontToBack.end(), myBox) -
                       frontToBack.begin());
  const std::vector<char>* activeMask = active.empty() ? nullptr : &active;
  std::ostringstream problems;
  bool ok = false;
  switch (exchange)
  {
    case CompositeExchange::Swap:
      ok = CompositeBySwap(mode, comm, decomposition, layout, viewer, image, stats, problems);
      break;
    case CompositeExchange::Direct:
      ok = CompositeByDirectSend(comm, frontToBack, layout, skipEmpty, image, stats, problems);
      break;
    default:
      ok = grid ? CompositeByTree(mode, comm, decomposition, layout, viewer, activeMask, image,
                                  stats, problems)
                : CompositeByBisection(mode, comm, decomposition, layout, frontToBack, activeMask,
                                       image, stats, problems);
  }

  stats.CompositeSeconds = MPI_Wtime() - start;
  if (!ok && error)
  {
    *error = "ParaViz compositor: " + problems.str();
  }
  return ok;
}

} // namespace paraviz
