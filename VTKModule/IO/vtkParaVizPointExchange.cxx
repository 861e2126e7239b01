// ParaViz: the point exchange (see vtkParaVizPointExchange.h).
#include "vtkParaVizPointExchange.h"

#include "Decomposition.h"
#include "GhostRule.h"
#include "PointTransport.h"
#include "vtkParaVizHugePages.h"
#include "vtkParaVizMPIUtilities.h"
#include "vtkParaVizRangeArrays.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt32Array.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>

namespace paraviz
{
namespace points
{
namespace
{
using paraviz::mpiutil::AllTrue;

/// One entry per numeric point array: what must agree between ranks.
struct ArraySpec
{
  std::string Name;
  int Type;
  int Components;
};

/// What travels: the points' data type and the numeric point arrays, ordered by name
/// (Arrays[a] is null on a rank that has no data and adopted the others' arrays).
struct ArrayPlan
{
  int PointsType = VTK_DOUBLE;
  std::vector<ArraySpec> Specs;
  std::vector<vtkDataArray*> Arrays;

  std::string Schema() const
  {
    std::ostringstream s;
    s << "points:" << this->PointsType << ";";
    for (const auto& a : this->Specs)
    {
      s << a.Name << ":" << a.Type << ":" << a.Components << ";";
    }
    return s.str();
  }

  /// Replaces the plan by the one `schema` describes (no local arrays).
  void Adopt(const std::string& schema)
  {
    this->Specs.clear();
    this->Arrays.clear();
    std::istringstream in(schema);
    std::string item;
    bool first = true;
    while (std::getline(in, item, ';'))
    {
      if (item.empty())
      {
        continue;
      }
      if (first)
      {
        this->PointsType = std::stoi(item.substr(item.find(':') + 1));
        first = false;
        continue;
      }
      const size_t c2 = item.rfind(':');
      const size_t c1 = item.rfind(':', c2 - 1);
      this->Specs.push_back({ item.substr(0, c1), std::stoi(item.substr(c1 + 1, c2 - c1 - 1)),
                              std::stoi(item.substr(c2 + 1)) });
      this->Arrays.push_back(nullptr);
    }
  }
};

/// The numeric, named point arrays of `input` but its ghost array; the others are named in
/// `warning`.
ArrayPlan CollectArrays(vtkPointSet* input, std::string& warning)
{
  ArrayPlan plan;
  if (!input)
  {
    return plan;
  }
  if (input->GetPoints())
  {
    plan.PointsType = input->GetPoints()->GetDataType();
  }
  vtkPointData* pd = input->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* abstract = pd->GetAbstractArray(i);
    vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
    if (abstract && abstract->GetName() &&
        std::strcmp(abstract->GetName(), vtkDataSetAttributes::GhostArrayName()) == 0)
    {
      continue; // ghosts are recomputed, never carried
    }
    if (!array || !array->GetName())
    {
      if (abstract)
      {
        std::string name = abstract->GetName() ? abstract->GetName() : "(unnamed)";
        warning += "dropped non-numeric or unnamed point array '" + name + "'. ";
      }
      continue;
    }
    plan.Specs.push_back(
      { array->GetName(), array->GetDataType(), array->GetNumberOfComponents() });
    plan.Arrays.push_back(array);
  }
  // By name: ranks whose producer added the arrays in different orders (Redistribute DataSet
  // does) still exchange them in the same order.
  std::vector<size_t> order(plan.Arrays.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&plan](size_t x, size_t y) { return plan.Specs[x].Name < plan.Specs[y].Name; });
  ArrayPlan sorted = plan;
  for (size_t k = 0; k < order.size(); ++k)
  {
    sorted.Specs[k] = plan.Specs[order[k]];
    sorted.Arrays[k] = plan.Arrays[order[k]];
  }
  return sorted;
}

/**
 * Collective. The arrays of the ranks that have points (n > 0) must agree; a rank without points
 * adopts theirs, so every rank builds the same output arrays. False with `error` otherwise.
 */
bool AgreeOnArrays(ArrayPlan& plan, vtkIdType n, vtkMultiProcessController* controller,
                   std::string& error)
{
  if (NumberOfRanks(controller) <= 1)
  {
    return true;
  }
  const std::string schema = plan.Schema();
  const std::vector<std::string> all =
    paraviz::mpiutil::AllGatherStrings(n > 0 ? schema : std::string(), controller);
  std::string reference;
  for (size_t r = 0; r < all.size(); ++r)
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
    plan.Adopt(reference);
  }
  return true;
}

