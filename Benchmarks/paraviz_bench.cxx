// paraviz-bench: the same sub-images composited by ParaViz, the global Z-buffer tree and IceT
// (BenchExperiment.cxx), and the cost model that projects the first two to many ranks
// (--calibrate, --model: BenchModel.cxx). Options: BenchOptions.cxx; MPI setup and option
// parsing: paraviz::RunMPIProgram (src/render/ProgramOptions.h).
#include "BenchModes.h"
#include "BenchOptions.h"
#include "ProgramOptions.h"

using namespace paraviz;
using namespace paraviz::bench;

int main(int argc, char** argv)
{
  Options opt;
  if (ProgramOptions::Contains(argc, argv, "--quick"))
  {
    ApplyQuickDefaults(opt);
  }
  ProgramOptions table("paraviz-bench", "usage: mpirun -np P paraviz-bench [options]");
  AddBenchOptions(table, opt);
  return RunMPIProgram(argc, argv, table, 2,
                       [&opt](const MPIProgram& mpi)
                       {
                         if (!opt.CalibrateFile.empty())
                         {
                           return RunCalibrate(mpi, opt);
                         }
                         if (!opt.ModelFile.empty())
                         {
                           return RunModel(mpi, opt);
                         }
                         if (opt.RenderCost)
                         {
                           return RunRenderCost(mpi, opt);
                         }
                         return RunExperiment(mpi, opt);
                       });
}
