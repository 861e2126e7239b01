// ParaViz: spatial partitioning of point data onto the ranks that own the boxes.
#include "vtkParaVizPartition.h"

#include "Decomposition.h"
#include "vtkParaVizMPIUtilities.h"
#include "vtkParaVizMetadata.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMPI.h"
#include "vtkMPICommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkParaVizPartition);
vtkCxxSetObjectMacro(vtkParaVizPartition, Controller, vtkMultiProcessController);

namespace
{
int NumberOfRanks(vtkMultiProcessController* c)
{
  return c ? c->GetNumberOfProcesses() : 1;
}

int LocalRank(vtkMultiProcessController* c)
{
  return c ? c->GetLocalProcessId() : 0;
}

bool IsFinite(const double p[3])
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

/// One entry per numeric point array: what must agree between ranks.
struct ArraySpec
{
  std::string Name;
  int Type;
  int Components;
};

std::string SchemaString(int pointsType, const std::vector<ArraySpec>& specs)
{
  std::ostringstream s;
  s << "points:" << pointsType << ";";
  for (const auto& a : specs)
  {
    s << a.Name << ":" << a.Type << ":" << a.Components << ";";
  }
  return s.str();
}

/// All-gathers a string from every rank (P > 1, valid communicator).
std::vector<std::string> AllGatherStrings(const std::string& mine, MPI_Comm comm, int P)
{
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
  MPI_Allgatherv(
    mine.data(), len, MPI_CHAR, buffer.data(), lens.data(), displs.data(), MPI_CHAR, comm);
  std::vector<std::string> all(P);
  for (int r = 0; r < P; ++r)
  {
    all[r].assign(buffer.data() + displs[r], static_cast<size_t>(lens[r]));
  }
  return all;
}
} // namespace

//------------------------------------------------------------------------------
vtkParaVizPartition::vtkParaVizPartition()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkParaVizPartition::~vtkParaVizPartition()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkParaVizPartition::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkParaVizPartition::AllTrue(bool flag, vtkMultiProcessController* controller)
{
  const MPI_Comm comm = paraviz::mpiutil::ControllerComm(controller);
  if (NumberOfRanks(controller) <= 1 || comm == MPI_COMM_NULL)
  {
    return flag;
  }
  int mine = flag ? 1 : 0;
  int all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, comm);
  return all == 1;
}