/// A ghost array (vtkDataSetAttributes::GhostArrayName()) of `n` zeros: no point is a ghost.
vtkSmartPointer<vtkUnsignedCharArray> NewGhostArray(vtkIdType n)
{
  vtkSmartPointer<vtkUnsignedCharArray> ghosts = paraviz::NewRangeArrayOf<vtkUnsignedCharArray>();
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(n);
  paraviz::AdviseHugePages(ghosts);
  ghosts->FillValue(0);
  return ghosts;
}

/// Output = the input's points and arrays as they are (shallow), empty arrays where adopted;
/// with `withGhostArray` a ghost array of zeros (no input point is a ghost: they were dropped).
void PassThrough(vtkPoints* inPoints, const ArrayPlan& plan, bool withGhostArray,
                 vtkPolyData* output)
{
  if (inPoints)
  {
    output->SetPoints(inPoints);
  }
  else
  {
    output->SetPoints(paraviz::NewRangePoints(plan.PointsType, 0));
  }
  for (size_t a = 0; a < plan.Specs.size(); ++a)
  {
    if (plan.Arrays[a])
    {
      output->GetPointData()->AddArray(plan.Arrays[a]);
      continue;
    }
    vtkSmartPointer<vtkDataArray> empty = paraviz::NewRangeArray(plan.Specs[a].Type);
    empty->SetName(plan.Specs[a].Name.c_str());
    empty->SetNumberOfComponents(plan.Specs[a].Components);
    output->GetPointData()->AddArray(empty);
  }
  if (withGhostArray)
  {
    output->GetPointData()->AddArray(NewGhostArray(output->GetNumberOfPoints()));
  }
}

/// The largest tuple in bytes among the points and the arrays of `plan`.
size_t RowBytes(const ArrayPlan& plan)
{
  size_t rowBytes = 3 * static_cast<size_t>(vtkDataArray::GetDataTypeSize(plan.PointsType));
  for (const auto& s : plan.Specs)
  {
    rowBytes =
      std::max(rowBytes, static_cast<size_t>(s.Components) * vtkDataArray::GetDataTypeSize(s.Type));
  }
  return rowBytes;
}

/// Removes `array` from the point data of `owner` (the exchange's input handed over).
void Release(vtkPointSet* owner, vtkAbstractArray* array)
{
  vtkPointData* pd = owner->GetPointData();
  for (int i = 0; array && i < pd->GetNumberOfArrays(); ++i)
  {
    if (pd->GetAbstractArray(i) == array)
    {
      pd->RemoveArray(i);
      return;
    }
  }
}

/// The tuples of `array` (null for none), for PointTransport::Move.
const void* TuplesOf(vtkDataArray* array)
{
  return array && array->GetNumberOfTuples() > 0 ? array->GetVoidPointer(0) : nullptr;
}

/// Room for the tuples `array` receives, for PointTransport::Move.
void* RoomIn(vtkDataArray* array)
{
  return array->GetNumberOfTuples() > 0 ? array->GetVoidPointer(0) : nullptr;
}

/**
 * Collective. Moves the points and arrays of `plan` to their owners into `output`. With
 * `release` (the input, handed over) each input array is removed from it as soon as it has
 * travelled, so that input and output overlap by one array at a time.
 */
