// ParaViz: spatial partitioning of point data onto the ranks that own the boxes.
#include "vtkParaVizPartition.h"

#include "Balance.h"
#include "Decomposition.h"
#include "GhostRule.h"
#include "Layout.h"
#include "vtkParaVizMPIUtilities.h"
#include "vtkParaVizMetadata.h"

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

/// Output = the input's points and arrays as they are (shallow), empty arrays where adopted.
void PassThrough(vtkPoints* inPoints, const ArrayPlan& plan, vtkPolyData* output)
{
  if (inPoints)
  {
    output->SetPoints(inPoints);
  }
  else
  {
    vtkNew<vtkPoints> empty;
    empty->SetDataType(plan.PointsType);
    output->SetPoints(empty);
  }
  for (size_t a = 0; a < plan.Specs.size(); ++a)
  {
    if (plan.Arrays[a])
    {
      output->GetPointData()->AddArray(plan.Arrays[a]);
      continue;
    }
    vtkSmartPointer<vtkDataArray> empty;
    empty.TakeReference(vtkDataArray::CreateDataArray(plan.Specs[a].Type));
    empty->SetName(plan.Specs[a].Name.c_str());
    empty->SetNumberOfComponents(plan.Specs[a].Components);
    output->GetPointData()->AddArray(empty);
  }
}

/**
 * What to send: one entry per copy of an input point, Dest[k] the rank (box) it goes to,
 * Source[k] the input point, Ghost[k] 1 for a ghost copy (a box that does not own the point),
 * 0 for the owner's copy. A point can have one owner entry and any number of ghost entries.
 */
struct SendList
{
  std::vector<int> Dest;
  std::vector<vtkIdType> Source;
  std::vector<unsigned char> Ghost;

  void Add(int dest, vtkIdType source, bool ghost)
  {
    this->Dest.push_back(dest);
    this->Source.push_back(source);
    this->Ghost.push_back(ghost ? 1 : 0);
  }

  void Swap(SendList& other)
  {
    this->Dest.swap(other.Dest);
    this->Source.swap(other.Source);
    this->Ghost.swap(other.Ghost);
  }
};

/**
 * The all-to-all move of point copies to their ranks, built from a SendList. `LocalOnly` (one
 * rank, or data already in place with nothing to exchange) compacts locally without
 * communicating; then every entry must go to rank 0 of a one-rank exchange or to `self`.
 *
 * Memory: the order of the entries (9 bytes each) is all it keeps. An array travels in rounds of
 * at most about RoundBytes per rank (the same number of rounds on every rank, each round one
 * MPI_Alltoallv of a slice of every destination's tuples), packed into one round's send buffer and
 * received in place into the output array: no full-size send buffer. Locally the tuples are copied
 * straight from the input to the output.
 */
class Exchange
{
public:
  /// Consumes `sends` (freed before the constructor returns). Collective unless `localOnly`.
  Exchange(SendList&& sends, int P, MPI_Comm comm, bool localOnly)
    : P(P)
    , Comm(comm)
    , LocalOnly(localOnly)
    , SendCounts(P, 0)
    , RecvCounts(P, 0)
    , Start(P + 1, 0)
    , RecvStart(P + 1, 0)
  {
    // Order the entries by destination (counting sort, stable).
    for (int o : sends.Dest)
    {
      ++this->SendCounts[o];
    }
    for (int r = 0; r < P; ++r)
    {
      this->Start[r + 1] = this->Start[r] + this->SendCounts[r];
    }
    this->Order.resize(static_cast<size_t>(this->Start[P]));
    this->Ghost.resize(this->Order.size());
    std::vector<vtkIdType> fill(this->Start.begin(), this->Start.end() - 1);
    for (size_t k = 0; k < sends.Dest.size(); ++k)
    {
      const vtkIdType slot = fill[sends.Dest[k]]++;
      this->Order[slot] = sends.Source[k];
      this->Ghost[slot] = sends.Ghost[k];
    }
    SendList().Swap(sends);
    if (localOnly)
    {
      this->RecvCounts = this->SendCounts;
    }
    else
    {
      MPI_Alltoall(this->SendCounts.data(), 1, MPI_INT, this->RecvCounts.data(), 1, MPI_INT, comm);
    }
    for (int r = 0; r < P; ++r)
    {
      this->RecvStart[r + 1] = this->RecvStart[r] + this->RecvCounts[r];
    }
    this->OutCount = this->RecvStart[P];
    if (!localOnly)
    {
      // The most tuples any rank sends or receives decides the rounds (the same on every rank).
      long long mine = std::max<long long>(this->Start[P], this->OutCount);
      MPI_Allreduce(&mine, &this->MostTuples, 1, MPI_LONG_LONG, MPI_MAX, comm);
    }
  }

