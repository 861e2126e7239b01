#include "CompositeMessage.h"

#include <algorithm>
#include <climits>
#include <cstring>

namespace paraviz
{
namespace message
{
namespace
{

const size_t HeaderWords = sizeof(Header) / sizeof(uint32_t);

/// Header::HasDepth of a pixel message: bit 0 depths, bit 1 blended pixels.
int PixelKind(const PixelMessage& what, const SubImage& image)
{
  return (what.WithDepth ? 1 : 0) | (image.Blend ? 2 : 0);
}

/// [begin, end) clipped to the image's span and trimmed to its first/last non-empty pixel.
void ClipToContent(const SubImage& image, int& begin, int& end)
{
  begin = std::max(begin, image.Begin);
  end = std::min(end, image.End);
  begin = NextPixelOfKind(image.Color.data(), begin, end, true);
  while (end > begin && IsEmptyPixel(image.Color[end - 1]))
  {
    --end;
  }
  if (begin >= end)
  {
    begin = end = 0;
  }
}

/// Appends one run "skip, count, colors[, depths]" of pixels [s, e) at word w of scratch.
void AppendRun(const SubImage& image, bool withDepth, int previousEnd, int s, int e,
               std::vector<uint32_t>& scratch, size_t& w)
{
  scratch[w++] = static_cast<uint32_t>(s - previousEnd);
  scratch[w++] = static_cast<uint32_t>(e - s);
  std::memcpy(scratch.data() + w, image.Color.data() + s, (e - s) * sizeof(uint32_t));
  w += e - s;
  if (withDepth)
  {
    std::memcpy(scratch.data() + w, image.Depth.data() + s, (e - s) * sizeof(float));
    w += e - s;
  }
}

/**
 * Packs the runs of [begin, end) less `covered` behind the header already in scratch. With
 * everyNonEmpty only non-empty pixels travel; otherwise every pixel of an uncovered interval.
 * Returns the number of words; *pixels gets the number of pixels packed.
 */
size_t PackRuns(const SubImage& image, int begin, int end,
                const std::vector<PixelInterval>* covered, bool onlyNonEmpty, bool withDepth,
                std::vector<uint32_t>& scratch, std::uint64_t& pixels)
{
  // Worst case: alternating pixels, (skip, count, color[, depth]) per pixel.
  const size_t n = static_cast<size_t>(std::max(end - begin, 0));
  const size_t most = HeaderWords + n * (withDepth ? 4 : 3) / 2 + 4;
  if (scratch.size() < most)
  {
    scratch.resize(most); // grown only: a resize up fills the new words with zeros
  }
  size_t w = HeaderWords;
  int previousEnd = begin;
  const std::vector<PixelInterval> none;
  for (const PixelInterval& u : UncoveredIntervals(begin, end, covered ? *covered : none))
  {
    int p = u.first;
    while (p < u.second)
    {
      const int s = onlyNonEmpty ? NextPixelOfKind(image.Color.data(), p, u.second, true) : p;
      if (s == u.second)
      {
        break;
      }
      const int e =
        onlyNonEmpty ? NextPixelOfKind(image.Color.data(), s + 1, u.second, false) : u.second;
      AppendRun(image, withDepth, previousEnd, s, e, scratch, w);
      pixels += static_cast<std::uint64_t>(e - s);
      previousEnd = p = e;
    }
  }
  return w;
}

/// Sends [begin, end) of the span encoding without copying (header + colors + depths).
void SendSpanInPlace(MPI_Comm comm, int dest, int tag, const SubImage& image, const Header& h,
                     FrameStats& stats)
{
  const int n = h.End - h.Begin;
  int lengths[3] = { static_cast<int>(sizeof(Header)), 0, 0 };
  MPI_Aint displs[3];
  MPI_Datatype types[3] = { MPI_BYTE, MPI_BYTE, MPI_BYTE };
  MPI_Get_address(&h, &displs[0]);
  int parts = 1;
  if (n > 0)
  {
    lengths[1] = n * static_cast<int>(sizeof(uint32_t));
    MPI_Get_address(image.Color.data() + h.Begin, &displs[1]);
    parts = 2;
    if (h.HasDepth & 1)
    {
      lengths[2] = n * static_cast<int>(sizeof(float));
      MPI_Get_address(image.Depth.data() + h.Begin, &displs[2]);
      parts = 3;
    }
  }
  MPI_Datatype message;
  MPI_Type_create_struct(parts, lengths, displs, types, &message);
  MPI_Type_commit(&message);
  MPI_Send(MPI_BOTTOM, 1, message, dest, tag, comm);
  MPI_Type_free(&message);
  stats.MessagesSent += 1;
  stats.PixelsSent += static_cast<std::uint64_t>(n);
  for (int p = 0; p < parts; ++p)
  {
    stats.BytesSent += static_cast<std::uint64_t>(lengths[p]);
  }
}

/// Sends `bytes` bytes of data (blocking, or MPI_Isend with request) and counts them.
void SendBytes(MPI_Comm comm, int dest, int tag, const void* data, int bytes, FrameStats& stats,
               MPI_Request* request)
{
  if (request)
  {
    MPI_Isend(data, bytes, MPI_BYTE, dest, tag, comm, request);
  }
  else
  {
    MPI_Send(data, bytes, MPI_BYTE, dest, tag, comm);
  }
  stats.MessagesSent += 1;
  stats.BytesSent += static_cast<std::uint64_t>(bytes);
}

/// Sends words of scratch (blocking, or MPI_Isend with request) and counts them.
void SendPacked(MPI_Comm comm, int dest, int tag, const std::vector<uint32_t>& scratch,
                size_t words, FrameStats& stats, MPI_Request* request)
{
  SendBytes(comm, dest, tag, scratch.data(), static_cast<int>(words * sizeof(uint32_t)), stats,
            request);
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
  auto integrate = [&](const uint32_t* color, const float* depth, int begin, int end)
  {
    if (withDepth)
    {
      IntegrateByDepth(image, color, depth, begin, end);
    }
    else
    {
      IntegrateByRank(image, localRank, color, begin, end, h.VisibilityRank);
    }
  };
  const size_t perPixel = withDepth ? 2 : 1;
  if (h.Encoding == 0)
  {
    if (payloadWords != static_cast<size_t>(n) * perPixel)
    {
      return -1;
    }
    // Span layout is all colors then all depths: one call covers it.
    integrate(payload, reinterpret_cast<const float*>(payload + n), h.Begin, h.End);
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
    integrate(payload + w, reinterpret_cast<const float*>(payload + w + count),
              static_cast<int>(pos), static_cast<int>(pos + count));
    w += count * perPixel;
    pos += count;
    merged += count;
  }
  return merged;
}

} // namespace

void SendPixels(MPI_Comm comm, int dest, int tag, const SubImage& image, int begin, int end,
                const std::vector<PixelInterval>* covered, const PixelMessage& what,
                std::vector<uint32_t>& scratch, FrameStats& stats, MPI_Request* request)
{
  ClipToContent(image, begin, end);
  const bool runs = what.Encoding != 0 || covered != nullptr;
  Header h{ what.VisibilityRank,    begin,        end,         image.Width, image.Height,
            PixelKind(what, image), what.HullEnd, runs ? 1 : 0 };
  if (!runs && !request)
  {
    SendSpanInPlace(comm, dest, tag, image, h, stats);
    return;
  }
  size_t words = 0;
  if (runs)
  {
    words = PackRuns(image, begin, end, covered, what.Encoding != 0, what.WithDepth, scratch,
                     stats.PixelsSent);
  }
  else
  {
    const size_t n = static_cast<size_t>(end - begin);
    scratch.resize(HeaderWords + n * (what.WithDepth ? 2 : 1));
    std::memcpy(scratch.data() + HeaderWords, image.Color.data() + begin, n * sizeof(uint32_t));
    if (what.WithDepth)
    {
      std::memcpy(scratch.data() + HeaderWords + n, image.Depth.data() + begin, n * sizeof(float));
    }
    words = scratch.size();
    stats.PixelsSent += n;
  }
  std::memcpy(scratch.data(), &h, sizeof(Header));
  SendPacked(comm, dest, tag, scratch, words, stats, request);
}

void SendPixelRuns(MPI_Comm comm, int dest, int tag, const SubImage& image,
                   const std::vector<PixelInterval>& runs, const PixelMessage& what,
                   std::vector<uint32_t>& scratch, FrameStats& stats)
{
  const int begin = runs.empty() ? 0 : runs.front().first;
  const int end = runs.empty() ? 0 : runs.back().second;
  const Header h{ what.VisibilityRank,    begin,        end, image.Width, image.Height,
                  PixelKind(what, image), what.HullEnd, 1 };
  size_t words = HeaderWords;
  for (const PixelInterval& u : runs)
  {
    words += 2 + static_cast<size_t>(u.second - u.first) * (what.WithDepth ? 2 : 1);
  }
  if (scratch.size() < words)
  {
    scratch.resize(words);
  }
  size_t w = HeaderWords;
  int previousEnd = begin;
  for (const PixelInterval& u : runs)
  {
    AppendRun(image, what.WithDepth, previousEnd, u.first, u.second, scratch, w);
    stats.PixelsSent += static_cast<std::uint64_t>(u.second - u.first);
    previousEnd = u.second;
  }
  std::memcpy(scratch.data(), &h, sizeof(Header));
  SendPacked(comm, dest, tag, scratch, w, stats, nullptr);
}

const Header* ReceiveMessage(MPI_Comm comm, int source, int tag, std::vector<uint32_t>& buffer,
                             int& bytes, FrameStats& stats, bool final)
{
  MPI_Status status;
  MPI_Probe(source, tag, comm, &status);
  MPI_Get_count(&status, MPI_BYTE, &bytes);
  buffer.resize(static_cast<size_t>(bytes) / sizeof(uint32_t) + 1);
  MPI_Recv(buffer.data(), bytes, MPI_BYTE, status.MPI_SOURCE, tag, comm, MPI_STATUS_IGNORE);
  stats.BytesReceived += static_cast<std::uint64_t>(bytes);
  if (final)
  {
    stats.FinalBytesReceived += static_cast<std::uint64_t>(bytes);
  }
  return bytes >= static_cast<int>(sizeof(Header)) ? reinterpret_cast<const Header*>(buffer.data())
                                                   : nullptr;
}

bool ReceiveAndIntegrate(MPI_Comm comm, int source, int tag, SubImage& image, bool withDepth,
                         int localRank, std::vector<uint32_t>& buffer, FrameStats& stats,
                         int* hullEnd, bool final)
{
  const double t0 = MPI_Wtime();
  int bytes = 0;
  const Header* h = ReceiveMessage(comm, source, tag, buffer, bytes, stats, final);
  const double t1 = MPI_Wtime();
  stats.ExchangeSeconds += t1 - t0;
  if (!h || h->Width != image.Width || h->Height != image.Height ||
      (h->HasDepth & 1) != (withDepth ? 1 : 0) || ((h->HasDepth & 2) != 0) != image.Blend ||
      h->Begin < 0 || h->End > image.NumberOfPixels())
  {
    return false;
  }
  if (hullEnd)
  {
    *hullEnd = h->HullEnd;
  }
  const long long merged =
    IntegrateMessage(image, *h, buffer.data() + HeaderWords,
                     (bytes - sizeof(Header)) / sizeof(uint32_t), withDepth, localRank);
  stats.MergeSeconds += MPI_Wtime() - t1;
  if (merged < 0)
  {
    return false;
  }
  stats.PixelsMerged += static_cast<std::uint64_t>(merged);
  return true;
}

namespace
{

/**
 * Sends a mask message: scratch holds the header words, then the mask's run lengths as words;
 * they travel as varints (PackVarints) right behind the 32-byte header. Counted as a mask.
 */
void SendMask(MPI_Comm comm, int dest, std::vector<uint32_t>& scratch, FrameStats& stats,
              MPI_Request* request)
{
  static thread_local std::vector<uint8_t> packed;
  packed.assign(reinterpret_cast<const uint8_t*>(scratch.data()),
                reinterpret_cast<const uint8_t*>(scratch.data() + HeaderWords));
  PackVarints(scratch.data() + HeaderWords, scratch.size() - HeaderWords, packed);
  scratch.resize((packed.size() + sizeof(uint32_t) - 1) / sizeof(uint32_t));
  std::memcpy(scratch.data(), packed.data(), packed.size());
  const int bytes = static_cast<int>(packed.size());
  SendBytes(comm, dest, MaskTag, scratch.data(), bytes, stats, request);
  stats.MaskMessagesSent += 1;
  stats.MaskBytesSent += static_cast<std::uint64_t>(bytes);
}

} // namespace

void SendCoverage(MPI_Comm comm, int dest, const SubImage& image, int begin, int end, bool covers,
                  std::vector<uint32_t>& scratch, FrameStats& stats)
{
  const double t0 = MPI_Wtime();
  begin = std::max(begin, image.Begin);
  end = std::min(end, image.End);
  if (!covers || begin >= end)
  {
    begin = end = 0;
  }
  Header h{ 0, begin, end, image.Width, image.Height, 0, 0, 2 };
  scratch.resize(HeaderWords);
  EncodeCoverage(image.Color.data(), begin, end, scratch, image.HidingAlpha());
  std::memcpy(scratch.data(), &h, sizeof(Header));
  SendMask(comm, dest, scratch, stats, nullptr);
  stats.ExchangeSeconds += MPI_Wtime() - t0;
}

void SendIntervals(MPI_Comm comm, int dest, const std::vector<PixelInterval>& covered, int width,
                   int height, std::vector<uint32_t>& scratch, FrameStats& stats,
                   MPI_Request* request)
{
  const double t0 = MPI_Wtime();
  const int begin = covered.empty() ? 0 : covered.front().first;
  const int end = covered.empty() ? 0 : covered.back().second;
  Header h{ 0, begin, end, width, height, 0, 0, 2 };
  scratch.resize(HeaderWords);
  EncodeIntervals(covered, scratch);
  std::memcpy(scratch.data(), &h, sizeof(Header));
  SendMask(comm, dest, scratch, stats, request);
  stats.ExchangeSeconds += MPI_Wtime() - t0;
}

bool ReceiveCoverage(MPI_Comm comm, int source, std::vector<uint32_t>& buffer,
                     std::vector<PixelInterval>& covered, FrameStats& stats)
{
  const double t0 = MPI_Wtime();
  int bytes = 0;
  const Header* h = ReceiveMessage(comm, source, MaskTag, buffer, bytes, stats);
  stats.ExchangeSeconds += MPI_Wtime() - t0;
  covered.clear();
  static thread_local std::vector<uint32_t> runs;
  return h && h->Encoding == 2 &&
    UnpackVarints(reinterpret_cast<const uint8_t*>(buffer.data()) + sizeof(Header),
                  static_cast<size_t>(bytes) - sizeof(Header), runs) &&
    DecodeCoverage(runs.data(), runs.size(), h->Begin, h->End, covered);
}

std::vector<int> RankOfBox(const std::vector<int>& boxOfRank, int size)
{
  std::vector<int> rankOfBox(size);
  for (int r = 0; r < size; ++r)
  {
    rankOfBox[boxOfRank.empty() ? r : boxOfRank[r]] = r;
  }
  return rankOfBox;
}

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

ExchangeRanks RanksOf(MPI_Comm comm, const std::vector<int>& boxOfRank)
{
  ExchangeRanks r;
  MPI_Comm_rank(comm, &r.Me);
  MPI_Comm_size(comm, &r.Size);
  r.RankOfBox = RankOfBox(boxOfRank, r.Size);
  r.MyBox = boxOfRank.empty() ? r.Me : boxOfRank[r.Me];
  return r;
}

bool HandOffToRoot(MPI_Comm comm, int holderBox, const std::vector<int>& rankOfBox, int root,
                   bool withDepth, int encoding, SubImage& image, std::vector<uint32_t>& buffer,
                   std::vector<uint32_t>& scratch, FrameStats& stats, std::ostringstream& problems)
{
  const int holder = holderBox < 0 ? -1 : rankOfBox[holderBox];
  int me = 0;
  MPI_Comm_rank(comm, &me);
  if (holder == root)
  {
    return true;
  }
  const double t = MPI_Wtime();
  bool ok = true;
  if (me == holder)
  {
    PixelMessage what{ 0, 0, withDepth, encoding };
    SendPixels(comm, root, FinalTag, image, 0, image.NumberOfPixels(), nullptr, what, scratch,
               stats);
    stats.ExchangeSeconds += MPI_Wtime() - t;
  }
  else if (me == root)
  {
    image.Clear();
    if (holder >= 0)
    {
      ok = ReceiveAndIntegrate(comm, holder, FinalTag, image, withDepth, INT_MAX, buffer, stats,
                               nullptr, true);
    }
  }
  if (!ok)
  {
    problems << "the final image from rank " << holder << " does not match; ";
  }
  return ok;
}

} // namespace message
} // namespace paraviz