void MoveArrays(vtkPoints* inPoints, const ArrayPlan& plan, const paraviz::PointTransport& exchange,
                vtkPolyData* output, vtkPointSet* release)
{
  const vtkIdType outCount = exchange.GetOutCount();
  vtkSmartPointer<vtkPoints> points = paraviz::NewRangePoints(plan.PointsType, outCount);
  paraviz::AdviseHugePages(points);
  exchange.Move(TuplesOf(inPoints ? inPoints->GetData() : nullptr), RoomIn(points->GetData()),
                3 * vtkDataArray::GetDataTypeSize(plan.PointsType));
  output->SetPoints(points);
  if (release)
  {
    release->SetPoints(nullptr);
  }
  for (size_t a = 0; a < plan.Specs.size(); ++a)
  {
    const ArraySpec& spec = plan.Specs[a];
    vtkSmartPointer<vtkDataArray> out = paraviz::NewRangeArray(spec.Type);
    out->SetName(spec.Name.c_str());
    out->SetNumberOfComponents(spec.Components);
    out->SetNumberOfTuples(outCount);
    paraviz::AdviseHugePages(out);
    exchange.Move(TuplesOf(plan.Arrays[a]), RoomIn(out),
                  spec.Components * vtkDataArray::GetDataTypeSize(spec.Type));
    output->GetPointData()->AddArray(out);
    if (release)
    {
      Release(release, plan.Arrays[a]);
    }
  }
}

/**
 * The narrowest box of `d` along an axis that is cut (more than one slab), with that axis
 * (0, 1, 2); +inf and -1 when no axis is cut.
 */
double NarrowestBox(const paraviz::Decomposition& d, int& axis)
{
  double narrowest = std::numeric_limits<double>::infinity();
  axis = -1;
  for (int b = 0; b < d.GetNumberOfBoxes(); ++b)
  {
    const std::array<double, 6> region = d.OwnedRegion(b);
    const std::array<double, 6> box = d.GetBoxBounds(b);
    for (int a = 0; a < 3; ++a)
    {
      // Only axes the box is cut along (a face that is not the domain's).
      const bool cut = std::isfinite(region[2 * a]) || std::isfinite(region[2 * a + 1]);
      if (cut && box[2 * a + 1] - box[2 * a] < narrowest)
      {
        narrowest = box[2 * a + 1] - box[2 * a];
        axis = a;
      }
    }
  }
  return narrowest;
}

/// The warning for a ghost width wider than a box ("" when it is not).
std::string GhostWidthWarning(const paraviz::Decomposition& d, double ghostWidth)
{
  int axis = -1;
  const double narrowest = NarrowestBox(d, axis);
  if (!(ghostWidth > narrowest))
  {
    return std::string();
  }
  std::ostringstream s;
  s << "Ghost width " << ghostWidth << " is larger than the narrowest box (" << narrowest
    << " along "
    << "xyz"[axis] << "): ghost atoms then come from boxes beyond the face "
    << "neighbours too. The image stays exact, but many atoms are copied; use fewer ranks "
    << "along that axis or smaller radii. ";
  return s.str();
}

/// One vertex cell per point of `output`, with offsets and connectivity of type `IdArray`.
template <typename IdArray>
void FillVertexCells(vtkPolyData* output)
{
  const vtkIdType n = output->GetNumberOfPoints();
  vtkNew<IdArray> offsets;
  vtkNew<IdArray> connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  paraviz::AdviseHugePages(offsets);
  paraviz::AdviseHugePages(connectivity);
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets->SetValue(i, static_cast<typename IdArray::ValueType>(i));
    connectivity->SetValue(i, static_cast<typename IdArray::ValueType>(i));
  }
  offsets->SetValue(n, static_cast<typename IdArray::ValueType>(n));
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  output->SetVerts(verts);
}

/**
 * One vertex cell per point of `output` (Surface and Point Gaussian representations draw the
 * cells, not the points). 32-bit storage (vtkCellArray::Use32BitStorage: 8 bytes a point instead
 * of 16) while the point ids fit, else 64-bit.
 */