  vtkIdType GetOutCount() const { return this->OutCount; }

  /// Points sent to and received from other ranks than `rank`.
  void Count(int rank, vtkIdType& sent, vtkIdType& received) const
  {
    for (int r = 0; r < this->P; ++r)
    {
      if (r != rank)
      {
        sent += this->SendCounts[r];
        received += this->RecvCounts[r];
      }
    }
  }

  /// Collective. Whether every rank's send and receive buffers of `rowBytes` per tuple fit MPI's
  /// int byte counts.
  bool Fits(size_t rowBytes, vtkMultiProcessController* controller) const
  {
    if (this->LocalOnly)
    {
      return true;
    }
    long long totalRecv = 0;
    long long totalSend = 0;
    for (int r = 0; r < this->P; ++r)
    {
      totalSend += static_cast<long long>(this->SendCounts[r]) * static_cast<long long>(rowBytes);
      totalRecv += static_cast<long long>(this->RecvCounts[r]) * static_cast<long long>(rowBytes);
    }
    return AllTrue(totalSend <= INT_MAX && totalRecv <= INT_MAX, controller);
  }

  /// Collective. Moves the tuples of `in` (null: nothing to send) of `tupleBytes` into `out`,
  /// which holds GetOutCount() tuples.
  void Move(vtkDataArray* in, vtkDataArray* out, int tupleBytes) const
  {
    const char* base = in ? static_cast<const char*>(in->GetVoidPointer(0)) : nullptr;
    const size_t bytes = static_cast<size_t>(tupleBytes);
    this->Send([&](size_t k, char* to) { std::memcpy(to, base + this->Order[k] * bytes, bytes); },
               out, tupleBytes);
  }

  /// Collective. The ghost flags of the copies this rank receives, as VTK ghost values
  /// (vtkDataSetAttributes::DUPLICATEPOINT for a ghost copy, 0 for an owned point).
  void MoveGhostFlags(vtkUnsignedCharArray* out) const
  {
    this->Send(
      [this](size_t k, char* to)
      { *to = static_cast<char>(this->Ghost[k] ? vtkDataSetAttributes::DUPLICATEPOINT : 0); },
      out, 1);
  }

private:
  /// The most bytes a rank packs for one round of an array (about; the slices are rounded).
  static constexpr long long RoundBytes = 4 << 20;

  /// The first of `count` tuples in round `j` of `rounds`.
  static long long Slice(long long count, long long j, long long rounds)
  {
    return count * j / rounds;
  }

  /// Collective unless local. `pack(k, to)` writes the tuple of entry k (in destination order)
  /// at `to`; the tuples this rank receives land in `out` in the order of their source ranks.
  template <typename Pack>
  void Send(Pack pack, vtkDataArray* out, int tupleBytes) const
  {
    char* recvBase = this->OutCount > 0 ? static_cast<char*>(out->GetVoidPointer(0)) : nullptr;
    if (this->LocalOnly)
    {
      for (size_t k = 0; k < this->Order.size(); ++k)
      {
        pack(k, recvBase + k * tupleBytes);
      }
      return;
    }
    const long long rounds =
      std::max(1LL, (this->MostTuples * tupleBytes + RoundBytes - 1) / RoundBytes);
    std::vector<int> sc(this->P), sd(this->P), rc(this->P), rd(this->P);
    std::vector<char> buffer;
    char dummy = 0;
    for (long long j = 0; j < rounds; ++j)
    {
      int soff = 0;
      for (int r = 0; r < this->P; ++r)
      {
        const long long send = this->SendCounts[r];
        const long long recv = this->RecvCounts[r];
        sc[r] =
          static_cast<int>((Slice(send, j + 1, rounds) - Slice(send, j, rounds)) * tupleBytes);
        sd[r] = soff;
        soff += sc[r];
        rc[r] =
          static_cast<int>((Slice(recv, j + 1, rounds) - Slice(recv, j, rounds)) * tupleBytes);
        rd[r] = static_cast<int>((this->RecvStart[r] + Slice(recv, j, rounds)) * tupleBytes);
      }
      buffer.resize(static_cast<size_t>(soff) + 1);
      for (int r = 0; r < this->P; ++r)
      {
        const long long first = this->Start[r] + Slice(this->SendCounts[r], j, rounds);
        for (int i = 0; i * tupleBytes < sc[r]; ++i)
        {
          pack(static_cast<size_t>(first + i), buffer.data() + sd[r] + i * tupleBytes);
        }
      }
      MPI_Alltoallv(buffer.data(), sc.data(), sd.data(), MPI_BYTE, recvBase ? recvBase : &dummy,
                    rc.data(), rd.data(), MPI_BYTE, this->Comm);
    }
  }

