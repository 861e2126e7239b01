// paraviz-demo: every MPI rank renders the atoms of its own box of an auto-factorised grid with
// the common camera; the very same sub-images are then composited by the ParaViz compositor
// (visibility ranks, color only) and by the global Z-buffer baseline (color + depth). Several
// frames with an orbiting camera; medians are reported, and both final images are compared with a
// serial render of all atoms on the root.
//
//   mpirun -np 4 paraviz-demo [--atoms-per-rank N] [--width W] [--height H] [--frames F]
//          [--grid PxxPyxPz] [--out image.png] [--csv file] [--seed S] [--offset X]
//          [--straddle] [--no-reference] [--no-skip-empty] [--check] [--threads N]
#include "Compositor.h"
#include "Decomposition.h"
#include "FrameStats.h"
#include "ImageIO.h"
#include "Scene.h"
#include "SphereRenderer.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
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
  bool Reference = true;
  bool SkipEmpty = true;
  bool Check = false;
  int Threads = 0; // llvmpipe threads per rank; 0: LP_NUM_THREADS if set, else cores / local ranks
};

void Usage()
{
  std::printf(
    "usage: mpirun -np P paraviz-demo [options]\n"
    "  --atoms-per-rank N  mean atoms per box/rank (default 64000)\n"
    "  --width W --height H image size (default 1024x768)\n"
    "  --frames F          frames with a moving camera (default 5; medians are reported)\n"
    "  --grid AxBxC        box grid (default: paraviz::FactorGrid(P))\n"
    "  --out FILE          ParaViz image of the last frame, .png or .ppm ('' = none)\n"
    "  --csv FILE          append one line per compositor (header written to a new file)\n"
    "  --seed S            scene seed (default 1)\n"
    "  --offset X          shift the whole domain by (X, X, X) (e.g. 1e7)\n"
    "  --straddle          keep spheres that straddle box faces (compositing then is not exact)\n"
    "  --no-reference      skip the serial reference render on rank 0\n"
    "  --no-skip-empty     empty sub-images still take part in the exchange\n"
    "  --check             exit 1 if a composited image differs from the serial render\n"
    "  --threads N         llvmpipe render threads per rank (sets LP_NUM_THREADS; default: the\n"
    "                      environment's LP_NUM_THREADS, else cores / ranks on this node)\n");
}

bool ParseGrid(const char* s, std::array<int, 3>& g)
{
  return std::sscanf(s, "%dx%dx%d", &g[0], &g[1], &g[2]) == 3 && g[0] > 0 && g[1] > 0 && g[2] > 0;
}