void AddVertexCells(vtkPolyData* output)
{
  if (output->GetNumberOfPoints() < VTK_TYPE_INT32_MAX)
  {
    FillVertexCells<vtkTypeInt32Array>(output);
  }
  else
  {
    FillVertexCells<vtkIdTypeArray>(output);
  }
}

/// Whether `d` can be served by the ranks of `controller`; the reason in `error` if not.
bool CheckRanks(const paraviz::Decomposition& d, vtkMultiProcessController* controller,
                MPI_Comm comm, std::string& error)
{
  const int P = NumberOfRanks(controller);
  if (!d.IsValid())
  {
    error = "invalid decomposition: " + d.GetError();
    return false;
  }
  if (d.GetNumberOfBoxes() != P)
  {
    std::ostringstream s;
    s << "the decomposition has " << d.GetNumberOfBoxes() << " boxes (" << d.Describe()
      << ") but there are " << P << " ranks; box b is owned by rank b, so they must be equal";
    error = s.str();
    return false;
  }
  if (P > 1 && comm == MPI_COMM_NULL)
  {
    error = "more than one rank but the controller is not an MPI controller";
    return false;
  }
  return true;
}

/**
 * Input: `input`'s points, the decomposition, this rank, the reach of the ghosts (<= 0: none)
 * and `onlyBox` (-1: every box; otherwise only the copies for that box, sent to slot 0);
 * `rankOfBox` (null: box b is rank b) the rank that holds each box, and `keepBox` (-1: the
 * owner copy goes to the box that contains the point) the box whose rank keeps every point as
 * its owner copy (AddGhosts: the points stay where a simulation put them).
 * Output: one owner copy of every finite point that is not an input ghost (input ghosts are
 * dropped: they are recomputed) plus its ghost copies; stats.Dropped (non-finite points),
 * stats.InputGhosts; `inPlace` whether every owner copy stays on `rank`.
 */
paraviz::SendList PlanSends(vtkPointSet* input, const paraviz::Decomposition& d, int rank,
                            double reach, int onlyBox, ExchangeResult& stats, bool& inPlace,
                            const std::vector<int>* rankOfBox = nullptr, int keepBox = -1)
{
  paraviz::SendList sends;
  inPlace = true;
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  // One owner copy a point and, with ghosts, a few percent more (beyond that the lists grow).
  sends.Reserve(static_cast<size_t>(n) + (reach > 0 ? static_cast<size_t>(n) / 8 : 0));
  vtkUnsignedCharArray* inputGhosts = InputGhosts(input);
  std::vector<int> boxes;
  const auto destination = [rankOfBox](int box) { return rankOfBox ? (*rankOfBox)[box] : box; };
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (IsInputGhost(inputGhosts, i))
    {
      ++stats.InputGhosts;
      continue;
    }
    double p[3];
    input->GetPoint(i, p);
    // With the box from the decomposition, also whether no other box is within reach (most
    // points: then BoxesWithinReach is not asked).
    bool alone = false;
    const int owner = !IsFinite(p) ? -1 : keepBox >= 0 ? keepBox : d.OwnerOf(p, reach, alone);
    if (owner < 0)
    {
      ++stats.Dropped;
      continue;
    }
    inPlace = inPlace && destination(owner) == rank;
    boxes.assign(1, owner);
    if (reach > 0 && !alone)
    {
      // The ghost rule (Decomposition::BoxesWithinReach), the owner already listed first.
      d.BoxesWithinReach(p, reach, boxes);
      boxes.erase(std::remove(boxes.begin() + 1, boxes.end(), owner), boxes.end());
    }
    for (size_t k = 0; k < boxes.size(); ++k)
    {
      if (onlyBox < 0 || boxes[k] == onlyBox)
      {
        sends.Add(onlyBox < 0 ? destination(boxes[k]) : 0, i, k > 0);
      }
    }
  }
  return sends;
}

