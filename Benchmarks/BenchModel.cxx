// paraviz-bench --calibrate and --model: the cost model's measurement and its projection
// (CostModel.h), plus the summaries every mode's report uses.
#include "BenchModes.h"
#include "BenchScene.h"
#include "CostModel.h"
#include "ImageError.h"

#include "SphereRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <utility>

namespace paraviz
{
namespace bench
{

double Quantile(std::vector<double> v, double q)
{
  if (v.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::sort(v.begin(), v.end());
  const double h = (v.size() - 1) * std::min(std::max(q, 0.0), 1.0);
  const std::size_t i = static_cast<std::size_t>(h);
  return i + 1 < v.size() ? v[i] + (h - i) * (v[i + 1] - v[i]) : v[i];
}

bool AllRendered(const MPIProgram& mpi, bool ok, const std::string& error)
{
  if (mpi.AllTrue(ok))
  {
    return true;
  }
  if (!ok)
  {
    std::cerr << "paraviz-bench: rank " << mpi.Rank << ": render failed: " << error << "\n";
  }
  return false;
}

double Median(std::vector<double> v)
{
  return Quantile(std::move(v), 0.5);
}

double Worst(const std::vector<double>& v, bool largest)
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
}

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

int ReportCheck(const std::vector<std::string>& problems, const std::string& passed)
{
  std::cout.flush();
  std::vector<std::string> lines;
  for (const std::string& p : problems)
  {
    lines.push_back("paraviz-bench: CHECK FAILED: " + p + "\n");
  }
  if (problems.empty())
  {
    lines.push_back("paraviz-bench: check passed (" + passed + ")\n");
  }
  for (const std::string& line : lines)
  {
    std::fwrite(line.data(), 1, line.size(), stderr);
  }
  std::fflush(stderr);
  return problems.empty() ? 0 : 1;
}

namespace
{

/// Rank 0: boxes 0 and 1 of the 2-box scene rendered into front and back (real sub-images for
/// the merge loops). Returns false (and says why) if the scene or a render fails.
bool RenderCalibrationImages(const Options& opt, SubImage& front, SubImage& back)
{
  SetupOptions so;
  so.Ranks = 2;
  so.AtomsPerRank = opt.AtomsPerRank;
  so.Seed = opt.Seed;
  Setup setup;
  std::string why;
  SphereRenderer renderer;
  BuildSetup(so, setup, &why);
  const Camera cam = FrameCamera(setup, 0, 1, opt.Width, opt.Height, opt.Hfov);
  const bool ok = why.empty() && renderer.Initialize(opt.Width, opt.Height) &&
    renderer.Render(cam, setup.TheScene.GetBoxAtoms(0), front, true) &&
    renderer.Render(cam, setup.TheScene.GetBoxAtoms(1), back, true);
  if (!ok)
  {
    std::cerr << "paraviz-bench: calibration render failed: " << why << renderer.GetError() << "\n";
  }
  return ok;
}

/// Rank 0: one CSV row and one stdout line of a projected compositor at P ranks.
void ReportModelRow(std::ostream& csv, const char* name, int P, const Setup& setup, double perRank,
                    const Options& opt, const std::vector<ModelFrame>& frames)
{
  std::vector<double> t, smax, stot, rmax, msg, pix, act, root;
  for (const ModelFrame& m : frames)
  {
    root.push_back(static_cast<double>(m.RootReceived));
    t.push_back(m.IntegrationSeconds);
    smax.push_back(static_cast<double>(m.BytesSentMax));
    stot.push_back(static_cast<double>(m.BytesSentTotal));
    rmax.push_back(static_cast<double>(m.BytesReceivedMax));
    msg.push_back(static_cast<double>(m.Messages));
    pix.push_back(static_cast<double>(m.PixelsMerged));
    act.push_back(m.ActiveBoxes);
  }
  csv << name << "," << P << "," << setup.GridString() << "," << FormatNumber(perRank, 8) << ","
      << opt.Width << "," << opt.Height << "," << FormatNumber(Median(t)) << ","
      << Count(Median(smax)) << "," << Count(Median(stot)) << "," << Count(Median(rmax)) << ","
      << Count(Median(msg)) << "," << Count(Median(pix)) << "," << Count(Median(act)) << ","
      << Count(Median(root)) << "\n";
  std::cout << "  P=" << std::setw(5) << P << " " << std::setw(8) << setup.GridString() << " "
            << std::setw(12) << name << " integration " << std::setprecision(4) << Median(t)
            << " s, bytes sent max " << Count(Median(smax)) << "\n";
}

/// Rank 0 of --model: the projection for every --model-ranks entry.
int ProjectModel(const Options& opt)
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
         "bytes_sent_total,bytes_recv_max,messages,pixels_merged,active_boxes,bytes_recv_root\n";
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
    // 0 ParaViz (tree), 1 ZBuffer (tree), 2 ParaViz-swap, 3 ParaViz-direct.
    for (int which = 0; which < 4; ++which)
    {
      std::vector<ModelFrame> frames;
      for (int f = 0; f < opt.Frames; ++f)
      {
        const Camera cam = FrameCamera(setup, f, opt.Frames, opt.Width, opt.Height, opt.Hfov);
        frames.push_back(which == 3 ? ModelDirectComposite(setup, cam, opt.Width, opt.Height, costs)
                           : which == 2
                           ? ModelSwapComposite(setup, cam, opt.Width, opt.Height, costs)
                           : ModelComposite(setup, cam, opt.Width, opt.Height, which == 1, costs));
      }
      const char* names[4] = { "ParaViz", "ZBuffer", "ParaViz-swap", "ParaViz-direct" };
      ReportModelRow(csv, names[which], P, setup, perRank, opt, frames);
    }
  }
  return 0;
}

} // namespace

int RunCalibrate(const MPIProgram& mpi, const Options& opt)
{
  if (mpi.Size < 2)
  {
    if (mpi.Rank == 0)
    {
      std::cerr << "paraviz-bench: --calibrate needs at least 2 ranks\n";
    }
    return 2;
  }
  SubImage front, back;
  int ready = 1;
  if (mpi.Rank == 0)
  {
    ready = RenderCalibrationImages(opt, front, back) ? 1 : 0;
  }
  if (!mpi.Broadcast(ready))
  {
    return 1;
  }
  const UnitCosts c = Calibrate(mpi.Comm, &front, &back);
  int code = 0;
  if (mpi.Rank == 0)
  {
    std::string why;
    if (!c.Write(opt.CalibrateFile, &why))
    {
      std::cerr << "paraviz-bench: " << why << "\n";
      code = 1;
    }
    std::cout << "unit costs: latency " << c.Latency << " s, " << c.Byte << " s/byte ("
              << (c.Byte > 0 ? 1e-9 / c.Byte : 0) << " GB/s), merge by rank " << c.MergeRank
              << " s/pixel, merge by depth " << c.MergeDepth << " s/pixel, span scan " << c.SpanScan
              << " s/pixel\n";
  }
  return code;
}

int RunModel(const MPIProgram& mpi, const Options& opt)
{
  return mpi.Rank == 0 ? ProjectModel(opt) : 0;
}

} // namespace bench
} // namespace paraviz
