#include "vtkParaVizMPIUtilities.h"

#include "vtkMPI.h"
#include "vtkMPICommunicator.h"
#include "vtkMPIController.h"
#include "vtkMultiProcessController.h"

namespace paraviz
{
namespace mpiutil
{
MPI_Comm ControllerComm(vtkMultiProcessController* controller)
{
  if (auto* mpi = vtkMPIController::SafeDownCast(controller))
  {
    auto* comm = vtkMPICommunicator::SafeDownCast(mpi->GetCommunicator());
    if (comm && comm->GetMPIComm() && comm->GetMPIComm()->GetHandle())
    {
      return *comm->GetMPIComm()->GetHandle();
    }
    return MPI_COMM_NULL;
  }
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized && controller && controller->GetNumberOfProcesses() == 1)
  {
    return MPI_COMM_SELF;
  }
  return MPI_COMM_NULL;
}
} // namespace mpiutil
} // namespace paraviz
