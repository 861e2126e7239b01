// paraviz-bench: the same sub-images composited by ParaViz, the global Z-buffer tree and IceT.
//
// Every rank renders the atoms of its own box with the OSMesa sphere renderer; then, after a
// barrier, each compositor in turn composites those very sub-images, so integration time is
// measured alone. Over K frames the camera orbits the domain; times are medians over the frames.
// Rank 0 also renders all atoms serially and every composited image is compared with it.
#include "BenchScene.h"
#include "CostModel.h"
#include "IceTCompositor.h"
#include "ImageError.h"

#include "Compositor.h"
#include "FrameStats.h"
#include "ImageIO.h"
#include "SphereRenderer.h"
#include "VisibilityRank.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using namespace paraviz;
using namespace paraviz::bench;

namespace
{

enum class Kind
{
  ParaViz,
  ZBuffer,
  IceTDepth,
  IceTOrdered
};

const char* KindName(Kind k)
{
  switch (k)
  {
    case Kind::ParaViz:
      return "ParaViz";
    case Kind::ZBuffer:
      return "ZBuffer";
    case Kind::IceTDepth:
      return "IceT-depth";
    case Kind::IceTOrdered:
      return "IceT-ordered";
  }
  return "?";
}

bool ParseKind(const std::string& s, Kind& k)
{
  for (Kind c : { Kind::ParaViz, Kind::ZBuffer, Kind::IceTDepth, Kind::IceTOrdered })
  {
    if (s == KindName(c))
    {
      k = c;
      return true;
    }
  }
  return false;
}

struct Options
{
  double AtomsPerRank = 64000;
  double TotalAtoms = 0;
  paraviz::SpanEncoding Encoding = paraviz::SpanEncoding::Runs;
  int Frames = 5;
  int Warmup = 1;
  int Repeat = 1;
  int RenderRepeat = 1;
  int Width = 1024;
  int Height = 768;
  std::string Csv;
  std::string FrameCsv;
  std::string ImagePrefix;
  std::vector<Kind> Compositors{ Kind::ParaViz, Kind::ZBuffer, Kind::IceTDepth, Kind::IceTOrdered };
  bool Straddle = false;
  bool Quick = false;
  bool Check = false;
  bool Reference = true;
  bool RenderInTurn = false;
  bool CsvHeader = true;
  bool ReverseOrder = false;
  std::array<int, 3> Grid{ { 0, 0, 0 } };
  std::uint64_t Seed = 1;
  double Hfov = 50;
  std::string CalibrateFile;
  std::string ModelFile;
  std::string CostsFile;
  std::vector<int> ModelRanks;
};

const char* Usage =
  "usage: mpirun -np P paraviz-bench [options]\n"
  "  --atoms-per-rank N   atoms in every box (weak scaling; default 64000)\n"
  "  --total-atoms N      fixed system of N atoms split over the P boxes (strong scaling)\n"
  "  --frames K           timed frames, the camera orbiting (default 5)\n"
  "  --warmup W           untimed frames before them (default 1)\n"
  "  --repeat R           composite each frame's sub-images R times, the compositors taking\n"
  "                       turns (default 1); medians over all frames and repeats\n"
  "  --width W --height H image size (default 1024 x 768)\n"
  "  --compositors LIST   comma-separated, of ParaViz,ZBuffer,IceT-depth,IceT-ordered (all)\n"
  "  --encoding E         span (the paper: every pixel between the first and last non-empty\n"
  "                       one) or runs (only non-empty pixels; the default) for ParaViz/ZBuffer\n"
  "  --grid PxxPyxPz      decomposition (default: paraviz::FactorGrid(P))\n"
  "  --straddle           radii 0.45/0.40 spacings and box faces on lattice planes, so spheres\n"
  "                       cross box faces (default: every sphere inside its box)\n"
  "  --csv FILE           one row per compositor (medians over the frames)\n"
  "  --no-csv-header      append rows to FILE without writing the header\n"
  "  --frame-csv FILE     one row per compositor and frame\n"
  "  --images PREFIX      write PREFIX-<compositor>.png and PREFIX-reference.png (last frame)\n"
  "  --no-reference       skip the serial reference render (error columns NA)\n"
  "  --render-in-turn     ranks render one after another, the others sleeping (render times\n"
  "                       free of oversubscription); compositing is unaffected\n"
  "  --render-repeat N    render each frame N times (same image) and keep the fastest time\n"
  "  --seed S             scene seed (default 1)\n"
  "  --reverse-order      self-test of --check: give IceT-ordered the back-to-front order\n"
  "  --calibrate FILE     measure unit costs (message latency, per byte, per merged pixel,\n"
  "                       per scanned pixel) on ranks 0-1 and write them to FILE, then exit\n"
  "  --model FILE         (1 rank) project ParaViz and ZBuffer counts and integration times\n"
  "                       for --model-ranks with the costs of --costs; CSV to FILE (a model)\n"
  "  --model-ranks LIST   e.g. 8,16,32,64,128,256,512,1024\n"
  "  --costs FILE         unit costs written by --calibrate\n"
  "  --quick              4096 atoms per rank, 256 x 192, 3 frames (for the test suite)\n"
  "  --check              exit 1 unless every compositor gives the reference image where it\n"
  "                       must (all four for in-box spheres; ZBuffer and IceT-depth when\n"
  "                       spheres straddle box faces)\n";

bool ParseDouble(const char* s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s, &end);
  return end && *end == '\0' && std::isfinite(v);
}

