// ParaViz: spatial partitioning of point data onto the ranks that own the boxes.
#include "vtkParaVizPartition.h"

#include "Balance.h"
#include "Decomposition.h"
#include "GhostRule.h"
#include "Layout.h"
#include "vtkParaVizMPIUtilities.h"
#include "vtkParaVizMetadata.h"
#include "vtkParaVizPointExchange.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt32Array.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkParaVizPartition);
vtkCxxSetObjectMacro(vtkParaVizPartition, Controller, vtkMultiProcessController);

namespace
{
using paraviz::mpiutil::AllTrue;
using paraviz::points::InputGhosts;
using paraviz::points::IsFinite;
using paraviz::points::IsInputGhost;
using paraviz::points::LocalRank;
using paraviz::points::NumberOfRanks;

/// The grid of the filter's GridDimensions for P ranks; false with `error` when it is invalid.
bool ChooseGrid(const int g[3], int P, std::array<int, 3>& dims, std::string& error)
{
  std::ostringstream s;
  if (g[0] == 0 && g[1] == 0 && g[2] == 0)
  {
    dims = paraviz::FactorGrid(P);
  }
  else if (g[0] < 1 || g[1] < 1 || g[2] < 1)
  {
    s << "GridDimensions " << g[0] << " " << g[1] << " " << g[2]
      << " is invalid: use 0 0 0 (automatic) or three ints >= 1.";
    error = s.str();
    return false;
  }
  else
  {
    dims = { g[0], g[1], g[2] };
  }
  const long long boxes = static_cast<long long>(dims[0]) * dims[1] * dims[2];
  if (boxes != P)
  {
    s << "GridDimensions " << dims[0] << "x" << dims[1] << "x" << dims[2] << " = " << boxes
      << " boxes, but there are " << P
      << " ranks: the product must equal the number of ranks "
         "(box b is owned by rank b). Use 0 0 0 for automatic.";
    error = s.str();
    return false;
  }
  return true;
}

/**
 * Collective. Whether every rank's input carries ParaViz metadata for a grid of `dims` with the
 * same cuts (e.g. a ParaViz reader's output); then `d` and `ghost` are that decomposition and
 * its ghost width.
 */
bool ReuseInputDecomposition(vtkPointSet* input, const std::array<int, 3>& dims,
                             vtkMultiProcessController* controller, paraviz::Decomposition& d,
                             double& ghost)
{
  paraviz::Decomposition given;
  int givenBox = -1;
  const bool mine =
    input && paraviz::metadata::Read(input, given, givenBox, &ghost) && given.GetDims() == dims;
  double checksum = 0.0;
  if (mine)
  {
    double weight = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      for (double c : given.GetCuts(a))
      {
        checksum += weight * c;
        weight += 1.0;
      }
    }
  }
  // Same cuts everywhere: the cut checksums agree (only asked when every rank has metadata).
  const bool reuse = AllTrue(mine, controller) && paraviz::mpiutil::AllEqual(checksum, controller);
  if (reuse)
  {
    d = given;
  }
  return reuse;
}

/**
 * vtkParaVizPartition::BalancedDecomposition (see the header); `boxes` the leaves of a
 * Bisection.
 */
bool BalancedCut(vtkPointSet* input, paraviz::balance::Balance balance,
                 const std::array<int, 3>& dims, int boxes, const std::array<double, 6>& bounds,
                 vtkMultiProcessController* controller, paraviz::Decomposition& d,
                 std::string& error)
{
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  vtkUnsignedCharArray* ghosts = InputGhosts(input);
  std::vector<vtkIdType> usable;
  usable.reserve(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (IsFinite(p) && !IsInputGhost(ghosts, i))
    {
      usable.push_back(i);
    }
  }
  const long long total = static_cast<long long>(
    paraviz::mpiutil::GlobalSum(static_cast<vtkIdType>(usable.size()), controller));
  const long long stride = paraviz::balance::SampleStride(total, paraviz::balance::MaxSample);
  std::vector<double> local;
  for (size_t k = 0; k < usable.size(); k += static_cast<size_t>(stride))
  {
    double p[3];
    input->GetPoint(usable[k], p);
    local.insert(local.end(), p, p + 3);
  }
  const MPI_Comm comm = paraviz::mpiutil::ControllerComm(controller);
  const std::vector<double> sample = comm == MPI_COMM_NULL || NumberOfRanks(controller) <= 1
    ? local
    : paraviz::balance::GatherSample(comm, local);
  const bool ok = balance == paraviz::balance::Balance::Slabs
    ? paraviz::balance::BalancedSlabs(sample, dims, bounds, d)
    : paraviz::balance::BalancedBisection(sample, boxes, bounds, d);
  if (!ok)
  {
    error = std::string("Cannot build the ") + paraviz::balance::BalanceName(balance) +
      " decomposition: " + d.GetError();
  }
  return ok;
}
/**
 * Collective (Balance Keep). The layout the ranks' data already has: the bounds of every rank's
 * finite, non-ghost points recognised as a grid or a bisection (layout::Resolve without
 * metadata: layout::FromBounds). False with the reason when they form neither; one rank: its
 * bounds as one box.
 */
