// ParaViz data test: the peak memory of one parallel read with the LAMMPS reader (issue 11,
// "Memory"; docs/data.md, "Measured read").
//
// usage: mpirun -np P TestParaVizReadMemory [ATOMS [MAX_RATIO]]   (default 800,000 atoms, 2.0)
//
// Rank 0 writes a dump of ATOMS atoms (the generator's columns `id type grain x y z vx vy vz`,
// uniform random positions at the density of alumina, so every box holds about ATOMS / P atoms)
// into the working directory; every rank reads it with the piece request matching the ranks (the
// parallel path: 1/P of the lines, one exchange, ghosts). Each rank measures the growth of its
// peak resident memory during the read, VmHWM - VmRSS before (/proc/self/status; the peak is
// reset just before the read), and divides it by the bytes of the atoms' own arrays in its output:
// the points and every point array, ghost copies included, with the "radius" and the ghost array
// (ParaVizReadMemory.h, OwnArrayBytes; the vertex cells count as overhead).
//
// Threshold 2.0 on every rank (issue 11 asks for at most 2x): the output itself is 1x, so the
// whole read (parsed share, exchange buffers and order, vertex cells, allocator slack) may hold
// at most one more copy of the atoms' arrays at its peak. Before the fix (the parsed share kept
// whole until the exchange returned, a full-size send buffer per array, 64-bit vertex cells) the
// test measured 2.47-2.49 (2 and 4 ranks), after it 1.58-1.65. A warm-up read of a small file
// comes first, so that one-time costs of the process (MPI's shared-memory buffers, VTK's lazy
// initialisation) are not counted as the read's.
// One rank (a serial session reading one piece): threshold 1.3 (CMakeLists). The parsed arrays are
// the output (the one box takes every atom in file order, ExtractBox passes them through): 1x
// plus the vertex cells, the ghost array and slack; measured 1.16. Copying them into a new output
// array by array, as before, measured 1.45.
// The atom count keeps every rank's arrays at >= 10 MiB up to 4 ranks, so that a few hundred KiB
// of fixed cost do not move the ratio.
#include "ParaVizDataTestUtilities.h"
#include "ParaVizReadMemory.h"
#include "vtkParaVizLAMMPSReader.h"

#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

using namespace paraviz_test;

namespace
{
/**
 * The atoms of the test's dump, one after the other from one random stream (so the writer and the
 * check agree): uniform positions in a periodic cube at 0.1 atoms per cubic Angstrom, the
 * generator's columns (Data/generate_alumina.py). Line() is an atom's line of the dump; Parse()
 * reads the numbers back as the file holds them.
 */
class AtomSource
{
public:
  explicit AtomSource(long long atoms)
    : Side(std::cbrt(atoms / 0.1))
    , Random(11)
    , Where(0.0, this->Side)
    , Speed(-0.03, 0.03)
  {
  }

  double GetSide() const { return this->Side; }

  /// The line of atom `id` (ids from 1, in order).
  const char* Line(long long id)
  {
    double v[6];
    for (double& value : v)
    {
      value = &value < v + 3 ? this->Where(this->Random) : this->Speed(this->Random);
    }
    std::snprintf(this->Text, sizeof(this->Text), "%lld %d %lld %.3f %.3f %.3f %.4f %.4f %.4f\n",
                  id, id % 5 < 2 ? 1 : 2, 1 + id % 64, v[0], v[1], v[2], v[3], v[4], v[5]);
    return this->Text;
  }

  /// The 9 columns of a Line().
  static void Parse(const char* line, double columns[9])
  {
    char* end = const_cast<char*>(line);
    for (int k = 0; k < 9; ++k)
    {
      columns[k] = std::strtod(end, &end);
    }
  }

private:
  double Side;
  std::mt19937_64 Random;
  std::uniform_real_distribution<double> Where;
  std::uniform_real_distribution<double> Speed;
  char Text[160];
};

/// Writes (on rank 0; the others wait) the dump of `atoms` atoms. Streams: no full-size buffer,
/// so the writer does not raise the peak memory.
void WriteDump(vtkMultiProcessController* c, const std::string& name, long long atoms)
{
  if (c->GetLocalProcessId() == 0)
  {
    AtomSource source(atoms);
    const double side = source.GetSide();
    FILE* out = std::fopen(name.c_str(), "wb");
    PVT_CHECK(out != nullptr, "cannot write " << name);
    if (out)
    {
      std::fprintf(out,
                   "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%lld\nITEM: BOX BOUNDS pp pp pp\n"
                   "0.0 %.6f\n0.0 %.6f\n0.0 %.6f\nITEM: ATOMS id type grain x y z vx vy vz\n",
                   atoms, side, side, side);
      for (long long id = 1; id <= atoms; ++id)
      {
        std::fputs(source.Line(id), out);
      }
      std::fclose(out);
    }
  }
  c->Barrier();
}

/**
 * Every atom of `out` (owned and ghost copies) carries the id, type, grain, position and velocity
 * the dump gave it, and lies in this rank's box exactly when it is owned: the exchange (several
 * rounds per array at this size) put every value of every array at its atom.
 */
void CheckValues(vtkPolyData* out, long long atoms, int rank)
{
  vtkPointData* pd = out->GetPointData();
  vtkDataArray* id = pd->GetArray("id");
  vtkDataArray* columns[9] = {
    id,      pd->GetArray("type"), pd->GetArray("grain"), nullptr,           nullptr,
    nullptr, pd->GetArray("vx"),   pd->GetArray("vy"),    pd->GetArray("vz")
  };
  auto* ghosts =
    vtkUnsignedCharArray::SafeDownCast(pd->GetArray(vtkDataSetAttributes::GhostArrayName()));
  paraviz::Decomposition d;
  int box = -1;
  PVT_CHECK(paraviz::metadata::Read(out, d, box) && box == rank, "metadata missing");
  for (vtkDataArray* a : columns)
  {
    PVT_CHECK(a || a == columns[3] || a == columns[4] || a == columns[5], "an array is missing");
  }
  if (!id || !columns[1] || !columns[2] || !columns[6] || !columns[7] || !columns[8] || !ghosts ||
      !d.IsValid())
  {
    return;
  }
  // Where each id is in `out` (-1: not here; a rank holds an atom at most once).
  std::vector<vtkIdType> at(static_cast<size_t>(atoms) + 1, -1);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    at[static_cast<size_t>(id->GetComponent(i, 0))] = i;
  }
  AtomSource source(atoms);
  long long bad = 0;
  for (long long atom = 1; atom <= atoms; ++atom)
  {
    const char* line = source.Line(atom);
    const vtkIdType i = at[static_cast<size_t>(atom)];
    if (i < 0)
    {
      continue;
    }
    double expected[9];
    AtomSource::Parse(line, expected);
    double p[3];
    out->GetPoint(i, p);
    bool same = (d.OwnerOf(p) == rank) == (ghosts->GetValue(i) == 0);
    for (int k = 0; k < 9; ++k)
    {
      const double v = k >= 3 && k < 6 ? p[k - 3] : columns[k]->GetComponent(i, 0);
      same = same && std::fabs(v - expected[k]) <= 1e-9 * (1 + std::fabs(expected[k]));
    }
    bad += same ? 0 : 1;
  }
  PVT_CHECK(bad == 0, bad << " atom(s) with a wrong value or ghost flag");
}