  int P;
  MPI_Comm Comm;
  bool LocalOnly;
  std::vector<int> SendCounts;
  std::vector<int> RecvCounts;
  std::vector<vtkIdType> Start;
  std::vector<vtkIdType> RecvStart;
  std::vector<vtkIdType> Order;
  std::vector<unsigned char> Ghost;
  vtkIdType OutCount = 0;
  long long MostTuples = 0;
};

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

/**
 * Collective. Moves the points and arrays of `plan` to their owners into `output`. With
 * `release` (the input, handed over) each input array is removed from it as soon as it has
 * travelled, so that input and output overlap by one array at a time.
 */
void MoveArrays(vtkPoints* inPoints, const ArrayPlan& plan, const Exchange& exchange,
                vtkPolyData* output, vtkPointSet* release)
{
  const vtkIdType outCount = exchange.GetOutCount();
  vtkNew<vtkPoints> points;
  points->SetDataType(plan.PointsType);
  points->SetNumberOfPoints(outCount);
  exchange.Move(inPoints ? inPoints->GetData() : nullptr, points->GetData(),
                3 * vtkDataArray::GetDataTypeSize(plan.PointsType));
  output->SetPoints(points);
  if (release)
  {
    release->SetPoints(nullptr);
  }
  for (size_t a = 0; a < plan.Specs.size(); ++a)
  {
    const ArraySpec& spec = plan.Specs[a];
    vtkSmartPointer<vtkDataArray> out;
    out.TakeReference(vtkDataArray::CreateDataArray(spec.Type));
    out->SetName(spec.Name.c_str());
    out->SetNumberOfComponents(spec.Components);
    out->SetNumberOfTuples(outCount);
    exchange.Move(plan.Arrays[a], out, spec.Components * vtkDataArray::GetDataTypeSize(spec.Type));
    output->GetPointData()->AddArray(out);
    if (release)
    {
      Release(release, plan.Arrays[a]);
    }
  }
}

/// A ghost array (vtkDataSetAttributes::GhostArrayName()) of `n` zeros: no point is a ghost.
vtkSmartPointer<vtkUnsignedCharArray> NewGhostArray(vtkIdType n)
{
  auto ghosts = vtkSmartPointer<vtkUnsignedCharArray>::New();
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(n);
  ghosts->FillValue(0);
  return ghosts;
}