bool ParseInt(const char* s, int& v)
{
  char* end = nullptr;
  const long x = std::strtol(s, &end, 10);
  if (!end || *end != '\0' || x < std::numeric_limits<int>::min() ||
    x > std::numeric_limits<int>::max())
  {
    return false;
  }
  v = static_cast<int>(x);
  return true;
}

/// Returns an empty string on success, else the reason.
std::string ParseOptions(int argc, char** argv, Options& o)
{
  bool quick = false;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--quick") == 0)
    {
      quick = true;
    }
  }
  if (quick)
  {
    o.Quick = true;
    o.AtomsPerRank = 4096;
    o.Width = 256;
    o.Height = 192;
    o.Frames = 3;
  }
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](const char*& v)
    {
      if (i + 1 >= argc)
      {
        return false;
      }
      v = argv[++i];
      return true;
    };
    const char* v = nullptr;
    if (a == "--quick")
    {
    }
    else if (a == "--help" || a == "-h")
    {
      return "help";
    }
    else if (a == "--straddle")
    {
      o.Straddle = true;
    }
    else if (a == "--check")
    {
      o.Check = true;
    }
    else if (a == "--no-reference")
    {
      o.Reference = false;
    }
    else if (a == "--render-in-turn")
    {
      o.RenderInTurn = true;
    }
    else if (a == "--reverse-order")
    {
      o.ReverseOrder = true;
    }
    else if (a == "--no-csv-header")
    {
      o.CsvHeader = false;
    }
    else if (a == "--atoms-per-rank" || a == "--total-atoms" || a == "--hfov")
    {
      double x = 0;
      if (!value(v) || !ParseDouble(v, x) || !(x >= 1))
      {
        return a + " needs a number >= 1";
      }
      (a == "--atoms-per-rank" ? o.AtomsPerRank : a == "--total-atoms" ? o.TotalAtoms : o.Hfov) = x;
      if (a == "--hfov" && !(x < 170))
      {
        return "--hfov must be below 170 degrees";
      }
    }
    else if (a == "--repeat" || a == "--render-repeat")
    {
      int x = 0;
      if (!value(v) || !ParseInt(v, x) || x < 1 || x > 1000)
      {
        return a + " needs an integer in [1, 1000]";
      }
      (a == "--repeat" ? o.Repeat : o.RenderRepeat) = x;
    }
    else if (a == "--frames" || a == "--warmup" || a == "--width" || a == "--height")
    {
      int x = 0;
      const int minimum = (a == "--warmup") ? 0 : 1;
      if (!value(v) || !ParseInt(v, x) || x < minimum || x > 16384)
      {
        return a + " needs an integer in [" + std::to_string(minimum) + ", 16384]";
      }
      (a == "--frames"      ? o.Frames
          : a == "--warmup" ? o.Warmup
          : a == "--width"  ? o.Width
                            : o.Height) = x;
    }
    else if (a == "--seed")
    {
      double x = 0;
      if (!value(v) || !ParseDouble(v, x) || x < 0)
      {
        return "--seed needs a non-negative integer";
      }
      o.Seed = static_cast<std::uint64_t>(x);
    }
    else if (a == "--csv" || a == "--frame-csv" || a == "--images" || a == "--calibrate" ||
      a == "--model" || a == "--costs")
    {
      if (!value(v) || !*v)
      {
        return a + " needs a file name";
      }
      (a == "--csv"            ? o.Csv
          : a == "--frame-csv" ? o.FrameCsv
          : a == "--images"    ? o.ImagePrefix
          : a == "--calibrate" ? o.CalibrateFile
          : a == "--model"     ? o.ModelFile
                               : o.CostsFile) = v;
    }
    else if (a == "--model-ranks")
    {
      if (!value(v))
      {
        return "--model-ranks needs a list";
      }
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ','))
      {
        int x = 0;
        if (!ParseInt(item.c_str(), x) || x < 1)
        {
          return "--model-ranks needs positive integers, e.g. 8,16,32";
        }
        o.ModelRanks.push_back(x);
      }
    }
    else if (a == "--encoding")
    {
      if (!value(v) || (std::string(v) != "span" && std::string(v) != "runs"))
      {
        return "--encoding needs span or runs";
      }
      o.Encoding =
        std::string(v) == "span" ? paraviz::SpanEncoding::Span : paraviz::SpanEncoding::Runs;
    }
    else if (a == "--compositors")
    {
      if (!value(v))
      {
        return "--compositors needs a list";
      }
      o.Compositors.clear();
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ','))
      {
        Kind k;
        if (!ParseKind(item, k))
        {
          return "unknown compositor '" + item +
            "' (use ParaViz, ZBuffer, IceT-depth, IceT-ordered)";
        }
        if (std::find(o.Compositors.begin(), o.Compositors.end(), k) == o.Compositors.end())
        {
          o.Compositors.push_back(k);
        }
      }
      if (o.Compositors.empty())
      {
        return "--compositors needs at least one compositor";
      }
    }
    else if (a == "--grid")
    {
      int px = 0, py = 0, pz = 0;
      char tail = 0;
      if (!value(v) || std::sscanf(v, "%dx%dx%d%c", &px, &py, &pz, &tail) != 3 || px < 1 ||
        py < 1 || pz < 1)
      {
        return "--grid needs PxxPyxPz, e.g. 2x2x1";
      }
      o.Grid = { { px, py, pz } };
    }
    else
    {
      return "unknown option '" + a + "'";
    }
  }
  return std::string();
}

