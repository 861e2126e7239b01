#include "CostModel.h"

#include "CoverageMask.h"
#include "DirectExchange.h"
#include "ReductionSchedule.h"
#include "SubImage.h"
#include "SwapSchedule.h"
#include "VisibilityRank.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

namespace paraviz
{
namespace bench
{

bool UnitCosts::Write(const std::string& fileName, std::string* error) const
{
  std::ofstream f(fileName);
  if (!f)
  {
    if (error)
    {
      *error = "cannot write " + fileName;
    }
    return false;
  }
  f.precision(9);
  f << "# paraviz-bench --calibrate: measured unit costs in seconds\n"
    << "latency_s " << this->Latency << "\n"
    << "byte_s " << this->Byte << "\n"
    << "merge_rank_pixel_s " << this->MergeRank << "\n"
    << "merge_depth_pixel_s " << this->MergeDepth << "\n"
    << "span_scan_pixel_s " << this->SpanScan << "\n";
  for (const auto& pp : this->PingPong)
  {
    f << "pingpong " << pp.first << " " << pp.second << "\n";
  }
  f << "# " << this->Source << "\n";
  return static_cast<bool>(f);
}

bool UnitCosts::Read(const std::string& fileName, std::string* error)
{
  std::ifstream f(fileName);
  if (!f)
  {
    if (error)
    {
      *error = "cannot read " + fileName;
    }
    return false;
  }
  std::string key;
  int found = 0;
  std::string line;
  while (std::getline(f, line))
  {
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    std::istringstream s(line);
    double v = 0;
    if (line.compare(0, 9, "pingpong ") == 0)
    {
      double bytes = 0, seconds = 0;
      std::string tag;
      if (s >> tag >> bytes >> seconds && bytes >= 0 && seconds >= 0)
      {
        this->PingPong.emplace_back(bytes, seconds);
      }
      continue;
    }
    if (!(s >> key >> v) || !std::isfinite(v) || v < 0)
    {
      continue;
    }
    if (key == "latency_s")
    {
      this->Latency = v, found |= 1;
    }
    else if (key == "byte_s")
    {
      this->Byte = v, found |= 2;
    }
    else if (key == "merge_rank_pixel_s")
    {
      this->MergeRank = v, found |= 4;
    }
    else if (key == "merge_depth_pixel_s")
    {
      this->MergeDepth = v, found |= 8;
    }
    else if (key == "span_scan_pixel_s")
    {
      this->SpanScan = v, found |= 16;
    }
  }
  if (found != 31)
  {
    if (error)
    {
      *error = fileName +
        " lacks some of latency_s, byte_s, merge_rank_pixel_s, "
        "merge_depth_pixel_s, span_scan_pixel_s";
    }
    return false;
  }
  std::sort(this->PingPong.begin(), this->PingPong.end());
  this->Source = fileName;
  return true;
}

double UnitCosts::MessageSeconds(double bytes) const
{
  const auto& t = this->PingPong;
  if (t.size() < 2)
  {
    return this->Latency + this->Byte * bytes;
  }
  std::size_t i = 1;
  while (i + 1 < t.size() && t[i].first < bytes)
  {
    ++i;
  }
  const double x0 = t[i - 1].first, y0 = t[i - 1].second, x1 = t[i].first, y1 = t[i].second;
  const double y = y0 + (y1 - y0) * (bytes - x0) / (x1 - x0);
  return std::max(y, t.front().second);
}

UnitCosts Calibrate(MPI_Comm comm, const SubImage* front, const SubImage* back)
{
  UnitCosts c;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);

