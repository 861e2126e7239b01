// ParaViz data tests: the LAMMPS dump and XYZ readers, serial and under mpirun.
//
// The test writes its own small files (every column layout, several timesteps, scaled,
// unwrapped and triclinic coordinates, extended XYZ, malformed files), reads them back with the
// piece request matching the ranks (the parallel path: 1/P of the lines per rank, one exchange),
// and checks the atom count, the positions, the arrays, the time steps, ownership of the boxes and
// the metadata. On one rank it also reads 4 pieces one after the other (the no-communication
// path). Malformed files must give an error naming the file and line, and an empty output, on
// every rank, without hanging. Every atom's "radius" follows TypeElements / TypeRadii /
// RadiusScale, the element and radius columns and the covalent-radius table; bad maps are refused.
#include "ParaVizDataTestUtilities.h"
#include "ReadAhead.h"
#include "vtkParaVizLAMMPSReader.h"
#include "vtkParaVizPartition.h"
#include "vtkParaVizXYZReader.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <vtksys/SystemTools.hxx>
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iterator>
#include <map>
#include <regex>

using namespace paraviz_test;

namespace
{
const int NAtoms = 57;

/// Position of atom `id` at block `t` in the cell [-5,5] x [0,20] x [1,3] (exactly representable
/// in the %.6f text the files use).
void Pos(int id, int t, double p[3])
{
  p[0] = -5 + 10.0 * ((id * 7 + t) % 50) / 50.0;
  p[1] = 20.0 * ((id * 13 + 3 * t) % 40) / 40.0;
  p[2] = 1 + 2.0 * ((id * 3 + t) % 16) / 16.0;
}

int TypeOf(int id)
{
  return id % 3 + 1;
}

double VxOf(int id, int t)
{
  return 0.125 * id - t;
}

/// The ids in a scrambled (non-sorted) order, as LAMMPS writes them in parallel.
std::vector<int> Scrambled()
{
  std::vector<int> ids;
  for (int k = 0; k < NAtoms; ++k)
  {
    ids.push_back(1 + (k * 23) % NAtoms);
  }
  return ids;
}

std::string Fmt(double v)
{
  char b[64];
  std::snprintf(b, sizeof(b), "%.6f", v);
  return b;
}

/// A LAMMPS block. `value(column, id)` gives the text of each column.
std::string Block(long long step, const std::string& boxHeader, const std::string& boxLines,
                  const std::vector<std::string>& columns,
                  const std::function<std::string(const std::string&, int)>& value)
{
  std::ostringstream s;
  s << "ITEM: TIMESTEP\n" << step << "\nITEM: NUMBER OF ATOMS\n" << NAtoms << "\n";
  s << boxHeader << "\n" << boxLines << "ITEM: ATOMS";
  for (const auto& c : columns)
  {
    s << " " << c;
  }
  s << "\n";
  for (int id : Scrambled())
  {
    for (size_t c = 0; c < columns.size(); ++c)
    {
      s << (c ? " " : "") << value(columns[c], id);
    }
    s << "\n";
  }
  return s.str();
}

const char* OrthoHeader = "ITEM: BOX BOUNDS pp pp pp";
const char* OrthoLines = "-5.0 5.0\n0.0 20.0\n1.0 3.0\n";

/// Reads with the piece request matching the ranks; returns the owned atoms of the output (the
/// ghost copies of neighbours' atoms left out: OwnedAtoms), *ghosts their number.
template <typename Reader>
vtkSmartPointer<vtkPolyData> ReadParallel(Reader* reader, vtkMultiProcessController* c,
                                          double time = -1, vtkIdType* ghosts = nullptr)
{
  if (time >= 0)
  {
    reader->UpdateTimeStep(time, c->GetLocalProcessId(), c->GetNumberOfProcesses());
  }
  else
  {
    reader->UpdatePiece(c->GetLocalProcessId(), c->GetNumberOfProcesses(), 0);
  }
  CheckRangeArrays(reader->GetOutput(), reader->GetClassName());
  return OwnedAtoms(reader->GetOutput(), ghosts);
}

/// Checks atoms 1..NAtoms over all ranks: each once, in its box, position = expected(id).
void CheckRead(vtkMultiProcessController* c, vtkPolyData* out, const double domain[6],
               const std::function<void(int, double[3])>& expected, const char* where)
{
  const int P = c->GetNumberOfProcesses();
  paraviz::Decomposition d =
    CheckMetadata(out, paraviz::FactorGrid(P), domain, c->GetLocalProcessId(), where);
  CheckOwnership(out, d, domain, c->GetLocalProcessId(), where);
  vtkDataArray* ids = out->GetPointData()->GetArray("id");
  PVT_CHECK(ids, where << ": no id array");
  if (!ids)
  {
    return;
  }
  int bad = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const int id = static_cast<int>(ids->GetComponent(i, 0));
    double p[3], q[3];
    out->GetPoint(i, p);
    expected(id, q);
    if ((std::fabs(p[0] - q[0]) > 1e-6 || std::fabs(p[1] - q[1]) > 1e-6 ||
         std::fabs(p[2] - q[2]) > 1e-6) &&
        bad++ < 3)
    {
      PVT_CHECK(false,
                where << ": atom " << id << " at (" << p[0] << ", " << p[1] << ", " << p[2]
                      << ") expected (" << q[0] << ", " << q[1] << ", " << q[2] << ")");
    }
  }
  std::vector<long long> all = AllGatherIds(c, out, "id");
  std::sort(all.begin(), all.end());
  bool exact = static_cast<int>(all.size()) == NAtoms;
  for (size_t i = 0; exact && i < all.size(); ++i)
  {
    exact = all[i] == static_cast<long long>(i + 1);
  }
  PVT_CHECK(exact,
            where << ": " << all.size() << " atoms over all ranks; expected ids 1.." << NAtoms
                  << " once each");
}

/// Reads a malformed file: must fail with `expect` (and the file name) in the error, empty
/// output, on every rank.
template <typename Reader>
void CheckMalformed(vtkMultiProcessController* c, const std::string& name, const std::string& text,
                    const std::string& expect)
{
  WriteFile(c, name, text);
  ObservedReader<Reader> reader(name);
  reader->UpdatePiece(c->GetLocalProcessId(), c->GetNumberOfProcesses(), 0);
  vtkPolyData* out = reader->GetOutput();
  PVT_CHECK(out->GetNumberOfPoints() == 0, name << ": output not empty after an error");
  PVT_CHECK(!reader.Messages->Errors.empty(), name << ": no error reported");
  // The rank whose share holds the bad line names it; the others say another rank failed.
  const bool named = reader.Messages->Errors.find(expect) != std::string::npos &&
    reader.Messages->Errors.find(name) != std::string::npos;
  const bool other = reader.Messages->Errors.find("another rank failed") != std::string::npos;
  PVT_CHECK(named || other,
            name << ": expected an error containing '" << expect << "' and the file name, got '"
                 << reader.Messages->Errors << "'");
  const long long namedAnywhere = SumAll(c, named ? 1 : 0);
  PVT_CHECK(namedAnywhere >= 1, name << ": no rank named the problem '" << expect << "'");
}

/// The value of field-data array `name` component `i` (NaN if absent).
double Field(vtkPolyData* pd, const char* name, int i)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  if (!a || i >= a->GetNumberOfValues())
  {
    return std::nan("");
  }
  const int nc = a->GetNumberOfComponents();
  return a->GetComponent(i / nc, i % nc);
}

/// The first `lines` lines of `text`.
std::string FirstLines(const std::string& text, int lines)
{
  size_t end = 0;
  for (int n = 0; n < lines && end != std::string::npos; ++n)
  {
    end = text.find('\n', end);
    end = end == std::string::npos ? end : end + 1;
  }
  return end == std::string::npos ? text : text.substr(0, end);
}

/// A dump block of timestep `step` (id type x y z, positions Pos(id, t)).
std::string PlainBlock(long long step, int t, const std::string& boxLines = OrthoLines)
{
  return Block(step, OrthoHeader, boxLines, { "id", "type", "x", "y", "z" },
               [t](const std::string& col, int id)
               {
                 double p[3];
                 Pos(id, t, p);
                 if (col == "id" || col == "type")
                 {
                   return std::to_string(col == "id" ? id : TypeOf(id));
                 }
                 return Fmt(p[col[0] - 'x']);
               });
}

/// An extended XYZ frame (species pos id, Lattice 10 x 20 x 2) of Pos(id, t) shifted into it
/// (`inCell`) or not (x from -5, z from 1: partly outside the cell, as unwrapped output).
std::string XYZFrame(int t, int atoms = NAtoms, bool inCell = true)
{
  const double dx = inCell ? 5 : 0;
  const double dz = inCell ? -1 : 0;
  std::ostringstream s;
  s << NAtoms << "\nLattice=\"10.0 0.0 0.0 0.0 20.0 0.0 0.0 0.0 2.0\" "
    << "Properties=species:S:1:pos:R:3:id:I:1\n";
  for (int id = 1; id <= atoms; ++id)
  {
    double p[3];
    Pos(id, t, p);
    s << (id % 2 ? "Al" : "O") << " " << Fmt(p[0] + dx) << " " << Fmt(p[1]) << " " << Fmt(p[2] + dz)
      << " " << id << "\n";
  }
  return s.str();
}

/// A test file written and opened by a reader that records its messages.
template <typename Reader>
struct OpenedFile
{
  /// Writes `text` to `name` (unless `write` is false: the file is there) and opens it; its
  /// time steps must be `times`.
  OpenedFile(vtkMultiProcessController* controller, const std::string& name,
             const std::string& text, const std::vector<double>& times, bool write = true)
    : C(controller)
    , Name(name)
  {
    if (write)
    {
      WriteFile(this->C, name, text);
    }
    Observe(this->File, this->Messages);
    this->File->SetFileName(name.c_str());
    this->File->UpdateInformation();
    vtkInformation* info = this->File->GetOutputInformation(0);
    const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double* ts = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    bool same = n == static_cast<int>(times.size());
    for (int i = 0; same && i < n; ++i)
    {
      same = ts[i] == times[i];
    }
    PVT_CHECK(same, name << ": " << n << " time steps, not the " << times.size() << " expected");
  }

  /// Rank 0 (only) was warned once with `expect`.
  void CheckOneWarning(const std::string& expect) const
  {
    const std::string& w = this->Messages->Warnings;
    const size_t at = w.find(expect);
    const bool once = at != std::string::npos && w.find(expect, at + 1) == std::string::npos;
    PVT_CHECK((this->C->GetLocalProcessId() == 0) == once,
              this->Name << ": expected one warning '" << expect << "' (on rank 0), got '" << w
                         << "'");
  }

