#include "vtkParaVizMPIUtilities.h"

#include "vtkDataArray.h"
#include "vtkMPI.h"
#include "vtkMPICommunicator.h"
#include "vtkMPIController.h"
#include "vtkMultiProcessController.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

#include <algorithm>
#include <cmath>

namespace paraviz
{
namespace mpiutil
{
namespace
{
/// The communicator to reduce over, or MPI_COMM_NULL when this rank answers alone.
MPI_Comm CollectiveComm(vtkMultiProcessController* controller)
{
  if (!controller || controller->GetNumberOfProcesses() <= 1)
  {
    return MPI_COMM_NULL;
  }
  return ControllerComm(controller);
}
} // namespace

//------------------------------------------------------------------------------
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

//------------------------------------------------------------------------------
int RanksOnThisNode(vtkMultiProcessController* controller)
{
  const MPI_Comm comm = CollectiveComm(controller);
  if (comm == MPI_COMM_NULL)
  {
    return 1;
  }
  MPI_Comm node = MPI_COMM_NULL;
  int size = 1;
  if (MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node) == MPI_SUCCESS &&
      node != MPI_COMM_NULL)
  {
    MPI_Comm_size(node, &size);
    MPI_Comm_free(&node);
  }
  return size;
}

//------------------------------------------------------------------------------
bool AllTrue(bool flag, vtkMultiProcessController* controller)
{
  const MPI_Comm comm = CollectiveComm(controller);
  if (comm == MPI_COMM_NULL)
  {
    return flag;
  }
  int mine = flag ? 1 : 0;
  int all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, comm);
  return all == 1;
}

//------------------------------------------------------------------------------
void BroadcastString(std::string& data, int root, vtkMultiProcessController* controller)
{
  const MPI_Comm comm = CollectiveComm(controller);
  if (comm == MPI_COMM_NULL)
  {
    return;
  }
  unsigned long long size = data.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, root, comm);
  data.resize(static_cast<size_t>(size));
  const unsigned long long piece = 1ULL << 30;
  for (unsigned long long at = 0; at < size; at += piece)
  {
    const int n = static_cast<int>(std::min(piece, size - at));
    MPI_Bcast(&data[static_cast<size_t>(at)], n, MPI_CHAR, root, comm);
  }
}

//------------------------------------------------------------------------------
bool AllEqual(double value, vtkMultiProcessController* controller)
{
  const MPI_Comm comm = CollectiveComm(controller);
  if (comm == MPI_COMM_NULL)
  {
    return true;
  }
  // The minimum of the value and of its negation in one reduction: min == max.
  double mine[2] = { value, -value };
  double mins[2];
  MPI_Allreduce(mine, mins, 2, MPI_DOUBLE, MPI_MIN, comm);
  return mins[0] == -mins[1];
}

//------------------------------------------------------------------------------
long long GlobalSum(long long value, vtkMultiProcessController* controller)
{
  const MPI_Comm comm = CollectiveComm(controller);
  if (comm == MPI_COMM_NULL)
  {
    return value;
  }
  long long all = 0;
  MPI_Allreduce(&value, &all, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return all;
}

//------------------------------------------------------------------------------
std::vector<std::string> AllGatherStrings(const std::string& mine,
                                          vtkMultiProcessController* controller)
{
  const MPI_Comm comm = CollectiveComm(controller);
  if (comm == MPI_COMM_NULL)
  {
    return { mine };
  }
  const int P = controller->GetNumberOfProcesses();
  int len = static_cast<int>(mine.size());
  std::vector<int> lens(P, 0);
  MPI_Allgather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, comm);
  std::vector<int> displs(P, 0);
  int total = 0;
  for (int r = 0; r < P; ++r)
  {
    displs[r] = total;
    total += lens[r];
  }
  std::vector<char> buffer(static_cast<size_t>(std::max(total, 1)));
  MPI_Allgatherv(mine.data(), len, MPI_CHAR, buffer.data(), lens.data(), displs.data(), MPI_CHAR,
                 comm);
  std::vector<std::string> all(P);
  for (int r = 0; r < P; ++r)
  {
    all[r].assign(buffer.data() + displs[r], static_cast<size_t>(lens[r]));
  }
  return all;
}

//------------------------------------------------------------------------------
bool GlobalBounds(vtkPointSet* input, vtkMultiProcessController* controller, double bounds[6])
{
  // mins and negated maxes, so a single MPI_MIN reduction does both.
  double local[6] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX,
                      VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      local[a] = std::min(local[a], p[a]);
      local[3 + a] = std::min(local[3 + a], -p[a]);
    }
  }
  double global[6];
  const MPI_Comm comm = CollectiveComm(controller);
  if (comm != MPI_COMM_NULL)
  {
    MPI_Allreduce(local, global, 6, MPI_DOUBLE, MPI_MIN, comm);
  }
  else
  {
    std::copy(local, local + 6, global);
  }
  if (global[0] == VTK_DOUBLE_MAX)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = global[a];
    bounds[2 * a + 1] = -global[3 + a];
  }
  return true;
}

//------------------------------------------------------------------------------
double GlobalArrayMax(vtkPointSet* input, const char* name, vtkMultiProcessController* controller)
{
  double local = -1.0;
  vtkDataArray* array = input ? input->GetPointData()->GetArray(name) : nullptr;
  if (array && array->GetNumberOfComponents() == 1)
  {
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      const double v = array->GetComponent(i, 0);
      if (std::isfinite(v))
      {
        local = std::max(local, v);
      }
    }
  }
  double global = local;
  const MPI_Comm comm = CollectiveComm(controller);
  if (comm != MPI_COMM_NULL)
  {
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
  }
  return global;
}
} // namespace mpiutil
} // namespace paraviz