/**
 * Collective unless `exchange` is local. Writes into `output` the points and arrays of `plan`
 * that `exchange` brings to this rank and their ghost array when `withGhostArray` (the vertex
 * cells come after, once the exchange is freed); counts the ghosts in stats.Ghosts. `release`:
 * see MoveArrays.
 */
void BuildOutput(vtkPoints* inPoints, const ArrayPlan& plan,
                 const paraviz::PointTransport& exchange, bool withGhostArray, vtkPolyData* output,
                 ExchangeResult& stats, vtkPointSet* release)
{
  MoveArrays(inPoints, plan, exchange, output, release);
  if (withGhostArray)
  {
    vtkSmartPointer<vtkUnsignedCharArray> ghosts = NewGhostArray(exchange.GetOutCount());
    exchange.MoveGhostFlags(ghosts->GetNumberOfTuples() > 0 ? ghosts->GetPointer(0) : nullptr,
                            vtkDataSetAttributes::DUPLICATEPOINT);
    for (vtkIdType i = 0; i < ghosts->GetNumberOfTuples(); ++i)
    {
      stats.Ghosts += ghosts->GetValue(i) != 0 ? 1 : 0;
    }
    output->GetPointData()->AddArray(ghosts);
  }
}

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

//------------------------------------------------------------------------------
bool IsFinite(const double p[3])
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

//------------------------------------------------------------------------------
vtkUnsignedCharArray* InputGhosts(vtkPointSet* input)
{
  return input && input->GetNumberOfPoints() > 0
    ? vtkUnsignedCharArray::SafeDownCast(
        input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()))
    : nullptr;
}

//------------------------------------------------------------------------------
bool IsInputGhost(vtkUnsignedCharArray* ghosts, vtkIdType i)
{
  return ghosts && (ghosts->GetValue(i) & vtkDataSetAttributes::DUPLICATEPOINT) != 0;
}