  /**
   * Reads time `time`: without `error`, checks the atoms of step `t` (in `domain`, shifted by
   * `shift`) and that no error was reported; with `error`, checks that every rank reports it
   * (with the file name) and the output is empty.
   */
  void CheckStep(double time, int t, const double domain[6], const double shift[3],
                 const std::string& error = "")
  {
    const std::string where = this->Name + " t=" + std::to_string(time);
    this->Messages->Errors.clear();
    vtkSmartPointer<vtkPolyData> out = ReadParallel(this->File.Get(), this->C, time);
    const std::string& e = this->Messages->Errors;
    if (!error.empty())
    {
      PVT_CHECK(out->GetNumberOfPoints() == 0 && e.find(error) != std::string::npos &&
                  e.find(this->Name) != std::string::npos,
                where << ": expected an error with '" << error << "' and an empty output, got '"
                      << e << "'");
      return;
    }
    CheckRead(
      this->C, out, domain,
      [t, shift](int id, double q[3])
      {
        Pos(id, t, q);
        for (int a = 0; a < 3; ++a)
        {
          q[a] += shift[a];
        }
      },
      where.c_str());
    PVT_CHECK(e.empty(), where << ": unexpected errors " << e);
  }

  vtkMultiProcessController* C;
  std::string Name;
  vtkNew<Reader> File;
  vtkNew<MessageObserver> Messages;
};

/// The union of `cell` and the positions of atoms 1..NAtoms given by `position`.
std::vector<double> UnionWithAtoms(const double cell[6],
                                   const std::function<void(int, double[3])>& position)
{
  std::vector<double> u(cell, cell + 6);
  for (int id = 1; id <= NAtoms; ++id)
  {
    double p[3];
    position(id, p);
    for (int a = 0; a < 3; ++a)
    {
      u[2 * a] = std::min(u[2 * a], p[a]);
      u[2 * a + 1] = std::max(u[2 * a + 1], p[a]);
    }
  }
  return u;
}

/**
 * An extended XYZ file whose atoms lie partly outside its Lattice cell (negative coordinates,
 * as in unwrapped output): the decomposition covers the cell and the atoms, so every atom is
 * inside its rank's box.
 */
void CheckAtomsOutsideTheLattice(vtkMultiProcessController* c, const std::string& prefix)
{
  const double lattice[6] = { 0, 10, 0, 20, 0, 2 };
  const double none[3] = { 0, 0, 0 };
  const std::vector<double> domain =
    UnionWithAtoms(lattice, [](int id, double q[3]) { Pos(id, 0, q); });
  PVT_CHECK(domain[0] < 0 && domain[5] > 2, "outside.extxyz: the atoms do not leave the cell");
  OpenedFile<vtkParaVizXYZReader> f(c, prefix + "outside.extxyz",
                                    XYZFrame(0, NAtoms, false) + XYZFrame(1, NAtoms, false),
                                    { 0, 1 });
  f.CheckStep(0, 0, domain.data(), none);
}

/**
 * An extended XYZ file with a non-orthogonal Lattice (b tilted by 30 degrees towards a, c
 * towards b): cut into parallelepipeds in the lattice's fractional coordinates, every atom on
 * the rank of the parallelepiped that holds it, the metadata carrying the cell (origin 0).
 */
void CheckTiltedLattice(vtkMultiProcessController* c, const std::string& prefix)
{
  const double L[9] = { 10, 0, 0, 5.7735, 10, 0, 0, 2.5, 4 };
  std::ostringstream text;
  text << NAtoms << "\nLattice=\"";
  for (int i = 0; i < 9; ++i)
  {
    text << (i ? " " : "") << L[i];
  }
  text << "\" Properties=species:S:1:pos:R:3:id:I:1\n";
  for (int id = 1; id <= NAtoms; ++id)
  {
    // Fractions spread over the cell (Pos's box is 10 x 20 x 2 from (-5, 0, 1)).
    double p[3];
    Pos(id, 0, p);
    const double f[3] = { (p[0] + 5) / 10, p[1] / 20, (p[2] - 1) / 2 };
    text << (id % 2 ? "Al" : "O");
    for (int a = 0; a < 3; ++a)
    {
      text << " " << Fmt(f[0] * L[a] + f[1] * L[3 + a] + f[2] * L[6 + a]);
    }
    text << " " << id << "\n";
  }
  const std::string name = prefix + "tilted.extxyz";
  WriteFile(c, name, text.str());
  vtkNew<vtkParaVizXYZReader> reader;
  reader->SetFileName(name.c_str());
  vtkSmartPointer<vtkPolyData> out = ReadParallel(reader.Get(), c);
  const double unit[6] = { 0, 1, 0, 1, 0, 1 };
  paraviz::Decomposition d = CheckMetadata(out, paraviz::FactorGrid(c->GetNumberOfProcesses()),
                                           unit, c->GetLocalProcessId(), "tilted");
  PVT_CHECK(d.HasCell() && d.GetCellOrigin() == (std::array<double, 3>{ { 0, 0, 0 } }) &&
              d.GetCellEdges()[1][0] == L[3] && d.GetCellEdges()[2][1] == L[7],
            "tilted: the metadata has no cell, or not the lattice's");
  CheckOwnership(out, d, unit, c->GetLocalProcessId(), "tilted");
  PVT_CHECK(SumAll(c, out->GetNumberOfPoints()) >= NAtoms, "tilted: atoms lost");
}

/**
 * Atoms with NaN coordinates: the warning names the file and step and the count over all ranks,
 * on rank 0 only, once (reading the step again, e.g. for another pipeline request, says nothing
 * new; another step with drops says it again).
 */
void CheckDroppedAtomsWarnOnce(vtkMultiProcessController* c, const std::string& prefix)
{
  std::ostringstream text;
  for (int t = 0; t < 2; ++t)
  {
    text << "ITEM: TIMESTEP\n"
         << t << "\nITEM: NUMBER OF ATOMS\n"
         << NAtoms << "\n"
         << OrthoHeader << "\n"
         << OrthoLines << "ITEM: ATOMS id type x y z\n";
    for (int id = 1; id <= NAtoms; ++id)
    {
      double p[3];
      Pos(id, t, p);
      text << id << " " << TypeOf(id) << " " << (id % 5 == 0 ? std::string("nan") : Fmt(p[0]))
           << " " << Fmt(p[1]) << " " << Fmt(p[2]) << "\n";
    }
  }
  const std::string name = prefix + "nan.dump";
  WriteFile(c, name, text.str());
  ObservedReader<vtkParaVizLAMMPSReader> reader(name);
  const auto count = [&](const std::string& what)
  {
    size_t n = 0;
    for (size_t at = reader.Messages->Warnings.find(what); at != std::string::npos;
         at = reader.Messages->Warnings.find(what, at + 1))
    {
      ++n;
    }
    return n;
  };
  ReadParallel(reader.Get(), c, 0.0);
  reader->Modified(); // the same step once more
  ReadParallel(reader.Get(), c, 0.0);
  const std::string dropped = "dropped " + std::to_string(NAtoms / 5) + " atom(s)";
  const size_t want = c->GetLocalProcessId() == 0 ? 1 : 0;
  PVT_CHECK(count(dropped) == want && count("timestep 0") == want,
            "nan.dump: " << count(dropped) << " warnings '" << dropped
                         << "' for timestep 0 on rank " << c->GetLocalProcessId() << ", expected "
                         << want << ": '" << reader.Messages->Warnings << "'");
  ReadParallel(reader.Get(), c, 1.0);
  PVT_CHECK(count(dropped) == 2 * want && count("timestep 1") == want,
            "nan.dump: timestep 1's warning missing or repeated: '" << reader.Messages->Warnings
                                                                    << "'");
}

/// Sum over the ranks of a reader counter.
long long SumCounter(vtkMultiProcessController* c, vtkTypeInt64 value)
{
  return SumAll(c, static_cast<long long>(value));
}

/**
 * A dump of `steps` blocks of `atoms` atoms at positions Pos(id, t), with `eol` line ends, an
 * `ITEM: UNITS` item in each header when `units`, `between` written after every block but the
 * last, and with `uneven` the x of the first third of the atoms padded with 40 zeros (so that
 * an even split of the bytes is not one of the lines).
 */
std::string BigDump(int atoms, int steps, const std::string& eol = "\n", bool units = false,
                    const std::string& between = "", bool uneven = false)
{
  std::ostringstream text;
  for (int t = 0; t < steps; ++t)
  {
    text << (t ? between : "") << "ITEM: TIMESTEP" << eol << 10 * t << eol
         << (units ? "ITEM: UNITS" + eol + "metal" + eol : "") << "ITEM: NUMBER OF ATOMS" << eol
         << atoms << eol << OrthoHeader << eol << "-5.0 5.0" << eol << "0.0 20.0" << eol
         << "1.0 3.0" << eol << "ITEM: ATOMS id type x y z" << eol;
    for (int id = 1; id <= atoms; ++id)
    {
      double p[3];
      Pos(id, t, p);
      text << id << " " << TypeOf(id) << " " << Fmt(p[0])
           << (uneven && id <= atoms / 3 ? std::string(40, '0') : "") << " " << Fmt(p[1]) << " "
           << Fmt(p[2]) << eol;
    }
  }
  return text.str();
}

/// Checks that the ranks' atoms of block `t` are ids 1..atoms once each at Pos(id, t).
void CheckBigDumpAtoms(vtkMultiProcessController* c, vtkPolyData* out, int atoms, int t,
                       const std::string& where)
{
  vtkDataArray* ids = out->GetPointData()->GetArray("id");
  long long bad = 0;
  for (vtkIdType i = 0; ids && i < out->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    out->GetPoint(i, p);
    Pos(static_cast<int>(ids->GetComponent(i, 0)), t, q);
    bad += std::fabs(p[0] - q[0]) + std::fabs(p[1] - q[1]) + std::fabs(p[2] - q[2]) > 1e-6;
  }
  bad = SumAll(c, bad);
  std::vector<long long> all = AllGatherIds(c, out, "id");
  std::sort(all.begin(), all.end());
  bool once = static_cast<int>(all.size()) == atoms;
  for (size_t i = 0; once && i < all.size(); ++i)
  {
    once = all[i] == static_cast<long long>(i + 1);
  }
  PVT_CHECK(ids && once && bad == 0,
            where << ": " << all.size() << " atoms over the ranks (expected ids 1.." << atoms
                  << " once each), " << bad << " at the wrong position");
}

/// The bytes read for the index: the file once over the ranks (from their scans), plus at most
/// `headers` bytes of block headers that rank 0 reads again; each rank about its 1/P.
void CheckIndexBytes(vtkMultiProcessController* c, vtkParaVizAtomReader* reader, long long fileSize,
                     long long headers, const std::string& where)
{
  const int P = c->GetNumberOfProcesses();
  const long long mine = reader->GetBytesReadForIndex();
  const long long all = SumCounter(c, mine);
  const bool parallel = reader->GetIndexedFromScan();
  const bool share = parallel && mine <= 1.3 * fileSize / P + headers;
  PVT_CHECK(all >= fileSize && all <= fileSize + headers && share,
            where << ": " << all << " bytes read to index (this rank " << mine << ", from the scan "
                  << parallel << "), expected the file (" << fileSize << ") once"
                  << ", about 1/P of it on each rank");
}

