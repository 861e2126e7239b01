// ParaViz in situ: the adaptor between a running LAMMPS and ParaView Catalyst (legacy API).
//
// Input: a LAMMPS instance (C library handle) whose input has set up a system, the driver's
// options and a Catalyst processor with the user's script. Attach() adds the output fix
// (`fix paraviz_insitu all external pf/callback N N`, which adds no force); from then on, at
// every step that is a multiple of N (step 0 included), every rank hands Catalyst, on channel
// "atoms", a vtkPolyData of the atoms LAMMPS owns on that rank with point arrays id, type, radius
// and velocity, plus:
// - the ParaViz decomposition metadata (vtkParaVizMetadata.h) of the simulation's own sub-domains
//   (layout::FromSubdomains of every rank's sublo/subhi: one allgather per output), so that the
//   ParaViz Render View composites by visibility rank with no atom moved; box b need not be
//   rank b (`processors ... map cart`), cuts may be uneven (`balance`, `fix balance`);
// - ghost copies (vtkParaVizPartition::AddGhosts, DUPLICATEPOINT in vtkGhostType) of the atoms
//   of other ranks whose sphere reaches into this rank's box, so that box-clipped spheres give
//   the image of all atoms exactly, also for atoms LAMMPS lets drift out of their sub-domain
//   between re-neighbourings (owned atoms never move);
// - field data LAMMPSBox (boxlo/boxhi, 6 doubles), LAMMPSStep, LAMMPSNumberOfTypes for the
//   script's camera and colours.
// A triclinic box or sub-domains that are not a grid (comm_style tiled) get no metadata and no
// ghosts but the reason (metadata::AttachNotPartitioned): the ParaViz view then composites with
// depth (IceT) and warns once, naming it.
// Timings of every output are kept and printed by Summary(): the wait at the entry barrier (the
// simulation's imbalance), the ghosts and metadata, Catalyst, and the output without the wait.
#ifndef paraviz_LAMMPSAdaptor_h
#define paraviz_LAMMPSAdaptor_h

#include "InSituOptions.h"

#include <mpi.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class vtkCPProcessor;
class vtkMultiProcessController;

namespace paraviz
{
namespace insitu
{

class LAMMPSAdaptor
{
public:
  /// lmp: the LAMMPS handle; processor: an initialized Catalyst processor with its pipelines.
  LAMMPSAdaptor(void* lmp, MPI_Comm comm, const Options& options, vtkCPProcessor* processor);

  /**
   * Collective. Reads the types' radii, adds the fix and registers the callback. Returns "" or
   * the reason it cannot (no simulation box yet, bad -radius/-elements).
   */
  std::string Attach();

  /// Collective. The timing table of the outputs (rank 0 prints it), written to `csvPath` too
  /// when it is not empty.
  void Summary(const std::string& csvPath);

  /// Run just before a failed output ends the process (which skips at-exit handlers).
  std::function<void()> BeforeExit;

  /// The fix external callback (LAMMPS_SMALLBIG signature).
  static void Callback(void* self, int64_t step, int nlocal, int* tag, double** x, double** f);

private:
  void Output(int64_t step, int nlocal, const int* tag, double** x);

  void* LAMMPS;
  MPI_Comm Comm;
  int Rank = 0;
  int Size = 1;
  Options Opts;
  vtkCPProcessor* Processor;
  std::vector<double> TypeRadius; ///< index = LAMMPS type
  double MaxRadius = 0;
  int64_t LastStep = -1;
  int64_t FailedStep = -1;

  struct Timing
  {
    int64_t Step;
    long long Atoms;  ///< owned atoms on this rank
    long long Ghosts; ///< ghost copies on this rank
    double Wait;      ///< waiting at the entry barrier for the slowest rank, s
    double Ghost;     ///< the sub-domain gather and ghost exchange, s
    double Catalyst;  ///< CoProcess, s
    double Total;     ///< the whole callback, s
  };
  std::vector<Timing> Timings;
};

} // namespace insitu
} // namespace paraviz

#endif
