// ParaViz data tests: vtkParaVizPartition under mpirun at any rank count.
//
// Every rank makes a different number of atoms scattered over the whole domain (so nearly every
// atom must move), each atom's arrays being functions of its global id. After the partition:
// every atom is on exactly one rank, inside that rank's box, with its arrays intact, and the
// metadata (grid, box = rank, uniform cuts over the global bounds, ghost width = max radius) is
// right. Every output also holds ghost copies (the ghost width is the largest radius): exactly
// the atoms of other boxes within the ghost width of this rank's region, marked DUPLICATEPOINT,
// with their arrays intact, counted in the statistics. Then: re-partitioning the output moves no
// owned atom and does not double the ghosts (with ghost width 0 it passes the points through);
// explicit grids; a wrong grid is a clear error; NaN atoms are dropped and counted; atoms outside
// DomainBounds go to the nearest box; a ghost width wider than a box warns and stays exact;
// AddGhosts (in situ) keeps every rank's atoms where they are, boxes mapped to ranks in reverse,
// and brings exactly the ghosts of its box.
#include "GhostRule.h"
#include "ParaVizDataTestUtilities.h"
#include "vtkParaVizPartition.h"

#include <vtkCellArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <limits>
#include <set>

using namespace paraviz_test;

namespace
{
/// Deterministic pseudo-random position of atom `id` in [0,10] x [0,6] x [0,4] (with a few
/// atoms placed on the domain corners so the global bounds are exactly that box).
void PositionOf(long long id, double p[3])
{
  if (id == 0)
  {
    p[0] = 0;
    p[1] = 0;
    p[2] = 0;
    return;
  }
  if (id == 1)
  {
    p[0] = 10;
    p[1] = 6;
    p[2] = 4;
    return;
  }
  unsigned long long s =
    static_cast<unsigned long long>(id) * 6364136223846793005ULL + 1442695040888963407ULL;
  const double ext[3] = { 10, 6, 4 };
  for (int a = 0; a < 3; ++a)
  {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    p[a] = ext[a] * static_cast<double>(s >> 11) / static_cast<double>(1ULL << 53);
  }
}

int TypeOf(long long id)
{
  return static_cast<int>(id % 3) + 1;
}

double RadiusOf(long long id)
{
  return 0.5 + 0.25 * TypeOf(id);
}

/// This rank's input: `n` atoms with ids [first, first + n) and arrays id, type, vel, radius.
vtkSmartPointer<vtkPolyData> MakeAtoms(long long first, long long n, int nanAtoms)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataType(VTK_DOUBLE);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("id");
  vtkNew<vtkIntArray> type;
  type->SetName("type");
  vtkNew<vtkFloatArray> vel;
  vel->SetName("vel");
  vel->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  for (long long i = 0; i < n + nanAtoms; ++i)
  {
    const long long id = i < n ? first + i : -1 - i;
    double p[3];
    if (i < n)
    {
      PositionOf(id, p);
    }
    else
    {
      p[0] = std::numeric_limits<double>::quiet_NaN();
      p[1] = 1;
      p[2] = 1;
    }
    pts->InsertNextPoint(p);
    ids->InsertNextValue(static_cast<vtkIdType>(id));
    type->InsertNextValue(TypeOf(id < 0 ? 0 : id));
    const float v[3] = { static_cast<float>(id), static_cast<float>(-id),
                         static_cast<float>(0.5 * id) };
    vel->InsertNextTypedTuple(v);
    radius->InsertNextValue(RadiusOf(id < 0 ? 0 : id));
  }
  pd->SetPoints(pts);
  pd->GetPointData()->AddArray(ids);
  pd->GetPointData()->AddArray(type);
  pd->GetPointData()->AddArray(vel);
  pd->GetPointData()->AddArray(radius);
  return pd;
}