/**
 * The bytes the readers read (their own counters): the index reads the file once (each rank its
 * byte range, rank 0 the block headers once more), and a time step costs the ranks together at
 * most 1.3x its atom lines, also when playing through the steps and back.
 */
void CheckBytesRead(vtkMultiProcessController* c, const std::string& prefix)
{
  const int P = c->GetNumberOfProcesses();
  const int atoms = 40000; // 2,500 lines a rank at 16 ranks
  const std::string name = prefix + "bytes.dump";
  const std::string text = BigDump(atoms, 3);
  WriteFile(c, name, text);
  const long long fileSize = static_cast<long long>(text.size());
  vtkNew<vtkParaVizLAMMPSReader> reader;
  reader->SetFileName(name.c_str());
  const std::vector<double> times = { 0.0, 20.0, 10.0, 0.0 };
  for (size_t k = 0; k < times.size(); ++k)
  {
    const double time = times[k];
    vtkSmartPointer<vtkPolyData> out = ReadParallel(reader.Get(), c, time);
    const long long indexBytes = SumCounter(c, reader->GetBytesReadForIndex());
    const long long stepBytes = SumCounter(c, reader->GetBytesReadForStep());
    const long long step = reader->GetStepBytes();
    const long long points = SumAll(c, out->GetNumberOfPoints());
    CheckIndexBytes(c, reader, fileSize, 3 * 256, "bytes t=" + std::to_string(time));
    PVT_CHECK(step > 0 && step < fileSize / 3 && stepBytes <= 1.3 * step && points == atoms,
              "bytes t=" << time << ": the " << P << " ranks read " << stepBytes
                         << " bytes for a step of " << step << " (at most 1.3x), " << points
                         << " atoms");
    if (Rank() == 0 && k == 0)
    {
      std::cout << "bytes on " << P << " ranks: index " << indexBytes << " (file " << fileSize
                << "), step " << stepBytes << " for " << step << " (" << double(stepBytes) / step
                << "x)" << std::endl;
    }
  }
}

/// Counts a reader's executions (its EndEvents).
struct ExecutionCounter
{
  int Count = 0;
  void Executed() { ++this->Count; }
};

/**
 * A re-execution for the same step (an update without a time step, then one at that step's time,
 * as a script's UpdatePipeline() before Show makes) hands out the last read: the reader executes
 * again but reads nothing (StepsRead unchanged) and gives the same atoms; another step, a changed
 * setting or a changed file read again.
 */
void CheckSameStepReadOnce(vtkMultiProcessController* c, const std::string& prefix)
{
  const int atoms = 4000;
  const std::string name = prefix + "again.dump";
  WriteFile(c, name, BigDump(atoms, 2));
  vtkNew<vtkParaVizLAMMPSReader> reader;
  reader->SetFileName(name.c_str());
  ExecutionCounter runs;
  reader->AddObserver(vtkCommand::EndEvent, &runs, &ExecutionCounter::Executed);
  auto points = [&](double time)
  { return SumAll(c, ReadParallel(reader.Get(), c, time)->GetNumberOfPoints()); };
  const long long first = points(-1); // no time step in the request
  const long long again = points(0.0);
  PVT_CHECK(runs.Count == 2 && reader->GetStepsRead() == 1 && first == atoms && again == atoms,
            "same step: " << runs.Count << " executions (expected 2), " << reader->GetStepsRead()
                          << " steps read (expected 1), " << first << " and " << again
                          << " atoms (expected " << atoms << ")");
  const long long next = points(10.0);
  reader->SetRadiusScale(2.0);
  const long long scaled = points(10.0);
  WriteFile(c, name, BigDump(atoms / 2, 2));
  reader->Modified(); // ParaView's Reload Files
  const long long rewritten = points(10.0);
  PVT_CHECK(
    reader->GetStepsRead() == 4 && next == atoms && scaled == atoms && rewritten == atoms / 2,
    "another step, a setting, a rewritten file: " << reader->GetStepsRead()
                                                  << " steps read (expected 4), atoms " << next
                                                  << ", " << scaled << ", " << rewritten);
}

/**
 * The index from the ranks' scans (docs/data.md, "Index"): at any rank count a plain text dump is
 * indexed from the ranks' scans of their byte ranges (GetIndexedFromScan), for LF and CRLF
 * line ends, extra header items and no final line end, and reads the same atoms as on one rank;
 * in a one-step file each rank's share is the byte range it scanned. A file whose lines do not
 * fit its headers (text between blocks) is indexed by rank 0's serial pass, with the same result
 * as on one rank.
 */
void CheckParallelIndex(vtkMultiProcessController* c, const std::string& prefix)
{
  const int P = c->GetNumberOfProcesses();
  const int atoms = 30000;
  struct Case
  {
    const char* Name;
    int Steps;
    std::string Text;
    bool Parallel; // expected on P > 1 ranks
  };
  std::string cut = BigDump(atoms, 2, "\r\n", true);
  cut.resize(cut.size() - 2); // no line end after the last line
  const std::vector<Case> cases = {
    { "one.dump", 1, BigDump(atoms, 1, "\n", false, "", true), true },
    { "crlf.dump", 2, cut, true },
    { "junk.dump", 2, BigDump(atoms, 2, "\n", false, "junk between the blocks\n"), false },
  };
  for (const Case& k : cases)
  {
    const std::string name = prefix + k.Name;
    WriteFile(c, name, k.Text);
    const long long fileSize = static_cast<long long>(k.Text.size());
    vtkNew<vtkParaVizLAMMPSReader> reader;
    reader->SetFileName(name.c_str());
    for (int t = 0; t < k.Steps; ++t)
    {
      vtkSmartPointer<vtkPolyData> out = ReadParallel(reader.Get(), c, 10.0 * t);
      const std::string where = std::string(k.Name) + " step " + std::to_string(t);
      CheckBigDumpAtoms(c, out, atoms, t, where);
      PVT_CHECK(reader->GetNumberOfTimeSteps() == k.Steps &&
                  reader->GetIndexedFromScan() == k.Parallel,
                where << ": " << reader->GetNumberOfTimeSteps() << " steps (expected " << k.Steps
                      << "), from the scan " << reader->GetIndexedFromScan());
      if (k.Parallel)
      {
        CheckIndexBytes(c, reader, fileSize, k.Steps * 256, where);
      }
    }
    if (k.Steps == 1 && P > 1)
    {
      // Rank r > 0 reads exactly the bytes it scanned (rank 0: its range less the header, which
      // it read twice), so they come from its node's page cache: the file is read from storage
      // once.
      const long long scanned = reader->GetBytesReadForIndex();
      const long long read = reader->GetBytesReadForStep();
      const bool same = Rank() ? read == scanned : read < scanned && scanned - read <= 512;
      const long long all = SumCounter(c, read);
      PVT_CHECK(same && all == reader->GetStepBytes(),
                k.Name << ": this rank read " << read << " bytes of the step and scanned "
                       << scanned << " for the index (expected the same bytes)");
    }
  }
}

/**
 * A dump and an XYZ file that end inside their last step (a simulation killed while writing):
 * every complete step reads, the cut one is left out with one warning naming file:line. A
 * malformed step in the middle errors only when it is the step asked for.
 */
void CheckIncompleteAndMalformedSteps(vtkMultiProcessController* c, const std::string& prefix)
{
  const double cell[6] = { -5, 5, 0, 20, 1, 3 };
  const double lattice[6] = { 0, 10, 0, 20, 0, 2 };
  const double none[3] = { 0, 0, 0 };
  const double inLattice[3] = { 5, 0, -1 };
  {
    // 66 lines a block: the third one stops after 10 of its 57 atom lines (line 151).
    OpenedFile<vtkParaVizLAMMPSReader> f(
      c, prefix + "cut.dump",
      PlainBlock(0, 0) + PlainBlock(100, 1) + FirstLines(PlainBlock(200, 2), 19), { 0, 100 });
    f.CheckOneWarning(f.Name + ":152: unexpected end of file after 10 of 57 atom lines");
    f.CheckStep(0, 0, cell, none);
    f.CheckStep(100, 1, cell, none);
  }
  {
    // The y bounds of the second block (its line 7, line 73 of the file) are malformed.
    OpenedFile<vtkParaVizLAMMPSReader> f(
      c, prefix + "middle.dump",
      PlainBlock(0, 0) + PlainBlock(100, 1, "-5.0 5.0\n0.0\n1.0 3.0\n") + PlainBlock(200, 2),
      { 0, 100, 200 });
    f.CheckStep(0, 0, cell, none);
    f.CheckStep(200, 2, cell, none);
    f.CheckStep(100, 1, cell, none,
                f.Name + ":73: expected 2 numbers (lo hi) for the y box bounds");
    f.CheckStep(0, 0, cell, none);
  }
  {
    // 59 lines a frame: the third frame stops after 20 of its atom lines (line 140).
    OpenedFile<vtkParaVizXYZReader> f(c, prefix + "cut.extxyz",
                                      XYZFrame(0) + XYZFrame(1) + XYZFrame(2, 20), { 0, 1 });
    f.CheckOneWarning(f.Name + ":141: unexpected end of file after 20 of 57 atom lines");
    f.CheckStep(0, 0, lattice, inLattice);
    f.CheckStep(1, 1, lattice, inLattice);
  }
  {
    // The second frame's 5th atom line (line 66) lacks a column.
    const std::string frame = XYZFrame(1);
    const std::string bad =
      FirstLines(frame, 6) + "Al 1.0 2.0 3\n" + frame.substr(FirstLines(frame, 7).size());
    OpenedFile<vtkParaVizXYZReader> f(c, prefix + "middle.extxyz", XYZFrame(0) + bad + XYZFrame(2),
                                      { 0, 1, 2 });
    f.CheckStep(2, 2, lattice, inLattice);
    f.CheckStep(1, 1, lattice, inLattice,
                f.Name + ":66: expected 5 columns (from Properties=), found 4");
    f.CheckStep(0, 0, lattice, inLattice);
  }
}

/**
 * Damaged endings and lines (docs/data.md "Damaged files"): NUL bytes after the last complete
 * step (a crash artefact), junk after it or between steps, a line inserted inside a step, a
 * directory. Complete steps always read; the damaged step's error names the damaged line;
 * binary bytes are quoted as \xNN. Fails before the fix: the last step lost (NUL, junk), the
 * inserted line reported where the step ends (:67, not :40), a directory read as an empty file.
 */
