// ParaViz data tests: vtkParaVizPartition under mpirun at any rank count.
//
// Every rank makes a different number of atoms scattered over the whole domain (so nearly every
// atom must move), each atom's arrays being functions of its global id. After the partition:
// every atom is on exactly one rank, inside that rank's box, with its arrays intact, and the
// metadata (grid, box = rank, uniform cuts over the global bounds, ghost width = max radius) is
// right. Then: re-partitioning the output exchanges nothing; explicit grids; a wrong grid is a
// clear error; NaN atoms are dropped and counted; atoms outside DomainBounds go to the nearest box.
#include "ParaVizDataTestUtilities.h"
#include "vtkParaVizPartition.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>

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
    const float v[3] = {
      static_cast<float>(id), static_cast<float>(-id), static_cast<float>(0.5 * id)
    };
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

/// Checks every atom's arrays against its id, and that the ids over all ranks are [0, total).
void CheckAtoms(vtkMultiProcessController* c, vtkPolyData* out, long long total, const char* where)
{
  auto* ids = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("id"));
  auto* type = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("type"));
  auto* vel = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("vel"));
  auto* radius = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("radius"));
  PVT_CHECK(ids && type && vel && radius,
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
  std::vector<long long> all = AllGatherIds(c, out, "id");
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
    const std::array<int, 3> dims = paraviz::FactorGrid(P);
    paraviz::Decomposition d = CheckMetadata(out, dims, domain, rank, "automatic");
    CheckOwnership(out, d, domain, rank, "automatic");
    CheckAtoms(controller, out, total, "automatic");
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
        "automatic: expected a warning about 2 NaN atoms, got '" << messages->Warnings << "'");
    }
    PVT_CHECK(partition->GetExchangeSkipped() == (P == 1 ? 1 : 0),
      "automatic: exchange skipped = " << partition->GetExchangeSkipped());
    if (P > 1)
    {
      PVT_CHECK(
        SumAll(controller, partition->GetNumberOfPointsSent()) > 0, "automatic: nothing was sent");
    }

    // 2. Partitioning the result again leaves it in place: no exchange, same points.
    vtkNew<vtkParaVizPartition> again;
    again->SetInputData(out);
    again->Update();
    PVT_CHECK(again->GetExchangeSkipped() == 1, "in place: the exchange was not skipped");
    PVT_CHECK(again->GetNumberOfPointsSent() == 0 && again->GetNumberOfPointsReceived() == 0,
      "in place: sent " << again->GetNumberOfPointsSent() << " received "
                        << again->GetNumberOfPointsReceived());
    PVT_CHECK(again->GetOutput()->GetPoints() == out->GetPoints(),
      "in place: the points were copied instead of passed through");
    PVT_CHECK(again->GetOutput()->GetNumberOfPoints() == out->GetNumberOfPoints(),
      "in place: point count changed");
    CheckAtoms(controller, again->GetOutput(), total, "in place");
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
      CheckOwnership(partition->GetOutput(), d, domain, rank, name.str().c_str());
      CheckAtoms(controller, partition->GetOutput(), total, name.str().c_str());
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
      "wrong grid: expected an error about the rank count, got '" << messages->Errors << "'");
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
    paraviz::Decomposition d =
      CheckMetadata(out, paraviz::FactorGrid(P), small, rank, "domain bounds");
    CheckOwnership(out, d, small, rank, "domain bounds");
    CheckAtoms(controller, out, total, "domain bounds");
    double ghost = -1;
    int box = -1;
    paraviz::metadata::Read(out, d, box, &ghost);
    PVT_CHECK(ghost == 0.25, "domain bounds: explicit ghost width not kept: " << ghost);
  }

  // 6. Empty input on every rank but the last: the arrays still arrive everywhere.
  {
    vtkNew<vtkParaVizPartition> partition;
    partition->SetInputData(
      rank == P - 1 ? MakeAtoms(0, total, 0) : vtkSmartPointer<vtkPolyData>::New());
    partition->Update();
    vtkPolyData* out = partition->GetOutput();
    paraviz::Decomposition d =
      CheckMetadata(out, paraviz::FactorGrid(P), domain, rank, "one rank holds all");
    CheckOwnership(out, d, domain, rank, "one rank holds all");
    CheckAtoms(controller, out, total, "one rank holds all");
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
