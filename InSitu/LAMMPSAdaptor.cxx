#include "LAMMPSAdaptor.h"

#include "Layout.h"
#include "vtkParaVizMetadata.h"
#include "vtkParaVizPartition.h"

#include "library.h" // LAMMPS C library

#include <vtkCPDataDescription.h>
#include <vtkCPInputDataDescription.h>
#include <vtkCPProcessor.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

namespace paraviz
{
namespace insitu
{
namespace
{
const char* FixId = "paraviz_insitu";

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The owned atoms of this rank: points, id, type, radius and (when LAMMPS has them) velocity.
vtkSmartPointer<vtkPolyData> OwnedAtoms(void* lmp, int nlocal, const int* tag, double** x,
                                        const std::vector<double>& typeRadius)
{
  auto atoms = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nlocal);
  auto* xyz = static_cast<vtkDoubleArray*>(points->GetData())->GetPointer(0);
  vtkNew<vtkIntArray> id;
  id->SetName("id");
  id->SetNumberOfValues(nlocal);
  vtkNew<vtkIntArray> type;
  type->SetName("type");
  type->SetNumberOfValues(nlocal);
  vtkNew<vtkFloatArray> radius;
  radius->SetName("radius");
  radius->SetNumberOfValues(nlocal);
  const int* types = static_cast<const int*>(lammps_extract_atom(lmp, "type"));
  const int ntypes = static_cast<int>(typeRadius.size()) - 1;
  for (int i = 0; i < nlocal; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      xyz[3 * i + a] = x[i][a];
    }
    id->SetValue(i, tag[i]);
    const int t = types ? types[i] : 1;
    type->SetValue(i, t);
    radius->SetValue(i, static_cast<float>(t >= 1 && t <= ntypes ? typeRadius[t] : DefaultRadius));
  }
  atoms->SetPoints(points);
  atoms->GetPointData()->AddArray(id);
  atoms->GetPointData()->AddArray(type);
  atoms->GetPointData()->AddArray(radius);
  if (auto** v = static_cast<double**>(lammps_extract_atom(lmp, "v")))
  {
    vtkNew<vtkDoubleArray> velocity;
    velocity->SetName("velocity");
    velocity->SetNumberOfComponents(3);
    velocity->SetNumberOfTuples(nlocal);
    for (int i = 0; i < nlocal; ++i)
    {
      velocity->SetTypedTuple(i, v[i]);
    }
    atoms->GetPointData()->AddArray(velocity);
  }
  return atoms;
}

/// Collective: the sub-domain of every rank (sublo/subhi, one allgather).
std::vector<std::array<double, 6>> AllSubdomains(void* lmp, MPI_Comm comm, int size, bool lamda)
{
  const double* lo =
    static_cast<const double*>(lammps_extract_global(lmp, lamda ? "sublo_lambda" : "sublo"));
  const double* hi =
    static_cast<const double*>(lammps_extract_global(lmp, lamda ? "subhi_lambda" : "subhi"));
  std::array<double, 6> mine{ { lo[0], hi[0], lo[1], hi[1], lo[2], hi[2] } };
  std::vector<std::array<double, 6>> all(size);
  MPI_Allgather(mine.data(), 6, MPI_DOUBLE, all.data(), 6, MPI_DOUBLE, comm);
  return all;
}

/// How far the points of `atoms` lie outside `box` (finite bounds), at most: from the bounds
/// the polydata keeps (the view asks for them too).
double FarthestOutside(vtkPolyData* atoms, const std::array<double, 6>& box)
{
  if (atoms->GetNumberOfPoints() == 0)
  {
    return 0.0;
  }
  const double* b = atoms->GetBounds();
  double far = 0;
  for (int a = 0; a < 3; ++a)
  {
    far = std::max(far, std::max(box[2 * a] - b[2 * a], b[2 * a + 1] - box[2 * a + 1]));
  }
  return far;
}

void AddScalar(vtkPolyData* data, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfValues(1);
  a->SetValue(0, value);
  data->GetFieldData()->AddArray(a);
}
} // namespace