bool KeptLayout(vtkPointSet* input, vtkMultiProcessController* controller,
                paraviz::Decomposition& d, std::vector<int>& boxOfRank, std::string& why)
{
  paraviz::layout::LocalPiece piece;
  vtkUnsignedCharArray* ghosts = InputGhosts(input);
  double* b = piece.Bounds;
  for (vtkIdType i = 0; input && i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!IsFinite(p) || IsInputGhost(ghosts, i))
    {
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = piece.HasData ? std::min(b[2 * a], p[a]) : p[a];
      b[2 * a + 1] = piece.HasData ? std::max(b[2 * a + 1], p[a]) : p[a];
    }
    piece.HasData = true;
  }
  const MPI_Comm comm = paraviz::mpiutil::ControllerComm(controller);
  if (NumberOfRanks(controller) == 1 || comm == MPI_COMM_NULL)
  {
    double bounds[6] = { 0, 1, 0, 1, 0, 1 };
    std::copy(b, b + (piece.HasData ? 6 : 0), bounds);
    vtkParaVizPartition::PadBounds(bounds);
    boxOfRank.assign(1, 0);
    return d.SetUniform({ { 1, 1, 1 } },
                        { { bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5] } });
  }
  const paraviz::layout::Partition p = paraviz::layout::Resolve(comm, piece);
  why = p.Reason;
  d = p.Boxes;
  boxOfRank = p.BoxOfRank;
  return p.Valid;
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
//------------------------------------------------------------------------------
bool vtkParaVizPartition::BalancedDecomposition(vtkPointSet* input, int balance,
                                                const std::array<int, 3>& dims, int boxes,
                                                const std::array<double, 6>& bounds,
                                                vtkMultiProcessController* controller,
                                                paraviz::Decomposition& d, std::string& error)
{
  if (balance != 1 && balance != 2)
  {
    error = "BalancedDecomposition: Balance must be 1 (Slabs) or 2 (Bisection)";
    return false;
  }
  return BalancedCut(input, static_cast<paraviz::balance::Balance>(balance), dims, boxes, bounds,
                     controller, d, error);
}

//------------------------------------------------------------------------------
bool vtkParaVizPartition::Redistribute(vtkPointSet* input, const paraviz::Decomposition& d,
                                       vtkMultiProcessController* controller, vtkPolyData* output,
                                       std::string& error, ExchangeResult* result,
                                       double ghostWidth, bool releaseInput)
{
  return paraviz::points::ExchangePoints(input, d, controller, output, error, result, ghostWidth,
                                         releaseInput, nullptr);
}

//------------------------------------------------------------------------------
bool vtkParaVizPartition::AddGhosts(vtkPointSet* input, const paraviz::Decomposition& d,
                                    const std::vector<int>& boxOfRank,
                                    vtkMultiProcessController* controller, vtkPolyData* output,
                                    std::string& error, ExchangeResult* result, double ghostWidth)
{
  return paraviz::points::ExchangePoints(input, d, controller, output, error, result, ghostWidth,
                                         false, &boxOfRank);
}

//------------------------------------------------------------------------------
bool vtkParaVizPartition::ExtractBox(vtkPointSet* input, const paraviz::Decomposition& d, int box,
                                     double ghostWidth, vtkPolyData* output, std::string& error,
                                     ExchangeResult* result, bool releaseInput)
{
  return paraviz::points::ExtractBox(input, d, box, ghostWidth, output, error, result,
                                     releaseInput);
}

