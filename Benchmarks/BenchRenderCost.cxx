// paraviz-bench --render-cost: what exact mode costs per frame (render + composite), measured
// side by side in one run so that the noise of a shared machine cancels. For every frame's
// camera, --repeat pairs of frames are run back to back: one frame of the approximate atom set
// (own atoms, no clip) and one of the exact set (own atoms + ghosts, clipped to the owned
// region), the order swapped from pair to pair. A frame is what a view does: every rank renders
// (fastest of --render-repeat; with --render-in-turn the ranks take turns while the others
// sleep, so that each render has a core to itself on an oversubscribed machine), then, after a
// barrier, the ParaViz compositor composites the sub-images (the first --exchange and --masks
// entries). render = max over ranks, composite = max over ranks of the integration time, frame =
// render + composite. Rank 0 prints, per camera and over all pairs, the medians of both modes and
// the median and interquartile range of the per-pair ratios exact/approximate, and checks both
// composited images of each camera against a serial render (exact: 0 differing pixels owed).
#include "BenchModes.h"
#include "BenchScene.h"
#include "ImageError.h"

#include "Compositor.h"
#include "FrameStats.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace paraviz
{
namespace bench
{

void SelectRenderAtomsTimed(const MPIProgram& mpi, const Setup& setup, bool inTurn,
                            RankAtoms& atoms)
{
  SleepyBarrier(mpi.Comm);
  for (int r = 0; r < (inTurn ? mpi.Size : 1); ++r)
  {
    if (!inTurn || r == mpi.Rank)
    {
      double fastest = HUGE_VAL;
      for (int k = 0; k < 3; ++k)
      {
        SelectRenderAtoms(setup, atoms);
        fastest = std::min(fastest, atoms.GhostSeconds);
      }
      atoms.GhostSeconds = fastest;
    }
    if (inTurn)
    {
      SleepyBarrier(mpi.Comm);
    }
  }
}

SetupOptions MakeSetupOptions(const MPIProgram& mpi, const Options& opt)
{
  SetupOptions so;
  so.Ranks = mpi.Size;
  so.Grid = opt.Grid;
  so.AtomsPerRank = opt.AtomsPerRank;
  so.TotalAtoms = opt.TotalAtoms;
  so.Straddle = opt.Straddle;
  so.Seed = opt.Seed;
  return so;
}

namespace
{

const double NaN = std::numeric_limits<double>::quiet_NaN();
const char* const ModeNames[2] = { "approximate", "exact" };

/// Fastest of `repeat` renders of atoms (with its clip) into image; HUGE_VAL on failure.
double FastestRender(const Setup& setup, const RankAtoms& atoms, const Camera& cam, int repeat,
                     SphereRenderer& renderer, SubImage& image)
{
  double best = HUGE_VAL;
  for (int k = 0; k < repeat; ++k)
  {
    const double t0 = MPI_Wtime();
    if (!ApplyRankClip(setup, atoms, renderer) || !renderer.Render(cam, atoms.Render, image, true))
    {
      return HUGE_VAL;
    }
    best = std::min(best, MPI_Wtime() - t0);
  }
  return best;
}

/// A distribution-free confidence interval of the median of v, about 95%: the order statistics
/// j and k (1-based) with j = floor((n - 1.96 sqrt(n)) / 2), k = ceil(1 + (n + 1.96 sqrt(n)) / 2)
/// (the normal approximation of the binomial; clamped to 1..n). NaN for an empty v.
std::pair<double, double> MedianInterval(std::vector<double> v)
{
  if (v.empty())
  {
    return { NaN, NaN };
  }
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size()), w = 1.96 * std::sqrt(n);
  const double j = std::max(1.0, std::floor(0.5 * (n - w)));
  const double k = std::min(n, std::ceil(1 + 0.5 * (n + w)));
  return { v[static_cast<std::size_t>(j) - 1], v[static_cast<std::size_t>(k) - 1] };
}

/// One frame's times, max over ranks (rank 0's copy).
struct FrameTime
{
  double Render = 0;
  double Composite = 0;
  double Frame() const { return this->Render + this->Composite; }
};

/// What rank 0 keeps of one camera, or of all of them: per mode (0 approximate, 1 exact) the
/// frame times, per pair the ratios exact/approximate, the worst differing pixels.
struct CostSeries
{
  std::vector<double> Render[2], Composite[2], Frame[2];
  std::vector<double> FrameRatio, RenderRatio;
  /// Per pair: the largest over ranks of a rank's own exact/approximate render time ratio (its
  /// two renders back to back, so the machine's load cancels best there), and the frame ratio
  /// bound it gives: (RankRatioMax x render approx + composite exact) / frame approx. The
  /// slowest exact render is at most RankRatioMax x the slowest approximate one, so this bounds
  /// the frame ratio from above, with the composites' noise weighed by their share of a frame.
  std::vector<double> RankRatioMax, Bound;
  double DiffPixels[2] = { NaN, NaN };

  void AddPair(const FrameTime (&t)[2], double rankRatioMax)
  {
    this->RankRatioMax.push_back(rankRatioMax);
    this->Bound.push_back((rankRatioMax * t[0].Render + t[1].Composite) / t[0].Frame());
    for (int m = 0; m < 2; ++m)
    {
      this->Render[m].push_back(t[m].Render);
      this->Composite[m].push_back(t[m].Composite);
      this->Frame[m].push_back(t[m].Frame());
    }
    this->FrameRatio.push_back(t[1].Frame() / t[0].Frame());
    this->RenderRatio.push_back(t[1].Render / t[0].Render);
  }
  void Append(const CostSeries& o)
  {
    for (int m = 0; m < 2; ++m)
    {
      this->Render[m].insert(this->Render[m].end(), o.Render[m].begin(), o.Render[m].end());
      this->Composite[m].insert(this->Composite[m].end(), o.Composite[m].begin(),
                                o.Composite[m].end());
      this->Frame[m].insert(this->Frame[m].end(), o.Frame[m].begin(), o.Frame[m].end());
      this->DiffPixels[m] = std::isnan(this->DiffPixels[m])
        ? o.DiffPixels[m]
        : std::max(this->DiffPixels[m], o.DiffPixels[m]);
    }
    this->FrameRatio.insert(this->FrameRatio.end(), o.FrameRatio.begin(), o.FrameRatio.end());
    this->RenderRatio.insert(this->RenderRatio.end(), o.RenderRatio.begin(), o.RenderRatio.end());
    this->RankRatioMax.insert(this->RankRatioMax.end(), o.RankRatioMax.begin(),
                              o.RankRatioMax.end());
    this->Bound.insert(this->Bound.end(), o.Bound.begin(), o.Bound.end());
  }
};

/// One --render-cost run. Initialize() and Run() are collective; Report() is rank 0's.
class RenderCost : ModeRun
{
public:
  using ModeRun::ModeRun;
  /// Geometry, both atom sets, renderer. Returns 0, or the exit code to stop with.
  int Initialize();
  /// Warm-up and timed cameras. False when a render or a composite failed (on every rank).
  bool Run();
  /// Rank 0: the table on stdout, --csv, --frame-csv, --check. Returns 0 or 1.
  int Report();

private:
  bool RenderPair(int first, const Camera& cam, double (&seconds)[2]);
  bool TimePair(int first, const Camera& cam, const Viewpoint& vp, FrameTime (&t)[2],
                double& rankRatioMax);
  void PrintRow(const std::string& label, const CostSeries& s) const;
  void WriteCsvRow(std::ostream& csv, const std::string& label, const CostSeries& s) const;
  const char* SceneName() const { return this->Opt.Straddle ? "straddle" : "inbox"; }

  Setup TheSetup;
  RankAtoms Sets[2]; // approximate, exact
  Atoms All;         // rank 0: the serial reference's atoms
  SphereRenderer Renderer;
  SubImage Images[2], Reference; // per mode
  double GhostMean = 0, GhostMax = 0, GhostSecondsMax = 0;
  std::string Exchange; // the exchange that ran last
  std::vector<CostSeries> Cameras;
  std::ofstream PairCsv;
};

int RenderCost::Initialize()
{
  std::string error;
  if (!BuildSetup(MakeSetupOptions(this->Mpi, this->Opt), this->TheSetup, &error))
  {
    if (this->Mpi.Rank == 0)
    {
      std::cerr << "paraviz-bench: " << error << "\n";
    }
    return 2;
  }
  for (int m = 0; m < 2; ++m)
  {
    LoadRankAtoms(this->TheSetup, this->Mpi.Rank, m == 1, this->Sets[m]);
    SelectRenderAtomsTimed(this->Mpi, this->TheSetup, this->Opt.RenderInTurn, this->Sets[m]);
  }
  if (!this->Mpi.AllTrue(this->Renderer.Initialize(this->Opt.Width, this->Opt.Height)))
  {
    std::cerr << "paraviz-bench: rank " << this->Mpi.Rank
              << ": renderer: " << this->Renderer.GetError() << "\n";
    return 1;
  }
  if (this->Mpi.Rank == 0 && this->Opt.Reference)
  {
    this->All = this->TheSetup.TheScene.GetAllAtoms();
  }
  const double mine[2] = { static_cast<double>(this->Sets[1].Ghosts), this->Sets[1].GhostSeconds };
  double sum = 0, most[2] = { 0, 0 };
  MPI_Reduce(&mine[0], &sum, 1, MPI_DOUBLE, MPI_SUM, 0, this->Mpi.Comm);
  MPI_Reduce(mine, most, 2, MPI_DOUBLE, MPI_MAX, 0, this->Mpi.Comm);
  this->GhostMean = sum / this->Mpi.Size;
  this->GhostMax = most[0];
  this->GhostSecondsMax = most[1];
  if (this->Mpi.Rank == 0)
  {
    std::cout << "paraviz-bench --render-cost: P=" << this->Mpi.Size
              << " grid=" << this->TheSetup.GridString() << " " << this->SceneName() << " "
              << this->Opt.Width << "x" << this->Opt.Height << ", " << this->Opt.Repeat
              << " pairs per camera, ranks render "
              << (this->Opt.RenderInTurn ? "in turn" : "at once") << ", ghost atoms/rank "
              << this->GhostMean << " (max " << this->GhostMax << ", selected in "
              << FormatNumber(this->GhostSecondsMax, 3) << " s)\n"
              << "camera frame_approx frame_exact ratio [q1 - q3] (95% CI of the median) "
                 "render_approx render_exact "
                 "composite_approx composite_exact diffpx_approx diffpx_exact "
                 "rank_render_ratio_max bound (95% CI)\n";
    if (!this->Opt.FrameCsv.empty())
    {
      this->PairCsv.open(this->Opt.FrameCsv);
      this->PairCsv << "P,grid,scene,frame,pair,first,render_approx_s,composite_approx_s,"
                       "render_exact_s,composite_exact_s,frame_ratio,rank_render_ratio_max,"
                       "frame_ratio_bound\n";
    }
  }
  return 0;
}

/// Collective: this rank's sub-images of both sets, `first` first, into Images (fastest of
/// --render-repeat each); seconds[m]: this rank's times. With --render-in-turn the ranks take
/// turns, each rendering its two sets back to back while the others sleep; otherwise all ranks
/// render set `first` at once, then the other one.
bool RenderCost::RenderPair(int first, const Camera& cam, double (&seconds)[2])
{
  const int repeat = this->Opt.RenderRepeat;
  auto render = [&](int m)
  {
    seconds[m] =
      FastestRender(this->TheSetup, this->Sets[m], cam, repeat, this->Renderer, this->Images[m]);
  };
  if (this->Opt.RenderInTurn)
  {
    RenderInTurn(this->Mpi, true,
                 [&]()
                 {
                   render(first);
                   render(1 - first);
                 });
  }
  else
  {
    RenderInTurn(this->Mpi, false, [&]() { render(first); });
    RenderInTurn(this->Mpi, false, [&]() { render(1 - first); });
  }
  return AllRendered(this->Mpi, std::isfinite(seconds[0]) && std::isfinite(seconds[1]),
                     this->Renderer.GetError());
}

/// Collective: one pair of frames, `first` first: both renders (RenderPair), then the two
/// composites after a barrier each; t[m]: max over ranks (rank 0). Rank 0's Images then hold
/// the composited images.
bool RenderCost::TimePair(int first, const Camera& cam, const Viewpoint& vp, FrameTime (&t)[2],
                          double& rankRatioMax)
{
  double seconds[2];
  if (!this->RenderPair(first, cam, seconds))
  {
    return false;
  }
  const double ratio = seconds[1] / seconds[0];
  rankRatioMax = 0;
  MPI_Reduce(&ratio, &rankRatioMax, 1, MPI_DOUBLE, MPI_MAX, 0, this->Mpi.Comm);
  FrameStats st[2];
  st[0].RenderSeconds = seconds[0];
  st[1].RenderSeconds = seconds[1];
  CompositeLayout layout;
  layout.Encoding = this->Opt.Encoding;
  layout.Exchange = this->Opt.Exchanges.front();
  layout.OcclusionMasks = this->Opt.Masks.front();
  for (int m : { first, 1 - first })
  {
    std::string error;
    MPI_Barrier(this->Mpi.Comm);
    const bool ok = Composite(CompositeMode::ParaViz, this->Mpi.Comm, this->TheSetup.Decomp, layout,
                              vp, this->Images[m], st[m], &error);
    if (!this->Mpi.AllTrue(ok))
    {
      std::cerr << "paraviz-bench: rank " << this->Mpi.Rank << ": composite failed: " << error
                << "\n";
      return false;
    }
    const GlobalFrameStats g = ReduceFrameStats(this->Mpi.Comm, st[m], 0);
    t[m].Render = g.RenderSecondsMax;
    t[m].Composite = g.CompositeSecondsMax;
    this->Exchange = CompositeExchangeName(static_cast<CompositeExchange>(g.Exchange));
  }
  return true;
}

bool RenderCost::Run()
{
  const Options& opt = this->Opt;
  for (int f = -opt.Warmup; f < opt.Frames; ++f)
  {
    const Camera cam =
      FrameCamera(this->TheSetup, std::max(f, 0), opt.Frames, opt.Width, opt.Height, opt.Hfov);
    const Viewpoint vp = cam.GetViewpoint();
    const bool reference = f >= 0 && opt.Reference;
    if (reference && this->Mpi.Rank == 0)
    {
      // The serial reference: all atoms, no clip (untimed; the others sleep meanwhile).
      this->Renderer.RemoveClipRegion();
      if (!this->Renderer.Render(cam, this->All, this->Reference, false))
      {
        std::cerr << "paraviz-bench: reference render failed: " << this->Renderer.GetError()
                  << "\n";
        this->Reference = SubImage();
      }
    }
    CostSeries s;
    for (int k = 0; k < opt.Repeat; ++k)
    {
      FrameTime t[2];
      double rankRatioMax = 0;
      if (!this->TimePair(k % 2, cam, vp, t, rankRatioMax)) // approximate first in even pairs
      {
        return false;
      }
      for (int m = 0; m < 2 && reference && k < 2 && this->Mpi.Rank == 0; ++m)
      {
        const ImageError e = MeasureImageError(this->Images[m], this->Reference);
        const double px = e.Valid ? static_cast<double>(e.DifferingPixels) : HUGE_VAL;
        s.DiffPixels[m] = std::isnan(s.DiffPixels[m]) ? px : std::max(s.DiffPixels[m], px);
      }
      if (f >= 0 && this->Mpi.Rank == 0)
      {
        s.AddPair(t, rankRatioMax);
        if (this->PairCsv.is_open())
        {
          this->PairCsv << this->Mpi.Size << "," << this->TheSetup.GridString() << ","
                        << this->SceneName() << "," << f << "," << k << "," << ModeNames[k % 2]
                        << "," << FormatNumber(t[0].Render) << "," << FormatNumber(t[0].Composite)
                        << "," << FormatNumber(t[1].Render) << "," << FormatNumber(t[1].Composite)
                        << "," << FormatNumber(s.FrameRatio.back()) << ","
                        << FormatNumber(s.RankRatioMax.back()) << ","
                        << FormatNumber(s.Bound.back()) << "\n";
        }
      }
    }
    if (f >= 0 && this->Mpi.Rank == 0)
    {
      this->Cameras.push_back(s);
      this->PrintRow(std::to_string(f), s);
    }
  }
  return true;
}

void RenderCost::PrintRow(const std::string& label, const CostSeries& s) const
{
  const std::pair<double, double> ci = MedianInterval(s.FrameRatio);
  std::cout << std::left << std::setw(6) << label << std::right << std::setprecision(4)
            << std::setw(10) << Median(s.Frame[0]) << std::setw(10) << Median(s.Frame[1])
            << std::setw(9) << Median(s.FrameRatio) << "  [" << std::setw(6)
            << Quantile(s.FrameRatio, 0.25) << " - " << std::setw(6) << Quantile(s.FrameRatio, 0.75)
            << "]  (" << std::setw(6) << ci.first << " - " << std::setw(6) << ci.second << ")"
            << std::setw(10) << Median(s.Render[0]) << std::setw(10) << Median(s.Render[1])
            << std::setw(11) << Median(s.Composite[0]) << std::setw(11) << Median(s.Composite[1])
            << std::setw(8) << Count(s.DiffPixels[0]) << std::setw(8) << Count(s.DiffPixels[1])
            << std::setw(9) << Median(s.RankRatioMax) << std::setw(9) << Median(s.Bound) << "  ("
            << std::setw(6) << MedianInterval(s.Bound).first << " - " << std::setw(6)
            << MedianInterval(s.Bound).second << ")\n";
}

void RenderCost::WriteCsvRow(std::ostream& csv, const std::string& label, const CostSeries& s) const
{
  const std::pair<double, double> ci = MedianInterval(s.FrameRatio);
  const double values[] = { Median(s.Render[0]),
                            Median(s.Render[1]),
                            Median(s.Composite[0]),
                            Median(s.Composite[1]),
                            Median(s.Frame[0]),
                            Median(s.Frame[1]),
                            Median(s.FrameRatio),
                            Quantile(s.FrameRatio, 0.25),
                            Quantile(s.FrameRatio, 0.75),
                            ci.first,
                            ci.second,
                            Median(s.RenderRatio),
                            Median(s.RankRatioMax),
                            Median(s.Bound),
                            MedianInterval(s.Bound).first,
                            MedianInterval(s.Bound).second };
  csv << this->Mpi.Size << "," << this->TheSetup.GridString() << "," << this->SceneName() << ","
      << label << "," << s.FrameRatio.size() << "," << (this->Opt.RenderInTurn ? "yes" : "no")
      << "," << this->Exchange << "," << FormatNumber(this->GhostMean) << ","
      << Count(this->GhostMax) << "," << FormatNumber(this->GhostSecondsMax);
  for (double v : values)
  {
    csv << "," << FormatNumber(v);
  }
  csv << "," << Count(s.DiffPixels[0]) << "," << Count(s.DiffPixels[1]) << "\n";
}

int RenderCost::Report()
{
  CostSeries all;
  for (const CostSeries& s : this->Cameras)
  {
    all.Append(s);
  }
  this->PrintRow("all", all);
  std::cout << "(columns: camera, frame_approx_s, frame_exact_s, median of the per-pair "
               "ratios exact/approx [quartiles] (its ~95% confidence interval), render approx, "
               "render exact, composite approx, composite exact (medians, max over ranks), "
               "differing pixels approx, exact, the largest rank's own render ratio, the frame "
               "ratio bound it gives (and its CI); exchange "
            << this->Exchange << ")\n";
  int code = 0;
  if (!this->Opt.Csv.empty())
  {
    std::ofstream csv(this->Opt.Csv);
    csv << "P,grid,scene,frame,pairs,render_in_turn,exchange,ghost_atoms_mean,ghost_atoms_max,"
           "ghost_s,render_approx_s,render_exact_s,composite_approx_s,composite_exact_s,"
           "frame_approx_s,frame_exact_s,frame_ratio,frame_ratio_q1,frame_ratio_q3,"
           "frame_ratio_ci_lo,frame_ratio_ci_hi,"
           "render_ratio,rank_render_ratio_max,frame_ratio_bound,frame_ratio_bound_ci_lo,"
           "frame_ratio_bound_ci_hi,diff_pixels_approx,diff_pixels_exact\n";
    for (std::size_t f = 0; f < this->Cameras.size(); ++f)
    {
      this->WriteCsvRow(csv, std::to_string(f), this->Cameras[f]);
    }
    this->WriteCsvRow(csv, "all", all);
    if (!csv)
    {
      std::cerr << "paraviz-bench: cannot write " << this->Opt.Csv << "\n";
      code = 1;
    }
  }
  if (this->Opt.Check)
  {
    // Exact mode owes the serial image in every camera; the times must be real numbers.
    std::vector<std::string> problems;
    if (!this->Opt.Reference)
    {
      problems.push_back("--check needs the reference render (drop --no-reference)");
    }
    else if (!(all.DiffPixels[1] == 0))
    {
      problems.push_back("exact mode differs from the serial render in " +
                         Count(all.DiffPixels[1]) + " pixels in its worst camera");
    }
    if (!std::all_of(all.FrameRatio.begin(), all.FrameRatio.end(),
                     [](double r) { return r > 0 && std::isfinite(r); }))
    {
      problems.push_back("a frame time ratio is not a positive number");
    }
    if (this->Opt.Reference && this->Opt.Straddle && !(all.DiffPixels[0] > 0))
    {
      // The negative control: the comparison must see the box-face error of approximate mode.
      problems.push_back("approximate mode shows no box-face error in the straddling scene");
    }
    if (this->Opt.Straddle && !(this->GhostMax > 0))
    {
      problems.push_back("exact mode found no ghost atoms in the straddling scene");
    }
    const std::string passed = "--render-cost, " + std::to_string(all.FrameRatio.size()) +
      " pairs, exact mode 0 differing pixels";
    code = ReportCheck(problems, passed) != 0 ? 1 : code;
  }
  return code;
}

} // namespace

int RunRenderCost(const MPIProgram& mpi, const Options& opt)
{
  return RunModeObject<RenderCost>(mpi, opt);
}

} // namespace bench
} // namespace paraviz