LAMMPSAdaptor::LAMMPSAdaptor(void* lmp, MPI_Comm comm, const Options& options,
                             vtkCPProcessor* processor)
  : LAMMPS(lmp)
  , Comm(comm)
  , Opts(options)
  , Processor(processor)
{
  MPI_Comm_rank(comm, &this->Rank);
  MPI_Comm_size(comm, &this->Size);
}

std::string LAMMPSAdaptor::Attach()
{
  if (!lammps_extract_setting(this->LAMMPS, "box_exist"))
  {
    return "the input has not defined the simulation box (create_box, read_data, read_restart) "
           "before its first run or loop: paraviz-lammps attaches its output there";
  }
  const int ntypes = lammps_extract_setting(this->LAMMPS, "ntypes");
  const std::string error = TypeRadiusTable(this->Opts, ntypes, this->TypeRadius);
  if (!error.empty())
  {
    return error;
  }
  this->MaxRadius = 0;
  for (int t = 1; t <= ntypes; ++t)
  {
    this->MaxRadius = std::max(this->MaxRadius, this->TypeRadius[t]);
  }
  std::ostringstream fix;
  // Napply = Ncall: the fix adds its force array only at the steps it calls back, right after
  // Callback zeroed it (an atom created between calls would otherwise bring uninitialized
  // values into the forces every step).
  fix << "fix " << FixId << " all external pf/callback " << this->Opts.Every << " "
      << this->Opts.Every;
  lammps_command(this->LAMMPS, fix.str().c_str());
  lammps_set_fix_external_callback(this->LAMMPS, FixId, &LAMMPSAdaptor::Callback, this);
  return "";
}

void LAMMPSAdaptor::Callback(void* self, int64_t step, int nlocal, int* tag, double** x, double** f)
{
  // The fix adds f to the forces: no force of ours.
  for (int i = 0; i < nlocal; ++i)
  {
    f[i][0] = f[i][1] = f[i][2] = 0.0;
  }
  static_cast<LAMMPSAdaptor*>(self)->Output(step, nlocal, tag, x);
}