//------------------------------------------------------------------------------
int vtkParaVizPartition::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                     vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfPointsSent = 0;
  this->NumberOfPointsReceived = 0;
  this->NumberOfPointsDropped = 0;
  this->ExchangeSkipped = 0;
  this->NumberOfGhostPoints = 0;
  this->NumberOfInputGhostsDropped = 0;
  this->ExchangeSeconds = 0;

  const int P = NumberOfRanks(this->Controller);
  const int rank = LocalRank(this->Controller);
  std::string error;
  if (this->Balance < 0 || this->Balance > 3)
  {
    vtkErrorMacro("Balance " << this->Balance
                             << " is invalid: use 0 (Uniform), 1 (Slabs), 2 (Bisection) or 3 "
                                "(Keep).");
    return 0;
  }
  auto balance = static_cast<paraviz::balance::Balance>(this->Balance);
  // Keep: the data stays where it is if its ranks' bounds form a grid or a bisection.
  paraviz::Decomposition d;
  std::vector<int> keptBoxOfRank;
  if (balance == paraviz::balance::Balance::Keep)
  {
    std::string why;
    if (!KeptLayout(input, this->Controller, d, keptBoxOfRank, why))
    {
      if (rank == 0)
      {
        vtkWarningMacro("Balance Keep: the ranks' data has no layout ParaViz can order ("
                        << why << "); redistributing it by Bisection instead.");
      }
      balance = paraviz::balance::Balance::Bisection;
      keptBoxOfRank.clear();
    }
  }
  const bool keep = !keptBoxOfRank.empty();
  const bool bisection = balance == paraviz::balance::Balance::Bisection;
  std::array<int, 3> dims{ { P, 1, 1 } };
  if (!bisection && !ChooseGrid(this->GridDimensions, P, dims, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  // Input that already carries ParaViz metadata for this grid (e.g. a ParaViz reader's output)
  // keeps its decomposition when DomainBounds is automatic and the cut is uniform, so it stays
  // in place.
  const double* db = this->DomainBounds;
  const bool userBounds = db[0] < db[1] && db[2] < db[3] && db[4] < db[5];
  const bool uniform = balance == paraviz::balance::Balance::Uniform;
  double inputGhost = 0.0;
  if (!keep &&
      (userBounds || !uniform ||
       !ReuseInputDecomposition(input, dims, this->Controller, d, inputGhost)))
  {
    double bounds[6];
    if (userBounds)
    {
      std::copy(db, db + 6, bounds);
    }
    else if (!paraviz::mpiutil::GlobalBounds(input, this->Controller, bounds))
    {
      // No finite point anywhere: any valid domain will do.
      const double unit[6] = { 0, 1, 0, 1, 0, 1 };
      std::copy(unit, unit + 6, bounds);
    }
    vtkParaVizPartition::PadBounds(bounds);
    const std::array<double, 6> domain{ { bounds[0], bounds[1], bounds[2], bounds[3], bounds[4],
                                          bounds[5] } };
    if (uniform && !d.SetUniform(dims, domain))
    {
      vtkErrorMacro("Cannot build the decomposition: " << d.GetError());
      return 0;
    }
    if (!uniform && !BalancedCut(input, balance, dims, P, domain, this->Controller, d, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    inputGhost = 0.0;
  }

  // The ghost width must be known before the exchange: it decides which copies travel. With a
  // "radius" array the radii as they are now decide (a Calculator between a reader and this
  // filter may have changed them, so the reader's width is stale); else the input's width.
  double ghost = this->GhostWidth;
  if (ghost < 0)
  {
    const double radius = paraviz::mpiutil::GlobalArrayMax(input, "radius", this->Controller);
    ghost = radius >= 0 ? radius : inputGhost;
  }
  ExchangeResult stats;
  const bool exchanged = keep
    ? vtkParaVizPartition::AddGhosts(input, d, keptBoxOfRank, this->Controller, output, error,
                                     &stats, ghost)
    : vtkParaVizPartition::Redistribute(input, d, this->Controller, output, error, &stats, ghost);
  if (!exchanged)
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
    vtkWarningMacro("Dropped " << stats.GlobalDropped
                               << " point(s) with non-finite (NaN/Inf) coordinates.");
  }
  if (input)
  {
    // Keep the input's field data (e.g. the reader's box), then (re)attach the metadata.
    output->GetFieldData()->PassData(input->GetFieldData());
  }
  paraviz::metadata::Attach(output, d, keep ? keptBoxOfRank[rank] : rank, ghost);
  paraviz::metadata::AttachGhostStatistics(output, stats.Ghosts, stats.Seconds);

  this->NumberOfPointsSent = stats.Sent;
  this->NumberOfPointsReceived = stats.Received;
  this->NumberOfPointsDropped = stats.Dropped;
  this->ExchangeSkipped = stats.Skipped ? 1 : 0;
  this->NumberOfGhostPoints = stats.Ghosts;
  this->NumberOfInputGhostsDropped = stats.InputGhosts;
  this->ExchangeSeconds = stats.Seconds;
  return 1;
}

//------------------------------------------------------------------------------
void vtkParaVizPartition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridDimensions: " << this->GridDimensions[0] << " " << this->GridDimensions[1]
     << " " << this->GridDimensions[2] << "\n";
  os << indent << "Balance: " << this->Balance << "\n";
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
  os << indent << "NumberOfGhostPoints: " << this->NumberOfGhostPoints << "\n";
  os << indent << "NumberOfInputGhostsDropped: " << this->NumberOfInputGhostsDropped << "\n";
  os << indent << "ExchangeSeconds: " << this->ExchangeSeconds << "\n";
}
