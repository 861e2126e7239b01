// paraviz-demo: every MPI rank renders the atoms of its own box of an auto-factorised grid with
// the common camera; the very same sub-images are then composited by the ParaViz compositor
// (visibility ranks, color only) and by the global Z-buffer baseline (color + depth). Several
// frames with an orbiting camera; medians are reported, and both final images are compared with a
// serial render of all atoms on the root.
//
// Exact by default: every rank also renders ghost copies of the other boxes' atoms that reach
// into its box (ghost width = the largest radius) and clips its render to its owned region
// (Scene::GetBoxAtomsWithGhosts, SphereRenderer::SetClipRegion), so both composited images equal
// the serial render even when spheres straddle box faces (--straddle). --approximate renders the
// own atoms only, without a clip (the paper's mode: exact only when no sphere leaves its box).
//
//   mpirun -np 4 paraviz-demo [--atoms-per-rank N] [--width W] [--height H] [--frames F]
//          [--grid PxxPyxPz] [--out image.png] [--csv file] [--seed S] [--offset X]
//          [--straddle] [--approximate] [--no-reference] [--no-skip-empty] [--check]
//          [--threads N]
#include "Compositor.h"
#include "Decomposition.h"
#include "FrameStats.h"
#include "ImageIO.h"
#include "ProgramOptions.h"
#include "Scene.h"
#include "SphereRenderer.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace
{

struct Options
{
  double AtomsPerRank = 64000;
  int Width = 1024;
  int Height = 768;
  int Frames = 5;
  std::array<int, 3> Grid{ { 0, 0, 0 } }; // 0: FactorGrid(P)
  std::string Out = "paraviz-demo.png";
  std::string Csv;
  std::uint64_t Seed = 1;
  double Offset = 0;
  bool Straddle = false;
  bool Approximate = false;
  bool Reference = true;
  bool SkipEmpty = true;
  bool Check = false;
  int Threads = 0; // llvmpipe threads per rank; 0: LP_NUM_THREADS if set, else cores / local ranks
};

/// The option table; parsing writes into `o` (which must outlive it).
void AddDemoOptions(paraviz::ProgramOptions& t, Options& o)
{
  const int most = std::numeric_limits<int>::max();
  t.AddDouble("--atoms-per-rank", "N", "mean atoms per box/rank (default 64000)", o.AtomsPerRank,
              1);
  t.AddInt("--width", "W", "image width (default 1024)", o.Width, 1, 16384);
  t.AddInt("--height", "H", "image height (default 768)", o.Height, 1, 16384);
  t.AddInt("--frames", "F", "frames with a moving camera (default 5; medians are reported)",
           o.Frames, 1, most);
  t.AddGrid("--grid", "box grid (default: paraviz::FactorGrid(P))", o.Grid);
  // File names that may be empty ('' = none).
  auto text = [](std::string& target)
  {
    return [&target](const std::string& v)
    {
      target = v;
      return std::string();
    };
  };
  t.AddValue("--out", "FILE", "ParaViz image of the last frame, .png or .ppm ('' = none)",
             text(o.Out));
  t.AddValue("--csv", "FILE", "append one line per compositor (header written to a new file)",
             text(o.Csv));
  t.AddValue("--seed", "S", "scene seed (default 1)",
             [&o](const std::string& v)
             {
               char* end = nullptr;
               const unsigned long long x = std::strtoull(v.c_str(), &end, 10);
               if (v.empty() || *end != '\0')
               {
                 return std::string("--seed needs a non-negative integer");
               }
               o.Seed = x;
               return std::string();
             });
  t.AddValue("--offset", "X", "shift the whole domain by (X, X, X) (e.g. 1e7)",
             [&o](const std::string& v)
             {
               return std::string(paraviz::ProgramOptions::ParseDouble(v, o.Offset)
                                    ? ""
                                    : "--offset needs a number");
             });
  t.AddFlag("--straddle", "keep spheres that straddle box faces (exact: ghosts + clip handle them)",
            [&o] { o.Straddle = true; });
  t.AddFlag("--approximate",
            "own atoms only, no clip (the paper's mode; not exact with --straddle)",
            [&o] { o.Approximate = true; });
  t.AddFlag("--no-reference", "skip the serial reference render on rank 0",
            [&o] { o.Reference = false; });
  t.AddFlag("--no-skip-empty", "empty sub-images still take part in the exchange",
            [&o] { o.SkipEmpty = false; });
  t.AddFlag("--check", "exit 1 if a composited image differs from the serial render",
            [&o] { o.Check = true; });
  t.AddInt("--threads", "N",
           "llvmpipe render threads per rank (sets LP_NUM_THREADS; default: the\n"
           "environment's LP_NUM_THREADS, else cores / ranks on this node)",
           o.Threads, 1, most);
}

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Series
{
  std::vector<double> Render, Composite, Exchange, Merge, BytesMax, BytesTotal, Messages, Merged;
  double WorstFraction = 0;
  int WorstChannel = 0;
  long long WorstPixels = 0;
  bool Compared = false;
  void Add(const paraviz::GlobalFrameStats& g)
  {
    this->Render.push_back(g.RenderSecondsMax);
    this->Composite.push_back(g.CompositeSecondsMax);
    this->Exchange.push_back(g.ExchangeSecondsMax);
    this->Merge.push_back(g.MergeSecondsMax);
    this->BytesMax.push_back(static_cast<double>(g.BytesSentMax));
    this->BytesTotal.push_back(static_cast<double>(g.BytesSentTotal));
    this->Messages.push_back(static_cast<double>(g.MessagesTotal));
    this->Merged.push_back(static_cast<double>(g.PixelsMergedTotal));
  }
  void AddDifference(const paraviz::ImageDifference& d)
  {
    this->Compared = true;
    if (!d.SameSize)
    {
      this->WorstFraction = 1;
      this->WorstChannel = 255;
      return;
    }
    this->WorstFraction = std::max(this->WorstFraction, d.Fraction());
    this->WorstChannel = std::max(this->WorstChannel, d.MaxChannelDifference);
    this->WorstPixels = std::max(this->WorstPixels, d.DifferingPixels);
  }
};

/// llvmpipe reads LP_NUM_THREADS when the first context is created: decide before the renderer
/// is initialised. Several ranks per node each running one thread per core oversubscribe the
/// cores badly, so the default is cores / ranks on this node.
void SetRenderThreads(const paraviz::MPIProgram& mpi, int requested)
{
  if (requested <= 0 && std::getenv("LP_NUM_THREADS"))
  {
    return;
  }
  int threads = requested;
  if (threads <= 0)
  {
    MPI_Comm node;
    MPI_Comm_split_type(mpi.Comm, MPI_COMM_TYPE_SHARED, mpi.Rank, MPI_INFO_NULL, &node);
    int local = 1;
    MPI_Comm_size(node, &local);
    MPI_Comm_free(&node);
    const unsigned cores = std::thread::hardware_concurrency();
    threads = std::max(1, static_cast<int>(cores > 0 ? cores : 1) / std::max(local, 1));
  }
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
}

/// One demo run. Initialize() and Run() are collective; Report() is the root's.
class Demo
{
public:
  Demo(const paraviz::MPIProgram& mpi, const Options& opt)
    : Mpi(mpi)
    , Opt(opt)
  {
  }
  /// Grid, scene, renderer; the header lines on the root. 0, or the exit code to stop with.
  int Initialize();
  /// Every frame rendered and composited by both compositors. False if anything failed.
  bool Run();
  /// Root: the table, the CSV lines, the image, --check. Returns the exit code.
  int Report() const;

private:
  bool BuildScene();
  /// Exact mode: the renderer clips to this rank's owned region. False on a bad region.
  bool ApplyClip();
  void PrintHeader() const;
  bool CompositeBoth(const paraviz::Camera& camera, double renderSeconds, bool compare);
  bool OpenCsv(std::ofstream& csv) const;
  void ReportSeries(int m, const char* gridText, std::ofstream& csv) const;

  static constexpr int Root = 0;
  const paraviz::MPIProgram& Mpi;
  const Options& Opt;
  std::array<int, 3> Grid{ { 0, 0, 0 } };
  paraviz::Decomposition Decomp;
  paraviz::Scene TheScene;
  paraviz::CompositeLayout Layout; // identity BoxOfRank
  paraviz::Atoms Mine, All;
  unsigned long long AtomsMax = 0, AtomsTotal = 0, GhostsMax = 0, GhostsTotal = 0;
  paraviz::SphereRenderer Renderer;
  Series AllSeries[2];
  const paraviz::CompositeMode Modes[2] = { paraviz::CompositeMode::ParaViz,
                                            paraviz::CompositeMode::ZBuffer };
  paraviz::SubImage Rendered, Work, Reference, LastParaViz;
};

/// Unit-cube boxes; the domain is the grid of them (shifted by --offset). False (the root says
/// why) if the grid does not match the ranks or the scene cannot be made.
bool Demo::BuildScene()
{
  const int size = this->Mpi.Size;
  const bool root = this->Mpi.Rank == Root;
  const std::array<int, 3> grid =
    this->Opt.Grid[0] > 0 ? this->Opt.Grid : paraviz::FactorGrid(size);
  this->Grid = grid;
  if (grid[0] * grid[1] * grid[2] != size)
  {
    if (root)
    {
      std::fprintf(stderr, "paraviz-demo: grid %dx%dx%d has %d boxes but there are %d ranks\n",
                   grid[0], grid[1], grid[2], grid[0] * grid[1] * grid[2], size);
    }
    return false;
  }
  const double o = this->Opt.Offset;
  this->Decomp.SetUniform(grid, { o, o + grid[0], o, o + grid[1], o, o + grid[2] });
  paraviz::SceneParameters params;
  params.AtomsPerBox = this->Opt.AtomsPerRank;
  params.Seed = this->Opt.Seed;
  params.KeepInside = !this->Opt.Straddle;
  if (this->Opt.Straddle)
  {
    // paraviz-bench's straddling radii (0.45 / 0.40 spacings): spheres on a face reach well into
    // the neighbouring box, so --approximate shows the box-face error.
    params.RadiusA = 0.45;
    params.RadiusB = 0.40;
  }
  if (!this->Decomp.IsValid() || !this->TheScene.Initialize(this->Decomp, params))
  {
    if (root)
    {
      std::fprintf(stderr, "paraviz-demo: %s\n",
                   this->Decomp.IsValid() ? this->TheScene.GetError().c_str()
                                          : this->Decomp.GetError().c_str());
    }
    return false;
  }
  return true;
}

bool Demo::ApplyClip()
{
  return this->Opt.Approximate ||
    this->Renderer.SetClipRegion(this->Decomp.OwnedRegion(this->Mpi.Rank));
}

int Demo::Initialize()
{
  if (!this->BuildScene())
  {
    return 1;
  }
  const int rank = this->Mpi.Rank;
  this->Layout.Root = Root;
  this->Layout.SkipEmpty = this->Opt.SkipEmpty;
  this->Mine = this->TheScene.GetBoxAtoms(rank);
  const unsigned long long own[2] = { this->Mine.Size(), 0 };
  if (!this->Opt.Approximate)
  {
    this->TheScene.GetBoxAtomsWithGhosts(rank, this->TheScene.GetMaxRadius(), this->Mine);
  }
  const unsigned long long counts[2] = { own[0], this->Mine.Size() - own[0] };
  unsigned long long most[2] = { 0, 0 }, sums[2] = { 0, 0 };
  MPI_Reduce(counts, most, 2, MPI_UNSIGNED_LONG_LONG, MPI_MAX, Root, this->Mpi.Comm);
  MPI_Reduce(counts, sums, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, Root, this->Mpi.Comm);
  this->AtomsMax = most[0];
  this->AtomsTotal = sums[0];
  this->GhostsMax = most[1];
  this->GhostsTotal = sums[1];
  if (rank == Root && this->Opt.Reference)
  {
    this->All = this->TheScene.GetAllAtoms();
  }
  SetRenderThreads(this->Mpi, this->Opt.Threads);
  const bool ok = this->Renderer.Initialize(this->Opt.Width, this->Opt.Height) && this->ApplyClip();
  if (!this->Mpi.AllTrue(ok))
  {
    std::fprintf(stderr, "paraviz-demo: rank %d: renderer: %s\n", rank,
                 ok ? "(failed on another rank)" : this->Renderer.GetError().c_str());
    return 1;
  }
  if (rank == Root)
  {
    this->PrintHeader();
  }
  return 0;
}

void Demo::PrintHeader() const
{
  const std::array<int, 3>& grid = this->Grid;
  const int size = this->Mpi.Size;
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::printf("paraviz-demo: P=%d grid=%dx%dx%d atoms total=%llu (mean %.0f/rank, max %llu) "
              "lattice %dx%dx%d image %dx%d frames=%d%s\n",
              size, grid[0], grid[1], grid[2], this->AtomsTotal, double(this->AtomsTotal) / size,
              this->AtomsMax, this->TheScene.GetLatticeDims()[0],
              this->TheScene.GetLatticeDims()[1], this->TheScene.GetLatticeDims()[2],
              this->Opt.Width, this->Opt.Height, this->Opt.Frames,
              this->Opt.Straddle ? " (straddling spheres)" : "");
  std::printf("mode: %s, ghost atoms per rank %.0f (max %llu)\n",
              this->Opt.Approximate ? "approximate (own atoms, no clip)"
                                    : "exact (own atoms + ghosts, clip to the owned region)",
              double(this->GhostsTotal) / size, this->GhostsMax);
  std::printf("renderer: %s, LP_NUM_THREADS=%s per rank\n", this->Renderer.GetGLInfo().c_str(),
              threads ? threads : "(unset)");
}

bool Demo::Run()
{
  const int rank = this->Mpi.Rank;
  const std::array<double, 6> bounds = this->TheScene.GetSphereBounds();
  bool failed = false;
  for (int frame = 0; frame < this->Opt.Frames && !failed; ++frame)
  {
    const paraviz::Camera camera = paraviz::OrbitCamera(bounds, 30.0 + 20.0 * frame, 25.0, 30.0);
    MPI_Barrier(this->Mpi.Comm);
    const double t0 = MPI_Wtime();
    const bool ok = this->Renderer.Render(camera, this->Mine, this->Rendered, true);
    const double renderSeconds = MPI_Wtime() - t0;
    if (!this->Mpi.AllTrue(ok))
    {
      if (!ok)
      {
        std::fprintf(stderr, "paraviz-demo: rank %d: render: %s\n", rank,
                     this->Renderer.GetError().c_str());
      }
      return false;
    }
    if (rank == Root && this->Opt.Reference)
    {
      this->Renderer.RemoveClipRegion(); // the reference: all atoms, no clip
      const bool referenceOk = this->Renderer.Render(camera, this->All, this->Reference, false);
      failed = !this->ApplyClip() || !referenceOk;
    }
    if (failed)
    {
      std::fprintf(stderr, "paraviz-demo: reference render: %s\n",
                   this->Renderer.GetError().c_str());
      failed = true; // the other ranks learn it through the composite results below
    }
    failed = !this->CompositeBoth(camera, renderSeconds, this->Opt.Reference && !failed) || failed;
    int f = failed ? 1 : 0, anyFailed = 0;
    MPI_Allreduce(&f, &anyFailed, 1, MPI_INT, MPI_MAX, this->Mpi.Comm);
    failed = anyFailed != 0;
  }
  return !failed;
}

/// The same sub-image composited by ParaViz (its color only) and by ZBuffer; the root records
/// the statistics and (if `compare`) the differences from the reference. False if a composite
/// failed.
bool Demo::CompositeBoth(const paraviz::Camera& camera, double renderSeconds, bool compare)
{
  const bool root = this->Mpi.Rank == Root;
  for (int m = 0; m < 2; ++m)
  {
    paraviz::SubImage& work = this->Work;
    work.Width = this->Rendered.Width;
    work.Height = this->Rendered.Height;
    work.Color = this->Rendered.Color;
    work.Begin = this->Rendered.Begin;
    work.End = this->Rendered.End;
    if (this->Modes[m] == paraviz::CompositeMode::ZBuffer)
    {
      work.Depth = this->Rendered.Depth;
    }
    else
    {
      work.Depth.clear();
    }
    paraviz::FrameStats stats;
    stats.RenderSeconds = renderSeconds;
    MPI_Barrier(this->Mpi.Comm);
    std::string why;
    if (!paraviz::Composite(this->Modes[m], this->Mpi.Comm, this->Decomp, this->Layout,
                            camera.GetViewpoint(), work, stats, &why))
    {
      if (root)
      {
        std::fprintf(stderr, "paraviz-demo: %s\n", why.c_str());
      }
      return false;
    }
    const paraviz::GlobalFrameStats g = paraviz::ReduceFrameStats(this->Mpi.Comm, stats, Root);
    if (root)
    {
      this->AllSeries[m].Add(g);
      if (compare)
      {
        this->AllSeries[m].AddDifference(paraviz::CompareImages(work, this->Reference));
      }
      if (m == 0)
      {
        this->LastParaViz = work;
      }
    }
  }
  return true;
}

/// Root: a new or empty --csv file gets the header line. False if the file cannot be written.
bool Demo::OpenCsv(std::ofstream& csv) const
{
  std::ifstream probe(this->Opt.Csv);
  const bool newCsv = !probe.good() || probe.peek() == std::ifstream::traits_type::eof();
  csv.open(this->Opt.Csv, std::ios::app);
  if (!csv)
  {
    std::fprintf(stderr, "paraviz-demo: cannot write %s\n", this->Opt.Csv.c_str());
    return false;
  }
  if (newCsv)
  {
    csv << "compositor,P,grid,atoms_per_rank_mean,atoms_per_rank_max,width,height,frames,"
           "render_s,composite_s,exchange_s,merge_s,bytes_sent_max,bytes_sent_total,"
           "messages,pixels_merged,diff_fraction,max_channel_diff,mode,ghost_atoms_mean,"
           "ghost_atoms_max,diff_pixels\n";
  }
  return true;
}

/// Root: one table line (and CSV line) of compositor m.
void Demo::ReportSeries(int m, const char* gridText, std::ofstream& csv) const
{
  const Series& s = this->AllSeries[m];
  const Options& opt = this->Opt;
  const int size = this->Mpi.Size;
  char image[32], diff[32], maxd[16];
  std::snprintf(image, sizeof(image), "%dx%d", opt.Width, opt.Height);
  if (s.Compared)
  {
    std::snprintf(diff, sizeof(diff), "%.3g", s.WorstFraction);
    std::snprintf(maxd, sizeof(maxd), "%d", s.WorstChannel);
  }
  else
  {
    std::snprintf(diff, sizeof(diff), "n/a");
    std::snprintf(maxd, sizeof(maxd), "n/a");
  }
  std::printf("%-8s %4d %-9s %10.0f %10s %9.4f %10.5f %12.5f %12.0f %14.0f %8.0f %12.0f %10s %8s\n",
              paraviz::CompositeModeName(this->Modes[m]), size, gridText,
              double(this->AtomsTotal) / size, image, Median(s.Render), Median(s.Composite),
              Median(s.Exchange), Median(s.BytesMax), Median(s.BytesTotal), Median(s.Messages),
              Median(s.Merged), diff, maxd);
  if (csv.is_open() && csv)
  {
    csv << paraviz::CompositeModeName(this->Modes[m]) << "," << size << "," << gridText << ","
        << double(this->AtomsTotal) / size << "," << this->AtomsMax << "," << opt.Width << ","
        << opt.Height << "," << opt.Frames << "," << Median(s.Render) << "," << Median(s.Composite)
        << "," << Median(s.Exchange) << "," << Median(s.Merge) << ","
        << std::llround(Median(s.BytesMax)) << "," << std::llround(Median(s.BytesTotal)) << ","
        << std::llround(Median(s.Messages)) << "," << std::llround(Median(s.Merged)) << ","
        << (s.Compared ? s.WorstFraction : -1) << "," << (s.Compared ? s.WorstChannel : -1) << ","
        << (opt.Approximate ? "approximate" : "exact") << "," << double(this->GhostsTotal) / size
        << "," << this->GhostsMax << "," << (s.Compared ? s.WorstPixels : -1) << "\n";
  }
}

int Demo::Report() const
{
  const Options& opt = this->Opt;
  int exitCode = 0;
  char gridText[64];
  std::snprintf(gridText, sizeof(gridText), "%dx%dx%d", this->Grid[0], this->Grid[1],
                this->Grid[2]);
  std::printf("\n%-8s %4s %-9s %10s %10s %9s %10s %12s %12s %14s %8s %12s %10s %8s\n", "composit",
              "P", "grid", "atoms/rank", "image", "render_s", "composite", "exchange_s",
              "bytes_max", "bytes_total", "messages", "px_merged", "diff_frac", "max_diff");
  std::ofstream csv;
  if (!opt.Csv.empty() && !this->OpenCsv(csv))
  {
    exitCode = 1;
  }
  for (int m = 0; m < 2; ++m)
  {
    this->ReportSeries(m, gridText, csv);
    const Series& s = this->AllSeries[m];
    if (opt.Check && (!s.Compared || s.WorstPixels > 0))
    {
      exitCode = 1;
    }
  }
  std::printf("(medians over %d frames; render_s and composite times are the max over ranks; "
              "diff = worst frame vs the serial render of all atoms on rank %d)\n",
              opt.Frames, Root);
  if (!opt.Out.empty())
  {
    std::string why;
    if (!paraviz::WriteImage(opt.Out, this->LastParaViz, { 38, 40, 48 }, &why))
    {
      std::fprintf(stderr, "paraviz-demo: %s\n", why.c_str());
      exitCode = 1;
    }
    else
    {
      std::printf("wrote %s (ParaViz image of the last frame)\n", opt.Out.c_str());
    }
  }
  if (opt.Check)
  {
    std::printf("check: %s\n",
                exitCode == 0 ? "composited images identical to the serial render" : "FAILED");
  }
  return exitCode;
}

} // namespace

int main(int argc, char** argv)
{
  Options opt;
  paraviz::ProgramOptions table("paraviz-demo", "usage: mpirun -np P paraviz-demo [options]");
  AddDemoOptions(table, opt);
  return paraviz::RunMPIProgram(argc, argv, table, 1,
                                [&opt](const paraviz::MPIProgram& mpi)
                                {
                                  Demo demo(mpi, opt);
                                  int code = demo.Initialize();
                                  if (code == 0)
                                  {
                                    code = demo.Run() ? 0 : 1;
                                  }
                                  return (code == 0 && mpi.Rank == 0) ? demo.Report() : code;
                                });
}