void LAMMPSAdaptor::Output(int64_t step, int nlocal, const int* tag, double** x)
{
  // A run's setup calls back for the step the previous run ended on: that one is out already.
  // A failed output stops the outputs (the driver ends the run after it).
  if (step == this->LastStep || this->FailedStep >= 0)
  {
    return;
  }
  this->LastStep = step;
  // Ranks arrive when their share of the step is done: what one waits here for the slowest is
  // the simulation's imbalance, timed apart from the output's own work.
  const double arrived = Now();
  MPI_Barrier(this->Comm);
  const double start = Now();
  vtkSmartPointer<vtkPolyData> owned = OwnedAtoms(this->LAMMPS, nlocal, tag, x, this->TypeRadius);

  // The simulation's decomposition: a grid or a bisection of its sub-domains; for a tilted
  // (triclinic) box the grid LAMMPS cuts in its lamda (fractional) coordinates, made a
  // parallelepiped grid of the box's cell.
  const bool triclinic = lammps_extract_setting(this->LAMMPS, "triclinic") != 0;
  layout::Partition grid =
    layout::FromSubdomains(AllSubdomains(this->LAMMPS, this->Comm, this->Size, triclinic));
  if (grid.Valid && triclinic && !grid.Boxes.IsGrid())
  {
    grid.Valid = false;
    grid.Reason = "the simulation box is triclinic and its sub-domains are no grid (a tilted "
                  "recursive bisection)";
  }
  else if (grid.Valid && triclinic)
  {
    double lo[3], hi[3], xy, yz, xz;
    int periodic[3], changing;
    lammps_extract_box(this->LAMMPS, lo, hi, &xy, &yz, &xz, periodic, &changing);
    if (!grid.Boxes.SetCell(
          { { lo[0], lo[1], lo[2] } },
          { { { hi[0] - lo[0], 0, 0 }, { xy, hi[1] - lo[1], 0 }, { xz, yz, hi[2] - lo[2] } } }))
    {
      grid.Valid = false;
      grid.Reason = "the triclinic box is degenerate: " + grid.Boxes.GetError();
    }
  }
  auto atoms = vtkSmartPointer<vtkPolyData>::New();
  std::string error;
  vtkParaVizPartition::ExchangeResult exchange;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (grid.Valid)
  {
    if (!vtkParaVizPartition::AddGhosts(owned, grid.Boxes, grid.BoxOfRank, controller, atoms, error,
                                        &exchange, this->Size > 1 ? this->MaxRadius : 0.0))
    {
      grid.Valid = false;
      grid.Reason = error;
    }
  }
  if (grid.Valid)
  {
    // How far this rank's geometry reaches beyond its box: the largest radius plus the farthest
    // centre outside it (atoms drift past their sub-domain between re-neighbourings).
    const int box = grid.BoxOfRank[this->Rank];
    double far = FarthestOutside(atoms, grid.Boxes.GetBoxBounds(box));
    MPI_Allreduce(MPI_IN_PLACE, &far, 1, MPI_DOUBLE, MPI_MAX, this->Comm);
    paraviz::metadata::Attach(atoms, grid.Boxes, box, this->MaxRadius + far);
    paraviz::metadata::AttachGhostStatistics(atoms, exchange.Ghosts, exchange.Seconds);
  }
  else
  {
    // Depth compositing needs neither ghosts nor metadata: the owned atoms, one vertex each.
    atoms = vtkSmartPointer<vtkPolyData>::New();
    const layout::Partition trivial = layout::Trivial(this->Size);
    vtkParaVizPartition::AddGhosts(owned, trivial.Boxes, trivial.BoxOfRank, controller, atoms,
                                   error, nullptr, 0.0);
    // The ParaViz view warns once, with this reason first, and composites with depth.
    paraviz::metadata::AttachNotPartitioned(
      atoms,
      "in situ from LAMMPS: " + grid.Reason +
        ": ParaViz cannot order these sub-domains by "
        "visibility, and moving atoms to other ranks is what in situ avoids");
  }
  owned = nullptr;
  double boxlo[3], boxhi[3], xy, yz, xz;
  int periodic[3], changing;
  lammps_extract_box(this->LAMMPS, boxlo, boxhi, &xy, &yz, &xz, periodic, &changing);
  vtkNew<vtkDoubleArray> simBox;
  simBox->SetName("LAMMPSBox");
  simBox->SetNumberOfValues(6);
  for (int a = 0; a < 3; ++a)
  {
    simBox->SetValue(2 * a, boxlo[a]);
    simBox->SetValue(2 * a + 1, boxhi[a]);
  }
  atoms->GetFieldData()->AddArray(simBox);
  AddScalar(atoms, "LAMMPSStep", static_cast<double>(step));
  AddScalar(atoms, "LAMMPSNumberOfTypes", static_cast<double>(this->TypeRadius.size() - 1));
  const double ghostDone = Now();

  // Catalyst.
  const double* dt = static_cast<const double*>(lammps_extract_global(this->LAMMPS, "dt"));
  vtkNew<vtkCPDataDescription> description;
  description->AddInput("atoms");
  description->SetTimeData(dt ? *dt * static_cast<double>(step) : static_cast<double>(step),
                           static_cast<vtkIdType>(step));
  int ok = 1;
  if (this->Processor->RequestDataDescription(description))
  {
    description->GetInputDescriptionByName("atoms")->SetGrid(atoms);
    ok = this->Processor->CoProcess(description);
  }
  const double end = Now();
  MPI_Allreduce(MPI_IN_PLACE, &ok, 1, MPI_INT, MPI_MIN, this->Comm);
  if (!ok)
  {
    // This LAMMPS has no exceptions and no way to end a run from a callback: stop here, every
    // rank saying why, rather than simulate on without the outputs asked for.
    // Every rank knows (the allreduce above), so all end together, as LAMMPS's own
    // Error::all does: MPI_Finalize, then exit.
    this->FailedStep = step;
    std::ostringstream s;
    s << "paraviz-lammps: rank " << this->Rank << ": error: the Catalyst script failed at step "
      << step << " (its Python error is printed above by rank 0); stopping the run\n";
    std::cerr << s.str() << std::flush;
    if (this->BeforeExit)
    {
      this->BeforeExit(); // before the barrier: mpirun may kill this rank once others exit
    }
    MPI_Barrier(this->Comm);
    MPI_Finalize();
    // mpirun kills the other ranks as soon as one exits non-zero: let their lines get out
    // first, and be killed quietly (ParaView's logger prints a stack trace on SIGTERM).
    std::signal(SIGTERM, SIG_DFL);
    if (this->Rank == 0)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    std::fflush(nullptr);
    std::_Exit(3); // not exit(): the driver's at-exit message is for LAMMPS's errors
  }
  // AddGhosts counted this rank's ghost copies (none in the fallback: exchange stays empty).
  this->Timings.push_back({ step, nlocal, static_cast<long long>(exchange.Ghosts), start - arrived,
                            ghostDone - start, end - ghostDone, end - start });
}