/// Whether point i of `input` is a ghost copy (DUPLICATEPOINT in the input's ghost array).
bool IsInputGhost(vtkUnsignedCharArray* ghosts, vtkIdType i)
{
  return ghosts && (ghosts->GetValue(i) & vtkDataSetAttributes::DUPLICATEPOINT) != 0;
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
  auto* ghosts = n > 0 ? vtkUnsignedCharArray::SafeDownCast(
                           input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()))
                       : nullptr;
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
  auto* ghosts = input ? vtkUnsignedCharArray::SafeDownCast(
                           input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()))
                       : nullptr;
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
namespace
{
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
SendList PlanSends(vtkPointSet* input, const paraviz::Decomposition& d, int rank, double reach,
                   int onlyBox, vtkParaVizPartition::ExchangeResult& stats, bool& inPlace,
                   const std::vector<int>* rankOfBox = nullptr, int keepBox = -1)
{
  SendList sends;
  inPlace = true;
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  auto* inputGhosts = n > 0 ? vtkUnsignedCharArray::SafeDownCast(input->GetPointData()->GetArray(
                                vtkDataSetAttributes::GhostArrayName()))
                            : nullptr;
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
    const int owner = !IsFinite(p) ? -1 : keepBox >= 0 ? keepBox : d.OwnerOf(p);
    if (owner < 0)
    {
      ++stats.Dropped;
      continue;
    }
    inPlace = inPlace && destination(owner) == rank;
    boxes.assign(1, owner);
    if (reach > 0)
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
void BuildOutput(vtkPoints* inPoints, const ArrayPlan& plan, const Exchange& exchange,
                 bool withGhostArray, vtkPolyData* output,
                 vtkParaVizPartition::ExchangeResult& stats, vtkPointSet* release)
{
  MoveArrays(inPoints, plan, exchange, output, release);
  if (withGhostArray)
  {
    vtkSmartPointer<vtkUnsignedCharArray> ghosts = NewGhostArray(exchange.GetOutCount());
    exchange.MoveGhostFlags(ghosts);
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
namespace
{
/**
 * Collective. Redistribute (boxOfRank null: every point moves to the rank of its box, box b on
 * rank b) and AddGhosts (boxOfRank[r] the box of rank r: every point stays, only ghost copies
 * travel) in one body.
 */
bool ExchangePoints(vtkPointSet* input, const paraviz::Decomposition& d,
                    vtkMultiProcessController* controller, vtkPolyData* output, std::string& error,
                    vtkParaVizPartition::ExchangeResult* result, double ghostWidth,
                    bool releaseInput, const std::vector<int>* boxOfRank)
{
  using ExchangeResult = vtkParaVizPartition::ExchangeResult;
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
  SendList sends = PlanSends(input, d, rank, ghosts ? paraviz::GhostReach(ghostWidth) : 0, -1,
                             stats, inPlace, boxOfRank ? &rankOfBox : nullptr, keepBox);
  stats.GlobalDropped =
    static_cast<vtkIdType>(paraviz::mpiutil::GlobalSum(stats.Dropped, controller));
  stats.Skipped = AllTrue(inPlace, controller);

  // Already partitioned and no ghosts wanted: nothing travels (the same answer on every rank).
  const bool communicate = P > 1 && !(stats.Skipped && !ghosts);
  if (!communicate && stats.Dropped == 0 && stats.InputGhosts == 0)
  {
    // Pass the points and arrays through without copying.
    SendList().Swap(sends);
    PassThrough(inPoints, plan, output);
    if (ghostWidth > 0)
    {
      output->GetPointData()->AddArray(NewGhostArray(output->GetNumberOfPoints()));
    }
  }
  else
  {
    // Without communication (one rank, or in place with points to drop) this compacts
    // locally: the other ranks may not be in this branch at all.
    const Exchange exchange(std::move(sends), P, comm, !communicate);
    exchange.Count(rank, stats.Sent, stats.Received);
    // Byte counts must fit MPI's int counts; agree on that before exchanging anything.
    if (!exchange.Fits(RowBytes(plan), controller))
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
} // namespace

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
  return ExchangePoints(input, d, controller, output, error, result, ghostWidth, releaseInput,
                        nullptr);
}

//------------------------------------------------------------------------------
bool vtkParaVizPartition::AddGhosts(vtkPointSet* input, const paraviz::Decomposition& d,
                                    const std::vector<int>& boxOfRank,
                                    vtkMultiProcessController* controller, vtkPolyData* output,
                                    std::string& error, ExchangeResult* result, double ghostWidth)
{
  return ExchangePoints(input, d, controller, output, error, result, ghostWidth, false, &boxOfRank);
}

//------------------------------------------------------------------------------
bool vtkParaVizPartition::ExtractBox(vtkPointSet* input, const paraviz::Decomposition& d, int box,
                                     double ghostWidth, vtkPolyData* output, std::string& error,
                                     ExchangeResult* result, bool releaseInput)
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
  {
    const Exchange exchange(PlanSends(input, d, box, reach, box, stats, inPlace), 1, MPI_COMM_NULL,
                            true);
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
