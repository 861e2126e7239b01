// paraviz-bench --render-cost: what exact mode's ghosts and clip cost in render time, measured
// side by side in one run. Every rank renders, for every frame's camera, its exact atom set
// (own atoms + ghosts, clipped to its owned region) and its approximate one (own atoms, no clip)
// alternately (the order swapped from repeat to repeat), --render-repeat times each, keeping the
// fastest of each; the ranks take turns while the others sleep, so a render has one core to
// itself and a load change on a shared machine hits both modes alike. Rank 0 prints, per frame,
// the max over ranks of each mode's time and their ratio (and writes them to --csv).
#include "BenchModes.h"
#include "BenchScene.h"
#include "ImageError.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <vector>

namespace paraviz
{
namespace bench
{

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

/// Collective: this rank's fastest approximate and exact render times of one camera, in turn
/// with the other ranks (seconds[0] approximate, seconds[1] exact). False if a render failed.
bool TimeBothModes(const MPIProgram& mpi, const Setup& setup, const RankAtoms (&sets)[2],
  const Camera& cam, int repeat, SphereRenderer& renderer, double (&seconds)[2])
{
  SubImage image;
  seconds[0] = seconds[1] = HUGE_VAL;
  for (int r = 0; r < mpi.Size; ++r)
  {
    if (r == mpi.Rank)
    {
      for (int k = 0; k < repeat; ++k)
      {
        for (int i = 0; i < 2; ++i)
        {
          const int m = (k + i) % 2; // approximate first on even repeats, exact first on odd
          seconds[m] = std::min(seconds[m], FastestRender(setup, sets[m], cam, 1, renderer, image));
        }
      }
    }
    SleepyBarrier(mpi.Comm);
  }
  return mpi.AllTrue(std::isfinite(seconds[0]) && std::isfinite(seconds[1]));
}

} // namespace

int RunRenderCost(const MPIProgram& mpi, const Options& opt)
{
  Setup setup;
  std::string error;
  if (!BuildSetup(MakeSetupOptions(mpi, opt), setup, &error))
  {
    if (mpi.Rank == 0)
    {
      std::cerr << "paraviz-bench: " << error << "\n";
    }
    return 2;
  }
  RankAtoms sets[2]; // approximate, exact
  for (int m = 0; m < 2; ++m)
  {
    LoadRankAtoms(setup, mpi.Rank, m == 1, sets[m]);
    SelectRenderAtoms(setup, sets[m]);
  }
  SphereRenderer renderer;
  if (!mpi.AllTrue(renderer.Initialize(opt.Width, opt.Height)))
  {
    std::cerr << "paraviz-bench: rank " << mpi.Rank << ": renderer: " << renderer.GetError()
              << "\n";
    return 1;
  }
  double ghosts = static_cast<double>(sets[1].Ghosts), ghostsSum = 0, ghostsMax = 0;
  MPI_Reduce(&ghosts, &ghostsSum, 1, MPI_DOUBLE, MPI_SUM, 0, mpi.Comm);
  MPI_Reduce(&ghosts, &ghostsMax, 1, MPI_DOUBLE, MPI_MAX, 0, mpi.Comm);
  std::ofstream csv;
  if (mpi.Rank == 0)
  {
    std::cout << "paraviz-bench --render-cost: P=" << mpi.Size << " grid=" << setup.GridString()
              << (opt.Straddle ? " straddle" : " in-box") << " ghost atoms/rank "
              << ghostsSum / mpi.Size << " (max " << ghostsMax << ")\n"
              << "frame render_approx_s render_exact_s exact/approx (max over ranks)\n";
    if (!opt.Csv.empty())
    {
      csv.open(opt.Csv);
      csv << "P,grid,scene,frame,render_approx_s,render_exact_s,ratio,ghost_atoms_mean,"
             "ghost_atoms_max\n";
    }
  }
  std::vector<double> ratios;
  for (int f = -opt.Warmup; f < opt.Frames; ++f)
  {
    const Camera cam =
      FrameCamera(setup, std::max(f, 0), opt.Frames, opt.Width, opt.Height, opt.Hfov);
    double mine[2], most[2] = { 0, 0 };
    if (!TimeBothModes(mpi, setup, sets, cam, opt.RenderRepeat, renderer, mine))
    {
      std::cerr << "paraviz-bench: rank " << mpi.Rank << ": render failed\n";
      return 1;
    }
    MPI_Reduce(mine, most, 2, MPI_DOUBLE, MPI_MAX, 0, mpi.Comm);
    if (mpi.Rank == 0 && f >= 0)
    {
      ratios.push_back(most[1] / most[0]);
      std::cout << f << " " << most[0] << " " << most[1] << " " << ratios.back() << "\n";
      if (csv.is_open())
      {
        csv << mpi.Size << "," << setup.GridString() << "," << (opt.Straddle ? "straddle" : "inbox")
            << "," << f << "," << FormatNumber(most[0]) << "," << FormatNumber(most[1]) << ","
            << FormatNumber(ratios.back()) << "," << FormatNumber(ghostsSum / mpi.Size) << ","
            << Count(ghostsMax) << "\n";
      }
    }
  }
  if (mpi.Rank == 0)
  {
    std::cout << "median exact/approx render time ratio " << FormatNumber(Median(ratios), 4)
              << "\n";
  }
  return 0;
}

} // namespace bench
} // namespace paraviz