void LAMMPSAdaptor::Summary(const std::string& csvPath)
{
  // Maxima over ranks of every timing, sums of the atom counts.
  const size_t n = this->Timings.size();
  constexpr size_t k = 4;
  std::vector<double> times(k * n), counts(2 * n);
  for (size_t i = 0; i < n; ++i)
  {
    times[k * i] = this->Timings[i].Ghost;
    times[k * i + 1] = this->Timings[i].Catalyst;
    times[k * i + 2] = this->Timings[i].Total;
    times[k * i + 3] = this->Timings[i].Wait;
    counts[2 * i] = static_cast<double>(this->Timings[i].Atoms);
    counts[2 * i + 1] = static_cast<double>(this->Timings[i].Ghosts);
  }
  MPI_Allreduce(MPI_IN_PLACE, times.data(), static_cast<int>(times.size()), MPI_DOUBLE, MPI_MAX,
                this->Comm);
  MPI_Allreduce(MPI_IN_PLACE, counts.data(), static_cast<int>(counts.size()), MPI_DOUBLE, MPI_SUM,
                this->Comm);
  if (this->Rank != 0)
  {
    return;
  }
  std::ostringstream table;
  table << "step,atoms,ghosts,wait_s,ghosts_s,catalyst_s,output_s\n";
  for (size_t i = 0; i < n; ++i)
  {
    table << this->Timings[i].Step << "," << static_cast<long long>(counts[2 * i]) << ","
          << static_cast<long long>(counts[2 * i + 1]) << "," << std::setprecision(6)
          << times[k * i + 3] << "," << times[k * i] << "," << times[k * i + 1] << ","
          << times[k * i + 2] << "\n";
  }
  if (!csvPath.empty())
  {
    std::ofstream(csvPath) << table.str();
  }
  std::vector<double> later;
  for (size_t i = 1; i < n; ++i)
  {
    later.push_back(times[k * i + 2]);
  }
  std::sort(later.begin(), later.end());
  std::cout << "paraviz-lammps: " << n << " output(s) on " << this->Size << " rank(s)";
  if (n > 0)
  {
    std::cout << "; first " << std::fixed << std::setprecision(3) << times[2]
              << " s (Catalyst and ParaView set-up)";
  }
  if (!later.empty())
  {
    std::cout << ", then median " << later[later.size() / 2] << " s, min " << later.front()
              << " s per output (max over ranks)";
  }
  std::cout << std::endl;
}

} // namespace insitu
} // namespace paraviz
