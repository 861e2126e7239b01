#include "Compositor.h"

#include "ReductionSchedule.h"

#include <algorithm>
#include <climits>
#include <cstring>
#include <sstream>

namespace paraviz
{

namespace
{
/// CompositeModeName() and ParseCompositeMode(), indexed by the enum value.
const char* const CompositeModeNames[NumberOfCompositeModes] = { "ParaViz", "ZBuffer" };
}

const char* CompositeModeName(CompositeMode mode)
{
  const int i = static_cast<int>(mode);
  return i >= 0 && i < NumberOfCompositeModes ? CompositeModeNames[i] : "unknown";
}

bool ParseCompositeMode(const std::string& name, CompositeMode& mode)
{
  for (int i = 0; i < NumberOfCompositeModes; ++i)
  {
    if (name == CompositeModeNames[i])
    {
      mode = static_cast<CompositeMode>(i);
      return true;
    }
  }
  return false;
}

const char* SpanEncodingName(SpanEncoding encoding)
{
  return encoding == SpanEncoding::Runs ? "runs" : "span";
}

namespace
{
// Tags of the compositor's point-to-point messages.
const int ReduceTag = 0x5056;
const int FinalTag = 0x5057;

/**
 * Every message is one MPI message: this header, then the color span, then (ZBuffer only) the
 * depth span. Eight ints keep the pixel payload 8-byte aligned in the receive buffer.
 */
struct Header
{
  int VisibilityRank; ///< of the sender's group (GroupRank)
  int Begin;
  int End;
  int Width;
  int Height;
  int HasDepth;
  int HullEnd;  ///< last index along the step's axis that the sender's group covers
  int Encoding; ///< SpanEncoding of the payload
};
static_assert(sizeof(Header) == 32, "header must stay 32 bytes");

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
    msg << "the grid has " << d.GetNumberOfBoxes() << " boxes (" << d.GetDims()[0] << "x"
        << d.GetDims()[1] << "x" << d.GetDims()[2] << ") but the communicator has " << size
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
 * Sends image's span [Begin, End) with its header as one message.
 *
 * Span encoding: the span's pixels as they are (then its depths, when withDepth), sent with a
 * struct datatype over absolute addresses, so nothing is copied.
 * Runs encoding: only the non-empty pixels, as runs "skip, count, count colors[, count depths]"
 * packed behind the header in `scratch` (the empty pixels inside the span are never sent).
 */
void SendSpan(MPI_Comm comm, int dest, int tag, const SubImage& image, int visibilityRank,
  int hullEnd, bool withDepth, SpanEncoding encoding, std::vector<uint32_t>& scratch,
  FrameStats& stats)
{
  Header h{ visibilityRank, image.Begin, image.End, image.Width, image.Height, withDepth ? 1 : 0,
    hullEnd, static_cast<int>(encoding) };
  const int n = image.End - image.Begin;
  if (encoding == SpanEncoding::Runs)
  {
    const size_t headerWords = sizeof(Header) / sizeof(uint32_t);
    // Worst case: alternating pixels, (skip, count, color[, depth]) per pixel.
    scratch.resize(headerWords + static_cast<size_t>(n) * (withDepth ? 4 : 3) / 2 + 4);
    std::memcpy(scratch.data(), &h, sizeof(Header));
    size_t w = headerWords;
    const uint32_t* color = image.Color.data();
    const float* depth = withDepth ? image.Depth.data() : nullptr;
    int p = image.Begin;
    while (p < image.End)
    {
      int s = p;
      while (s < image.End && IsEmptyPixel(color[s]))
      {
        ++s;
      }
      if (s == image.End)
      {
        break;
      }
      int e = s + 1;
      while (e < image.End && !IsEmptyPixel(color[e]))
      {
        ++e;
      }
      scratch[w++] = static_cast<uint32_t>(s - p);
      scratch[w++] = static_cast<uint32_t>(e - s);
      std::memcpy(scratch.data() + w, color + s, (e - s) * sizeof(uint32_t));
      w += e - s;
      if (depth)
      {
        std::memcpy(scratch.data() + w, depth + s, (e - s) * sizeof(float));
        w += e - s;
      }
      p = e;
    }
    const int bytes = static_cast<int>(w * sizeof(uint32_t));
    MPI_Send(scratch.data(), bytes, MPI_BYTE, dest, tag, comm);
    stats.MessagesSent += 1;
    stats.BytesSent += static_cast<std::uint64_t>(bytes);
    return;
  }
  // A struct datatype over absolute addresses sends header + spans without packing a copy.
  int lengths[3] = { static_cast<int>(sizeof(Header)), 0, 0 };
  MPI_Aint displs[3];
  MPI_Datatype types[3] = { MPI_BYTE, MPI_BYTE, MPI_BYTE };
  MPI_Get_address(&h, &displs[0]);
  int parts = 1;
  if (n > 0)
  {
    lengths[1] = n * static_cast<int>(sizeof(uint32_t));
    MPI_Get_address(image.Color.data() + image.Begin, &displs[1]);
    parts = 2;
    if (withDepth)
    {
      lengths[2] = n * static_cast<int>(sizeof(float));
      MPI_Get_address(image.Depth.data() + image.Begin, &displs[2]);
      parts = 3;
    }
  }
  MPI_Datatype message;
  MPI_Type_create_struct(parts, lengths, displs, types, &message);
  MPI_Type_commit(&message);
  MPI_Send(MPI_BOTTOM, 1, message, dest, tag, comm);
  MPI_Type_free(&message);
  stats.MessagesSent += 1;
  for (int p = 0; p < parts; ++p)
  {
    stats.BytesSent += static_cast<std::uint64_t>(lengths[p]);
  }
}

/// Receives one message into buffer; returns its header (payload follows it) or nullptr when
/// the message is too short to hold one.
const Header* ReceiveSpan(
  MPI_Comm comm, int source, int tag, std::vector<uint32_t>& buffer, int& bytes, FrameStats& stats)
{
  MPI_Status status;
  MPI_Probe(source, tag, comm, &status);
  MPI_Get_count(&status, MPI_BYTE, &bytes);
  buffer.resize(static_cast<size_t>(bytes) / sizeof(uint32_t) + 1);
  MPI_Recv(buffer.data(), bytes, MPI_BYTE, source, tag, comm, MPI_STATUS_IGNORE);
  stats.BytesReceived += static_cast<std::uint64_t>(bytes);
  return bytes >= static_cast<int>(sizeof(Header)) ? reinterpret_cast<const Header*>(buffer.data())
                                                   : nullptr;
}

/**
 * Integrates a received message into `image`: Table 3 with the two group ranks (ParaViz) or the
 * depth test (ZBuffer), over the whole span or run by run. Returns the number of received pixels
 * integrated, or -1 when the payload does not match its header (nothing is read out of bounds).
 */
long long IntegrateMessage(SubImage& image, const Header& h, const uint32_t* payload,
  size_t payloadWords, bool withDepth, int localRank)
{
  const long long n = static_cast<long long>(h.End) - h.Begin;
  if (n <= 0)
  {
    return payloadWords == 0 ? 0 : -1;
  }
  auto integrate = [&](const uint32_t* color, int begin, int end) {
    if (withDepth)
    {
      const auto* depth = reinterpret_cast<const float*>(color + (end - begin));
      IntegrateByDepth(image, color, depth, begin, end);
    }
    else
    {
      IntegrateByRank(image, localRank, color, begin, end, h.VisibilityRank);
    }
  };
  const size_t perPixel = withDepth ? 2 : 1;
  if (h.Encoding == static_cast<int>(SpanEncoding::Span))
  {
    if (payloadWords != static_cast<size_t>(n) * perPixel)
    {
      return -1;
    }
    if (withDepth)
    {
      // Span layout is all colors then all depths: one call covers it.
      IntegrateByDepth(image, payload, reinterpret_cast<const float*>(payload + n), h.Begin, h.End);
    }
    else
    {
      integrate(payload, h.Begin, h.End);
    }
    return n;
  }
  long long merged = 0;
  size_t w = 0;
  long long pos = h.Begin;
  while (w < payloadWords)
  {
    if (w + 2 > payloadWords)
    {
      return -1;
    }
    pos += payload[w];
    const long long count = payload[w + 1];
    w += 2;
    if (count <= 0 || pos + count > h.End || w + count * perPixel > payloadWords)
    {
      return -1;
    }
    integrate(payload + w, static_cast<int>(pos), static_cast<int>(pos + count));
    w += count * perPixel;
    pos += count;
    merged += count;
  }
  return merged;
}

/**
 * The visibility rank of a partially merged group (the paper's Table 3 "min" rule, made exact
 * when idle boxes are left out). A group that takes part in a step on `axis` covers the whole
 * grid on the axes already reduced, the index interval [coords[axis], hullEnd] on `axis`, and
 * its own coordinates on the axes still to come. Its rank is the Manhattan distance from the
 * viewer cell to that block. With every box active this equals the minimum of the members'
 * ranks; with idle boxes it still counts the idle ones the group spans, which keeps every merge
 * of two contiguous groups in front-to-back order (the minimum over active members alone does
 * not: see the "idle-row-of-the-eye" case of the MPI test).
 */
int GroupRank(const std::array<int, 3>& dims, const std::array<int, 3>& viewer,
  const std::array<int, 3>& coords, int axis, int hullEnd)
{
  auto distance = [](int e, int lo, int hi) { return std::max(0, std::max(lo - e, e - hi)); };
  int rank = 0;
  for (int a = 0; a < 3; ++a)
  {
    if (a < axis)
    {
      rank += distance(viewer[a], 0, dims[a] - 1);
    }
    else if (a == axis)
    {
      rank += distance(viewer[a], coords[a], hullEnd);
    }
    else
    {
      rank += distance(viewer[a], coords[a], coords[a]);
    }
  }
  return rank;
}

/**
 * Collective: which boxes have a non-empty sub-image this frame (one MPI_Allgather of a byte
 * per rank), indexed by box. Adds the exchange to `stats`.
 */
std::vector<char> GatherActiveBoxes(
  MPI_Comm comm, const CompositeLayout& layout, const SubImage& image, FrameStats& stats)
{
  int size = 0;
  MPI_Comm_size(comm, &size);
  const double t = MPI_Wtime();
  std::vector<char> byRank(size);
  const char mine = image.IsEmpty() ? 0 : 1;
  MPI_Allgather(&mine, 1, MPI_CHAR, byRank.data(), 1, MPI_CHAR, comm);
  std::vector<char> active(size);
  for (int r = 0; r < size; ++r)
  {
    active[layout.BoxOfRank.empty() ? r : layout.BoxOfRank[r]] = byRank[r];
  }
  stats.ExchangeSeconds += MPI_Wtime() - t;
  // Counted as what it delivers: this rank's byte reaches the P-1 others, and P-1 bytes
  // reach it (so totals sent and received agree). One collective, counted as one message.
  stats.MessagesSent += 1;
  stats.BytesSent += static_cast<std::uint64_t>(size - 1);
  stats.BytesReceived += static_cast<std::uint64_t>(size - 1);
  return active;
}

} // namespace

bool Composite(CompositeMode mode, MPI_Comm comm, const Decomposition& decomposition,
  const CompositeLayout& layout, const Viewpoint& viewpoint, SubImage& image, FrameStats& stats,
  std::string* error)
{
  const double start = MPI_Wtime();
  const double render = stats.RenderSeconds;
  const double wait = stats.WaitSeconds;
  stats.Reset();
  stats.RenderSeconds = render;
  stats.WaitSeconds = wait;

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
  std::vector<int> rankOfBox(size);
  for (int r = 0; r < size; ++r)
  {
    rankOfBox[layout.BoxOfRank.empty() ? r : layout.BoxOfRank[r]] = r;
  }
  const int myBox = layout.BoxOfRank.empty() ? me : layout.BoxOfRank[me];
  const bool withDepth = mode == CompositeMode::ZBuffer;

  double t = MPI_Wtime();
  image.ComputeSpan();
  stats.SpanSeconds = MPI_Wtime() - t;

  // Who has anything to show this frame (a byte per rank), so that idle ranks stay out.
  std::vector<char> active;
  if (layout.SkipEmpty && size > 1)
  {
    active = GatherActiveBoxes(comm, layout, image, stats);
  }
  const std::vector<char>* activeMask = active.empty() ? nullptr : &active;

  const auto& dims = decomposition.GetDims();
  const auto viewer = ViewerCell(decomposition, viewpoint);
  const auto coords = decomposition.BoxCoords(myBox);
  stats.VisibilityRank = VisibilityRank(coords, viewer);
  // The group this rank holds: along the current axis it spans [coords[axis], hullEnd].
  int axis = 0;
  int hullEnd = coords[0];

  // Message buffers, kept between frames (no page faults for fresh allocations every frame).
  static thread_local std::vector<uint32_t> buffer, scratch;
  const SpanEncoding encoding = layout.Encoding;
  bool ok = true;
  std::ostringstream problems;
  for (const ReductionStep& step : ReductionSchedule(decomposition.GetDims(), myBox, activeMask))
  {
    ++stats.Steps;
    const int partner = rankOfBox[step.Partner];
    if (step.Axis != axis)
    {
      axis = step.Axis;
      hullEnd = coords[axis];
    }
    const int R = GroupRank(dims, viewer, coords, axis, hullEnd);
    if (step.Type == ReductionStep::Send)
    {
      t = MPI_Wtime();
      SendSpan(comm, partner, ReduceTag, image, R, hullEnd, withDepth, encoding, scratch, stats);
      stats.ExchangeSeconds += MPI_Wtime() - t;
      continue;
    }
    t = MPI_Wtime();
    int bytes = 0;
    const Header* h = ReceiveSpan(comm, partner, ReduceTag, buffer, bytes, stats);
    stats.ExchangeSeconds += MPI_Wtime() - t;
    long long merged = -1;
    if (h && h->Width == image.Width && h->Height == image.Height &&
      (h->HasDepth != 0) == withDepth && h->Begin >= 0 && h->End <= image.NumberOfPixels())
    {
      hullEnd = std::max(hullEnd, h->HullEnd);
      t = MPI_Wtime();
      merged = IntegrateMessage(image, *h, buffer.data() + sizeof(Header) / sizeof(uint32_t),
        (bytes - sizeof(Header)) / sizeof(uint32_t), withDepth, R);
      stats.MergeSeconds += MPI_Wtime() - t;
    }
    if (merged < 0)
    {
      ok = false;
      problems << "rank " << partner << " sent a sub-image that does not match this rank's "
               << image.Width << "x" << image.Height << " image; ";
      continue;
    }
    stats.PixelsMerged += static_cast<std::uint64_t>(merged);
  }

  // The merged image ends on the first active box; hand it to the root if that is elsewhere.
  const int holderBox = ReductionRoot(decomposition.GetDims(), activeMask);
  const int holder = holderBox < 0 ? -1 : rankOfBox[holderBox];
  if (holder != layout.Root)
  {
    t = MPI_Wtime();
    if (me == holder)
    {
      SendSpan(comm, layout.Root, FinalTag, image, 0, 0, withDepth, encoding, scratch, stats);
    }
    else if (me == layout.Root)
    {
      image.Clear();
      if (holder >= 0)
      {
        int bytes = 0;
        const Header* h = ReceiveSpan(comm, holder, FinalTag, buffer, bytes, stats);
        // Into the cleared image everything received wins: the local rank is "behind all".
        const long long copied =
          (h && h->Width == image.Width && h->Height == image.Height && h->Begin >= 0 &&
            h->End <= image.NumberOfPixels() && (h->HasDepth != 0) == withDepth)
          ? IntegrateMessage(image, *h, buffer.data() + sizeof(Header) / sizeof(uint32_t),
              (bytes - sizeof(Header)) / sizeof(uint32_t), withDepth, INT_MAX)
          : -1;
        if (copied < 0)
        {
          ok = false;
          problems << "the final image from rank " << holder << " does not match; ";
        }
      }
    }
    stats.ExchangeSeconds += MPI_Wtime() - t;
  }

  stats.CompositeSeconds = MPI_Wtime() - start;
  if (!ok && error)
  {
    *error = "ParaViz compositor: " + problems.str();
  }
  return ok;
}

} // namespace paraviz