void CheckDamagedEndings(vtkMultiProcessController* c, const std::string& prefix)
{
  const double cell[6] = { -5, 5, 0, 20, 1, 3 };
  const double lattice[6] = { 0, 10, 0, 20, 0, 2 };
  const double none[3] = { 0, 0, 0 };
  const double inLattice[3] = { 5, 0, -1 };
  const std::string nuls(5000, '\0');
  const std::string junk = std::string("crash junk \x01\x02\xff") + std::string(60, 'z') + "\n";
  const std::string blocks = PlainBlock(0, 0) + PlainBlock(100, 1) + PlainBlock(200, 2);
  {
    // 3 blocks of 66 lines, then NUL bytes (line 199, byte blocks.size()).
    OpenedFile<vtkParaVizLAMMPSReader> f(c, prefix + "nul.dump", blocks + nuls, { 0, 100, 200 });
    f.CheckOneWarning(f.Name + ":199: NUL bytes from byte " + std::to_string(blocks.size()) +
                      " on (a crash or a full disk leaves them): the last 5000 bytes are not read");
    f.CheckStep(200, 2, cell, none);
    f.CheckStep(0, 0, cell, none);
  }
  {
    // The last block cut by the NUL bytes inside its 20th line: dropped with a warning.
    const std::string cut = FirstLines(PlainBlock(200, 2), 19) + "12 1 0.5";
    OpenedFile<vtkParaVizLAMMPSReader> f(
      c, prefix + "nul_cut.dump", PlainBlock(0, 0) + PlainBlock(100, 1) + cut + nuls, { 0, 100 });
    f.CheckOneWarning(f.Name + ":152: unexpected end of file after 10 of 57 atom lines");
    f.CheckOneWarning(f.Name + ":152: NUL bytes from byte");
    f.CheckStep(100, 1, cell, none);
  }
  {
    // Binary junk after the last block: a warning quoting at most 40 bytes, \xNN for binary.
    OpenedFile<vtkParaVizLAMMPSReader> f(c, prefix + "junk.dump", blocks + junk, { 0, 100, 200 });
    f.CheckOneWarning(f.Name + ":199: skipped text that belongs to no block after the block of " +
                      "timestep 200, up to the end of the file: 'crash junk \\x01\\x02\\xff" +
                      std::string(26, 'z') + "...'");
    f.CheckStep(200, 2, cell, none);
  }
  {
    // Junk between two blocks: both read.
    OpenedFile<vtkParaVizLAMMPSReader> f(c, prefix + "junk_between.dump",
                                         PlainBlock(0, 0) + junk + "more\n" + PlainBlock(100, 1),
                                         { 0, 100 });
    f.CheckOneWarning(f.Name + ":67: skipped text that belongs to no block after the block of " +
                      "timestep 0, up to the next ITEM: TIMESTEP (line 69)");
    f.CheckStep(0, 0, cell, none);
    f.CheckStep(100, 1, cell, none);
  }
  {
    // A line inserted after the 30th atom line of the second block (line 66 + 9 + 31 = 106):
    // that step's error names it; the others read.
    const std::string second = PlainBlock(100, 1);
    const std::string head = FirstLines(second, 39);
    OpenedFile<vtkParaVizLAMMPSReader> f(c, prefix + "inserted.dump",
                                         PlainBlock(0, 0) + head + "not an atom\n" +
                                           second.substr(head.size()) + PlainBlock(200, 2),
                                         { 0, 100, 200 });
    f.CheckStep(100, 1, cell, none,
                f.Name + ":106: expected 5 values (id type x y z), found 3 in 'not an atom'");
    f.CheckStep(0, 0, cell, none);
    f.CheckStep(200, 2, cell, none);
  }
  {
    // A line cut short inside the first block, the block cut off there (a restart appended the
    // next block): the error names the short line (40), not the ITEM: line (43) that follows.
    const std::string first = PlainBlock(0, 0);
    OpenedFile<vtkParaVizLAMMPSReader> f(
      c, prefix + "short.dump",
      FirstLines(first, 39) + "12 1 0.5\n" +
        FirstLines(first.substr(FirstLines(first, 40).size()), 2) + PlainBlock(100, 1),
      { 0, 100 });
    f.CheckStep(0, 0, cell, none, f.Name + ":40: expected 5 values (id type x y z), found 3");
    f.CheckStep(100, 1, cell, none);
  }
  const std::string frames = XYZFrame(0) + XYZFrame(1);
  {
    // 2 frames of 59 lines, then NUL bytes; then junk: both frames read.
    OpenedFile<vtkParaVizXYZReader> f(c, prefix + "nul.extxyz", frames + nuls, { 0, 1 });
    f.CheckOneWarning(f.Name + ":119: NUL bytes from byte " + std::to_string(frames.size()));
    f.CheckStep(1, 1, lattice, inLattice);
  }
  {
    OpenedFile<vtkParaVizXYZReader> f(c, prefix + "junk.extxyz", frames + junk, { 0, 1 });
    f.CheckOneWarning(f.Name + ":119: skipped the end of the file, which is no XYZ frame (" +
                      std::to_string(junk.size()) + " bytes from 'crash junk \\x01");
    f.CheckStep(1, 1, lattice, inLattice);
    f.CheckStep(0, 0, lattice, inLattice);
  }
  {
    // An extra atom line after the last frame: that frame's count is wrong.
    OpenedFile<vtkParaVizXYZReader> f(c, prefix + "extra.extxyz", frames + "Al 1 2 3 4\n",
                                      { 0, 1 });
    f.CheckStep(1, 1, lattice, inLattice,
                f.Name + ":119: the frame of line 60 has more atom " + "lines than its count (57)");
    f.CheckStep(0, 0, lattice, inLattice);
  }
  // A directory is not an empty file.
  const std::string dir = prefix + "folder.dump";
  if (c->GetLocalProcessId() == 0)
  {
    vtksys::SystemTools::MakeDirectory(dir);
  }
  c->Barrier();
  CheckMalformed<vtkParaVizLAMMPSReader>(c, dir, "", "is a directory, not a file");
  CheckMalformed<vtkParaVizXYZReader>(c, dir, "", "is a directory, not a file");
}

/// Writes `text` gzip-compressed to `name` on rank 0 (zlib, as LAMMPS's dump custom/gz does).
void WriteGzipFile(vtkMultiProcessController* c, const std::string& name, const std::string& text)
{
  if (c->GetLocalProcessId() == 0)
  {
    gzFile out = gzopen(name.c_str(), "wb6");
    gzwrite(out, text.data(), static_cast<unsigned>(text.size()));
    gzclose(out);
  }
  c->Barrier();
}

/**
 * The read-ahead (src/io/ReadAhead.h): a reader with ReadAhead on gives, step for step, the
 * atoms and the errors of one with it off, in a plain and a gzip dump (whose access points the
 * read-ahead's reads add to), while it takes the steps played forward and backward from the
 * read-ahead (StepsReadAhead) and drops it for a jump, a changed setting (the radius) and a
 * rewritten file. A line that only the parse finds malformed gives the same error either way.
 */