/// A barrier whose waiting ranks sleep instead of spinning: with more ranks than cores, ranks
/// spinning in MPI_Barrier would steal the core of the rank that is rendering.
void SleepyBarrier(MPI_Comm comm)
{
  MPI_Request request;
  MPI_Ibarrier(comm, &request);
  int done = 0;
  MPI_Test(&request, &done, MPI_STATUS_IGNORE);
  while (!done)
  {
    usleep(200);
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
  }
}

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// What rank 0 keeps of one compositor over the timed frames.
struct Series
{
  Kind Which;
  std::vector<double> Render, Integration, SentMax, SentTotal, RecvMax, Messages, Pixels;
  std::vector<double> ErrFraction, ErrMax, Psnr, IceTTime;
};

std::string Count(double v)
{
  if (std::isnan(v))
  {
    return "NA";
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(0) << v;
  return s.str();
}

/// --model: projected counts and integration times of the two tree compositors (rank 0 only).
int RunModel(const Options& opt)
{
  UnitCosts costs;
  std::string why;
  if (opt.CostsFile.empty() || !costs.Read(opt.CostsFile, &why))
  {
    std::cerr << "paraviz-bench: --model needs --costs FILE from --calibrate"
              << (why.empty() ? "" : ": " + why) << "\n";
    return 2;
  }
  if (opt.ModelRanks.empty())
  {
    std::cerr << "paraviz-bench: --model needs --model-ranks\n";
    return 2;
  }
  std::ofstream csv(opt.ModelFile);
  if (!csv)
  {
    std::cerr << "paraviz-bench: cannot write " << opt.ModelFile << "\n";
    return 1;
  }
  csv << "compositor,P,grid,atoms_per_rank,width,height,integration_s,bytes_sent_max,"
         "bytes_sent_total,bytes_recv_max,messages,pixels_merged,active_boxes\n";
  std::cout << "MODEL (projection, not a measurement): costs from " << opt.CostsFile << "\n";
  for (int P : opt.ModelRanks)
  {
    SetupOptions so;
    so.Ranks = P;
    so.AtomsPerRank = opt.AtomsPerRank;
    so.TotalAtoms = opt.TotalAtoms;
    so.Straddle = opt.Straddle;
    so.Seed = opt.Seed;
    Setup setup;
    if (!BuildSetup(so, setup, &why))
    {
      std::cerr << "paraviz-bench: P=" << P << ": " << why << "\n";
      return 2;
    }
    const double perRank = opt.TotalAtoms > 0 ? opt.TotalAtoms / P : opt.AtomsPerRank;
    for (int zb = 0; zb < 2; ++zb)
    {
      std::vector<double> t, smax, stot, rmax, msg, pix, act;
      for (int f = 0; f < opt.Frames; ++f)
      {
        const Camera cam = FrameCamera(setup, f, opt.Frames, opt.Width, opt.Height, opt.Hfov);
        const ModelFrame m = ModelComposite(setup, cam, opt.Width, opt.Height, zb == 1, costs);
        t.push_back(m.IntegrationSeconds);
        smax.push_back(static_cast<double>(m.BytesSentMax));
        stot.push_back(static_cast<double>(m.BytesSentTotal));
        rmax.push_back(static_cast<double>(m.BytesReceivedMax));
        msg.push_back(static_cast<double>(m.Messages));
        pix.push_back(static_cast<double>(m.PixelsMerged));
        act.push_back(m.ActiveBoxes);
      }
      const char* name = zb ? "ZBuffer" : "ParaViz";
      csv << name << "," << P << "," << setup.GridString() << "," << FormatNumber(perRank, 8) << ","
          << opt.Width << "," << opt.Height << "," << FormatNumber(Median(t)) << ","
          << Count(Median(smax)) << "," << Count(Median(stot)) << "," << Count(Median(rmax)) << ","
          << Count(Median(msg)) << "," << Count(Median(pix)) << "," << Count(Median(act)) << "\n";
      std::cout << "  P=" << std::setw(5) << P << " " << std::setw(8) << setup.GridString() << " "
                << std::setw(8) << name << " integration " << std::setprecision(4) << Median(t)
                << " s, bytes sent max " << Count(Median(smax)) << "\n";
    }
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const MPI_Comm comm = MPI_COMM_WORLD;

  Options opt;
  const std::string parseError = ParseOptions(argc, argv, opt);
  if (!parseError.empty())
  {
    if (rank == 0)
    {
      if (parseError != "help")
      {
        std::cerr << "paraviz-bench: " << parseError << "\n";
      }
      std::cerr << Usage;
    }
    MPI_Finalize();
    return parseError == "help" ? 0 : 2;
  }

  if (!opt.CalibrateFile.empty())
  {
    if (size < 2)
    {
      if (rank == 0)
      {
        std::cerr << "paraviz-bench: --calibrate needs at least 2 ranks\n";
      }
      MPI_Finalize();
      return 2;
    }
    // Real sub-images for the merge loops: boxes 0 and 1 of the 2-box scene, rendered on rank 0.
    SubImage front, back;
    int ready = 1;
    if (rank == 0)
    {
      SetupOptions so;
      so.Ranks = 2;
      so.AtomsPerRank = opt.AtomsPerRank;
      so.Seed = opt.Seed;
      Setup setup;
      std::string why;
      SphereRenderer renderer;
      const Camera cam = [&]()
      {
        BuildSetup(so, setup, &why);
        return FrameCamera(setup, 0, 1, opt.Width, opt.Height, opt.Hfov);
      }();
      ready = why.empty() && renderer.Initialize(opt.Width, opt.Height) &&
        renderer.Render(cam, setup.TheScene.GetBoxAtoms(0), front, true) &&
        renderer.Render(cam, setup.TheScene.GetBoxAtoms(1), back, true);
      if (!ready)
      {
        std::cerr << "paraviz-bench: calibration render failed: " << why << renderer.GetError()
                  << "\n";
      }
    }
    MPI_Bcast(&ready, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (!ready)
    {
      MPI_Finalize();
      return 1;
    }
    const UnitCosts c = Calibrate(MPI_COMM_WORLD, &front, &back);
    int code = 0;
    if (rank == 0)
    {
      std::string why;
      if (!c.Write(opt.CalibrateFile, &why))
      {
        std::cerr << "paraviz-bench: " << why << "\n";
        code = 1;
      }
      std::cout << "unit costs: latency " << c.Latency << " s, " << c.Byte << " s/byte ("
                << (c.Byte > 0 ? 1e-9 / c.Byte : 0) << " GB/s), merge by rank " << c.MergeRank
                << " s/pixel, merge by depth " << c.MergeDepth << " s/pixel, span scan "
                << c.SpanScan << " s/pixel\n";
    }
    MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
    MPI_Finalize();
    return code;
  }
  if (!opt.ModelFile.empty())
  {
    int code = 0;
    if (rank == 0)
    {
      code = RunModel(opt);
    }
    MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
    MPI_Finalize();
    return code;
  }

  int exitCode = 0;
  {
    // ---- the experiment's geometry -----------------------------------------------------------
    SetupOptions so;
    so.Ranks = size;
    so.Grid = opt.Grid;
    so.AtomsPerRank = opt.AtomsPerRank;
    so.TotalAtoms = opt.TotalAtoms;
    so.Straddle = opt.Straddle;
    so.Seed = opt.Seed;
    Setup setup;
    std::string error;
    if (!BuildSetup(so, setup, &error))
    {
      if (rank == 0)
      {
        std::cerr << "paraviz-bench: " << error << "\n";
      }
      MPI_Finalize();
      return 2;
    }
    const int W = opt.Width, H = opt.Height;

    Atoms mine = setup.TheScene.GetBoxAtoms(rank);
    // Spheres that reach out of the box owning their center (the cause of ParaViz's error).
    const std::array<double, 6> bb = setup.Decomp.GetBoxBounds(rank);
    unsigned long long straddling = 0;
    for (std::size_t i = 0; i < mine.Size(); ++i)
    {
      const double r = mine.Radii[i];
      for (int a = 0; a < 3; ++a)
      {
        const double x = mine.Positions[3 * i + a];
        if (x - r < bb[2 * a] || x + r > bb[2 * a + 1])
        {
          ++straddling;
          break;
        }
      }
    }
    unsigned long long localCount[2] = { static_cast<unsigned long long>(mine.Size()), straddling };
    unsigned long long totals[2] = { 0, 0 };
    unsigned long long maxAtoms = 0;
    MPI_Allreduce(localCount, totals, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
    MPI_Allreduce(&localCount[0], &maxAtoms, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, comm);
    const double atomsPerRank = static_cast<double>(totals[0]) / size;

    SphereRenderer renderer;
    int okInit = renderer.Initialize(W, H) ? 1 : 0;
    int allInit = 0;
    MPI_Allreduce(&okInit, &allInit, 1, MPI_INT, MPI_MIN, comm);
    if (!allInit)
    {
      std::cerr << "paraviz-bench: rank " << rank << ": renderer: " << renderer.GetError() << "\n";
      MPI_Finalize();
      return 1;
    }
    Atoms all;
    if (rank == 0 && opt.Reference)
    {
      all = setup.TheScene.GetAllAtoms();
    }

    const bool needIceT = std::any_of(opt.Compositors.begin(), opt.Compositors.end(),
      [](Kind k) { return k == Kind::IceTDepth || k == Kind::IceTOrdered; });
    IceTCompositor icet;
    if (needIceT && !icet.Initialize(comm, W, H, &error))
    {
      if (rank == 0)
      {
        std::cerr << "paraviz-bench: " << error << "\n";
      }
      MPI_Finalize();
      return 1;
    }

    if (rank == 0)
    {
      std::cerr << "[bench] P=" << size << " grid=" << setup.GridString() << " atoms=" << totals[0]
                << " (" << atomsPerRank << " per rank, max " << maxAtoms
                << ") straddling=" << totals[1] << " image=" << W << "x" << H
                << " frames=" << opt.Frames << " (+" << opt.Warmup << " warm-up)"
                << (opt.Straddle ? " straddle" : " in-box") << "\n";
      std::cerr << "[bench] renderer: " << renderer.GetGLInfo() << "\n";
      if (needIceT)
      {
        std::cerr << "[bench] IceT strategy " << icet.GetStrategyName()
                  << ", single-image strategy " << icet.GetSingleImageStrategyName() << "\n";
      }
    }

    std::vector<Series> series;
    for (Kind k : opt.Compositors)
    {
      series.push_back(Series{ k, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {} });
    }
    std::ofstream frameCsv;
    if (rank == 0 && !opt.FrameCsv.empty())
    {
      frameCsv.open(opt.FrameCsv);
      frameCsv << "compositor,P,grid,frame,repeat,render_s,integration_s,bytes_sent_max,"
                  "bytes_sent_total,bytes_recv_max,messages,pixels_merged,err_fraction,err_max,"
                  "psnr,icet_composite_s\n";
    }

    SubImage sub, work, reference, result;
    int icetByteMismatches = 0; // frames where counted bytes != ICET_BYTES_SENT (rank 0)
    double worstCoverage = 1.0;
    bool failed = false;
    for (int f = -opt.Warmup; f < opt.Frames && !failed; ++f)
    {
      const Camera cam = FrameCamera(setup, std::max(f, 0), opt.Frames, W, H, opt.Hfov);
      const Viewpoint vp = cam.GetViewpoint();

      // ---- render ------------------------------------------------------------------------------
      double renderSeconds = 0;
      int renderOk = 1;
      // The fastest of --render-repeat renders (the image is the same every time).
      auto renderTimed = [&](double& seconds)
      {
        seconds = HUGE_VAL;
        for (int k = 0; k < opt.RenderRepeat; ++k)
        {
          const double t0 = MPI_Wtime();
          if (!renderer.Render(cam, mine, sub, true))
          {
            return 0;
          }
          seconds = std::min(seconds, MPI_Wtime() - t0);
        }
        return 1;
      };
      SleepyBarrier(comm);
      if (opt.RenderInTurn)
      {
        for (int r = 0; r < size; ++r)
        {
          if (r == rank)
          {
            renderOk = renderTimed(renderSeconds);
          }
          SleepyBarrier(comm);
        }
      }
      else
      {
        renderOk = renderTimed(renderSeconds);
      }
      if (rank == 0 && opt.Reference)
      {
        renderOk = renderOk && renderer.Render(cam, all, reference, false);
        worstCoverage = std::min(worstCoverage, Coverage(reference));
      }
      SleepyBarrier(comm); // the others sleep while rank 0 renders the reference
      int allOk = 0;
      MPI_Allreduce(&renderOk, &allOk, 1, MPI_INT, MPI_MIN, comm);
      if (!allOk)
      {
        std::cerr << "paraviz-bench: rank " << rank << ": render failed: " << renderer.GetError()
                  << "\n";
        failed = true;
        break;
      }

      // IceT's composite order: ranks front to back by visibility rank (ties by box index).
      std::vector<int> order(size);
      std::vector<int> vis(size);
      for (int r = 0; r < size; ++r)
      {
        order[r] = r;
        vis[r] = VisibilityRank(setup.Decomp, r, vp);
      }
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return vis[a] < vis[b]; });
      if (opt.ReverseOrder)
      {
        std::reverse(order.begin(), order.end()); // deliberately wrong (self-test of --check)
      }

      // ---- composite the same sub-images with every compositor, in turns ----------------------
      for (int rep = 0; rep < opt.Repeat && !failed; ++rep)
      {
        for (Series& s : series)
        {
          FrameStats st;
          st.RenderSeconds = renderSeconds;
          bool ok = true;
          const SubImage* final = nullptr;
          if (s.Which == Kind::ParaViz || s.Which == Kind::ZBuffer)
          {
            work = sub; // untimed copy: the compositor overwrites its input
            CompositeLayout layout;
            layout.Encoding = opt.Encoding;
            MPI_Barrier(comm);
            ok =
              Composite(s.Which == Kind::ParaViz ? CompositeMode::ParaViz : CompositeMode::ZBuffer,
                comm, setup.Decomp, layout, vp, work, st, &error);
            final = &work;
          }
          else
          {
            MPI_Barrier(comm);
            ok = icet.Composite(s.Which == Kind::IceTDepth ? IceTCompositor::Mode::Depth
                                                           : IceTCompositor::Mode::Ordered,
              sub, order, &result, st, &error);
            final = &result;
          }
          int okInt = ok ? 1 : 0, allGood = 0;
          MPI_Allreduce(&okInt, &allGood, 1, MPI_INT, MPI_MIN, comm);
          if (!allGood)
          {
            if (!ok)
            {
              std::cerr << "paraviz-bench: rank " << rank << ": " << KindName(s.Which)
                        << " failed: " << error << "\n";
            }
            failed = true;
            break;
          }
          const GlobalFrameStats g = ReduceFrameStats(comm, st, 0);
          double icetTime = 0;
          if (s.Which == Kind::IceTDepth || s.Which == Kind::IceTOrdered)
          {
            const double mineT = icet.GetIceTCompositeTime();
            MPI_Reduce(&mineT, &icetTime, 1, MPI_DOUBLE, MPI_MAX, 0, comm);
            // Cross-check of the counting communicator: IceT's own ICET_BYTES_SENT must agree.
            const int differs =
              static_cast<double>(st.BytesSent) != icet.GetIceTBytesSent() ? 1 : 0;
            int anyDiffers = 0;
            MPI_Reduce(&differs, &anyDiffers, 1, MPI_INT, MPI_MAX, 0, comm);
            if (anyDiffers)
            {
              ++icetByteMismatches;
            }
          }
          if (rank != 0 || f < 0)
          {
            continue;
          }
          const bool isIceT = s.Which == Kind::IceTDepth || s.Which == Kind::IceTOrdered;
          ImageError e;
          if (opt.Reference)
          {
            e = MeasureImageError(*final, reference);
            if (!e.Valid)
            {
              std::cerr << "paraviz-bench: " << KindName(s.Which)
                        << " produced an image of the wrong size\n";
              e.Fraction = 1;
              e.MaxChannel = 255;
              e.PSNR = 0;
            }
          }
          const double nan = std::numeric_limits<double>::quiet_NaN();
          s.Render.push_back(g.RenderSecondsMax);
          s.Integration.push_back(g.CompositeSecondsMax);
          s.SentMax.push_back(static_cast<double>(g.BytesSentMax));
          s.SentTotal.push_back(static_cast<double>(g.BytesSentTotal));
          s.RecvMax.push_back(static_cast<double>(g.BytesReceivedMax));
          s.Messages.push_back(static_cast<double>(g.MessagesTotal));
          s.Pixels.push_back(isIceT ? nan : static_cast<double>(g.PixelsMergedTotal));
          s.ErrFraction.push_back(opt.Reference ? e.Fraction : nan);
          s.ErrMax.push_back(opt.Reference ? e.MaxChannel : nan);
          s.Psnr.push_back(opt.Reference ? e.PSNR : nan);
          s.IceTTime.push_back(isIceT ? icetTime : nan);
          std::cerr << "[bench] frame " << f + 1 << "/" << opt.Frames << "." << rep << " "
                    << std::setw(12) << KindName(s.Which) << " integration " << std::setprecision(4)
                    << g.CompositeSecondsMax << " s, sent max " << g.BytesSentMax << " B, err "
                    << (opt.Reference ? FormatNumber(e.Fraction) : "NA") << "\n";
          if (frameCsv.is_open())
          {
            frameCsv << KindName(s.Which) << "," << size << "," << setup.GridString() << "," << f
                     << "," << rep << "," << FormatNumber(g.RenderSecondsMax) << ","
                     << FormatNumber(g.CompositeSecondsMax) << "," << g.BytesSentMax << ","
                     << g.BytesSentTotal << "," << g.BytesReceivedMax << "," << g.MessagesTotal
                     << "," << (isIceT ? "NA" : std::to_string(g.PixelsMergedTotal)) << ","
                     << FormatNumber(s.ErrFraction.back()) << "," << FormatNumber(s.ErrMax.back())
                     << "," << FormatNumber(s.Psnr.back()) << "," << FormatNumber(s.IceTTime.back())
                     << "\n";
          }
          if (!opt.ImagePrefix.empty() && f == opt.Frames - 1 && rep == 0)
          {
            std::string why;
            if (!WriteImage(opt.ImagePrefix + "-" + KindName(s.Which) + ".png", *final,
                  { { 255, 255, 255 } }, &why))
            {
              std::cerr << "paraviz-bench: " << why << "\n";
            }
            if (opt.Reference && &s == &series.front() &&
              !WriteImage(
                opt.ImagePrefix + "-reference.png", reference, { { 255, 255, 255 } }, &why))
            {
              std::cerr << "paraviz-bench: " << why << "\n";
            }
          }
        }
      }
    }

    // ---- report ------------------------------------------------------------------------------
    int failedInt = failed ? 1 : 0;
    if (rank == 0 && !failed)
    {
      const double zbIntegration = [&]()
      {
        for (const Series& s : series)
        {
          if (s.Which == Kind::ZBuffer)
          {
            return Median(s.Integration);
          }
        }
        return std::numeric_limits<double>::quiet_NaN();
      }();
      const double zbBytes = [&]()
      {
        for (const Series& s : series)
        {
          if (s.Which == Kind::ZBuffer)
          {
            return Median(s.SentMax);
          }
        }
        return std::numeric_limits<double>::quiet_NaN();
      }();
      auto worst = [](const std::vector<double>& v, bool largest)
      {
        double w = largest ? -HUGE_VAL : HUGE_VAL;
        for (double x : v)
        {
          if (std::isnan(x))
          {
            return x;
          }
          w = largest ? std::max(w, x) : std::min(w, x);
        }
        return v.empty() ? std::numeric_limits<double>::quiet_NaN() : w;
      };

      std::cout << "paraviz-bench: P=" << size << " grid=" << setup.GridString()
                << " atoms/rank=" << atomsPerRank << " image=" << W << "x" << H
                << " frames=" << opt.Frames << (opt.Straddle ? " (straddling spheres)" : "")
                << "\n";
      std::cout << std::left << std::setw(13) << "compositor" << std::right << std::setw(10)
                << "render_s" << std::setw(11) << "integr_s" << std::setw(22) << "[min - max]"
                << std::setw(8) << "vs ZB" << std::setw(12) << "sent_max" << std::setw(8) << "vs ZB"
                << std::setw(13) << "sent_total" << std::setw(12) << "recv_max" << std::setw(7)
                << "msgs" << std::setw(11) << "pixels" << std::setw(10) << "err_frac"
                << std::setw(8) << "errmax" << std::setw(8) << "psnr"
                << "\n";
      for (const Series& s : series)
      {
        const double integ = Median(s.Integration);
        const double sent = Median(s.SentMax);
        std::ostringstream spread;
        spread << std::setprecision(3) << "[" << worst(s.Integration, false) << " - "
               << worst(s.Integration, true) << "]";
        std::cout << std::left << std::setw(13) << KindName(s.Which) << std::right
                  << std::setprecision(4) << std::setw(10) << Median(s.Render) << std::setw(11)
                  << integ << std::setw(22) << spread.str() << std::setw(8) << std::setprecision(3)
                  << integ / zbIntegration << std::setw(12) << Count(sent) << std::setw(8)
                  << sent / zbBytes << std::setw(13) << Count(Median(s.SentTotal)) << std::setw(12)
                  << Count(Median(s.RecvMax)) << std::setw(7) << Count(Median(s.Messages))
                  << std::setw(11) << Count(Median(s.Pixels)) << std::setw(10)
                  << FormatNumber(worst(s.ErrFraction, true), 3) << std::setw(8)
                  << FormatNumber(worst(s.ErrMax, true), 3) << std::setw(8)
                  << FormatNumber(worst(s.Psnr, false), 4) << "\n";
      }
      std::cout << "(times: medians over frames, max over ranks; bytes/messages/pixels: medians; "
                   "errors: worst frame; IceT pixels merged: not exposed by IceT)\n";

      if (!opt.Csv.empty())
      {
        std::ofstream csv(opt.Csv, opt.CsvHeader ? std::ios::out : std::ios::app);
        if (!csv)
        {
          std::cerr << "paraviz-bench: cannot write " << opt.Csv << "\n";
          failedInt = 1;
        }
        if (opt.CsvHeader)
        {
          csv << "compositor,P,grid,atoms_per_rank,width,height,render_s,integration_s,"
                 "bytes_sent_max,bytes_sent_total,bytes_recv_max,messages,pixels_merged,"
                 "err_fraction,err_max,psnr\n";
        }
        for (const Series& s : series)
        {
          csv << KindName(s.Which) << "," << size << "," << setup.GridString() << ","
              << FormatNumber(atomsPerRank, 8) << "," << W << "," << H << ","
              << FormatNumber(Median(s.Render)) << "," << FormatNumber(Median(s.Integration)) << ","
              << Count(Median(s.SentMax)) << "," << Count(Median(s.SentTotal)) << ","
              << Count(Median(s.RecvMax)) << "," << Count(Median(s.Messages)) << ","
              << Count(Median(s.Pixels)) << "," << FormatNumber(worst(s.ErrFraction, true)) << ","
              << FormatNumber(worst(s.ErrMax, true)) << "," << FormatNumber(worst(s.Psnr, false))
              << "\n";
        }
      }

      if (opt.Check)
      {
        std::vector<std::string> problems;
        if (!opt.Reference)
        {
          problems.push_back("--check needs the reference render (drop --no-reference)");
        }
        // A reference that is almost empty would make every comparison pass vacuously.
        if (worstCoverage < 0.02)
        {
          problems.push_back("the reference image covers only " +
            FormatNumber(100 * worstCoverage, 3) + "% of the pixels");
        }
        if (!opt.Straddle && totals[1] != 0)
        {
          problems.push_back(
            std::to_string(totals[1]) + " spheres cross box faces in the in-box scene");
        }
        if (icetByteMismatches > 0)
        {
          problems.push_back("the bytes counted on IceT's communicator differ from IceT's "
                             "ICET_BYTES_SENT in " +
            std::to_string(icetByteMismatches) + " composites");
        }
        if (opt.Straddle && totals[1] == 0)
        {
          problems.push_back("no sphere crosses a box face in the straddling scene");
        }
        for (const Series& s : series)
        {
          const double ef = worst(s.ErrFraction, true);
          const bool depth = s.Which == Kind::ZBuffer || s.Which == Kind::IceTDepth;
          // Exact where exactness is owed: every compositor for in-box spheres (visibility
          // order is exact there), the depth compositors always (per-pixel nearest fragment,
          // like the serial depth test).
          if ((depth || !opt.Straddle) && !(ef == 0))
          {
            problems.push_back(std::string(KindName(s.Which)) +
              " differs from the serial render in " + FormatNumber(100 * ef, 3) +
              "% of the pixels");
          }
          // With straddling spheres the ordering compositors may only be wrong where spheres
          // reach across box faces: a small fraction of the image. 5% of all pixels is far
          // above what the quick scene's face crossings can cover and far below what a lost or
          // misordered sub-image would cost.
          if (!depth && opt.Straddle && !(ef <= 0.05))
          {
            problems.push_back(std::string(KindName(s.Which)) + " differs in " +
              FormatNumber(100 * ef, 3) + "% of the pixels (more than box-face crossings explain)");
          }
        }
        for (const std::string& p : problems)
        {
          std::cerr << "paraviz-bench: CHECK FAILED: " << p << "\n";
        }
        if (problems.empty())
        {
          std::cerr << "paraviz-bench: check passed (" << series.size() << " compositors, "
                    << opt.Frames
                    << " frames, reference coverage >= " << FormatNumber(100 * worstCoverage, 3)
                    << "%)\n";
        }
        else
        {
          failedInt = 1;
        }
      }
    }
    MPI_Bcast(&failedInt, 1, MPI_INT, 0, comm);
    if (failed || failedInt)
    {
      exitCode = 1;
    }
  } // IceT's context and MPI communicators are released here, before MPI_Finalize.
  MPI_Finalize();
  return exitCode;
}