//------------------------------------------------------------------------------
bool ExchangePoints(vtkPointSet* input, const paraviz::Decomposition& d,
                    vtkMultiProcessController* controller, vtkPolyData* output, std::string& error,
                    ExchangeResult* result, double ghostWidth, bool releaseInput,
                    const std::vector<int>* boxOfRank)
{
  using ExchangeResult = ExchangeResult;
  const double start = Now();
  ExchangeResult stats;
  error.clear();
  output->Initialize();
  const int P = NumberOfRanks(controller);
  const int rank = LocalRank(controller);
  const MPI_Comm comm = paraviz::mpiutil::ControllerComm(controller);
  if (!CheckRanks(d, controller, comm, error))
  {
    return false;
  }
  std::vector<int> rankOfBox;
  int keepBox = -1;
  if (boxOfRank)
  {
    rankOfBox.assign(P, -1);
    for (int r = 0; boxOfRank->size() == static_cast<size_t>(P) && r < P; ++r)
    {
      const int b = (*boxOfRank)[r];
      if (b >= 0 && b < P && rankOfBox[b] < 0)
      {
        rankOfBox[b] = r;
      }
    }
    if (std::find(rankOfBox.begin(), rankOfBox.end(), -1) != rankOfBox.end())
    {
      error = "the box of every rank must be a one-to-one map of the ranks onto the boxes";
      return false;
    }
    keepBox = (*boxOfRank)[rank];
  }
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  vtkPoints* inPoints = input ? input->GetPoints() : nullptr;
  ArrayPlan plan = CollectArrays(input, stats.Warning);
  if (!AgreeOnArrays(plan, n, controller, error))
  {
    return false;
  }

  // Owner copy and ghost copies of every point (ghosts only with more than one box).
  const bool ghosts = ghostWidth > 0 && P > 1;
  bool inPlace = true;
  paraviz::SendList sends =
    PlanSends(input, d, rank, ghosts ? paraviz::GhostReach(ghostWidth) : 0, -1, stats, inPlace,
              boxOfRank ? &rankOfBox : nullptr, keepBox);
  stats.GlobalDropped =
    static_cast<vtkIdType>(paraviz::mpiutil::GlobalSum(stats.Dropped, controller));
  stats.Skipped = AllTrue(inPlace, controller);

  // Already partitioned and no ghosts wanted: nothing travels (the same answer on every rank).
  const bool communicate = P > 1 && !(stats.Skipped && !ghosts);
  if (!communicate && stats.Dropped == 0 && stats.InputGhosts == 0)
  {
    // Pass the points and arrays through without copying.
    paraviz::SendList().Swap(sends);
    PassThrough(inPoints, plan, ghostWidth > 0, output);
  }
  else
  {
    // Without communication (one rank, or in place with points to drop) this compacts
    // locally: the other ranks may not be in this branch at all.
    const paraviz::PointTransport exchange(std::move(sends), P, comm, !communicate);
    long long sent = 0;
    long long received = 0;
    exchange.Count(rank, sent, received);
    stats.Sent = static_cast<vtkIdType>(sent);
    stats.Received = static_cast<vtkIdType>(received);
    // Byte counts must fit MPI's int counts; agree on that before exchanging anything.
    if (!exchange.Fits(RowBytes(plan)))
    {
      error = "an array to exchange exceeds 2 GiB on a rank; use more ranks";
      output->Initialize();
      return false;
    }
    BuildOutput(inPoints, plan, exchange, ghostWidth > 0, output, stats,
                releaseInput ? input : nullptr);
  }
  // After the exchange is freed (its order is 9 bytes a copy).
  AddVertexCells(output);
  stats.GlobalGhosts =
    static_cast<vtkIdType>(paraviz::mpiutil::GlobalSum(stats.Ghosts, controller));
  if (ghosts && rank == 0)
  {
    stats.Warning += GhostWidthWarning(d, ghostWidth);
  }
  stats.Seconds = Now() - start;
  if (result)
  {
    *result = stats;
  }
  return true;
}
//------------------------------------------------------------------------------
bool ExtractBox(vtkPointSet* input, const paraviz::Decomposition& d, int box, double ghostWidth,
                vtkPolyData* output, std::string& error, ExchangeResult* result, bool releaseInput)
{
  const double start = Now();
  ExchangeResult stats;
  error.clear();
  output->Initialize();
  if (!d.IsValid() || box < 0 || box >= d.GetNumberOfBoxes())
  {
    error = "invalid decomposition or box for ExtractBox";
    return false;
  }
  ArrayPlan plan = CollectArrays(input, stats.Warning);
  bool inPlace = true;
  const double reach = paraviz::GhostReach(ghostWidth);
  paraviz::SendList sends = PlanSends(input, d, box, reach, box, stats, inPlace);
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (sends.Source.size() == static_cast<size_t>(n) &&
      std::find(sends.Ghost.begin(), sends.Ghost.end(), 1) == sends.Ghost.end())
  {
    // Every input point is an owner copy of this box, in input order (one box, or all atoms
    // inside it): pass the points and arrays through without copying.
    paraviz::SendList().Swap(sends);
    PassThrough(input ? input->GetPoints() : nullptr, plan, ghostWidth > 0, output);
  }
  else
  {
    const paraviz::PointTransport exchange(std::move(sends), 1, MPI_COMM_NULL, true);
    BuildOutput(input ? input->GetPoints() : nullptr, plan, exchange, ghostWidth > 0, output, stats,
                releaseInput ? input : nullptr);
  }
  AddVertexCells(output);
  stats.GlobalDropped = stats.Dropped;
  stats.GlobalGhosts = stats.Ghosts;
  if (ghostWidth > 0 && box == 0)
  {
    stats.Warning += GhostWidthWarning(d, ghostWidth);
  }
  stats.Seconds = Now() - start;
  if (result)
  {
    *result = stats;
  }
  return true;
}

} // namespace points
} // namespace paraviz
