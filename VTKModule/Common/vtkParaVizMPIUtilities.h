// ParaViz VTK adapters: the one place where a vtkMultiProcessController becomes an MPI
// communicator, and the collective helpers that the readers, the partition filter and the view
// share. Internal (not a VTK class, not wrapped).
//
// Every helper is collective over the controller's ranks (all ranks must call it) when the
// controller has more than one process and an MPI communicator; otherwise it returns this rank's
// own answer without communicating.
#ifndef vtkParaVizMPIUtilities_h
#define vtkParaVizMPIUtilities_h

#include "ParaVizCommonModule.h" // for export macro

#include <mpi.h>

#include <string> // for AllGatherStrings
#include <vector> // for AllGatherStrings

class vtkMultiProcessController;
class vtkPointSet;

namespace paraviz
{
namespace mpiutil
{
/// The MPI communicator of a vtkMPIController; MPI_COMM_SELF for a one-process non-MPI
/// controller when MPI is initialized; MPI_COMM_NULL otherwise (no controller, or a
/// multi-process controller that is not MPI).
PARAVIZCOMMON_EXPORT MPI_Comm ControllerComm(vtkMultiProcessController* controller);

/// Logical AND of `flag` over all ranks.
PARAVIZCOMMON_EXPORT bool AllTrue(bool flag, vtkMultiProcessController* controller);

/// Whether `value` is the same on every rank.
PARAVIZCOMMON_EXPORT bool AllEqual(double value, vtkMultiProcessController* controller);

/// Sum of `value` over all ranks.
PARAVIZCOMMON_EXPORT long long GlobalSum(long long value, vtkMultiProcessController* controller);

/// The number of the controller's ranks on this rank's node (MPI_COMM_TYPE_SHARED); 1 without
/// an MPI controller of several ranks. Collective.
PARAVIZCOMMON_EXPORT int RanksOnThisNode(vtkMultiProcessController* controller);

/// Every rank's `mine`, indexed by rank.
PARAVIZCOMMON_EXPORT std::vector<std::string> AllGatherStrings(
  const std::string& mine, vtkMultiProcessController* controller);

/// Replaces `data` on every rank by rank `root`'s (two broadcasts: the size, then the bytes;
/// messages over 2 GiB are sent in pieces).
PARAVIZCOMMON_EXPORT void BroadcastString(std::string& data, int root,
                                          vtkMultiProcessController* controller);

/// Global bounds xmin xmax ymin ymax zmin zmax of the finite points of `input` (may be null)
/// over all ranks. False when there is no finite point anywhere.
PARAVIZCOMMON_EXPORT bool GlobalBounds(vtkPointSet* input, vtkMultiProcessController* controller,
                                       double bounds[6]);

/// Global maximum of the finite values of the 1-component point array `name` of `input`
/// (may be null); -1 when the array is absent everywhere.
PARAVIZCOMMON_EXPORT double GlobalArrayMax(vtkPointSet* input, const char* name,
                                           vtkMultiProcessController* controller);
} // namespace mpiutil
} // namespace paraviz

#endif