/// Checks every atom's position and arrays against its id.
void CheckArrays(vtkPolyData* out, const char* where)
{
  auto* ids = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("id"));
  auto* type = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("type"));
  auto* vel = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("vel"));
  auto* radius = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("radius"));
  PVT_CHECK(
    ids && type && vel && radius,
    where << ": arrays missing or of the wrong type (id vtkIdType, type int, vel float, radius "
             "double)");
  if (!(ids && type && vel && radius))
  {
    return;
  }
  PVT_CHECK(vel->GetNumberOfComponents() == 3, where << ": vel lost its components");
  int bad = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const long long id = ids->GetValue(i);
    double p[3], q[3];
    out->GetPoint(i, p);
    PositionOf(id, q);
    const bool ok = p[0] == q[0] && p[1] == q[1] && p[2] == q[2] &&
      type->GetValue(i) == TypeOf(id) && vel->GetTypedComponent(i, 0) == static_cast<float>(id) &&
      vel->GetTypedComponent(i, 1) == static_cast<float>(-id) &&
      vel->GetTypedComponent(i, 2) == static_cast<float>(0.5 * id) &&
      radius->GetValue(i) == RadiusOf(id);
    if (!ok && bad++ < 3)
    {
      PVT_CHECK(false, where << ": atom " << id << " arrived with wrong position or arrays");
    }
  }
}

/// The ghost array of `out` (null when it has none).
vtkUnsignedCharArray* GhostsOf(vtkPolyData* out)
{
  return vtkUnsignedCharArray::SafeDownCast(
    out->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
}

/// The points of `out` whose ghost value is (ghosts) or is not (!ghosts) DUPLICATEPOINT, with
/// their arrays (the ghost array left out) and one vertex cell each.
vtkSmartPointer<vtkPolyData> Part(vtkPolyData* out, bool ghosts)
{
  vtkUnsignedCharArray* flags = GhostsOf(out);
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const bool ghost = flags && flags->GetValue(i) == vtkDataSetAttributes::DUPLICATEPOINT;
    if (ghost == ghosts)
    {
      ids->InsertNextId(i);
    }
  }
  auto part = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(VTK_DOUBLE);
  points->SetNumberOfPoints(ids->GetNumberOfIds());
  vtkNew<vtkCellArray> verts;
  for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
  {
    points->SetPoint(k, out->GetPoint(ids->GetId(k)));
    verts->InsertNextCell(1, &k);
  }
  part->SetPoints(points);
  part->SetVerts(verts);
  vtkPointData* pd = out->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (array && array != flags)
    {
      vtkSmartPointer<vtkDataArray> copy;
      copy.TakeReference(array->NewInstance());
      copy->SetName(array->GetName());
      copy->SetNumberOfComponents(array->GetNumberOfComponents());
      copy->SetNumberOfTuples(ids->GetNumberOfIds());
      array->GetTuples(ids, copy);
      part->GetPointData()->AddArray(copy);
    }
  }
  return part;
}

/// Checks the owned atoms: arrays intact, and the ids over all ranks are [0, total) once each.
void CheckAtoms(vtkMultiProcessController* c, vtkPolyData* out, long long total, const char* where)
{
  vtkSmartPointer<vtkPolyData> owned = Part(out, false);
  CheckArrays(owned, where);
  std::vector<long long> all = AllGatherIds(c, owned, "id");
  std::sort(all.begin(), all.end());
  PVT_CHECK(static_cast<long long>(all.size()) == total,
            where << ": " << all.size() << " atoms over all ranks, expected " << total);
  bool exact = static_cast<long long>(all.size()) == total;
  for (size_t i = 0; exact && i < all.size(); ++i)
  {
    exact = all[i] == static_cast<long long>(i);
  }
  PVT_CHECK(exact,
            where << ": the ids over all ranks are not exactly 0.." << total - 1
                  << " once each (lost or duplicated atoms)");
}

/// A partitioned output of the automatic grid over `domain`: its metadata, every owned atom in
/// its box, each of the `total` atoms once with its arrays. Returns the decomposition.
paraviz::Decomposition CheckPartitioned(vtkMultiProcessController* c, vtkPolyData* out,
                                        const double domain[6], long long total, const char* where)
{
  const int rank = c->GetLocalProcessId();
  const paraviz::Decomposition d =
    CheckMetadata(out, paraviz::FactorGrid(c->GetNumberOfProcesses()), domain, rank, where);
  CheckOwnership(Part(out, false), d, domain, rank, where);
  CheckAtoms(c, out, total, where);
  return d;
}
/**
 * The ghosts of `out` on `rank` are exactly the atoms (ids [0, total)) that another box owns
 * and whose position lies within `width` (times 1 + GhostReachSlack, the ghost rule's slack) of
 * this rank's owned region, closed; each once, marked DUPLICATEPOINT, arrays intact; the counters
 * and the field-data statistics agree. Returns this rank's ghost count.
 */