/// The parallel read of `name` on every rank (piece = rank); the reader keeps the output.
vtkSmartPointer<vtkParaVizLAMMPSReader> Read(vtkMultiProcessController* c, const std::string& name)
{
  auto reader = vtkSmartPointer<vtkParaVizLAMMPSReader>::New();
  reader->SetController(c);
  reader->SetFileName(name.c_str());
  reader->SetTypeElements("1:Al 2:O");
  reader->UpdatePiece(c->GetLocalProcessId(), c->GetNumberOfProcesses(), 0);
  return reader;
}

/// Owned atoms (not ghosts) of `atoms`.
long long Owned(vtkPolyData* atoms)
{
  auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
    atoms->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  long long owned = 0;
  for (vtkIdType i = 0; i < atoms->GetNumberOfPoints(); ++i)
  {
    owned += ghosts && ghosts->GetValue(i) != 0 ? 0 : 1;
  }
  return owned;
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  StartMPITest(controller, &argc, &argv);
  vtkMultiProcessController* c = controller;
  const int P = c->GetNumberOfProcesses();
  const int rank = c->GetLocalProcessId();
  const long long atoms = argc > 1 ? std::stoll(argv[1]) : 800000;
  const double maxRatio = argc > 2 ? std::stod(argv[2]) : 2.0;
  const std::string prefix = "paraviz_read_memory_np" + std::to_string(P) + "_";
  const std::string small = prefix + "warmup.lammpstrj";
  const std::string large = prefix + "atoms.lammpstrj";
  WriteDump(c, small, 2000);
  WriteDump(c, large, atoms);

  // Warm-up: one small read, then the peak is reset (if the kernel lets us; otherwise the peak
  // includes the writer's and the warm-up's, both small).
  Read(c, small);
  c->Barrier();
  const bool reset = ResetPeakMemory();
  const long long before = ProcValue("/proc/self/status", "VmRSS:"); // KiB
  vtkSmartPointer<vtkParaVizLAMMPSReader> reader = Read(c, large);
  const long long peak = ProcValue("/proc/self/status", "VmHWM:"); // KiB
  vtkPolyData* out = reader->GetOutput();
  const long long own = OwnArrayBytes(out);
  const double ratio = own > 0 ? (peak - before) * 1024.0 / own : 0.0;

  PVT_CHECK(peak > 0 && before > 0, "VmHWM / VmRSS not readable from /proc/self/status");
  PVT_CHECK(SumAll(c, Owned(out)) == atoms, "the ranks do not own every atom once");
  PVT_CHECK(out->GetPointData()->GetArray("radius") &&
              out->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()),
            "the output lacks the radius or the ghost array");
  PVT_CHECK(out->GetVerts() && out->GetVerts()->GetNumberOfCells() == out->GetNumberOfPoints(),
            "not one vertex cell per atom");
  CheckValues(out, atoms, rank);
  PVT_CHECK(own >= 10ll * 1048576 || P > 4, "too few atoms per rank for a meaningful ratio");
  PVT_CHECK(ratio <= maxRatio,
            "peak memory of the read " << (peak - before) / 1024.0 << " MiB = " << ratio
                                       << " x the atoms' own arrays (at most " << maxRatio << ")");

  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << "rank " << rank << "/" << P << ": atoms " << out->GetNumberOfPoints() << " (owned "
    << Owned(out) << "), VmRSS before " << before / 1024.0 << " MiB, VmHWM " << peak / 1024.0
    << " MiB" << (reset ? "" : " (peak not reset)") << ", own arrays " << own / 1048576.0
    << " MiB (+ vertex cells " << VertexCellBytes(out) / 1048576.0 << " MiB), (VmHWM - before) "
    << "/ own arrays " << ratio << "\n";
  PrintInRankOrder(c, s.str());
  reader = nullptr;
  c->Barrier();
  if (rank == 0)
  {
    std::remove(small.c_str());
    std::remove(large.c_str());
  }
  return FinishMPITest(controller,
                       "TestParaVizReadMemory on " + std::to_string(P) + " rank(s), " +
                         std::to_string(atoms) + " atoms");
}
