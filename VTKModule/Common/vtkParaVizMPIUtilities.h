// ParaViz VTK adapters: the one place where a vtkMultiProcessController becomes an MPI
// communicator, and the small collective helpers that the readers, the partition filter and the
// view share. Internal (not a VTK class, not wrapped).
#ifndef vtkParaVizMPIUtilities_h
#define vtkParaVizMPIUtilities_h

#include "ParaVizCommonModule.h" // for export macro

#include <mpi.h>

class vtkMultiProcessController;

namespace paraviz
{
namespace mpiutil
{
/// The MPI communicator of a vtkMPIController; MPI_COMM_SELF for a one-process non-MPI
/// controller when MPI is initialized; MPI_COMM_NULL otherwise (no controller, or a
/// multi-process controller that is not MPI).
PARAVIZCOMMON_EXPORT MPI_Comm ControllerComm(vtkMultiProcessController* controller);
} // namespace mpiutil
} // namespace paraviz

#endif
