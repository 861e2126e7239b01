#include "HiddenBoxes.h"

#include "IdleWait.h"

#include <algorithm>
#include <chrono>
#include <thread>

namespace paraviz
{

namespace
{
/// Whether the intervals `spans` (sorted here) leave no column of [x0, x1) out.
bool HiddenSpansCover(std::vector<PixelInterval>& spans, int x0, int x1)
{
  std::sort(spans.begin(), spans.end());
  int x = x0;
  for (const PixelInterval& s : spans)
  {
    if (s.first > x)
    {
      break;
    }
    x = std::max(x, s.second);
  }
  return x >= x1;
}
} // namespace

//------------------------------------------------------------------------------
bool RectangleInUnion(const PixelRectangle& r, const std::vector<PixelRectangle>& others)
{
  if (r.IsEmpty())
  {
    return true;
  }
  std::vector<PixelRectangle> clipped;
  std::vector<int> ys = { r.Y0, r.Y1 };
  for (const PixelRectangle& o : others)
  {
    const PixelRectangle c = r.Intersect(o);
    if (!c.IsEmpty())
    {
      clipped.push_back(c);
      ys.push_back(c.Y0);
      ys.push_back(c.Y1);
    }
  }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  // Every horizontal slab between two consecutive row breaks is covered by the same
  // rectangles: sweep their column intervals along it.
  std::vector<PixelInterval> spans;
  for (size_t i = 0; i + 1 < ys.size(); ++i)
  {
    const int y = ys[i];
    spans.clear();
    for (const PixelRectangle& c : clipped)
    {
      if (c.Y0 <= y && y < c.Y1)
      {
        spans.emplace_back(c.X0, c.X1);
      }
    }
    if (!HiddenSpansCover(spans, r.X0, r.X1))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
std::vector<int> HiddenPlan::TargetsOf(int rank) const
{
  std::vector<int> targets;
  for (size_t t = 0; t < this->SourcesOf.size(); ++t)
  {
    const std::vector<int>& s = this->SourcesOf[t];
    if (std::find(s.begin(), s.end(), rank) != s.end())
    {
      targets.push_back(static_cast<int>(t));
    }
  }
  return targets;
}

int HiddenPlan::NumberOfCandidates() const
{
  return static_cast<int>(std::count_if(this->SourcesOf.begin(), this->SourcesOf.end(),
                                        [](const std::vector<int>& s) { return !s.empty(); }));
}

//------------------------------------------------------------------------------
namespace
{
/**
 * The plan for one target: `overlaps` holds (-area, position in frontToBack) of every rank
 * before it whose rectangle meets the target's, in any order. Keeps the MaxHiddenSources
 * largest (ties: the nearer first) and makes them `sources` (increasing rank) when their
 * rectangles' union holds the target's; else `sources` is empty.
 */
void PlanHiddenTarget(const std::vector<PixelRectangle>& rectOfRank,
                      const std::vector<int>& frontToBack, int target,
                      std::vector<std::pair<long long, int>>& overlaps,
                      std::vector<PixelRectangle>& chosen, std::vector<int>& sources)
{
  // The MaxHiddenSources first in (-area, position) order, a strict total order (positions
  // differ): the same ones whichever order `overlaps` came in.
  if (overlaps.size() > static_cast<size_t>(MaxHiddenSources))
  {
    std::nth_element(overlaps.begin(), overlaps.begin() + MaxHiddenSources, overlaps.end());
    overlaps.resize(MaxHiddenSources);
  }
  std::sort(overlaps.begin(), overlaps.end());
  chosen.clear();
  for (const auto& o : overlaps)
  {
    chosen.push_back(rectOfRank[frontToBack[o.second]]);
  }
  sources.clear();
  if (!chosen.empty() && RectangleInUnion(rectOfRank[target], chosen))
  {
    for (const auto& o : overlaps)
    {
      sources.push_back(frontToBack[o.second]);
    }
    std::sort(sources.begin(), sources.end());
  }
}

/**
 * PlanHiddenTestOf's search for the ranks whose rectangles meet a rectangle: a uniform grid
 * of cells over the rectangles' bounding box, each cell listing the positions (in frontToBack)
 * of the inserted rectangles that meet it. A query visits the cells of its rectangle and
 * reports each listed position once. The cell side is the mean of the rectangles' sides (a
 * typical rectangle meets about 4 cells), at most 256 cells a side; a rectangle that would meet
 * more than MaxCellsOfOne cells is listed once, for every query, instead. With every rectangle
 * the whole image the grid is one cell and the search compares all pairs.
 */
class HiddenRectangleGrid
{
public:
  explicit HiddenRectangleGrid(const std::vector<PixelRectangle>& rects)
  {
    long long sides = 0;
    long long count = 0;
    for (const PixelRectangle& r : rects)
    {
      if (r.IsEmpty())
      {
        continue;
      }
      this->Bounds = count == 0 ? r : Union(this->Bounds, r);
      sides += static_cast<long long>(r.X1 - r.X0) + (r.Y1 - r.Y0);
      ++count;
    }
    if (count == 0)
    {
      return;
    }
    const int width = this->Bounds.X1 - this->Bounds.X0;
    const int height = this->Bounds.Y1 - this->Bounds.Y0;
    const long long mean = std::max(1LL, sides / (2 * count));
    this->Cell = static_cast<int>(std::max(
      { mean, static_cast<long long>(width) / 256 + 1, static_cast<long long>(height) / 256 + 1 }));
    this->Columns = (width + this->Cell - 1) / this->Cell;
    this->Rows = (height + this->Cell - 1) / this->Cell;
    this->Cells.assign(static_cast<size_t>(this->Columns) * this->Rows, {});
    this->Seen.assign(rects.size(), -1);
  }

  void Insert(int position, const PixelRectangle& r)
  {
    if (this->CellsMet(r) > MaxCellsOfOne)
    {
      this->Big.push_back(position); // met by every query: cheaper than its cells
      return;
    }
    this->ForEachCell(r, [&](std::vector<int>& cell) { cell.push_back(position); });
  }

  /// Calls f(position) once for each inserted rectangle listed in a cell that `r` meets (query
  /// `query`: a number not used by an earlier query).
  template <typename F>
  void ForEachNear(const PixelRectangle& r, int query, F f)
  {
    const auto once = [&](int position)
    {
      if (this->Seen[position] != query)
      {
        this->Seen[position] = query;
        f(position);
      }
    };
    for (int position : this->Big)
    {
      once(position);
    }
    this->ForEachCell(r,
                      [&](std::vector<int>& cell)
                      {
                        for (int position : cell)
                        {
                          once(position);
                        }
                      });
  }

private:
  /// A rectangle that meets more cells than this is kept in Big instead (a grid of mostly small
  /// rectangles and a few as large as the image would list those in every cell).
  static constexpr long long MaxCellsOfOne = 64;

  long long CellsMet(const PixelRectangle& r) const
  {
    const PixelRectangle c = r.Intersect(this->Bounds);
    if (c.IsEmpty())
    {
      return 0;
    }
    const long long i =
      (c.X1 - 1 - this->Bounds.X0) / this->Cell - (c.X0 - this->Bounds.X0) / this->Cell;
    const long long j =
      (c.Y1 - 1 - this->Bounds.Y0) / this->Cell - (c.Y0 - this->Bounds.Y0) / this->Cell;
    return (i + 1) * (j + 1);
  }

  static PixelRectangle Union(const PixelRectangle& a, const PixelRectangle& b)
  {
    PixelRectangle u;
    u.X0 = std::min(a.X0, b.X0);
    u.Y0 = std::min(a.Y0, b.Y0);
    u.X1 = std::max(a.X1, b.X1);
    u.Y1 = std::max(a.Y1, b.Y1);
    return u;
  }

  template <typename F>
  void ForEachCell(const PixelRectangle& r, F f)
  {
    const PixelRectangle c = r.Intersect(this->Bounds);
    if (c.IsEmpty() || this->Cells.empty())
    {
      return;
    }
    const int i0 = (c.X0 - this->Bounds.X0) / this->Cell;
    const int i1 = (c.X1 - 1 - this->Bounds.X0) / this->Cell;
    const int j0 = (c.Y0 - this->Bounds.Y0) / this->Cell;
    const int j1 = (c.Y1 - 1 - this->Bounds.Y0) / this->Cell;
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        f(this->Cells[static_cast<size_t>(j) * this->Columns + i]);
      }
    }
  }

  PixelRectangle Bounds;
  int Cell = 1;
  int Columns = 0;
  int Rows = 0;
  std::vector<std::vector<int>> Cells;
  std::vector<int> Big;  ///< positions of rectangles that meet more than MaxCellsOfOne cells
  std::vector<int> Seen; ///< per position: the last query that reported it
};
} // namespace

//------------------------------------------------------------------------------
HiddenPlan PlanHiddenTest(const std::vector<PixelRectangle>& rectOfRank,
                          const std::vector<int>& frontToBack)
{
  HiddenPlan plan;
  plan.RectOfRank = rectOfRank;
  plan.SourcesOf.assign(rectOfRank.size(), {});
  std::vector<std::pair<long long, int>> overlaps; // (-area, position): largest first
  std::vector<PixelRectangle> chosen;
  for (size_t v = 1; v < frontToBack.size(); ++v)
  {
    const PixelRectangle& target = rectOfRank[frontToBack[v]];
    if (target.IsEmpty())
    {
      continue;
    }
    overlaps.clear();
    for (size_t u = 0; u < v; ++u)
    {
      const long long area = target.Intersect(rectOfRank[frontToBack[u]]).NumberOfPixels();
      if (area > 0)
      {
        overlaps.emplace_back(-area, static_cast<int>(u));
      }
    }
    if (!overlaps.empty())
    {
      PlanHiddenTarget(rectOfRank, frontToBack, frontToBack[v], overlaps, chosen,
                       plan.SourcesOf[frontToBack[v]]);
    }
  }
  return plan;
}

//------------------------------------------------------------------------------
HiddenRankPlan PlanHiddenTestOf(int rank, const std::vector<PixelRectangle>& rectOfRank,
                                const std::vector<int>& frontToBack)
{
  HiddenRankPlan plan;
  plan.Rank = rank;
  plan.RectOfRank = rectOfRank;
  const int n = static_cast<int>(frontToBack.size());
  std::vector<int> positionOf(rectOfRank.size(), -1);
  std::vector<PixelRectangle> inOrder(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v)
  {
    positionOf[frontToBack[v]] = v;
    inOrder[v] = rectOfRank[frontToBack[v]];
  }
  const int me = rank >= 0 && rank < static_cast<int>(positionOf.size()) ? positionOf[rank] : -1;
  if (me < 0 || inOrder[me].IsEmpty())
  {
    return plan;
  }
  HiddenRectangleGrid grid(inOrder);
  for (int v = 0; v < n; ++v)
  {
    grid.Insert(v, inOrder[v]);
  }
  int query = 0;
  // The ranks before position v whose rectangles meet its rectangle, as (-area, position).
  std::vector<std::pair<long long, int>> overlaps;
  auto nearerOverlaps = [&](int v)
  {
    overlaps.clear();
    const PixelRectangle& target = inOrder[v];
    grid.ForEachNear(target, query++,
                     [&](int u)
                     {
                       const long long area =
                         u < v ? target.Intersect(inOrder[u]).NumberOfPixels() : 0;
                       if (area > 0)
                       {
                         overlaps.emplace_back(-area, u);
                       }
                     });
  };
  std::vector<PixelRectangle> chosen;
  // This rank's own sources.
  nearerOverlaps(me);
  if (!overlaps.empty())
  {
    PlanHiddenTarget(rectOfRank, frontToBack, rank, overlaps, chosen, plan.Sources);
  }
  // The ranks behind whose rectangles meet this one's: those whose sources hold this rank.
  std::vector<int> behind;
  grid.ForEachNear(inOrder[me], query++,
                   [&](int t)
                   {
                     if (t > me && !inOrder[me].Intersect(inOrder[t]).IsEmpty())
                     {
                       behind.push_back(t);
                     }
                   });
  std::vector<int> sources;
  for (int t : behind)
  {
    nearerOverlaps(t);
    PlanHiddenTarget(rectOfRank, frontToBack, frontToBack[t], overlaps, chosen, sources);
    if (std::binary_search(sources.begin(), sources.end(), rank))
    {
      plan.Targets.push_back(frontToBack[t]);
    }
  }
  std::sort(plan.Targets.begin(), plan.Targets.end());
  return plan;
}

//------------------------------------------------------------------------------
void EncodeRectangleCoverage(const uint32_t* color, int width, const PixelRectangle& r,
                             uint32_t minAlpha, std::vector<uint8_t>& out)
{
  std::vector<uint32_t> words;
  std::vector<uint32_t> runs;
  bool any = false;
  for (int y = r.Y0; y < r.Y1; ++y)
  {
    runs.clear();
    EncodeCoverage(color + static_cast<size_t>(y) * width, r.X0, r.X1, runs, minAlpha);
    words.push_back(static_cast<uint32_t>(runs.size()));
    words.insert(words.end(), runs.begin(), runs.end());
    any = any || !runs.empty();
  }
  if (any)
  {
    PackVarints(words.data(), words.size(), out);
  }
}

//------------------------------------------------------------------------------
void RectangleCoverage::Reset(const PixelRectangle& target)
{
  this->Target = target;
  this->Rows.assign(target.IsEmpty() ? 0 : static_cast<size_t>(target.Y1 - target.Y0), {});
}

bool RectangleCoverage::Add(const uint8_t* bytes, size_t count, const PixelRectangle& r)
{
  if (count == 0)
  {
    return true; // nothing covered
  }
  const PixelRectangle inside = r.Intersect(this->Target);
  if (!(inside == r) || !UnpackVarints(bytes, count, this->Words))
  {
    return false;
  }
  size_t i = 0;
  for (int y = r.Y0; y < r.Y1; ++y)
  {
    if (i >= this->Words.size() || this->Words[i] > this->Words.size() - i - 1)
    {
      return false;
    }
    const size_t n = this->Words[i++];
    if (!DecodeCoverage(this->Words.data() + i, n, r.X0, r.X1, this->Covered))
    {
      return false;
    }
    i += n;
    std::vector<PixelInterval>& row = this->Rows[static_cast<size_t>(y - this->Target.Y0)];
    row.insert(row.end(), this->Covered.begin(), this->Covered.end());
  }
  return i == this->Words.size();
}

bool RectangleCoverage::CoversTarget()
{
  for (std::vector<PixelInterval>& row : this->Rows)
  {
    if (!HiddenSpansCover(row, this->Target.X0, this->Target.X1))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool HiddenBoxTest::Begin(MPI_Comm comm, const PixelRectangle& mine,
                          const std::vector<int>& frontToBack)
{
  this->End();
  int size = 1;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &this->Rank);
  this->Waited = 0;
  this->Sent = 0;
  this->Messages = 0;
  this->HasAnswer = false;
  this->Answer = false;
  const int four[4] = { mine.X0, mine.Y0, mine.X1, mine.Y1 };
  std::vector<int> all(static_cast<size_t>(4) * size);
  MPI_Request request;
  MPI_Iallgather(four, 4, MPI_INT, all.data(), 4, MPI_INT, comm, &request);
  SleepyWaitAll(1, &request);
  std::vector<PixelRectangle> rects(static_cast<size_t>(size));
  for (int r = 0; r < size; ++r)
  {
    const int* v = all.data() + 4 * r;
    rects[r].X0 = v[0];
    rects[r].Y0 = v[1];
    rects[r].X1 = v[2];
    rects[r].Y1 = v[3];
  }
  this->Frame = PlanHiddenTestOf(this->Rank, rects, frontToBack);
  if (this->Frame.Sources.empty() && this->Frame.Targets.empty())
  {
    return false;
  }
  this->Comm = comm;
  return true;
}

bool HiddenBoxTest::IsCandidate() const
{
  return this->InFrame() && !this->Frame.Sources.empty();
}

const PixelRectangle& HiddenBoxTest::Rectangle() const
{
  return this->Frame.RectOfRank[this->Rank];
}

//------------------------------------------------------------------------------
bool HiddenBoxTest::Test()
{
  if (!this->IsCandidate())
  {
    return false;
  }
  if (this->HasAnswer)
  {
    return this->Answer;
  }
  const double t0 = MPI_Wtime();
  const PixelRectangle& target = this->Rectangle();
  this->Coverage.Reset(target);
  std::vector<int> pending = this->Frame.Sources;
  bool wellFormed = true;
  std::vector<uint8_t> bytes;
  int sleep = MinSleepMicroseconds;
  while (!pending.empty())
  {
    bool progressed = false;
    for (size_t i = 0; i < pending.size();)
    {
      const int source = pending[i];
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(source, HiddenTag, this->Comm, &flag, &status);
      if (!flag)
      {
        ++i;
        continue;
      }
      int count = 0;
      MPI_Get_count(&status, MPI_BYTE, &count);
      bytes.resize(static_cast<size_t>(count));
      MPI_Recv(bytes.data(), count, MPI_BYTE, source, HiddenTag, this->Comm, MPI_STATUS_IGNORE);
      const PixelRectangle r = target.Intersect(this->Frame.RectOfRank[source]);
      wellFormed = this->Coverage.Add(bytes.data(), bytes.size(), r) && wellFormed;
      pending.erase(pending.begin() + static_cast<long>(i));
      progressed = true;
    }
    if (!pending.empty() && !progressed)
    {
      std::this_thread::sleep_for(std::chrono::microseconds(sleep));
      sleep = std::min(2 * sleep, MaxSleepMicroseconds);
    }
  }
  this->Answer = wellFormed && this->Coverage.CoversTarget();
  this->HasAnswer = true;
  this->Waited += MPI_Wtime() - t0;
  return this->Answer;
}

//------------------------------------------------------------------------------
void HiddenBoxTest::Send()
{
  this->SentFrame = true;
  for (size_t i = 0; i < this->Frame.Targets.size(); ++i)
  {
    const std::vector<uint8_t>& m = this->Outgoing[i];
    this->SendRequests.emplace_back();
    MPI_Isend(m.data(), static_cast<int>(m.size()), MPI_BYTE, this->Frame.Targets[i], HiddenTag,
              this->Comm, &this->SendRequests.back());
    this->Sent += m.size();
    ++this->Messages;
  }
}

void HiddenBoxTest::SendCoverage(const uint32_t* color, int width)
{
  if (!this->InFrame() || this->Frame.Targets.empty() || this->SentFrame)
  {
    return;
  }
  this->Outgoing.assign(this->Frame.Targets.size(), {});
  const PixelRectangle& mine = this->Rectangle();
  for (size_t i = 0; i < this->Frame.Targets.size(); ++i)
  {
    const PixelRectangle r = mine.Intersect(this->Frame.RectOfRank[this->Frame.Targets[i]]);
    EncodeRectangleCoverage(color, width, r, 255u, this->Outgoing[i]);
  }
  this->Send();
}

void HiddenBoxTest::SendNothing()
{
  if (!this->InFrame() || this->Frame.Targets.empty() || this->SentFrame)
  {
    return;
  }
  this->Outgoing.assign(this->Frame.Targets.size(), {});
  this->Send();
}

//------------------------------------------------------------------------------
void HiddenBoxTest::End()
{
  if (this->InFrame())
  {
    // Whatever happened in the frame, every target gets its message and every candidate
    // takes its sources' messages: nothing is left to mix with the next frame's.
    if (!this->SentFrame)
    {
      this->SendNothing();
    }
    this->Test();
  }
  if (!this->SendRequests.empty())
  {
    SleepyWaitAll(static_cast<int>(this->SendRequests.size()), this->SendRequests.data());
    this->SendRequests.clear();
  }
  this->Outgoing.clear();
  this->SentFrame = false;
  this->Comm = MPI_COMM_NULL;
}

} // namespace paraviz