/// 0: ok, 1: error (message printed by rank 0), 2: --help.
int Parse(int argc, char** argv, Options& o, std::string& error)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](const char*& v)
    {
      if (i + 1 >= argc)
      {
        error = a + " needs a value";
        return false;
      }
      v = argv[++i];
      return true;
    };
    const char* v = nullptr;
    if (a == "--help" || a == "-h")
    {
      return 2;
    }
    else if (a == "--atoms-per-rank" && value(v))
    {
      o.AtomsPerRank = std::atof(v);
      if (!(o.AtomsPerRank >= 1))
      {
        error = "--atoms-per-rank must be >= 1";
      }
    }
    else if (a == "--width" && value(v))
    {
      o.Width = std::atoi(v);
    }
    else if (a == "--height" && value(v))
    {
      o.Height = std::atoi(v);
    }
    else if (a == "--frames" && value(v))
    {
      o.Frames = std::atoi(v);
      if (o.Frames < 1)
      {
        error = "--frames must be >= 1";
      }
    }
    else if (a == "--grid" && value(v))
    {
      if (!ParseGrid(v, o.Grid))
      {
        error = std::string("bad --grid '") + v + "' (want e.g. 2x2x1)";
      }
    }
    else if (a == "--out" && value(v))
    {
      o.Out = v;
    }
    else if (a == "--csv" && value(v))
    {
      o.Csv = v;
    }
    else if (a == "--seed" && value(v))
    {
      o.Seed = std::strtoull(v, nullptr, 10);
    }
    else if (a == "--offset" && value(v))
    {
      o.Offset = std::atof(v);
    }
    else if (a == "--straddle")
    {
      o.Straddle = true;
    }
    else if (a == "--no-reference")
    {
      o.Reference = false;
    }
    else if (a == "--no-skip-empty")
    {
      o.SkipEmpty = false;
    }
    else if (a == "--threads" && value(v))
    {
      o.Threads = std::atoi(v);
      if (o.Threads < 1)
      {
        error = "--threads must be >= 1";
      }
    }
    else if (a == "--check")
    {
      o.Check = true;
    }
    else if (error.empty())
    {
      error = "unknown option '" + a + "'";
    }
    if (!error.empty())
    {
      return 1;
    }
  }
  if (o.Width < 1 || o.Height < 1 || o.Width > 16384 || o.Height > 16384)
  {
    error = "image size must be 1..16384 per side";
    return 1;
  }
  return 0;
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

} // namespace

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int root = 0;

  Options opt;
  std::string error;
  const int parsed = Parse(argc, argv, opt, error);
  if (parsed != 0)
  {
    if (rank == 0)
    {
      if (parsed == 1)
      {
        std::fprintf(stderr, "paraviz-demo: %s\n", error.c_str());
      }
      Usage();
    }
    MPI_Finalize();
    return parsed == 1 ? 1 : 0;
  }
  const std::array<int, 3> grid = opt.Grid[0] > 0 ? opt.Grid : paraviz::FactorGrid(size);
  if (grid[0] * grid[1] * grid[2] != size)
  {
    if (rank == 0)
    {
      std::fprintf(stderr,
        "paraviz-demo: grid %dx%dx%d has %d boxes but there are %d ranks\n",
        grid[0],
        grid[1],
        grid[2],
        grid[0] * grid[1] * grid[2],
        size);
    }
    MPI_Finalize();
    return 1;
  }

  // Unit-cube boxes; the domain is the grid of them (shifted by --offset).
  paraviz::Decomposition decomposition;
  const double o = opt.Offset;
  decomposition.SetUniform(grid, { o, o + grid[0], o, o + grid[1], o, o + grid[2] });
  paraviz::SceneParameters params;
  params.AtomsPerBox = opt.AtomsPerRank;
  params.Seed = opt.Seed;
  params.KeepInside = !opt.Straddle;
  paraviz::Scene scene;
  if (!decomposition.IsValid() || !scene.Initialize(decomposition, params))
  {
    if (rank == 0)
    {
      std::fprintf(stderr,
        "paraviz-demo: %s\n",
        decomposition.IsValid() ? scene.GetError().c_str() : decomposition.GetError().c_str());
    }
    MPI_Finalize();
    return 1;
  }
  paraviz::CompositeLayout layout; // identity BoxOfRank
  layout.Root = root;
  layout.SkipEmpty = opt.SkipEmpty;
  const paraviz::Atoms atoms = scene.GetBoxAtoms(rank);
  const unsigned long long myAtoms = atoms.Size();
  unsigned long long atomsMax = 0, atomsTotal = 0;
  MPI_Reduce(&myAtoms, &atomsMax, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, root, MPI_COMM_WORLD);
  MPI_Reduce(&myAtoms, &atomsTotal, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, root, MPI_COMM_WORLD);
  paraviz::Atoms all;
  if (rank == root && opt.Reference)
  {
    all = scene.GetAllAtoms();
  }

  // llvmpipe reads LP_NUM_THREADS when the first context is created: decide before Initialize.
  // Several ranks per node each running one thread per core oversubscribe the cores badly.
  if (opt.Threads > 0 || !std::getenv("LP_NUM_THREADS"))
  {
    int threads = opt.Threads;
    if (threads <= 0)
    {
      MPI_Comm node;
      MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
      int local = 1;
      MPI_Comm_size(node, &local);
      MPI_Comm_free(&node);
      const unsigned cores = std::thread::hardware_concurrency();
      threads = std::max(1, static_cast<int>(cores > 0 ? cores : 1) / std::max(local, 1));
    }
    setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  }
  paraviz::SphereRenderer renderer;
  int ok = renderer.Initialize(opt.Width, opt.Height) ? 1 : 0;
  int allOk = 0;
  MPI_Allreduce(&ok, &allOk, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (!allOk)
  {
    std::fprintf(stderr,
      "paraviz-demo: rank %d: renderer: %s\n",
      rank,
      ok ? "(failed on another rank)" : renderer.GetError().c_str());
    MPI_Finalize();
    return 1;
  }
  if (rank == root)
  {
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("paraviz-demo: P=%d grid=%dx%dx%d atoms total=%llu (mean %.0f/rank, max %llu) "
                "lattice %dx%dx%d image %dx%d frames=%d%s\n",
      size,
      grid[0],
      grid[1],
      grid[2],
      atomsTotal,
      double(atomsTotal) / size,
      atomsMax,
      scene.GetLatticeDims()[0],
      scene.GetLatticeDims()[1],
      scene.GetLatticeDims()[2],
      opt.Width,
      opt.Height,
      opt.Frames,
      opt.Straddle ? " (straddling spheres)" : "");
    std::printf("renderer: %s, LP_NUM_THREADS=%s per rank\n",
      renderer.GetGLInfo().c_str(),
      threads ? threads : "(unset)");
  }

  const std::array<double, 6> bounds = scene.GetSphereBounds();
  Series series[2];
  const paraviz::CompositeMode modes[2] = { paraviz::CompositeMode::ParaViz,
    paraviz::CompositeMode::ZBuffer };
  paraviz::SubImage rendered, work, reference, lastParaViz;
  bool failed = false;
  for (int frame = 0; frame < opt.Frames && !failed; ++frame)
  {
    const paraviz::Camera camera = paraviz::OrbitCamera(bounds, 30.0 + 20.0 * frame, 25.0, 30.0);
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    ok = renderer.Render(camera, atoms, rendered, true) ? 1 : 0;
    const double renderSeconds = MPI_Wtime() - t0;
    MPI_Allreduce(&ok, &allOk, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (!allOk)
    {
      if (!ok)
      {
        std::fprintf(
          stderr, "paraviz-demo: rank %d: render: %s\n", rank, renderer.GetError().c_str());
      }
      failed = true;
      break;
    }
    if (rank == root && opt.Reference)
    {
      if (!renderer.Render(camera, all, reference, false))
      {
        std::fprintf(stderr, "paraviz-demo: reference render: %s\n", renderer.GetError().c_str());
        failed = true; // the other ranks learn it through the composite results below
      }
    }
    for (int m = 0; m < 2; ++m)
    {
      // The same sub-image for both compositors; ParaViz gets its color only.
      work.Width = rendered.Width;
      work.Height = rendered.Height;
      work.Color = rendered.Color;
      work.Begin = rendered.Begin;
      work.End = rendered.End;
      if (modes[m] == paraviz::CompositeMode::ZBuffer)
      {
        work.Depth = rendered.Depth;
      }
      else
      {
        work.Depth.clear();
      }
      paraviz::FrameStats stats;
      stats.RenderSeconds = renderSeconds;
      MPI_Barrier(MPI_COMM_WORLD);
      std::string why;
      if (!paraviz::Composite(modes[m],
            MPI_COMM_WORLD,
            decomposition,
            layout,
            camera.GetViewpoint(),
            work,
            stats,
            &why))
      {
        if (rank == root)
        {
          std::fprintf(stderr, "paraviz-demo: %s\n", why.c_str());
        }
        failed = true;
        break;
      }
      const paraviz::GlobalFrameStats g = paraviz::ReduceFrameStats(MPI_COMM_WORLD, stats, root);
      if (rank == root)
      {
        series[m].Add(g);
        if (opt.Reference && !failed)
        {
          series[m].AddDifference(paraviz::CompareImages(work, reference));
        }
        if (m == 0)
        {
          lastParaViz = work;
        }
      }
    }
    int f = failed ? 1 : 0, anyFailed = 0;
    MPI_Allreduce(&f, &anyFailed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    failed = anyFailed != 0;
  }

  int exitCode = failed ? 1 : 0;
  if (rank == root && !failed)
  {
    char gridText[64];
    std::snprintf(gridText, sizeof(gridText), "%dx%dx%d", grid[0], grid[1], grid[2]);
    std::printf("\n%-8s %4s %-9s %10s %10s %9s %10s %12s %12s %14s %8s %12s %10s %8s\n",
      "composit",
      "P",
      "grid",
      "atoms/rank",
      "image",
      "render_s",
      "composite",
      "exchange_s",
      "bytes_max",
      "bytes_total",
      "messages",
      "px_merged",
      "diff_frac",
      "max_diff");
    bool newCsv = false;
    std::ofstream csv;
    if (!opt.Csv.empty())
    {
      std::ifstream probe(opt.Csv);
      newCsv = !probe.good() || probe.peek() == std::ifstream::traits_type::eof();
      csv.open(opt.Csv, std::ios::app);
      if (!csv)
      {
        std::fprintf(stderr, "paraviz-demo: cannot write %s\n", opt.Csv.c_str());
        exitCode = 1;
      }
      else if (newCsv)
      {
        csv << "compositor,P,grid,atoms_per_rank_mean,atoms_per_rank_max,width,height,frames,"
               "render_s,composite_s,exchange_s,merge_s,bytes_sent_max,bytes_sent_total,"
               "messages,pixels_merged,diff_fraction,max_channel_diff\n";
      }
    }
    for (int m = 0; m < 2; ++m)
    {
      const Series& s = series[m];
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
      std::printf(
        "%-8s %4d %-9s %10.0f %10s %9.4f %10.5f %12.5f %12.0f %14.0f %8.0f %12.0f %10s %8s\n",
        paraviz::CompositeModeName(modes[m]),
        size,
        gridText,
        double(atomsTotal) / size,
        image,
        Median(s.Render),
        Median(s.Composite),
        Median(s.Exchange),
        Median(s.BytesMax),
        Median(s.BytesTotal),
        Median(s.Messages),
        Median(s.Merged),
        diff,
        maxd);
      if (csv.is_open() && csv)
      {
        csv << paraviz::CompositeModeName(modes[m]) << "," << size << "," << gridText << ","
            << double(atomsTotal) / size << "," << atomsMax << "," << opt.Width << "," << opt.Height
            << "," << opt.Frames << "," << Median(s.Render) << "," << Median(s.Composite) << ","
            << Median(s.Exchange) << "," << Median(s.Merge) << ","
            << std::llround(Median(s.BytesMax)) << "," << std::llround(Median(s.BytesTotal)) << ","
            << std::llround(Median(s.Messages)) << "," << std::llround(Median(s.Merged)) << ","
            << (s.Compared ? s.WorstFraction : -1) << "," << (s.Compared ? s.WorstChannel : -1)
            << "\n";
      }
      if (opt.Check && (!s.Compared || s.WorstPixels > 0))
      {
        exitCode = 1;
      }
    }
    std::printf("(medians over %d frames; render_s and composite times are the max over ranks; "
                "diff = worst frame vs the serial render of all atoms on rank %d)\n",
      opt.Frames,
      root);
    if (!opt.Out.empty())
    {
      std::string why;
      if (!paraviz::WriteImage(opt.Out, lastParaViz, { 38, 40, 48 }, &why))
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
  }
  MPI_Bcast(&exitCode, 1, MPI_INT, root, MPI_COMM_WORLD);
  MPI_Finalize();
  return exitCode;
}