  // ---- ping-pong between ranks 0 and 1 -------------------------------------------------------
  const std::vector<int> sizes{ 0,       1024,    16384,   131072,  524288, 1 << 20,
                                2 << 20, 3 << 20, 4 << 20, 6 << 20, 8 << 20 };
  std::vector<double> oneWay;
  std::vector<char> buffer(8 << 20, 1);
  // Every round trip is timed on its own and the fastest one counts: on a shared, loaded
  // machine most round trips include a context switch that is not the cost of the transfer.
  const int reps = 40;
  for (int bytes : sizes)
  {
    MPI_Barrier(comm);
    double best = HUGE_VAL;
    for (int r = 0; r < reps; ++r)
    {
      const double t0 = MPI_Wtime();
      if (rank == 0)
      {
        MPI_Send(buffer.data(), bytes, MPI_BYTE, 1, 7, comm);
        MPI_Recv(buffer.data(), bytes, MPI_BYTE, 1, 7, comm, MPI_STATUS_IGNORE);
      }
      else if (rank == 1)
      {
        MPI_Recv(buffer.data(), bytes, MPI_BYTE, 0, 7, comm, MPI_STATUS_IGNORE);
        MPI_Send(buffer.data(), bytes, MPI_BYTE, 0, 7, comm);
      }
      best = std::min(best, 0.5 * (MPI_Wtime() - t0));
    }
    oneWay.push_back(best);
    c.PingPong.emplace_back(bytes, best);
  }
  // Least squares t = a + b * s.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(sizes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i)
  {
    const double x = sizes[i], y = oneWay[i];
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  c.Byte = std::max(0.0, (n * sxy - sx * sy) / (n * sxx - sx * sx));
  c.Latency = std::max(0.0, (sy - c.Byte * sx) / n);
  // The zero-byte message is the cleaner latency estimate when the fit's intercept is noisy.
  c.Latency = std::max(c.Latency, oneWay.front());

  // ---- merge and span-scan loops on rank 0, on real rendered sub-images ----------------------
  if (rank == 0 && front && back)
  {
    const int np = front->NumberOfPixels();
    SubImage local;
    const long long n = back->End - back->Begin;
    double rankBest = HUGE_VAL, depthBest = HUGE_VAL, scanBest = HUGE_VAL;
    for (int trial = 0; trial < 6 && n > 0; ++trial)
    {
      // Both branches of Table 3: the local image in front, then behind.
      local = *front;
      double t0 = MPI_Wtime();
      IntegrateByRank(local, trial % 2, back->Color.data() + back->Begin, back->Begin, back->End,
                      1 - trial % 2);
      rankBest = std::min(rankBest, (MPI_Wtime() - t0) / n);
      local = *front;
      t0 = MPI_Wtime();
      IntegrateByDepth(local, back->Color.data() + back->Begin, back->Depth.data() + back->Begin,
                       back->Begin, back->End);
      depthBest = std::min(depthBest, (MPI_Wtime() - t0) / n);
      local.Clear();
      t0 = MPI_Wtime();
      local.ComputeSpan();
      scanBest = std::min(scanBest, (MPI_Wtime() - t0) / np);
    }
    c.MergeRank = rankBest;
    c.MergeDepth = depthBest;
    c.SpanScan = scanBest;
    std::ostringstream s;
    s << "ping-pong ranks 0-1 of " << size << " (one-way s for bytes";
    for (std::size_t i = 0; i < sizes.size(); ++i)
    {
      s << " " << sizes[i] << ":" << oneWay[i];
    }
    s << "); merges of two rendered sub-images " << front->Width << "x" << front->Height << ", "
      << n << " received pixels";
    c.Source = s.str();
  }
  MPI_Barrier(comm);
  return c;
}

namespace
{

struct Span
{
  long long Begin = 0;
  long long End = 0;
  long long Length() const { return End > Begin ? End - Begin : 0; }
};

Span Unite(const Span& a, const Span& b)
{
  if (a.Length() == 0)
  {
    return b;
  }
  if (b.Length() == 0)
  {
    return a;
  }
  return { std::min(a.Begin, b.Begin), std::max(a.End, b.End) };
}

/// A screen rectangle of pixels [X0, X1] x [Y0, Y1] (inclusive); empty when X0 > X1.
struct Rect
{
  long long X0 = 0, X1 = -1, Y0 = 0, Y1 = -1;
  bool Empty() const { return X0 > X1 || Y0 > Y1; }
};

/// Screen rectangle of a world-space box, for a perspective VTK-style camera.
Rect ProjectRect(const Camera& cam, int width, int height, const std::array<double, 6>& b)
{
  std::array<double, 3> f, right, up;
  cam.GetFrame(f, right, up);
  const double t = std::tan(0.5 * cam.ViewAngle * 3.14159265358979323846 / 180.0);
  const double aspect = static_cast<double>(width) / height;
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  for (int c = 0; c < 8; ++c)
  {
    double v[3];
    for (int a = 0; a < 3; ++a)
    {
      v[a] = b[2 * a + ((c >> a) & 1)] - cam.Position[a];
    }
    const double z = v[0] * f[0] + v[1] * f[1] + v[2] * f[2];
    if (z <= cam.ClippingRange[0])
    {
      return { 0, width - 1, 0, height - 1 }; // reaches past the eye: all of it
    }
    const double xn = (v[0] * right[0] + v[1] * right[1] + v[2] * right[2]) / (z * t * aspect);
    const double yn = (v[0] * up[0] + v[1] * up[1] + v[2] * up[2]) / (z * t);
    x0 = std::min(x0, 0.5 * (xn + 1) * width);
    x1 = std::max(x1, 0.5 * (xn + 1) * width);
    y0 = std::min(y0, 0.5 * (yn + 1) * height);
    y1 = std::max(y1, 0.5 * (yn + 1) * height);
  }
  const long long ix0 = std::max(0LL, static_cast<long long>(std::floor(x0)));
  const long long ix1 =
    std::min(static_cast<long long>(width) - 1, static_cast<long long>(std::ceil(x1)));
  const long long iy0 = std::max(0LL, static_cast<long long>(std::floor(y0)));
  const long long iy1 =
    std::min(static_cast<long long>(height) - 1, static_cast<long long>(std::ceil(y1)));
  return { ix0, ix1, iy0, iy1 };
}

/// Span of ProjectRect's rectangle.
Span ProjectBox(const Camera& cam, int width, int height, const std::array<double, 6>& b)
{
  const Rect r = ProjectRect(cam, width, height, b);
  if (r.Empty())
  {
    return {};
  }
  return { r.Y0 * width + r.X0, r.Y1 * width + r.X1 + 1 };
}

/// A box's bounds grown by the largest radius (what its spheres can reach).
std::array<double, 6> PaddedBox(const Setup& setup, int box)
{
  const double r = setup.TheScene.GetMaxRadius();
  std::array<double, 6> b = setup.Decomp.GetBoxBounds(box);
  for (int a = 0; a < 3; ++a)
  {
    b[2 * a] -= r;
    b[2 * a + 1] += r;
  }
  return b;
}

/// Every box's projected span: its bounds grown by the largest radius, projected.
std::vector<Span> ProjectedSpans(const Setup& setup, const Camera& camera, int width, int height)
{
  std::vector<Span> own(setup.Decomp.GetNumberOfBoxes());
  for (int box = 0; box < setup.Decomp.GetNumberOfBoxes(); ++box)
  {
    own[box] = ProjectBox(camera, width, height, PaddedBox(setup, box));
  }
  return own;
}

Span Intersect(const Span& a, long long begin, long long end)
{
  const Span s{ std::max(a.Begin, begin), std::min(a.End, end) };
  return s.Length() > 0 ? s : Span{};
}

/// Message counts and the per-box byte totals into m (max, total, root's received).
void SummarizeBytes(ModelFrame& m, const std::vector<std::uint64_t>& sent,
                    const std::vector<std::uint64_t>& received)
{
  for (std::size_t box = 0; box < sent.size(); ++box)
  {
    m.BytesSentMax = std::max(m.BytesSentMax, sent[box]);
    m.BytesSentTotal += sent[box];
    m.BytesReceivedMax = std::max(m.BytesReceivedMax, received[box]);
  }
  m.RootReceived = received.empty() ? 0 : received[0];
}

} // namespace

ModelFrame ModelComposite(const Setup& setup, const Camera& camera, int width, int height,
                          bool zbuffer, const UnitCosts& costs)
{
  ModelFrame m;
  const Decomposition& d = setup.Decomp;
  const int P = d.GetNumberOfBoxes();
  const std::vector<Span> own = ProjectedSpans(setup, camera, width, height);
  std::vector<char> active(P, 0);
  for (int box = 0; box < P; ++box)
  {
    active[box] = own[box].Length() > 0 ? 1 : 0;
    m.ActiveBoxes += active[box];
  }
  const long long pixels = static_cast<long long>(width) * height;
  const int bpp = zbuffer ? 8 : 4;
  const double merge = zbuffer ? costs.MergeDepth : costs.MergeRank;
  const double gatherSteps = P > 1 ? std::ceil(std::log2(static_cast<double>(P))) : 0.0;
  std::vector<std::uint64_t> sent(P, 0), received(P, 0);
  if (P > 1)
  {
    for (int box = 0; box < P; ++box)
    {
      sent[box] += 1; // the allgather byte
      received[box] += static_cast<std::uint64_t>(P - 1);
      m.Messages += 1;
    }
  }
  std::vector<std::vector<ReductionStep>> steps(P);
  for (int box = 0; box < P; ++box)
  {
    steps[box] = ReductionSchedule(d.GetDims(), box, &active);
  }
  // Time (from the common start) at which `box` has done all its receives, and its span then.
  std::function<std::pair<double, Span>(int)> run = [&](int box)
  {
    // Span scan: from both ends to the first non-empty pixel.
    double t = costs.SpanScan * static_cast<double>(pixels - own[box].Length()) +
      costs.Latency * gatherSteps;
    Span span = own[box];
    for (const ReductionStep& s : steps[box])
    {
      if (s.Type == ReductionStep::Send)
      {
        break;
      }
      const std::pair<double, Span> q = run(s.Partner);
      const long long n = q.second.Length();
      const std::uint64_t bytes = 32 + static_cast<std::uint64_t>(bpp) * n;
      sent[s.Partner] += bytes;
      received[box] += bytes;
      m.Messages += 1;
      m.PixelsMerged += static_cast<std::uint64_t>(n);
      t = std::max(t, q.first) + costs.MessageSeconds(static_cast<double>(bytes)) +
        merge * static_cast<double>(n);
      span = Unite(span, q.second);
    }
    return std::make_pair(t, span);
  };
  const int root = ReductionRoot(d.GetDims(), &active);
  if (root >= 0)
  {
    std::pair<double, Span> done = run(root);
    m.IntegrationSeconds = done.first;
    if (root != 0)
    {
      const std::uint64_t bytes = 32 + static_cast<std::uint64_t>(bpp) * done.second.Length();
      sent[root] += bytes;
      received[0] += bytes;
      m.Messages += 1;
      m.IntegrationSeconds += costs.MessageSeconds(static_cast<double>(bytes));
    }
  }
  SummarizeBytes(m, sent, received);
  return m;
}

ModelFrame ModelSwapComposite(const Setup& setup, const Camera& camera, int width, int height,
                              const UnitCosts& costs)
{
  ModelFrame m;
  const Decomposition& d = setup.Decomp;
  const int P = d.GetNumberOfBoxes();
  const long long pixels = static_cast<long long>(width) * height;
  std::vector<Span> span = ProjectedSpans(setup, camera, width, height);
  std::vector<SwapPlan> plans(P);
  std::vector<std::size_t> next(P, 0);
  std::vector<double> t(P, 0);
  std::vector<std::uint64_t> sent(P, 0), received(P, 0);
  const double gatherSteps = P > 1 ? std::ceil(std::log2(static_cast<double>(P))) : 0.0;
  for (int box = 0; box < P; ++box)
  {
    m.ActiveBoxes += span[box].Length() > 0 ? 1 : 0;
    plans[box] = SwapSchedule(d.GetDims(), box, static_cast<int>(pixels));
    t[box] = costs.SpanScan * static_cast<double>(pixels - span[box].Length()) +
      costs.Latency * gatherSteps;
    if (P > 1)
    {
      sent[box] += 1; // the allgather byte
      received[box] += static_cast<std::uint64_t>(P - 1);
      m.Messages += 1;
    }
  }
  // One message from `from` (its span cut to [begin, end)) to `to`, merged there.
  auto transfer = [&](int from, int to, long long begin, long long end)
  {
    const Span part = Intersect(span[from], begin, end);
    const std::uint64_t bytes = 32 + 4 * static_cast<std::uint64_t>(part.Length());
    sent[from] += bytes;
    received[to] += bytes;
    m.Messages += 1;
    m.PixelsMerged += static_cast<std::uint64_t>(part.Length());
    return std::make_pair(part,
                          costs.MessageSeconds(static_cast<double>(bytes)) +
                            costs.MergeRank * static_cast<double>(part.Length()));
  };
  // Partners meet in schedule order: repeat until no box has a step left whose partner is there.
  for (bool progress = true; progress;)
  {
    progress = false;
    for (int a = 0; a < P; ++a)
    {
      if (next[a] >= plans[a].Steps.size())
      {
        continue;
      }
      const SwapStep& sa = plans[a].Steps[next[a]];
      const int b = sa.Partner;
      if (next[b] >= plans[b].Steps.size() || plans[b].Steps[next[b]].Partner != a)
      {
        continue;
      }
      const SwapStep& sb = plans[b].Steps[next[b]];
      const double start = std::max(t[a], t[b]);
      if (sa.Type == SwapStep::Exchange)
      {
        const auto ab = transfer(a, b, sa.SendBegin, sa.SendEnd);
        const auto ba = transfer(b, a, sb.SendBegin, sb.SendEnd);
        span[a] = Unite(Intersect(span[a], sa.KeepBegin, sa.KeepEnd), ba.first);
        span[b] = Unite(Intersect(span[b], sb.KeepBegin, sb.KeepEnd), ab.first);
        t[a] = start + ba.second;
        t[b] = start + ab.second;
      }
      else
      {
        const int from = sa.Type == SwapStep::FoldSend ? a : b;
        const int to = from == a ? b : a;
        const SwapStep& ss = from == a ? sa : sb;
        const auto x = transfer(from, to, ss.SendBegin, ss.SendEnd);
        span[to] = Unite(span[to], x.first);
        t[to] = start + x.second;
        t[from] = start + x.second;
      }
      ++next[a];
      ++next[b];
      progress = true;
    }
  }
  // The final gather: every holder's piece of its span to rank 0 (rank 0's own is local).
  double done = 0;
  for (int box = 0; box < P; ++box)
  {
    if (!plans[box].HoldsPiece || box == 0)
    {
      done = std::max(done, t[box]);
      continue;
    }
    const auto x = transfer(box, 0, plans[box].PieceBegin, plans[box].PieceEnd);
    m.PixelsMerged -= static_cast<std::uint64_t>(x.first.Length()); // copied, not merged
    done = std::max(done, t[box] + costs.MessageSeconds(32.0 + 4.0 * x.first.Length()));
  }
  m.IntegrationSeconds = done;
  SummarizeBytes(m, sent, received);
  return m;
}

namespace
{

/// The pixels of a rectangle as covered intervals (one per row) of a width-wide image.
std::vector<PixelInterval> DirectRectIntervals(const Rect& r, int width)
{
  std::vector<PixelInterval> out;
  for (long long y = r.Empty() ? 1 : r.Y0; y <= r.Y1 && !r.Empty(); ++y)
  {
    out.emplace_back(static_cast<int>(y * width + r.X0), static_cast<int>(y * width + r.X1 + 1));
  }
  return out;
}

long long DirectCovered(const std::vector<PixelInterval>& c)
{
  long long n = 0;
  for (const PixelInterval& i : c)
  {
    n += i.second - i.first;
  }
  return n;
}

} // namespace

ModelFrame ModelDirectComposite(const Setup& setup, const Camera& camera, int width, int height,
                                const UnitCosts& costs)
{
  ModelFrame m;
  const Decomposition& d = setup.Decomp;
  const int P = d.GetNumberOfBoxes();
  const long long pixels = static_cast<long long>(width) * height;
  const std::vector<int> order = FrontToBackBoxes(d, camera.GetViewpoint());
  std::vector<std::vector<PixelInterval>> own(P), window(P), front(P);
  std::vector<double> t(P, 0);
  std::vector<std::uint64_t> sent(P, 0), received(P, 0);
  for (int v = 0; v < P; ++v)
  {
    const Rect r = ProjectRect(camera, width, height, PaddedBox(setup, order[v]));
    own[v] = DirectRectIntervals(r, width);
    window[v] = own[v];
    m.ActiveBoxes += own[v].empty() ? 0 : 1;
    t[v] = costs.SpanScan * static_cast<double>(pixels - DirectCovered(own[v]));
  }
  // The coverage scan: round d, position v sends its window to v + d (header + 8 B per run).
  std::vector<PixelInterval> merged;
  for (int step = 1; step < P; step *= 2)
  {
    std::vector<std::vector<PixelInterval>> nextWindow = window;
    std::vector<double> nextT = t;
    for (int v = step; v < P; ++v)
    {
      const std::uint64_t bytes = 32 + 8 * static_cast<std::uint64_t>(window[v - step].size());
      sent[order[v - step]] += bytes;
      received[order[v]] += bytes;
      m.Messages += 1;
      nextT[v] = std::max(t[v], t[v - step]) + costs.MessageSeconds(static_cast<double>(bytes));
      UniteIntervals(front[v], window[v - step], merged);
      front[v].swap(merged);
      UniteIntervals(window[v], window[v - step], nextWindow[v]);
    }
    window.swap(nextWindow);
    t.swap(nextT);
  }
  // The direct send: each position's rectangle less its front coverage, to the root (box 0,
  // rank 0), which takes the messages as they arrive.
  std::vector<std::pair<double, int>> arrivals;
  std::vector<std::uint64_t> bytesOf(P, 0), pixelsOf(P, 0);
  for (int v = 0; v < P; ++v)
  {
    if (order[v] == 0)
    {
      continue;
    }
    long long shown = 0, runs = 0;
    for (const PixelInterval& u : own[v])
    {
      for (const PixelInterval& w : UncoveredIntervals(u.first, u.second, front[v]))
      {
        shown += w.second - w.first;
        runs += 1;
      }
    }
    bytesOf[v] = 32 + 8 * static_cast<std::uint64_t>(runs) + 4 * static_cast<std::uint64_t>(shown);
    pixelsOf[v] = static_cast<std::uint64_t>(shown);
    sent[order[v]] += bytesOf[v];
    received[0] += bytesOf[v];
    m.Messages += 1;
    arrivals.emplace_back(t[v] + costs.MessageSeconds(static_cast<double>(bytesOf[v])), v);
  }
  std::sort(arrivals.begin(), arrivals.end());
  double done = 0;
  for (int v = 0; v < P; ++v)
  {
    done = order[v] == 0 ? t[v] : done;
  }
  for (const auto& a : arrivals)
  {
    // Each receive occupies the root for a message latency, then its pixels are copied.
    done = std::max(done, a.first) + costs.Latency +
      costs.MergeRank * static_cast<double>(pixelsOf[a.second]);
    m.PixelsMerged += pixelsOf[a.second];
  }
  m.IntegrationSeconds = done;
  SummarizeBytes(m, sent, received);
  return m;
}

} // namespace bench
} // namespace paraviz
