// paraviz-bench's three modes. Each returns the program's exit code (0 ok, 1 failure, 2 bad
// arguments) and is called on every rank; RunMPIProgram hands rank 0's code to all ranks.
//
//   RunCalibrate (--calibrate FILE)  unit costs measured on ranks 0-1, written to FILE
//   RunModel     (--model FILE)      projected counts and times of ParaViz and ZBuffer (rank 0)
//   RunRenderCost (--render-cost)    exact against approximate render time, side by side
//   RunExperiment (default)          render, composite with every compositor, report, --check
#ifndef paraviz_bench_BenchModes_h
#define paraviz_bench_BenchModes_h

#include "BenchOptions.h"
#include "BenchScene.h"
#include "IdleWait.h"
#include "ProgramOptions.h"

#include <string>
#include <vector>

namespace paraviz
{
namespace bench
{

int RunCalibrate(const MPIProgram& mpi, const Options& opt);
int RunModel(const MPIProgram& mpi, const Options& opt);
int RunExperiment(const MPIProgram& mpi, const Options& opt);
int RunRenderCost(const MPIProgram& mpi, const Options& opt);

/**
 * The driver of a mode with a run object (RunExperiment, RunRenderCost): constructs Mode(mpi,
 * opt), then Initialize() (its non-zero code is returned), Run() (false: 1), and Report() on
 * rank 0 (its code; 0 elsewhere). The run object is destroyed before MPI_Finalize.
 */
template <class Mode>
int RunModeObject(const MPIProgram& mpi, const Options& opt)
{
  Mode run(mpi, opt);
  const int code = run.Initialize();
  if (code != 0)
  {
    return code;
  }
  if (!run.Run())
  {
    return 1;
  }
  return mpi.Rank == 0 ? run.Report() : 0;
}

/// What a mode's run object (RunModeObject) starts from: the program and its options.
struct ModeRun
{
  ModeRun(const MPIProgram& mpi, const Options& opt)
    : Mpi(mpi)
    , Opt(opt)
  {
  }
  const MPIProgram& Mpi;
  const Options& Opt;
};

/**
 * Collective: calls render() on every rank after a barrier; when inTurn, rank after rank with a
 * barrier after each (the others sleep in SleepyBarrier, so each render has a core to itself).
 */
template <class Render>
void RenderInTurn(const MPIProgram& mpi, bool inTurn, Render&& render)
{
  SleepyBarrier(mpi.Comm);
  if (!inTurn)
  {
    render();
    return;
  }
  for (int r = 0; r < mpi.Size; ++r)
  {
    if (r == mpi.Rank)
    {
      render();
    }
    SleepyBarrier(mpi.Comm);
  }
}

/// Collective: whether the renders went well on every rank (`ok` here); a rank where they did
/// not says so on stderr with the renderer's `error`.
bool AllRendered(const MPIProgram& mpi, bool ok, const std::string& error);

/// The scene options of a run on mpi.Size ranks.
SetupOptions MakeSetupOptions(const MPIProgram& mpi, const Options& opt);
// SleepyBarrier (src/composite/IdleWait.h): with more ranks than cores, ranks spinning in
// MPI_Barrier would steal the core of the rank that is rendering.
/// Collective: SelectRenderAtoms on every rank, GhostSeconds the fastest of 3 selections (the
/// first pays for cold caches: 0.07 s against 0.001 s for 448,000 candidates), in turn with the
/// other ranks when inTurn (each selection then has a core to itself, as a render does).
void SelectRenderAtomsTimed(const MPIProgram& mpi, const Setup& setup, bool inTurn,
                            RankAtoms& atoms);

// Summaries shared by the modes' tables and CSV files.
/// Median of v; NaN when v is empty.
double Median(std::vector<double> v);
/// The q-quantile of v (0 <= q <= 1, linear between order statistics: Quantile(v, 0.5) is the
/// median); NaN when v is empty.
double Quantile(std::vector<double> v, double q);
/// The largest (or smallest) value of v; NaN when v is empty or holds a NaN.
double Worst(const std::vector<double>& v, bool largest);
/// v rounded to an integer ("NA" for NaN).
std::string Count(double v);

/**
 * Rank 0, --check: prints "paraviz-bench: CHECK FAILED: <p>" for every problem p, or
 * "paraviz-bench: check passed (<passed>)" when there is none, on stderr, and returns 0 (passed)
 * or 1. Standard output (the table) is flushed first and every line leaves in one write: mpirun
 * forwards a rank's stdout and stderr through separate pipes, and a line written piece by piece
 * can be split by the other stream (the tests match these lines with regular expressions).
 */
int ReportCheck(const std::vector<std::string>& problems, const std::string& passed);

} // namespace bench
} // namespace paraviz

#endif