//------------------------------------------------------------------------------
void vtkParaVizPartition::PadBounds(double bounds[6])
{
  for (int a = 0; a < 3; ++a)
  {
    if (!(bounds[2 * a] < bounds[2 * a + 1]))
    {
      const double c = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
      bounds[2 * a] = c - 0.5;
      bounds[2 * a + 1] = c + 0.5;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkParaVizPartition::GlobalBounds(vtkPointSet* input,
  vtkMultiProcessController* controller,
  double bounds[6])
{
  // mins and negated maxes, so a single MPI_MIN reduction does both.
  double local[6] = {
    VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX
  };
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!IsFinite(p))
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
  const MPI_Comm comm = paraviz::mpiutil::ControllerComm(controller);
  if (NumberOfRanks(controller) > 1 && comm != MPI_COMM_NULL)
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
double vtkParaVizPartition::GlobalArrayMax(vtkPointSet* input,
  const char* name,
  vtkMultiProcessController* controller)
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
  const MPI_Comm comm = paraviz::mpiutil::ControllerComm(controller);
  if (NumberOfRanks(controller) > 1 && comm != MPI_COMM_NULL)
  {
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
  }
  return global;
}

//------------------------------------------------------------------------------
bool vtkParaVizPartition::Redistribute(vtkPointSet* input,
  const paraviz::Decomposition& d,
  vtkMultiProcessController* controller,
  vtkPolyData* output,
  std::string& error,
  ExchangeResult* result)
{
  ExchangeResult stats;
  error.clear();
  output->Initialize();
  const int P = NumberOfRanks(controller);
  const int rank = LocalRank(controller);
  const MPI_Comm comm = paraviz::mpiutil::ControllerComm(controller);
  if (!d.IsValid())
  {
    error = "invalid decomposition: " + d.GetError();
    return false;
  }
  if (d.GetNumberOfBoxes() != P)
  {
    std::ostringstream s;
    s << "the decomposition has " << d.GetNumberOfBoxes() << " boxes (" << d.GetDims()[0] << "x"
      << d.GetDims()[1] << "x" << d.GetDims()[2] << ") but there are " << P
      << " ranks; box b is owned by rank b, so they must be equal";
    error = s.str();
    return false;
  }
  if (P > 1 && comm == MPI_COMM_NULL)
  {
    error = "more than one rank but the controller is not an MPI controller";
    return false;
  }

  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  vtkPoints* inPoints = input ? input->GetPoints() : nullptr;

  // Which arrays travel: numeric point arrays, in the input's order.
  std::vector<ArraySpec> specs;
  std::vector<vtkDataArray*> arrays;
  if (input)
  {
    vtkPointData* pd = input->GetPointData();
    for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* abstract = pd->GetAbstractArray(i);
      vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
      if (!array || !array->GetName())
      {
        if (abstract)
        {
          std::string name = abstract->GetName() ? abstract->GetName() : "(unnamed)";
          stats.Warning += "dropped non-numeric or unnamed point array '" + name + "'. ";
        }
        continue;
      }
      specs.push_back({ array->GetName(), array->GetDataType(), array->GetNumberOfComponents() });
      arrays.push_back(array);
    }
  }
  const int pointsType = inPoints ? inPoints->GetDataType() : VTK_DOUBLE;

  // The arrays of the ranks that have points must agree; empty ranks adopt them.
  std::string schema = SchemaString(pointsType, specs);
  if (P > 1)
  {
    const std::vector<std::string> all = AllGatherStrings(n > 0 ? schema : std::string(), comm, P);
    std::string reference;
    for (int r = 0; r < P; ++r)
    {
      if (all[r].empty())
      {
        continue;
      }
      if (reference.empty())
      {
        reference = all[r];
      }
      else if (all[r] != reference)
      {
        std::ostringstream s;
        s << "the point arrays differ between ranks (rank " << r << ": '" << all[r] << "' vs '"
          << reference << "')";
        error = s.str();
        return false;
      }
    }
    if (n == 0 && !reference.empty() && reference != schema)
    {
      // Rebuild the spec list from the reference schema (this rank has no data to send).
      specs.clear();
      arrays.clear();
      std::istringstream in(reference);
      std::string item;
      bool first = true;
      int refPointsType = VTK_DOUBLE;
      while (std::getline(in, item, ';'))
      {
        if (item.empty())
        {
          continue;
        }
        const size_t c2 = item.rfind(':');
        const size_t c1 = item.rfind(':', c2 - 1);
        if (first)
        {
          refPointsType = std::stoi(item.substr(item.find(':') + 1));
          first = false;
          continue;
        }
        specs.push_back({ item.substr(0, c1),
          std::stoi(item.substr(c1 + 1, c2 - c1 - 1)),
          std::stoi(item.substr(c2 + 1)) });
        arrays.push_back(nullptr);
      }
      schema = SchemaString(refPointsType, specs);
    }
  }
  int outPointsType = pointsType;
  {
    const size_t colon = schema.find(':');
    outPointsType = std::stoi(schema.substr(colon + 1, schema.find(';') - colon - 1));
  }

  // Owner of every point; -1 for non-finite points (dropped).
  std::vector<int> owner(static_cast<size_t>(n));
  bool localInPlace = true;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    inPoints->GetPoint(i, p);
    if (!IsFinite(p))
    {
      owner[i] = -1;
      ++stats.Dropped;
      continue;
    }
    owner[i] = d.OwnerOf(p);
    if (owner[i] != rank)
    {
      localInPlace = false;
    }
  }
  stats.GlobalDropped = stats.Dropped;
  if (P > 1)
  {
    long long mine = stats.Dropped;
    long long all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_LONG_LONG, MPI_SUM, comm);
    stats.GlobalDropped = static_cast<vtkIdType>(all);
  }
  stats.Skipped = vtkParaVizPartition::AllTrue(localInPlace, controller);

  vtkIdType outCount = 0;
  if (stats.Skipped && stats.Dropped == 0)
  {
    // Already partitioned: pass the points and arrays through without copying.
    outCount = n;
    if (inPoints)
    {
      output->SetPoints(inPoints);
    }
    else
    {
      vtkNew<vtkPoints> empty;
      empty->SetDataType(outPointsType);
      output->SetPoints(empty);
    }
    for (size_t a = 0; a < specs.size(); ++a)
    {
      if (arrays[a])
      {
        output->GetPointData()->AddArray(arrays[a]);
      }
      else
      {
        vtkSmartPointer<vtkDataArray> empty;
        empty.TakeReference(vtkDataArray::CreateDataArray(specs[a].Type));
        empty->SetName(specs[a].Name.c_str());
        empty->SetNumberOfComponents(specs[a].Components);
        output->GetPointData()->AddArray(empty);
      }
    }
  }
  else
  {
    // Order the points by destination (counting sort); dropped points go nowhere.
    std::vector<int> sendCounts(P, 0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (owner[i] >= 0)
      {
        ++sendCounts[owner[i]];
      }
    }
    std::vector<vtkIdType> start(P + 1, 0);
    for (int r = 0; r < P; ++r)
    {
      start[r + 1] = start[r] + sendCounts[r];
    }
    std::vector<vtkIdType> order(static_cast<size_t>(start[P]));
    {
      std::vector<vtkIdType> fill(start.begin(), start.end() - 1);
      for (vtkIdType i = 0; i < n; ++i)
      {
        if (owner[i] >= 0)
        {
          order[fill[owner[i]]++] = i;
        }
      }
    }
    // Already partitioned but with dropped points: compact locally, no communication (the
    // other ranks may not be in this branch at all).
    const bool localOnly = P == 1 || stats.Skipped;
    std::vector<int> recvCounts(P, 0);
    if (!localOnly)
    {
      MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, comm);
    }
    else
    {
      recvCounts = sendCounts;
    }
    for (int r = 0; r < P; ++r)
    {
      outCount += recvCounts[r];
      if (r != rank)
      {
        stats.Sent += sendCounts[r];
        stats.Received += recvCounts[r];
      }
    }

    // Byte counts must fit MPI's int counts; agree on that before exchanging anything.
    size_t rowBytes = 3 * static_cast<size_t>(vtkDataArray::GetDataTypeSize(outPointsType));
    for (const auto& s : specs)
    {
      rowBytes = std::max(
        rowBytes, static_cast<size_t>(s.Components) * vtkDataArray::GetDataTypeSize(s.Type));
    }
    bool fits = true;
    long long totalRecv = 0;
    long long totalSend = 0;
    for (int r = 0; r < P; ++r)
    {
      totalSend += static_cast<long long>(sendCounts[r]) * static_cast<long long>(rowBytes);
      totalRecv += static_cast<long long>(recvCounts[r]) * static_cast<long long>(rowBytes);
    }
    fits = localOnly || (totalSend <= INT_MAX && totalRecv <= INT_MAX);
    if (!localOnly && !vtkParaVizPartition::AllTrue(fits, controller))
    {
      error = "an array to exchange exceeds 2 GiB on a rank; use more ranks";
      output->Initialize();
      return false;
    }

    // Exchanges one array (tuples of `tupleBytes`) in the destination order.
    auto exchange = [&](vtkDataArray* in, vtkDataArray* out, int tupleBytes)
    {
      std::vector<char> sendBuffer(static_cast<size_t>(start[P]) * tupleBytes + 1);
      if (in)
      {
        const char* base = static_cast<const char*>(in->GetVoidPointer(0));
        for (size_t k = 0; k < order.size(); ++k)
        {
          std::memcpy(sendBuffer.data() + k * tupleBytes,
            base + order[k] * tupleBytes,
            static_cast<size_t>(tupleBytes));
        }
      }
      char* recvBase = outCount > 0 ? static_cast<char*>(out->GetVoidPointer(0)) : nullptr;
      if (localOnly)
      {
        if (outCount > 0)
        {
          std::memcpy(recvBase, sendBuffer.data(), static_cast<size_t>(outCount) * tupleBytes);
        }
        return;
      }
      std::vector<int> sc(P), sd(P), rc(P), rd(P);
      int soff = 0;
      int roff = 0;
      for (int r = 0; r < P; ++r)
      {
        sc[r] = sendCounts[r] * tupleBytes;
        sd[r] = soff;
        soff += sc[r];
        rc[r] = recvCounts[r] * tupleBytes;
        rd[r] = roff;
        roff += rc[r];
      }
      char dummy = 0;
      MPI_Alltoallv(sendBuffer.data(),
        sc.data(),
        sd.data(),
        MPI_BYTE,
        recvBase ? recvBase : &dummy,
        rc.data(),
        rd.data(),
        MPI_BYTE,
        comm);
    };

    vtkNew<vtkPoints> points;
    points->SetDataType(outPointsType);
    points->SetNumberOfPoints(outCount);
    exchange(inPoints ? inPoints->GetData() : nullptr,
      points->GetData(),
      3 * vtkDataArray::GetDataTypeSize(outPointsType));
    output->SetPoints(points);
    for (size_t a = 0; a < specs.size(); ++a)
    {
      vtkSmartPointer<vtkDataArray> out;
      out.TakeReference(vtkDataArray::CreateDataArray(specs[a].Type));
      out->SetName(specs[a].Name.c_str());
      out->SetNumberOfComponents(specs[a].Components);
      out->SetNumberOfTuples(outCount);
      exchange(arrays[a], out, specs[a].Components * vtkDataArray::GetDataTypeSize(specs[a].Type));
      output->GetPointData()->AddArray(out);
    }
  }

  // One vertex cell per point.
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfValues(outCount + 1);
  connectivity->SetNumberOfValues(outCount);
  for (vtkIdType i = 0; i < outCount; ++i)
  {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(outCount, outCount);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  output->SetVerts(verts);

  if (result)
  {
    *result = stats;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkParaVizPartition::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfPointsSent = 0;
  this->NumberOfPointsReceived = 0;
  this->NumberOfPointsDropped = 0;
  this->ExchangeSkipped = 0;

  const int P = NumberOfRanks(this->Controller);
  const int rank = LocalRank(this->Controller);

  std::array<int, 3> dims;
  const int* g = this->GridDimensions;
  if (g[0] == 0 && g[1] == 0 && g[2] == 0)
  {
    dims = paraviz::FactorGrid(P);
  }
  else
  {
    if (g[0] < 1 || g[1] < 1 || g[2] < 1)
    {
      vtkErrorMacro("GridDimensions " << g[0] << " " << g[1] << " " << g[2]
                                      << " is invalid: use 0 0 0 (automatic) or three ints >= 1.");
      return 0;
    }
    dims = { g[0], g[1], g[2] };
  }
  if (static_cast<long long>(dims[0]) * dims[1] * dims[2] != P)
  {
    vtkErrorMacro("GridDimensions " << dims[0] << "x" << dims[1] << "x" << dims[2] << " = "
                                    << static_cast<long long>(dims[0]) * dims[1] * dims[2]
                                    << " boxes, but there are " << P
                                    << " ranks: the product must equal the number of ranks "
                                       "(box b is owned by rank b). Use 0 0 0 for automatic.");
    return 0;
  }

  const double* db = this->DomainBounds;
  const bool userBounds = db[0] < db[1] && db[2] < db[3] && db[4] < db[5];

  // Input that already carries ParaViz metadata for this grid (e.g. a ParaViz reader's output)
  // keeps its decomposition when DomainBounds is automatic, so it stays in place. Decided
  // collectively: every rank must have the same metadata.
  paraviz::Decomposition d;
  bool reuse = false;
  double inputGhost = 0.0;
  if (!userBounds)
  {
    paraviz::Decomposition given;
    int givenBox = -1;
    bool mine = input && paraviz::metadata::Read(input, given, givenBox, &inputGhost) &&
      given.GetDims() == dims;
    double sums[2] = { 0.0, 0.0 };
    if (mine)
    {
      double weight = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        for (double c : given.GetCuts(a))
        {
          sums[0] += weight * c;
          weight += 1.0;
        }
      }
      sums[1] = -sums[0];
    }
    reuse = vtkParaVizPartition::AllTrue(mine, this->Controller);
    const MPI_Comm comm = paraviz::mpiutil::ControllerComm(this->Controller);
    if (reuse && P > 1 && comm != MPI_COMM_NULL)
    {
      double mins[2];
      MPI_Allreduce(sums, mins, 2, MPI_DOUBLE, MPI_MIN, comm);
      reuse = mins[0] == -mins[1]; // min == max of the cut checksums: same cuts everywhere
    }
    if (reuse)
    {
      d = given;
    }
  }
  if (!reuse)
  {
    double bounds[6];
    if (userBounds)
    {
      std::copy(db, db + 6, bounds);
    }
    else if (!vtkParaVizPartition::GlobalBounds(input, this->Controller, bounds))
    {
      // No finite point anywhere: any valid domain will do.
      const double unit[6] = { 0, 1, 0, 1, 0, 1 };
      std::copy(unit, unit + 6, bounds);
    }
    vtkParaVizPartition::PadBounds(bounds);
    if (!d.SetUniform(dims, { bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5] }))
    {
      vtkErrorMacro("Cannot build the decomposition: " << d.GetError());
      return 0;
    }
    inputGhost = 0.0;
  }

  std::string error;
  ExchangeResult stats;
  if (!vtkParaVizPartition::Redistribute(input, d, this->Controller, output, error, &stats))
  {
    vtkErrorMacro("Partition failed: " << error);
    output->Initialize();
    return 0;
  }
  if (!stats.Warning.empty())
  {
    vtkWarningMacro(<< stats.Warning);
  }
  if (stats.GlobalDropped > 0 && rank == 0)
  {
    vtkWarningMacro(
      "Dropped " << stats.GlobalDropped << " point(s) with non-finite (NaN/Inf) coordinates.");
  }
  if (input)
  {
    // Keep the input's field data (e.g. the reader's box), then (re)attach the metadata.
    output->GetFieldData()->PassData(input->GetFieldData());
  }

  double ghost = this->GhostWidth;
  if (ghost < 0)
  {
    ghost = std::max(
      inputGhost, vtkParaVizPartition::GlobalArrayMax(output, "radius", this->Controller));
  }
  paraviz::metadata::Attach(output, d, rank, ghost);

  this->NumberOfPointsSent = stats.Sent;
  this->NumberOfPointsReceived = stats.Received;
  this->NumberOfPointsDropped = stats.Dropped;
  this->ExchangeSkipped = stats.Skipped ? 1 : 0;
  return 1;
}

//------------------------------------------------------------------------------
void vtkParaVizPartition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridDimensions: " << this->GridDimensions[0] << " " << this->GridDimensions[1]
     << " " << this->GridDimensions[2] << "\n";
  os << indent << "DomainBounds:";
  for (int i = 0; i < 6; ++i)
  {
    os << " " << this->DomainBounds[i];
  }
  os << "\n";
  os << indent << "GhostWidth: " << this->GhostWidth << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "NumberOfPointsSent: " << this->NumberOfPointsSent << "\n";
  os << indent << "NumberOfPointsReceived: " << this->NumberOfPointsReceived << "\n";
  os << indent << "NumberOfPointsDropped: " << this->NumberOfPointsDropped << "\n";
  os << indent << "ExchangeSkipped: " << this->ExchangeSkipped << "\n";
}