long long CheckGhosts(vtkMultiProcessController* c, vtkParaVizPartition* partition, long long total,
                      double width, const char* where)
{
  vtkPolyData* out = partition->GetOutput();
  paraviz::Decomposition d;
  int box = -1;
  if (!paraviz::metadata::Read(out, d, box))
  {
    PVT_CHECK(false, where << ": no metadata");
    return 0;
  }
  vtkUnsignedCharArray* flags = GhostsOf(out);
  PVT_CHECK((flags != nullptr) == (width > 0),
            where << ": ghost array " << (flags ? "present" : "absent") << " with ghost width "
                  << width);
  int badValues = 0;
  for (vtkIdType i = 0; flags && i < flags->GetNumberOfTuples(); ++i)
  {
    const int v = flags->GetValue(i);
    badValues += (v != 0 && v != vtkDataSetAttributes::DUPLICATEPOINT) ? 1 : 0;
  }
  PVT_CHECK(badValues == 0, where << ": " << badValues << " ghost values not 0/DUPLICATEPOINT");
  PVT_CHECK(out->GetNumberOfVerts() == out->GetNumberOfPoints(),
            where << ": " << out->GetNumberOfVerts() << " vertex cells for "
                  << out->GetNumberOfPoints() << " points");

  // Expected: a direct test of every atom against this rank's grown owned region.
  std::set<long long> expected;
  const std::array<double, 6> region = d.OwnedRegion(box);
  const double reach = width * (1 + paraviz::GhostReachSlack);
  for (long long id = 0; width > 0 && c->GetNumberOfProcesses() > 1 && id < total; ++id)
  {
    double p[3];
    PositionOf(id, p);
    bool within = d.OwnerOf(p) != box;
    for (int a = 0; a < 3 && within; ++a)
    {
      within = p[a] >= region[2 * a] - reach && p[a] <= region[2 * a + 1] + reach;
    }
    if (within)
    {
      expected.insert(id);
    }
  }
  vtkSmartPointer<vtkPolyData> ghosts = Part(out, true);
  CheckArrays(ghosts, where);
  std::multiset<long long> got;
  auto* ids = vtkIdTypeArray::SafeDownCast(ghosts->GetPointData()->GetArray("id"));
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i)
  {
    got.insert(ids->GetValue(i));
  }
  const std::multiset<long long> want(expected.begin(), expected.end());
  PVT_CHECK(got == want,
            where << ": " << got.size() << " ghosts, expected exactly the " << want.size()
                  << " atoms of other boxes within " << width << " of box " << box);
  const long long count = static_cast<long long>(got.size());
  PVT_CHECK(partition->GetNumberOfGhostPoints() == count,
            where << ": NumberOfGhostPoints " << partition->GetNumberOfGhostPoints()
                  << " != " << count);
  vtkIdType fdGhosts = -1;
  double fdSeconds = -1;
  PVT_CHECK(paraviz::metadata::ReadGhostStatistics(out, fdGhosts, fdSeconds) && fdGhosts == count &&
              fdSeconds >= 0 && fdSeconds == partition->GetExchangeSeconds(),
            where << ": field-data ghost statistics " << fdGhosts << " / " << fdSeconds << " s");
  return count;
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  const int P = controller->GetNumberOfProcesses();
  const int rank = controller->GetLocalProcessId();
  Rank() = rank;

  // Rank r has 300 + 41 r atoms (rank 0 gets the two domain corners: ids 0 and 1).
  long long first = 0;
  for (int r = 0; r < rank; ++r)
  {
    first += 300 + 41 * r;
  }
  const long long mine = 300 + 41 * rank;
  long long total = 0;
  for (int r = 0; r < P; ++r)
  {
    total += 300 + 41 * r;
  }
  const double domain[6] = { 0, 10, 0, 6, 0, 4 };

  // 1. Automatic grid over the global bounds, NaN atoms on rank 0.
  {
    vtkNew<MessageObserver> messages;
    vtkNew<vtkParaVizPartition> partition;
    Observe(partition, messages);
    partition->SetInputData(MakeAtoms(first, mine, rank == 0 ? 2 : 0));
    partition->Update();
    vtkPolyData* out = partition->GetOutput();
    PVT_CHECK(messages.Get()->Errors.empty(), "automatic: unexpected error " << messages->Errors);
    paraviz::Decomposition d = CheckPartitioned(controller, out, domain, total, "automatic");
    const long long ghosts = CheckGhosts(controller, partition, total, RadiusOf(2), "automatic");
    PVT_CHECK(messages->Warnings.find("Ghost width") == std::string::npos,
              "automatic: unexpected ghost width warning '" << messages->Warnings << "'");
    if (P > 1)
    {
      PVT_CHECK(SumAll(controller, ghosts) > 0, "automatic: no ghosts at all");
    }
    double ghost = -1;
    int box = -1;
    paraviz::metadata::Read(out, d, box, &ghost);
    PVT_CHECK(ghost == RadiusOf(2),
              "automatic: ghost width " << ghost << " expected the largest "
                                        << "radius " << RadiusOf(2));
    PVT_CHECK(partition->GetNumberOfPointsDropped() == (rank == 0 ? 2 : 0),
              "automatic: dropped " << partition->GetNumberOfPointsDropped());
    if (rank == 0)
    {
      PVT_CHECK(messages->Warnings.find("Dropped 2 point") != std::string::npos,
                "automatic: expected a warning about 2 NaN atoms, got '" << messages->Warnings
                                                                         << "'");
    }
    PVT_CHECK(partition->GetExchangeSkipped() == (P == 1 ? 1 : 0),
              "automatic: exchange skipped = " << partition->GetExchangeSkipped());
    if (P > 1)
    {
      PVT_CHECK(SumAll(controller, partition->GetNumberOfPointsSent()) > 0,
                "automatic: nothing was sent");
    }

    // 2. Partitioning the result again moves no owned atom and does not double the ghosts:
    // the input's ghosts are dropped and the same ones come back (one exchange, ghosts only).
    vtkNew<vtkParaVizPartition> again;
    again->SetInputData(out);
    again->Update();
    PVT_CHECK(again->GetExchangeSkipped() == 1, "in place: owned atoms were exchanged");
    PVT_CHECK(again->GetNumberOfInputGhostsDropped() == ghosts,
              "in place: dropped " << again->GetNumberOfInputGhostsDropped()
                                   << " input ghosts, expected " << ghosts);
    PVT_CHECK(again->GetNumberOfPointsReceived() == ghosts,
              "in place: received " << again->GetNumberOfPointsReceived() << ", expected only the "
                                    << ghosts << " ghosts");
    PVT_CHECK(Part(again->GetOutput(), false)->GetNumberOfPoints() ==
                Part(out, false)->GetNumberOfPoints(),
              "in place: owned point count changed");
    CheckAtoms(controller, again->GetOutput(), total, "in place");
    PVT_CHECK(CheckGhosts(controller, again, total, RadiusOf(2), "in place") == ghosts,
              "in place: ghost count changed (doubled or lost)");
  }

  // 2b. Ghost width 0: no ghost array, and partitioning again passes the points through.
  {
    vtkNew<vtkParaVizPartition> flat;
    flat->SetInputData(MakeAtoms(first, mine, 0));
    flat->SetGhostWidth(0);
    flat->Update();
    CheckGhosts(controller, flat, total, 0, "width 0");
    vtkPolyData* out = flat->GetOutput();
    vtkNew<vtkParaVizPartition> again;
    again->SetInputData(out);
    again->SetGhostWidth(0);
    again->Update();
    PVT_CHECK(again->GetExchangeSkipped() == 1, "width 0 in place: the exchange was not skipped");
    PVT_CHECK(again->GetNumberOfPointsSent() == 0 && again->GetNumberOfPointsReceived() == 0,
              "width 0 in place: sent " << again->GetNumberOfPointsSent() << " received "
                                        << again->GetNumberOfPointsReceived());
    PVT_CHECK(again->GetOutput()->GetPoints() == out->GetPoints(),
              "width 0 in place: the points were copied instead of passed through");
    PVT_CHECK(again->GetOutput()->GetNumberOfPoints() == out->GetNumberOfPoints(),
              "width 0 in place: point count changed");
    CheckAtoms(controller, again->GetOutput(), total, "width 0 in place");
  }

  // 3. Every explicit grid with P boxes (e.g. 1x1xP, Px1x1, and a 2D one when P factors).
  {
    std::vector<std::array<int, 3>> grids;
    for (int i = 1; i <= P; ++i)
    {
      if (P % i != 0)
      {
        continue;
      }
      for (int j = 1; j <= P / i; ++j)
      {
        if ((P / i) % j == 0)
        {
          grids.push_back({ i, j, P / i / j });
        }
      }
    }
    for (const auto& g : grids)
    {
      std::ostringstream name;
      name << "grid " << g[0] << "x" << g[1] << "x" << g[2];
      vtkNew<vtkParaVizPartition> partition;
      partition->SetInputData(MakeAtoms(first, mine, 0));
      partition->SetGridDimensions(g[0], g[1], g[2]);
      partition->Update();
      paraviz::Decomposition d =
        CheckMetadata(partition->GetOutput(), g, domain, rank, name.str().c_str());
      CheckOwnership(Part(partition->GetOutput(), false), d, domain, rank, name.str().c_str());
      CheckAtoms(controller, partition->GetOutput(), total, name.str().c_str());
      // Thin boxes (e.g. 1x6x1 over 6 units) are narrower than the ghost width.
      CheckGhosts(controller, partition, total, RadiusOf(2), name.str().c_str());
    }
  }

  // 4. A grid whose product is not the rank count is a clear error with an empty output.
  {
    vtkNew<MessageObserver> messages;
    vtkNew<vtkParaVizPartition> partition;
    Observe(partition, messages);
    partition->SetInputData(MakeAtoms(first, mine, 0));
    partition->SetGridDimensions(P + 1, 1, 1);
    partition->Update();
    PVT_CHECK(messages->Errors.find("must equal the number of ranks") != std::string::npos,
              "wrong grid: expected an error about the rank count, got '" << messages->Errors
                                                                          << "'");
    PVT_CHECK(partition->GetOutput()->GetNumberOfPoints() == 0, "wrong grid: output not empty");
  }

  // 5. DomainBounds smaller than the data: the atoms outside go to the nearest box.
  {
    const double small[6] = { 2, 8, 1, 5, 1, 3 };
    vtkNew<vtkParaVizPartition> partition;
    partition->SetInputData(MakeAtoms(first, mine, 0));
    partition->SetDomainBounds(small[0], small[1], small[2], small[3], small[4], small[5]);
    partition->SetGhostWidth(0.25);
    partition->Update();
    vtkPolyData* out = partition->GetOutput();
    paraviz::Decomposition d = CheckPartitioned(controller, out, small, total, "domain bounds");
    double ghost = -1;
    int box = -1;
    paraviz::metadata::Read(out, d, box, &ghost);
    PVT_CHECK(ghost == 0.25, "domain bounds: explicit ghost width not kept: " << ghost);
    CheckGhosts(controller, partition, total, 0.25, "domain bounds");
  }

  // 6. Empty input on every rank but the last: the arrays still arrive everywhere.
  {
    vtkNew<vtkParaVizPartition> partition;
    partition->SetInputData(rank == P - 1 ? MakeAtoms(0, total, 0)
                                          : vtkSmartPointer<vtkPolyData>::New());
    partition->Update();
    vtkPolyData* out = partition->GetOutput();
    CheckPartitioned(controller, out, domain, total, "one rank holds all");
    CheckGhosts(controller, partition, total, RadiusOf(2), "one rank holds all");
  }

  // 7. A ghost width 1.5 times the narrowest box: a warning naming both widths (rank 0), and
  // still exactly the atoms within reach, from boxes beyond the face neighbours too.
  {
    const std::array<int, 3> dims = paraviz::FactorGrid(P);
    double narrowest = 1e300;
    for (int a = 0; a < 3; ++a)
    {
      narrowest = dims[a] > 1 ? std::min(narrowest, (domain[2 * a + 1] - domain[2 * a]) / dims[a])
                              : narrowest;
    }
    const double width = P > 1 ? 1.5 * narrowest : 3.0;
    vtkNew<MessageObserver> messages;
    vtkNew<vtkParaVizPartition> partition;
    Observe(partition, messages);
    partition->SetInputData(MakeAtoms(first, mine, 0));
    partition->SetGhostWidth(width);
    partition->Update();
    CheckAtoms(controller, partition->GetOutput(), total, "wide ghosts");
    CheckGhosts(controller, partition, total, width, "wide ghosts");
    std::ostringstream widthText;
    widthText << "Ghost width " << width << " is larger than the narrowest box (" << narrowest;
    const bool warned = messages->Warnings.find(widthText.str()) != std::string::npos;
    PVT_CHECK(warned == (P > 1 && rank == 0),
              "wide ghosts: expected " << (P > 1 && rank == 0 ? "a" : "no") << " warning '"
                                       << widthText.str() << "', got '" << messages->Warnings
                                       << "'");
  }

  // 7. AddGhosts (in situ: the atoms stay where a simulation put them). The boxes are given to
  // the ranks in reverse (rank r renders box P-1-r, as LAMMPS's `map cart` may), and the atoms
  // of every rank lie anywhere, most outside its box (drift past the sub-domain, taken to the
  // extreme). Every rank keeps exactly its own atoms as owned ones, arrays intact; its ghosts
  // are exactly the other ranks' atoms within the ghost width of its box's owned region.
  {
    paraviz::Decomposition d;
    d.SetUniform(paraviz::FactorGrid(P), { { 0, 10, 0, 6, 0, 4 } });
    std::vector<int> boxOfRank(P);
    for (int r = 0; r < P; ++r)
    {
      boxOfRank[r] = P - 1 - r;
    }
    const double width = 0.8;
    vtkSmartPointer<vtkPolyData> in = MakeAtoms(first, mine, 1);
    vtkNew<vtkPolyData> out;
    std::string error;
    vtkParaVizPartition::ExchangeResult stats;
    const bool ok =
      vtkParaVizPartition::AddGhosts(in, d, boxOfRank, controller, out, error, &stats, width);
    PVT_CHECK(ok, "AddGhosts: " << error);
    CheckArrays(out, "AddGhosts");
    PVT_CHECK(stats.Dropped == 1, "AddGhosts: dropped " << stats.Dropped << ", expected 1 (NaN)");
    vtkSmartPointer<vtkPolyData> owned = Part(out, false);
    std::vector<long long> ownedIds;
    auto* ids = vtkIdTypeArray::SafeDownCast(owned->GetPointData()->GetArray("id"));
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i)
    {
      ownedIds.push_back(ids->GetValue(i));
    }
    std::sort(ownedIds.begin(), ownedIds.end());
    bool same = static_cast<long long>(ownedIds.size()) == mine;
    for (size_t i = 0; same && i < ownedIds.size(); ++i)
    {
      same = ownedIds[i] == first + static_cast<long long>(i);
    }
    PVT_CHECK(same,
              "AddGhosts: rank " << rank << " owns " << ownedIds.size()
                                 << " atoms, expected its own " << mine << " (moved or lost)");
    std::set<long long> expected;
    const std::array<double, 6> region = d.OwnedRegion(boxOfRank[rank]);
    const double reach = width * (1 + paraviz::GhostReachSlack);
    for (long long id = 0; P > 1 && id < total; ++id)
    {
      if (id >= first && id < first + mine)
      {
        continue;
      }
      double q[3];
      PositionOf(id, q);
      bool inside = true;
      for (int a = 0; a < 3; ++a)
      {
        inside = inside && q[a] >= region[2 * a] - reach && q[a] <= region[2 * a + 1] + reach;
      }
      if (inside)
      {
        expected.insert(id);
      }
    }
    vtkSmartPointer<vtkPolyData> ghosts = Part(out, true);
    auto* gids = vtkIdTypeArray::SafeDownCast(ghosts->GetPointData()->GetArray("id"));
    std::multiset<long long> got;
    for (vtkIdType i = 0; gids && i < gids->GetNumberOfTuples(); ++i)
    {
      got.insert(gids->GetValue(i));
    }
    PVT_CHECK(got == std::multiset<long long>(expected.begin(), expected.end()),
              "AddGhosts: rank " << rank << " has " << got.size() << " ghosts, expected "
                                 << expected.size());
    PVT_CHECK(P == 1 || SumAll(controller, static_cast<long long>(got.size())) > 0,
              "AddGhosts: no ghosts at all");
    // A map that is not one-to-one is an error on every rank.
    std::vector<int> bad(P, 0);
    vtkNew<vtkPolyData> none;
    PVT_CHECK(
      P == 1 ||
        !vtkParaVizPartition::AddGhosts(in, d, bad, controller, none, error, nullptr, width),
      "AddGhosts: a map with two ranks on box 0 was accepted");
  }

  const long long failures = SumAll(controller, Failures());
  if (rank == 0)
  {
    std::cout << "TestParaVizPartition on " << P << " rank(s), " << total
              << " atoms: " << (failures ? "FAILED" : "passed") << " (" << failures
              << " failure(s))" << std::endl;
  }
  controller->Finalize();
  return failures ? 1 : 0;
}