void CheckReadAhead(vtkMultiProcessController* c, const std::string& prefix)
{
  const int atoms = 3000;
  const int steps = 5;
  for (const bool gzip : { false, true })
  {
    const std::string name = prefix + (gzip ? "ahead.dump.gz" : "ahead.dump");
    const std::string where = gzip ? "read-ahead, gzip" : "read-ahead";
    gzip ? WriteGzipFile(c, name, BigDump(atoms, steps))
         : WriteFile(c, name, BigDump(atoms, steps));
    ObservedReader<vtkParaVizLAMMPSReader> ahead(name);
    ObservedReader<vtkParaVizLAMMPSReader> plain(name);
    PVT_CHECK(ahead->GetReadAhead() == 2, where << ": ReadAhead is not Automatic by default");
    ahead->SetReadAhead(1);
    plain->SetReadAhead(0);
    // Forward, backward, a jump: the step of the blocks, and how many steps the reader with
    // ReadAhead should have taken from it so far.
    const std::vector<std::pair<int, int>> play = { { 0, 0 }, { 1, 1 }, { 2, 2 }, { 3, 3 },
                                                    { 4, 4 }, { 3, 4 }, { 2, 5 }, { 4, 5 },
                                                    { 0, 5 }, { 1, 6 } };
    for (const auto& [t, taken] : play)
    {
      const std::string at = where + ", step " + std::to_string(t);
      CheckBigDumpAtoms(c, ReadParallel(ahead.Get(), c, 10.0 * t), atoms, t, at);
      CheckBigDumpAtoms(c, ReadParallel(plain.Get(), c, 10.0 * t), atoms, t, at + " (off)");
      // What downstream computes from the output (its bounds, cached by modification time) is
      // that of this step: a share parsed before the last output's bounds were computed.
      double b[6], bPlain[6];
      ahead->GetOutput()->GetBounds(b);
      plain->GetOutput()->GetBounds(bPlain);
      PVT_CHECK(std::equal(b, b + 6, bPlain),
                at << ": output bounds " << b[0] << ".." << b[1] << " x " << b[2] << ".." << b[3]
                   << ", without the read-ahead " << bPlain[0] << ".." << bPlain[1] << " x "
                   << bPlain[2] << ".." << bPlain[3]);
      PVT_CHECK(ahead->GetStepsReadAhead() == taken && plain->GetStepsReadAhead() == 0 &&
                  ahead->GetBytesReadForStep() == plain->GetBytesReadForStep(),
                at << ": " << ahead->GetStepsReadAhead() << " steps taken from the read-ahead ("
                   << taken << " expected), " << plain->GetStepsReadAhead()
                   << " with it off; bytes " << ahead->GetBytesReadForStep() << " and "
                   << plain->GetBytesReadForStep());
    }
    // A setting changed after step 1 (step 2 parsed ahead with the old radii): dropped.
    ahead->SetRadiusScale(2.0);
    vtkSmartPointer<vtkPolyData> out = ReadParallel(ahead.Get(), c, 20.0);
    auto* r = vtkFloatArray::SafeDownCast(ahead->GetOutput()->GetPointData()->GetArray("radius"));
    plain->SetRadiusScale(2.0);
    ReadParallel(plain.Get(), c, 20.0);
    auto* rPlain =
      vtkFloatArray::SafeDownCast(plain->GetOutput()->GetPointData()->GetArray("radius"));
    const bool sameRadii = r && rPlain && r->GetNumberOfTuples() == rPlain->GetNumberOfTuples() &&
      std::equal(r->GetPointer(0), r->GetPointer(0) + r->GetNumberOfTuples(),
                 rPlain->GetPointer(0));
    PVT_CHECK(SumAll(c, sameRadii ? 0 : 1) == 0 && ahead->GetStepsReadAhead() == 6,
              where << ": after RadiusScale 2 the radii differ from the reader without read-ahead"
                    << " or the old step was taken (" << ahead->GetStepsReadAhead() << ")");
    CheckBigDumpAtoms(c, out, atoms, 2, where + ", step 2 after RadiusScale");
    // The file rewritten (half the atoms) while step 3 was parsed ahead: dropped.
    gzip ? WriteGzipFile(c, name, BigDump(atoms / 2, steps))
         : WriteFile(c, name, BigDump(atoms / 2, steps));
    ahead->Modified(); // ParaView's Reload Files
    CheckBigDumpAtoms(c, ReadParallel(ahead.Get(), c, 30.0), atoms / 2, 3,
                      where + ", step 3 of the rewritten file");
    PVT_CHECK(ahead->GetStepsReadAhead() == 6,
              where << ": a step of the old file taken from the read-ahead");
    CheckBigDumpAtoms(c, ReadParallel(ahead.Get(), c, 40.0), atoms / 2, 4,
                      where + ", step 4 of the rewritten file");
    PVT_CHECK(ahead->GetStepsReadAhead() == 7 && ahead->GetLastParseSeconds() > 0,
              where << ": step 4 of the rewritten file not taken from the read-ahead ("
                    << ahead->GetStepsReadAhead() << "), or no parse time");
    PVT_CHECK(ahead.Messages->Errors.empty() && plain.Messages->Errors.empty(),
              where << ": unexpected errors " << ahead.Messages->Errors << plain.Messages->Errors);
  }

  // Step 2's atom 1000 has x "abc": the index counts tokens only, the parse finds it.
  std::string text = BigDump(atoms, steps);
  size_t at = 0;
  for (int k = 0; k < 3; ++k)
  {
    at = text.find("ITEM: ATOMS", at + 1);
  }
  at = text.find("\n1000 ", at) + 1;
  const size_t x = text.find(' ', text.find(' ', at) + 1) + 1;
  text.replace(x, text.find(' ', x) - x, "abc");
  const std::string name = prefix + "ahead_bad.dump";
  WriteFile(c, name, text);
  ObservedReader<vtkParaVizLAMMPSReader> ahead(name);
  ObservedReader<vtkParaVizLAMMPSReader> plain(name);
  ahead->SetReadAhead(1);
  plain->SetReadAhead(0);
  for (int t = 0; t < 4; ++t)
  {
    const long long n = SumAll(c, ReadParallel(ahead.Get(), c, 10.0 * t)->GetNumberOfPoints());
    const long long m = SumAll(c, ReadParallel(plain.Get(), c, 10.0 * t)->GetNumberOfPoints());
    PVT_CHECK(n == m && (t == 2) == (n == 0),
              "read-ahead, malformed step 2: step " << t << " has " << n << " atoms, " << m
                                                    << " without the read-ahead");
  }
  // The same messages but for the reader's address that vtkErrorMacro names.
  const std::regex address("\\(0x[0-9a-fA-F]+\\)");
  const std::string e = std::regex_replace(ahead.Messages->Errors, address, "");
  PVT_CHECK(e == std::regex_replace(plain.Messages->Errors, address, "") &&
              (e.empty() || e.find(name) != std::string::npos),
            "read-ahead, malformed step 2: errors '" << e << "' against '" << plain.Messages->Errors
                                                     << "'");
  PVT_CHECK(SumAll(c, e.find("'abc'") != std::string::npos ? 1 : 0) >= 1 &&
              ahead->GetStepsReadAhead() == 3,
            "read-ahead, malformed step 2: no rank named 'abc' ('"
              << e << "'), or " << ahead->GetStepsReadAhead() << " steps taken (3 expected)");

  // Automatic (the default): reads ahead where the thread has a CPU of its own, by this rank's
  // affinity mask and the ranks on its node (under mpirun --oversubscribe here: 1 or 2 ranks
  // are bound to a core each, more ranks than cores are not bound), and reads the same.
  MPI_Comm node;
  MPI_Comm_split_type(Comm(c), MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int onNode = 1;
  MPI_Comm_size(node, &onNode);
  MPI_Comm_free(&node);
  const bool expected = paraviz::io::ReadAheadHasACpu(paraviz::io::CpusOfThisProcess(), onNode);
  const std::string plainName = prefix + "ahead.dump";
  WriteFile(c, plainName, BigDump(atoms, steps));
  ObservedReader<vtkParaVizLAMMPSReader> automatic(plainName);
  for (int t = 0; t < 3; ++t)
  {
    CheckBigDumpAtoms(c, ReadParallel(automatic.Get(), c, 10.0 * t), atoms, t,
                      "read-ahead, Automatic, step " + std::to_string(t));
  }
  PVT_CHECK(automatic->GetReadingAhead() == (expected ? 1 : 0) &&
              automatic->GetStepsReadAhead() == (expected ? 2 : 0),
            "read-ahead, Automatic: reading ahead "
              << automatic->GetReadingAhead() << " with " << paraviz::io::CpusOfThisProcess()
              << " CPUs and " << onNode << " ranks on the node, " << automatic->GetStepsReadAhead()
              << " steps taken");
  if (Rank() == 0)
  {
    std::cout << "read-ahead, Automatic: " << (expected ? "on" : "off") << " with "
              << paraviz::io::CpusOfThisProcess() << " CPUs for rank 0 and " << onNode
              << " ranks on its node" << std::endl;
  }
}

/**
 * Compressed dumps (docs/data.md "Compressed files"): a gzip LAMMPS dump and a gzip extended XYZ
 * file read as the plain ones, every step, with the same parallel byte-range reads (the index's
 * access points travel with it); a damaged ending inside the compressed data keeps the complete
 * steps. Before: "no 'ITEM: TIMESTEP' block found" on the binary bytes.
 */
void CheckCompressed(vtkMultiProcessController* c, const std::string& prefix)
{
  const double cell[6] = { -5, 5, 0, 20, 1, 3 };
  const double lattice[6] = { 0, 10, 0, 20, 0, 2 };
  const double none[3] = { 0, 0, 0 };
  const double inLattice[3] = { 5, 0, -1 };
  {
    const std::string name = prefix + "plain.dump.gz";
    WriteGzipFile(c, name, PlainBlock(0, 0) + PlainBlock(100, 1) + PlainBlock(200, 2));
    OpenedFile<vtkParaVizLAMMPSReader> f(c, name, "", { 0, 100, 200 }, false);
    f.CheckStep(100, 1, cell, none);
    f.CheckStep(200, 2, cell, none);
    f.CheckStep(0, 0, cell, none);
  }
  {
    const std::string name = prefix + "frames.extxyz.gz";
    WriteGzipFile(c, name, XYZFrame(0) + XYZFrame(1));
    OpenedFile<vtkParaVizXYZReader> f(c, name, "", { 0, 1 }, false);
    f.CheckStep(1, 1, lattice, inLattice);
    f.CheckStep(0, 0, lattice, inLattice);
  }
  {
    // The compressed data cut in its last third: the steps before the cut read.
    const std::string whole = prefix + "whole.dump.gz";
    WriteGzipFile(c, whole, PlainBlock(0, 0) + PlainBlock(100, 1) + PlainBlock(200, 2));
    std::string bytes;
    if (c->GetLocalProcessId() == 0)
    {
      std::ifstream in(whole, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    WriteFile(c, prefix + "cut.dump.gz", bytes.substr(0, bytes.size() * 9 / 10));
    ObservedReader<vtkParaVizLAMMPSReader> reader(prefix + "cut.dump.gz");
    reader->UpdateInformation();
    const int n =
      reader->GetOutputInformation(0)->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    PVT_CHECK(n == 2, "cut.dump.gz: " << n << " time steps, not the 2 complete ones");
  }
}
} // namespace

/// Reads `name` on every rank with the reader's three radius rules set, its messages observed.
template <typename Reader>
vtkSmartPointer<vtkPolyData> ReadWithRadiusRules(vtkMultiProcessController* c,
                                                 const std::string& name, const char* elements,
                                                 const char* radii, double scale,
                                                 MessageObserver* messages)
{
  vtkNew<Reader> reader;
  Observe(reader, messages);
  reader->SetFileName(name.c_str());
  reader->SetTypeElements(elements);
  reader->SetTypeRadii(radii);
  reader->SetRadiusScale(scale);
  return ReadParallel(reader.Get(), c);
}

/**
 * Reads `name` (written from `text`) with the radius properties `elements`, `radii`, `scale`
 * and checks every atom's float "radius" against expected(id), the ghost width (the global
 * largest radius) and the warnings: one warning containing `warning` on rank 0 when it is not
 * empty, no warning otherwise.
 */
template <typename Reader>
void CheckRadii(vtkMultiProcessController* c, const std::string& name, const std::string& text,
                const char* elements, const char* radii, double scale,
                const std::function<double(int)>& expected,
                const std::string& warning = std::string())
{
  WriteFile(c, name, text);
  vtkNew<MessageObserver> messages;
  vtkSmartPointer<vtkPolyData> out =
    ReadWithRadiusRules<Reader>(c, name, elements, radii, scale, messages);
  const std::string where = name + " (" + elements + " | " + radii + ")";
  PVT_CHECK(messages->Errors.empty(), where << ": error " << messages->Errors);
  vtkFloatArray* r = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("radius"));
  vtkDataArray* ids = out->GetPointData()->GetArray("id");
  PVT_CHECK(r && ids, where << ": no float radius array or no id array");
  double largest = 0;
  for (int id = 1; id <= NAtoms; ++id)
  {
    largest = std::max(largest, expected(id));
  }
  int bad = 0;
  for (vtkIdType i = 0; r && ids && i < out->GetNumberOfPoints(); ++i)
  {
    const int id = static_cast<int>(ids->GetComponent(i, 0));
    const double want = expected(id);
    if (std::fabs(r->GetValue(i) - want) > 1e-6 && bad++ < 3)
    {
      PVT_CHECK(false,
                where << ": atom " << id << " radius " << r->GetValue(i) << ", expected " << want);
    }
  }
  PVT_CHECK(SumAll(c, out->GetNumberOfPoints()) == NAtoms, where << ": atoms lost");
  const double ghost = Field(out, "ParaVizGhostWidth", 0);
  PVT_CHECK(std::fabs(ghost - largest) < 1e-6,
            where << ": ghost width " << ghost << ", expected the largest radius " << largest);
  // On many ranks the test's small cell gives boxes narrower than the largest radius: the
  // reader then says so (ghosts from beyond the face neighbours), which is not a radius warning.
  const bool onlyWideGhosts =
    messages->Warnings.find("is larger than the narrowest box") != std::string::npos &&
    messages->Warnings.find("Warning", messages->Warnings.find("Warning") + 1) == std::string::npos;
  if (warning.empty())
  {
    PVT_CHECK(messages->Warnings.empty() || onlyWideGhosts,
              where << ": unexpected warning " << messages->Warnings);
    return;
  }
  const std::string& w = messages->Warnings;
  const size_t at = w.find(warning);
  const bool once = at != std::string::npos && w.find(warning, at + 1) == std::string::npos;
  PVT_CHECK((c->GetLocalProcessId() == 0) == once,
            where << ": expected one warning '" << warning << "' on rank 0, got '" << w << "'");
}

/// A radius property that cannot be parsed: an error naming `expect` on every rank, empty output.
template <typename Reader>
void CheckRadiusRefused(vtkMultiProcessController* c, const std::string& name, const char* elements,
                        const char* radii, double scale, const std::string& expect)
{
  vtkNew<MessageObserver> messages;
  vtkSmartPointer<vtkPolyData> out =
    ReadWithRadiusRules<Reader>(c, name, elements, radii, scale, messages);
  PVT_CHECK(out->GetNumberOfPoints() == 0, name << ": output not empty after '" << expect << "'");
  PVT_CHECK(messages->Errors.find(expect) != std::string::npos,
            name << ": expected an error containing \"" << expect << "\", got '" << messages->Errors
                 << "'");
}

/// A dump with the columns `columns` (positions Pos(id, 0)); `value(column, id)` for the others.
std::string ColumnsDump(const std::vector<std::string>& columns,
                        const std::function<std::string(const std::string&, int)>& value)
{
  return Block(0, OrthoHeader, OrthoLines, columns,
               [&value](const std::string& col, int id)
               {
                 double p[3];
                 Pos(id, 0, p);
                 if (col == "x" || col == "y" || col == "z")
                 {
                   return Fmt(p[col[0] - 'x']);
                 }
                 return col == "id" ? std::to_string(id) : value(col, id);
               });
}

/// Radii of the LAMMPS reader: types + TypeElements, element and atomic_number columns, a
/// radius column, overrides, the scale, the warning for a type without element; refusals.
void CheckLAMMPSRadii(vtkMultiProcessController* c, const std::string& prefix)
{
  const std::string typed = prefix + "radius_types.dump";
  const auto byType = [](double r1, double r2, double r3) {
    return [=](int id) { return TypeOf(id) == 1 ? r1 : TypeOf(id) == 2 ? r2 : r3; };
  };
  CheckRadii<vtkParaVizLAMMPSReader>(c, typed, PlainBlock(0, 0), "", "", 1, byType(1, 1, 1));
  CheckRadii<vtkParaVizLAMMPSReader>(c, typed, PlainBlock(0, 0), "1:Al 2:O", "", 1,
                                     byType(1.21, 0.66, 1.0),
                                     "type 3 has no element in TypeElements");
  CheckRadii<vtkParaVizLAMMPSReader>(c, typed, PlainBlock(0, 0), "1:Al, 2:O", "3:0.5 O:0.7", 2,
                                     byType(2.42, 1.4, 1.0));
  const char* symbols[] = { "", "Al", "O", "Fe" };
  const std::string element = prefix + "radius_element.dump";
  CheckRadii<vtkParaVizLAMMPSReader>(c, element,
                                     ColumnsDump({ "id", "element", "x", "y", "z" },
                                                 [&symbols](const std::string&, int id)
                                                 { return std::string(symbols[TypeOf(id)]); }),
                                     "", "", 1, byType(1.21, 0.66, 1.32));
  const std::string number = prefix + "radius_atomic_number.dump";
  CheckRadii<vtkParaVizLAMMPSReader>(
    c, number,
    ColumnsDump({ "id", "type", "atomic_number", "x", "y", "z" },
                [](const std::string& col, int id) {
                  return std::to_string(col == "type" ? TypeOf(id) : TypeOf(id) == 1 ? 13 : 8);
                }),
    "1:Fe 2:Fe 3:Fe", "", 1, byType(1.21, 0.66, 0.66)); // the column wins over TypeElements
  const std::string own = prefix + "radius_column.dump";
  CheckRadii<vtkParaVizLAMMPSReader>(
    c, own,
    ColumnsDump({ "id", "type", "radius", "x", "y", "z" },
                [](const std::string& col, int id)
                { return col == "type" ? std::to_string(TypeOf(id)) : Fmt(0.25 * TypeOf(id)); }),
    "1:Al 2:O 3:O", "1:0.3", 2, byType(0.6, 1.0, 1.5)); // the file's radii, type 1 overridden

  CheckRadiusRefused<vtkParaVizLAMMPSReader>(
    c, typed, "1:Xx", "", 1, "TypeElements: cannot read '1:Xx': 'Xx' is not an element symbol");
  CheckRadiusRefused<vtkParaVizLAMMPSReader>(
    c, typed, "a:Al", "", 1, "TypeElements: cannot read 'a:Al': 'a' is not an atom type");
  CheckRadiusRefused<vtkParaVizLAMMPSReader>(
    c, typed, "", "O:-1", 1, "TypeRadii: cannot read 'O:-1': '-1' is not a positive radius");
  CheckRadiusRefused<vtkParaVizLAMMPSReader>(c, typed, "", "1:nan", 1,
                                             "TypeRadii: cannot read '1:nan'");
  CheckRadiusRefused<vtkParaVizLAMMPSReader>(c, typed, "", "", 0, "RadiusScale: 0 is not");
}

/// Radii of the XYZ reader: the species (an element, or a symbol that is not one, typed by
/// first appearance), symbol overrides, TypeElements for the non-element species.
void CheckXYZRadii(vtkMultiProcessController* c, const std::string& prefix)
{
  // Species by id: Al, O, X (X is no element), so Al is type 1, O type 2, X type 3 (first
  // appearance in the file).
  const std::string name = prefix + "radius_species.xyz";
  std::ostringstream e;
  e << NAtoms << "\nProperties=species:S:1:pos:R:3:id:I:1\n";
  const char* species[] = { "Al", "O", "X" };
  for (int id = 1; id <= NAtoms; ++id)
  {
    double p[3];
    Pos(id, 0, p);
    e << species[(id - 1) % 3] << " " << Fmt(p[0]) << " " << Fmt(p[1]) << " " << Fmt(p[2]) << " "
      << id << "\n";
  }
  const auto bySpecies = [](double al, double o, double x) {
    return [=](int id) { return (id - 1) % 3 == 0 ? al : (id - 1) % 3 == 1 ? o : x; };
  };
  CheckRadii<vtkParaVizXYZReader>(c, name, e.str(), "", "", 1, bySpecies(1.21, 0.66, 1.0));
  CheckRadii<vtkParaVizXYZReader>(c, name, e.str(), "3:Fe", "Al:2", 0.5,
                                  bySpecies(1.0, 0.33, 0.66));
  CheckRadii<vtkParaVizXYZReader>(c, name, e.str(), "1:O", "", 1, bySpecies(1.21, 0.66, 1.0),
                                  "type 3 has no element");
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  vtkMultiProcessController* c = controller;
  const int P = c->GetNumberOfProcesses();
  const int rank = c->GetLocalProcessId();
  Rank() = rank;
  const std::string prefix = "paraviz_readers_np" + std::to_string(P) + "_";
  const double cell[6] = { -5, 5, 0, 20, 1, 3 };

  // 1. dump custom, several timesteps, columns in an unusual order, extra items.
  {
    const std::string name = prefix + "custom.lammpstrj";
    const std::vector<std::string> cols = { "vx", "z", "id", "x", "type", "y", "q" };
    std::string text = "ITEM: UNITS\nmetal\n";
    for (int t = 0; t < 3; ++t)
    {
      text += Block(100 * t, OrthoHeader, OrthoLines, cols,
                    [t](const std::string& col, int id)
                    {
                      double p[3];
                      Pos(id, t, p);
                      if (col == "x" || col == "y" || col == "z")
                      {
                        return Fmt(p[col[0] - 'x']);
                      }
                      if (col == "id")
                      {
                        return std::to_string(id);
                      }
                      if (col == "type")
                      {
                        return std::to_string(TypeOf(id));
                      }
                      if (col == "vx")
                      {
                        return Fmt(VxOf(id, t));
                      }
                      return Fmt(-0.5 * TypeOf(id)); // q
                    });
      if (t == 0)
      {
        text += "ITEM: TIME\n0.0\n";
      }
    }
    WriteFile(c, name, text);
    ObservedReader<vtkParaVizLAMMPSReader> reader(name);
    reader->UpdateInformation();
    PVT_CHECK(reader->GetNumberOfTimeSteps() == 3,
              "custom: " << reader->GetNumberOfTimeSteps() << " time steps, expected 3");
    vtkInformation* info = reader->GetOutputInformation(0);
    const int nt = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    PVT_CHECK(nt == 3, "custom: TIME_STEPS has " << nt << " values");
    if (nt == 3)
    {
      const double* ts = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
      PVT_CHECK(ts[0] == 0 && ts[1] == 100 && ts[2] == 200,
                "custom: time values " << ts[0] << " " << ts[1] << " " << ts[2]);
    }
    PVT_CHECK(info->Get(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST()) == 1,
              "custom: CAN_HANDLE_PIECE_REQUEST not set");
    for (int t = 0; t < 3; ++t)
    {
      std::string where = "custom t=" + std::to_string(t);
      vtkSmartPointer<vtkPolyData> out =
        ReadParallel(reader.Get(), c, 100.0 * t + (t == 1 ? 50 : 0));
      CheckRead(
        c, out, cell, [t](int id, double q[3]) { Pos(id, t, q); }, where.c_str());
      auto* type = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("type"));
      auto* ids = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("id"));
      auto* vx = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("vx"));
      auto* q = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("q"));
      PVT_CHECK(type && ids && vx && q,
                where << ": arrays id (vtkIdType), type (int), vx, q "
                         "(double) expected");
      PVT_CHECK(!out->GetPointData()->GetArray("x"), where << ": x became an array");
      for (vtkIdType i = 0; type && ids && vx && q && i < out->GetNumberOfPoints(); ++i)
      {
        const int id = static_cast<int>(ids->GetValue(i));
        PVT_CHECK(type->GetValue(i) == TypeOf(id) && vx->GetValue(i) == VxOf(id, t) &&
                    q->GetValue(i) == -0.5 * TypeOf(id),
                  where << ": arrays of atom " << id << " wrong");
      }
      PVT_CHECK(Field(out, "LAMMPSTimestep", 0) == 100.0 * t,
                where << ": LAMMPSTimestep " << Field(out, "LAMMPSTimestep", 0));
      // The reader's output is already partitioned: a partition filter after it moves nothing
      // and keeps the reader's decomposition (the box, not the atoms' bounds).
      // (With radii it adds ghosts again, in an exchange of ghosts only.)
      vtkNew<vtkParaVizPartition> partition;
      partition->SetInputData(out);
      partition->Update();
      PVT_CHECK(OwnedAtoms(partition->GetOutput())->GetNumberOfPoints() == out->GetNumberOfPoints(),
                where << ": the partition after the reader moved owned atoms ("
                      << OwnedAtoms(partition->GetOutput())->GetNumberOfPoints() << " owned, "
                      << out->GetNumberOfPoints() << " read)");
      CheckMetadata(partition->GetOutput(), paraviz::FactorGrid(P), cell, rank,
                    (where + " partition after reader").c_str());
    }
    PVT_CHECK(reader.Messages->Errors.empty(),
              "custom: unexpected errors " << reader.Messages->Errors);
  }

  // 2. Scaled coordinates (xs ys zs) in an orthogonal box.
  {
    const std::string name = prefix + "scaled.dump";
    const std::vector<std::string> cols = { "type", "id", "xs", "ys", "zs" };
    WriteFile(c, name,
              Block(7, OrthoHeader, OrthoLines, cols,
                    [](const std::string& col, int id)
                    {
                      double p[3];
                      Pos(id, 0, p);
                      if (col == "xs")
                      {
                        return Fmt((p[0] + 5) / 10);
                      }
                      if (col == "ys")
                      {
                        return Fmt(p[1] / 20);
                      }
                      if (col == "zs")
                      {
                        return Fmt((p[2] - 1) / 2);
                      }
                      return std::to_string(col == "id" ? id : TypeOf(id));
                    }));
    vtkNew<vtkParaVizLAMMPSReader> reader;
    reader->SetFileName(name.c_str());
    vtkSmartPointer<vtkPolyData> out = ReadParallel(reader.Get(), c);
    CheckRead(
      c, out, cell, [](int id, double q[3]) { Pos(id, 0, q); }, "scaled");

    // The same file with Windows line endings.
    std::ifstream in(name, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string crlf;
    for (char ch : text)
    {
      crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
    }
    c->Barrier();
    WriteFile(c, prefix + "scaled_crlf.dump", crlf);
    vtkNew<vtkParaVizLAMMPSReader> crlfReader;
    crlfReader->SetFileName((prefix + "scaled_crlf.dump").c_str());
    out = ReadParallel(crlfReader.Get(), c);
    CheckRead(
      c, out, cell, [](int id, double q[3]) { Pos(id, 0, q); }, "scaled, CRLF");
  }

  // 3. Unwrapped coordinates (xu yu zu), some atoms outside the box (the domain covers them), image
  // flags.
  {
    const std::string name = prefix + "unwrapped.lammps";
    const std::vector<std::string> cols = { "xu", "yu", "zu", "id", "type", "ix" };
    auto unwrapped = [](int id, double q[3])
    {
      Pos(id, 0, q);
      // Image flag (id % 5) - 2, and a small offset that keeps atoms off the cuts of the domain,
      // which the atoms' extent sets here (no tie between OwnerOf and the test's floor).
      q[0] += 10.0 * ((id % 5) - 2) + (id % 7) / 32.0;
    };
    WriteFile(c, name,
              Block(0, OrthoHeader, OrthoLines, cols,
                    [&](const std::string& col, int id)
                    {
                      double p[3];
                      unwrapped(id, p);
                      if (col == "xu" || col == "yu" || col == "zu")
                      {
                        return Fmt(p[col[0] - 'x']);
                      }
                      if (col == "ix")
                      {
                        return std::to_string((id % 5) - 2);
                      }
                      return std::to_string(col == "id" ? id : TypeOf(id));
                    }));
    vtkNew<vtkParaVizLAMMPSReader> reader;
    reader->SetFileName(name.c_str());
    vtkSmartPointer<vtkPolyData> out = ReadParallel(reader.Get(), c);
    // The decomposition covers the box and the atoms outside it.
    const std::vector<double> domain = UnionWithAtoms(cell, unwrapped);
    CheckRead(c, out, domain.data(), unwrapped, "unwrapped");
    auto* ix = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("ix"));
    PVT_CHECK(ix, "unwrapped: ix is not an int array");
  }

  // 4. Triclinic box with scaled coordinates: x = xlo + xs lx + ys xy + zs xz, ..., cut into
  //    parallelepipeds (the cell's fractional coordinates)
  {
    const std::string name = prefix + "triclinic.lammpstrj";
    const double xy = 2.0, xz = -1.0, yz = 0.5;
    // Bounding box header: xlo_bound = xlo + min(0,xy,xz,xy+xz), xhi_bound = xhi + max(...).
    std::ostringstream lines;
    lines << Fmt(-5 + std::min({ 0.0, xy, xz, xy + xz })) << " "
          << Fmt(5 + std::max({ 0.0, xy, xz, xy + xz })) << " " << Fmt(xy) << "\n"
          << Fmt(0 + std::min(0.0, yz)) << " " << Fmt(20 + std::max(0.0, yz)) << " " << Fmt(xz)
          << "\n"
          << "1.0 3.0 " << Fmt(yz) << "\n";
    auto scaled = [](int id, double s[3])
    {
      double p[3];
      Pos(id, 0, p);
      s[0] = (p[0] + 5) / 10;
      s[1] = p[1] / 20;
      s[2] = (p[2] - 1) / 2;
    };
    auto expected = [&](int id, double q[3])
    {
      double s[3];
      scaled(id, s);
      double r[3];
      for (int a = 0; a < 3; ++a)
      {
        r[a] = std::stod(Fmt(s[a]));
      }
      q[0] = -5 + r[0] * 10 + r[1] * xy + r[2] * xz;
      q[1] = 0 + r[1] * 20 + r[2] * yz;
      q[2] = 1 + r[2] * 2;
    };
    WriteFile(c, name,
              Block(3, "ITEM: BOX BOUNDS xy xz yz pp pp ff", lines.str(),
                    { "id", "type", "xs", "ys", "zs" },
                    [&](const std::string& col, int id)
                    {
                      double s[3];
                      scaled(id, s);
                      if (col[0] == 'x' || col[0] == 'y' || col[0] == 'z')
                      {
                        return Fmt(s[col[0] - 'x']);
                      }
                      return std::to_string(col == "id" ? id : TypeOf(id));
                    }));
    ObservedReader<vtkParaVizLAMMPSReader> reader(name);
    vtkSmartPointer<vtkPolyData> out = ReadParallel(reader.Get(), c);
    // Cut in the cell's fractional coordinates (every atom inside: [0, 1]^3), a parallelepiped
    // grid with the cell's corner and edges.
    const double unit[6] = { 0, 1, 0, 1, 0, 1 };
    CheckRead(c, out, unit, expected, "triclinic");
    paraviz::Decomposition tilted;
    int tiltedBox = -1;
    PVT_CHECK(paraviz::metadata::Read(out, tilted, tiltedBox) && tilted.HasCell(),
              "triclinic: no parallelepiped grid in the metadata");
    if (tilted.HasCell())
    {
      const std::array<std::array<double, 3>, 3> edges{
        { { { 10, 0, 0 } }, { { xy, 20, 0 } }, { { xz, yz, 2 } } }
      };
      PVT_CHECK(tilted.GetCellOrigin() == (std::array<double, 3>{ { -5, 0, 1 } }) &&
                  tilted.GetCellEdges() == edges,
                "triclinic: the cell's corner or edges are wrong");
    }
    PVT_CHECK(Field(out, "LAMMPSTilt", 0) == xy && Field(out, "LAMMPSTilt", 1) == xz &&
                Field(out, "LAMMPSTilt", 2) == yz,
              "triclinic: LAMMPSTilt wrong");
    PVT_CHECK(Field(out, "LAMMPSBox", 0) == -5 && Field(out, "LAMMPSBox", 1) == 5 &&
                Field(out, "LAMMPSBox", 3) == 20,
              "triclinic: LAMMPSBox wrong: " << Field(out, "LAMMPSBox", 0) << " "
                                             << Field(out, "LAMMPSBox", 1));
    PVT_CHECK(reader.Messages->Warnings.empty(),
              "triclinic: a warning about a cell that is read as it is: '"
                << reader.Messages->Warnings << "'");
    auto* boundary =
      vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("LAMMPSBoundary"));
    PVT_CHECK(boundary && boundary->GetValue(0) == "pp pp ff", "triclinic: LAMMPSBoundary");
  }

  // 5. element column; serial piece-by-piece reading (no communication) on one rank.
  {
    const std::string name = prefix + "element.dump";
    WriteFile(c, name,
              Block(0, OrthoHeader, OrthoLines, { "id", "element", "x", "y", "z" },
                    [](const std::string& col, int id)
                    {
                      double p[3];
                      Pos(id, 0, p);
                      if (col == "element")
                      {
                        return std::string(id % 2 ? "Al" : "O");
                      }
                      return col == "id" ? std::to_string(id) : Fmt(p[col[0] - 'x']);
                    }));
    vtkNew<vtkParaVizLAMMPSReader> reader;
    reader->SetFileName(name.c_str());
    vtkSmartPointer<vtkPolyData> out = ReadParallel(reader.Get(), c);
    CheckRead(
      c, out, cell, [](int id, double q[3]) { Pos(id, 0, q); }, "element");
    auto* el = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("element"));
    auto* ids = out->GetPointData()->GetArray("id");
    PVT_CHECK(el, "element: no int array 'element'");
    for (vtkIdType i = 0; el && ids && i < out->GetNumberOfPoints(); ++i)
    {
      const int id = static_cast<int>(ids->GetComponent(i, 0));
      PVT_CHECK(el->GetValue(i) == (id % 2 ? 13 : 8), "element: atomic number of atom " << id);
    }
    if (P == 1)
    {
      // Four pieces, no communication: each piece keeps its box; together all atoms once.
      std::map<int, int> seen;
      const std::array<int, 3> dims = paraviz::FactorGrid(4);
      for (int piece = 0; piece < 4; ++piece)
      {
        reader->UpdatePiece(piece, 4, 0);
        vtkSmartPointer<vtkPolyData> owned = OwnedAtoms(reader->GetOutput());
        vtkPolyData* o = owned;
        paraviz::Decomposition d = CheckMetadata(o, dims, cell, piece, "4 pieces");
        CheckOwnership(o, d, cell, piece, "4 pieces");
        for (vtkIdType i = 0; i < o->GetNumberOfPoints(); ++i)
        {
          ++seen[static_cast<int>(o->GetPointData()->GetArray("id")->GetComponent(i, 0))];
        }
      }
      bool once = static_cast<int>(seen.size()) == NAtoms;
      for (const auto& kv : seen)
      {
        once = once && kv.second == 1;
      }
      PVT_CHECK(once, "4 pieces: the pieces do not hold every atom exactly once");
    }
  }

  // 6. Plain XYZ, two frames, an extra column.
  {
    const std::string name = prefix + "plain.xyz";
    std::ostringstream s;
    for (int t = 0; t < 2; ++t)
    {
      s << NAtoms << "\nframe " << t << " written by the test\n";
      for (int k = 0; k < NAtoms; ++k)
      {
        const int id = 1 + k;
        double p[3];
        Pos(id, t, p);
        s << (id % 3 == 0     ? "O"
                : id % 3 == 1 ? "Al"
                              : "Xx")
          << " " << Fmt(p[0]) << " " << Fmt(p[1]) << "\t" << Fmt(p[2]) << " " << id << "\n";
      }
    }
    s << "\n";
    WriteFile(c, name, s.str());
    ObservedReader<vtkParaVizXYZReader> reader(name);
    reader->SetReadAhead(1); // frame 1 parsed while frame 0 is checked: the XYZ format's read-ahead
    reader->UpdateInformation();
    PVT_CHECK(reader->GetNumberOfTimeSteps() == 2,
              "plain xyz: " << reader->GetNumberOfTimeSteps() << " frames");
    for (int t = 0; t < 2; ++t)
    {
      vtkSmartPointer<vtkPolyData> out = ReadParallel(reader.Get(), c, t);
      // The extra column is "column5"; use it as the id for checking.
      vtkDataArray* col5 = out->GetPointData()->GetArray("column5");
      PVT_CHECK(col5, "plain xyz: no column5");
      if (!col5)
      {
        break;
      }
      vtkNew<vtkIdTypeArray> ids;
      ids->SetName("id");
      ids->SetNumberOfValues(out->GetNumberOfPoints());
      for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
      {
        ids->SetValue(i, static_cast<vtkIdType>(col5->GetComponent(i, 0)));
      }
      out->GetPointData()->AddArray(ids);
      // No lattice: the domain is the global bounds of the atoms of this frame.
      double b[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
      for (int id = 1; id <= NAtoms; ++id)
      {
        double p[3];
        Pos(id, t, p);
        for (int a = 0; a < 3; ++a)
        {
          b[2 * a] = std::min(b[2 * a], p[a]);
          b[2 * a + 1] = std::max(b[2 * a + 1], p[a]);
        }
      }
      const std::string where = "plain xyz t=" + std::to_string(t);
      CheckRead(
        c, out, b, [t](int id, double q[3]) { Pos(id, t, q); }, where.c_str());
      auto* type = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("type"));
      auto* z = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("atomic_number"));
      auto* species =
        vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("ParaVizSpecies"));
      PVT_CHECK(type && z && species && species->GetNumberOfValues() == 3,
                where << ": type / atomic_number / ParaVizSpecies missing");
      for (vtkIdType i = 0; type && z && species && i < out->GetNumberOfPoints(); ++i)
      {
        const int id = static_cast<int>(ids->GetValue(i));
        // First appearance order: id 1 Al, id 2 Xx, id 3 O.
        const int expectedType = id % 3 == 1 ? 1 : id % 3 == 2 ? 2 : 3;
        const int expectedZ = id % 3 == 1 ? 13 : id % 3 == 2 ? 0 : 8;
        PVT_CHECK(type->GetValue(i) == expectedType && z->GetValue(i) == expectedZ &&
                    species->GetValue(type->GetValue(i) - 1) ==
                      (id % 3 == 1     ? "Al"
                         : id % 3 == 2 ? "Xx"
                                       : "O"),
                  where << ": species of atom " << id);
      }
    }
    PVT_CHECK(reader.Messages->Errors.empty() && reader->GetStepsReadAhead() == 1,
              "plain xyz: unexpected errors " << reader.Messages->Errors << ", or "
                                              << reader->GetStepsReadAhead()
                                              << " frames taken from the read-ahead (1 expected)");
  }

  // 7. Extended XYZ: Lattice, Properties with vector, integer and logical columns, Time.
  {
    const std::string name = prefix + "ext.extxyz";
    std::ostringstream s;
    for (int t = 0; t < 2; ++t)
    {
      s << NAtoms << "\nLattice=\"10.0 0.0 0.0 0.0 20.0 0.0 0.0 0.0 2.0\" "
        << "Properties=species:S:1:pos:R:3:vel:R:3:id:I:1:fixed:L:1:label:S:1 Time=" << (0.5 + t)
        << " pbc=\"T T T\"\n";
      for (int k = 0; k < NAtoms; ++k)
      {
        const int id = NAtoms - k;
        double p[3];
        Pos(id, t, p);
        s << (id % 2 ? "Al" : "O") << " " << Fmt(p[0] + 5) << " " << Fmt(p[1]) << " "
          << Fmt(p[2] - 1) << " " << Fmt(id) << " " << Fmt(-id) << " " << Fmt(t) << " " << id << " "
          << (id % 4 == 0 ? "T" : "F") << " lbl" << id << "\n";
      }
    }
    WriteFile(c, name, s.str());
    ObservedReader<vtkParaVizXYZReader> reader(name);
    reader->UpdateInformation();
    vtkInformation* info = reader->GetOutputInformation(0);
    const double* ts = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    PVT_CHECK(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == 2 && ts[0] == 0.5 &&
                ts[1] == 1.5,
              "extxyz: time values from Time= expected 0.5 1.5");
    const double lattice[6] = { 0, 10, 0, 20, 0, 2 };
    for (int t = 0; t < 2; ++t)
    {
      const std::string where = "extxyz t=" + std::to_string(t);
      vtkSmartPointer<vtkPolyData> out = ReadParallel(reader.Get(), c, 0.5 + t);
      CheckRead(
        c, out, lattice,
        [t](int id, double q[3])
        {
          Pos(id, t, q);
          q[0] += 5;
          q[2] -= 1;
        },
        where.c_str());
      auto* vel = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("vel"));
      auto* fixed = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("fixed"));
      auto* ids = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("id"));
      PVT_CHECK(vel && vel->GetNumberOfComponents() == 3 && fixed && ids,
                where << ": vel (3 doubles), fixed (int), id (vtkIdType) expected");
      PVT_CHECK(!out->GetPointData()->GetAbstractArray("label"), where << ": label not skipped");
      for (vtkIdType i = 0; vel && fixed && ids && i < out->GetNumberOfPoints(); ++i)
      {
        const int id = static_cast<int>(ids->GetValue(i));
        PVT_CHECK(vel->GetComponent(i, 0) == id && vel->GetComponent(i, 1) == -id &&
                    vel->GetComponent(i, 2) == t && fixed->GetValue(i) == (id % 4 == 0 ? 1 : 0),
                  where << ": arrays of atom " << id);
      }
      PVT_CHECK(Field(out, "Lattice", 4) == 20, where << ": Lattice field data");
    }
    if (rank == 0)
    {
      PVT_CHECK(reader.Messages->Warnings.find("label") != std::string::npos,
                "extxyz: no warning about the skipped string property");
    }
  }

  // 8. Malformed files: clear errors, empty output, no hang.
  {
    const std::string good = Block(0, OrthoHeader, OrthoLines, { "id", "type", "x", "y", "z" },
                                   [](const std::string& col, int id)
                                   {
                                     double p[3];
                                     Pos(id, 0, p);
                                     if (col == "id" || col == "type")
                                     {
                                       return std::to_string(col == "id" ? id : TypeOf(id));
                                     }
                                     return Fmt(p[col[0] - 'x']);
                                   });
    auto replaceLine = [](const std::string& text, int line, const std::string& with)
    {
      std::istringstream in(text);
      std::ostringstream out;
      std::string l;
      for (int n = 1; std::getline(in, l); ++n)
      {
        if (n != line)
        {
          out << l << "\n";
        }
        else if (!with.empty())
        {
          out << with << "\n";
        }
      }
      return out.str();
    };
    // Line 10 is the first atom line; line 40 one in the middle. Each damaged file: its name,
    // its text, and what the error must say.
    const struct
    {
      const char* Name;
      std::string Text;
      const char* Expect;
    } damaged[] = {
      { "bad_short.dump", replaceLine(good, 40, "12 1 0.5 0.5"),
        ":40: expected 5 values (id type x y z), found 4" },
      { "bad_number.dump", replaceLine(good, 40, "12 1 0.5 abc 1.5"),
        ":40: column 'y' (4th): expected a number" },
      { "bad_int.dump", replaceLine(good, 10, "12 1.5 0.5 0.5 1.5"),
        ":10: column 'type' (2nd): expected an integer" },
      { "bad_count.dump", replaceLine(good, 4, "60") + good, ":67: expected atom line 58 of 60" },
      { "bad_truncated.dump", good.substr(0, good.size() / 2), "unexpected end of file after" },
      { "bad_box.dump", replaceLine(good, 7, "0.0"),
        ":7: expected 2 numbers (lo hi) for the y box bounds" },
      { "bad_columns.dump", replaceLine(good, 9, "ITEM: ATOMS id type x y q"),
        ":9: expected position columns" },
      { "bad_header.dump", replaceLine(good, 2, "zero"), ":2: expected the timestep number" },
      { "bad_empty.dump", "", "no 'ITEM: TIMESTEP' block found" },
      { "bad_garbage.dump", "hello world\n1 2 3\n", ":1: expected an 'ITEM:' line" },
    };
    for (const auto& d : damaged)
    {
      CheckMalformed<vtkParaVizLAMMPSReader>(c, prefix + d.Name, d.Text, d.Expect);
    }
    {
      ObservedReader<vtkParaVizLAMMPSReader> reader(prefix + "no_such_file.dump");
      reader->UpdatePiece(rank, P, 0);
      PVT_CHECK(reader.Messages->Errors.find("no_such_file.dump") != std::string::npos &&
                  reader->GetOutput()->GetNumberOfPoints() == 0,
                "missing file: expected an error naming it, got '" << reader.Messages->Errors
                                                                   << "'");
    }
    std::ostringstream x;
    x << "4\ncomment\nAl 0 0 0\nO 1 1 1\nO 1 2\nAl 2 2 2\n";
    CheckMalformed<vtkParaVizXYZReader>(
      c, prefix + "bad_cols.xyz", x.str(),
      ":5: expected 4 columns (as on the frame's first atom line), found 3");
    CheckMalformed<vtkParaVizXYZReader>(c, prefix + "bad_count.xyz", "four\ncomment\nAl 0 0 0\n",
                                        ":1: expected the number of atoms");
    CheckMalformed<vtkParaVizXYZReader>(c, prefix + "bad_short.xyz", "3\ncomment\nAl 0 0 0\n",
                                        ":4: unexpected end of file after 1 of 3 atom lines");
    CheckMalformed<vtkParaVizXYZReader>(c, prefix + "bad_value.xyz", "2\nc\nAl 0 0 0\nO 1 x 1\n",
                                        ":4: column 3 ('pos[1]'): expected a number, found 'x'");
    CheckMalformed<vtkParaVizXYZReader>(c, prefix + "bad_props.xyz",
                                        "1\nProperties=species:S:1:velo:R:3\nAl 0 0 0\n",
                                        ":2: Properties='species:S:1:velo:R:3' has "
                                        "no pos:R:3");
    CheckMalformed<vtkParaVizXYZReader>(
      c, prefix + "bad_lattice.xyz",
      "1\nLattice=\"1 0 0 0 1 0\" Properties=species:S:1:pos:R:3\nAl 0 0 0\n",
      ":2: expected Lattice=\"9 numbers\"");
  }

  // 9. Incomplete last steps, malformed steps in the middle.
  CheckIncompleteAndMalformedSteps(c, prefix);
  CheckDamagedEndings(c, prefix);
  CheckCompressed(c, prefix);
  // 10. Atoms outside their cell; a tilted lattice.
  CheckAtomsOutsideTheLattice(c, prefix);
  CheckTiltedLattice(c, prefix);
  CheckDroppedAtomsWarnOnce(c, prefix);
  // 11. Bytes read: one index, each step's byte range read about once.
  CheckBytesRead(c, prefix);
  CheckSameStepReadOnce(c, prefix);
  CheckReadAhead(c, prefix);
  CheckParallelIndex(c, prefix);
  // 12. Radii: the maps, the columns, the table, the scale, the ghost width; refusals.
  CheckLAMMPSRadii(c, prefix);
  CheckXYZRadii(c, prefix);

  const long long failures = SumAll(c, Failures());
  if (rank == 0)
  {
    std::cout << "TestParaVizReaders on " << P << " rank(s): " << (failures ? "FAILED" : "passed")
              << " (" << failures << " failure(s))" << std::endl;
  }
  controller->Finalize();
  return failures ? 1 : 0;
}
