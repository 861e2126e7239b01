// ParaViz data tests: tiny helpers shared by the reader and partition tests (MPI programs).
#ifndef ParaVizDataTestUtilities_h
#define ParaVizDataTestUtilities_h

#include "Decomposition.h"
#include "vtkParaVizMetadata.h"
#include "vtkParaVizRangeArrays.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkMPI.h>
#include <vtkMPICommunicator.h>
#include <vtkMPIController.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace paraviz_test
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline int& Rank()
{
  static int rank = 0;
  return rank;
}

#define PVT_CHECK(cond, what)                                                                      \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::ostringstream pvt_s;                                                                    \
      pvt_s << "[rank " << paraviz_test::Rank() << "] FAIL " << __FILE__ << ":" << __LINE__        \
            << ": " << #cond << " -- " << what << "\n";                                            \
      std::cerr << pvt_s.str() << std::flush;                                                      \
      ++paraviz_test::Failures();                                                                  \
    }                                                                                              \
  } while (0)

/// Collects error and warning messages of an algorithm (and keeps them off stderr).
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const char* text = static_cast<const char*>(data);
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings) += text ? text : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings) += "\n";
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  std::string Errors;
  std::string Warnings;
};

inline void Observe(vtkObject* o, MessageObserver* m)
{
  o->AddObserver(vtkCommand::ErrorEvent, m);
  o->AddObserver(vtkCommand::WarningEvent, m);
}

/// A reader of one file with a MessageObserver on it: `reader->` reaches the reader,
/// `reader.Messages` what it said.
template <typename Reader>
struct ObservedReader
{
  explicit ObservedReader(const std::string& fileName)
  {
    Observe(this->Algorithm, this->Messages);
    this->Algorithm->SetFileName(fileName.c_str());
  }
  Reader* operator->() const { return this->Algorithm.Get(); }
  operator Reader*() const { return this->Algorithm.Get(); }
  Reader* Get() const { return this->Algorithm.Get(); }
  vtkNew<Reader> Algorithm;
  vtkNew<MessageObserver> Messages;
};

inline MPI_Comm Comm(vtkMultiProcessController* c)
{
  return *vtkMPICommunicator::SafeDownCast(c->GetCommunicator())->GetMPIComm()->GetHandle();
}

/// Writes a text file on rank 0; every rank waits until it exists.
inline void WriteFile(vtkMultiProcessController* c, const std::string& name,
                      const std::string& text)
{
  if (c->GetLocalProcessId() == 0)
  {
    std::ofstream out(name, std::ios::binary);
    out << text;
  }
  c->Barrier();
}

/// All values of a 1-component vtkIdType point array over all ranks (on every rank).
inline std::vector<long long> AllGatherIds(vtkMultiProcessController* c, vtkPolyData* pd,
                                           const char* name)
{
  std::vector<long long> mine;
  vtkDataArray* a = pd->GetPointData()->GetArray(name);
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    mine.push_back(static_cast<long long>(a->GetComponent(i, 0)));
  }
  const int P = c->GetNumberOfProcesses();
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(P), displs(P, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, Comm(c));
  int total = 0;
  for (int r = 0; r < P; ++r)
  {
    displs[r] = total;
    total += counts[r];
  }
  std::vector<long long> all(static_cast<size_t>(total));
  MPI_Allgatherv(mine.data(), n, MPI_LONG_LONG, all.data(), counts.data(), displs.data(),
                 MPI_LONG_LONG, Comm(c));
  return all;
}

inline long long SumAll(vtkMultiProcessController* c, long long v)
{
  long long s = 0;
  MPI_Allreduce(&v, &s, 1, MPI_LONG_LONG, MPI_SUM, Comm(c));
  return s;
}

/// Starts an MPI test program on `c` (made the global controller; this rank in Rank()).
inline void StartMPITest(vtkMPIController* c, int* argc, char*** argv)
{
  c->Initialize(argc, argv);
  vtkMultiProcessController::SetGlobalController(c);
  Rank() = c->GetLocalProcessId();
}

/// Ends an MPI test program: rank 0 prints "`what`: passed" (or FAILED) with the failures of all
/// ranks; finalizes `c`. Returns the exit code.
inline int FinishMPITest(vtkMPIController* c, const std::string& what)
{
  const long long failures = SumAll(c, Failures());
  if (c->GetLocalProcessId() == 0)
  {
    std::cout << what << ": " << (failures ? "FAILED" : "passed") << " (" << failures
              << " failure(s))" << std::endl;
  }
  c->Finalize();
  return failures ? 1 : 0;
}

/// Independent owner computation (floor-based) for checking the decomposition's OwnerOf.
inline int ExpectedBox(const std::array<int, 3>& dims, const double b[6], const double p[3])
{
  int ijk[3];
  for (int a = 0; a < 3; ++a)
  {
    const double h = (b[2 * a + 1] - b[2 * a]) / dims[a];
    int i = static_cast<int>(std::floor((p[a] - b[2 * a]) / h));
    ijk[a] = std::max(0, std::min(dims[a] - 1, i));
  }
  return ijk[0] + dims[0] * (ijk[1] + dims[1] * ijk[2]);
}

/**
 * The owned atoms of `in`: its points whose vtkGhostType is 0 (all of them without that array),
 * with every point-data array except vtkGhostType, the field data, and one vertex cell each.
 * The readers' and the partition's output also holds ghost copies of the neighbours' atoms
 * (vtkGhostType DUPLICATEPOINT); checks about "each atom once, in its box" need the owned ones.
 * *ghosts gets the number of ghost points left out.
 */
inline vtkSmartPointer<vtkPolyData> OwnedAtoms(vtkPolyData* in, vtkIdType* ghosts = nullptr)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  const vtkIdType n = in->GetNumberOfPoints();
  auto* flags = vtkUnsignedCharArray::SafeDownCast(
    in->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  vtkNew<vtkPoints> points;
  points->SetDataType(in->GetPoints() ? in->GetPoints()->GetDataType() : VTK_FLOAT);
  out->GetPointData()->CopyAllOn();
  out->GetPointData()->CopyFieldOff(vtkDataSetAttributes::GhostArrayName());
  out->GetPointData()->CopyAllocate(in->GetPointData(), n);
  vtkNew<vtkCellArray> verts;
  vtkIdType left = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (flags && flags->GetValue(i) != 0)
    {
      ++left;
      continue;
    }
    const vtkIdType j = points->InsertNextPoint(in->GetPoint(i));
    out->GetPointData()->CopyData(in->GetPointData(), i, j);
    verts->InsertNextCell(1, &j);
  }
  out->SetPoints(points);
  out->SetVerts(verts);
  out->GetFieldData()->ShallowCopy(in->GetFieldData());
  if (ghosts)
  {
    *ghosts = left;
  }
  return out;
}

/// Checks the metadata against an expected grid and uniform domain; returns the decomposition.
inline paraviz::Decomposition CheckMetadata(vtkPolyData* out, const std::array<int, 3>& dims,
                                            const double bounds[6], int rank, const char* where)
{
  paraviz::Decomposition d;
  int box = -1;
  double ghost = -1;
  const bool ok = paraviz::metadata::Read(out, d, box, &ghost);
  PVT_CHECK(ok, where << ": metadata missing or inconsistent");
  if (!ok)
  {
    return d;
  }
  PVT_CHECK(box == rank, where << ": box " << box << " != rank " << rank);
  PVT_CHECK(d.GetDims() == dims,
            where << ": grid " << d.GetDims()[0] << "x" << d.GetDims()[1] << "x" << d.GetDims()[2]
                  << " expected " << dims[0] << "x" << dims[1] << "x" << dims[2]);
  for (int a = 0; a < 3 && d.GetDims() == dims; ++a)
  {
    const auto& cuts = d.GetCuts(a);
    for (int i = 0; i <= dims[a]; ++i)
    {
      const double expected = bounds[2 * a] + (bounds[2 * a + 1] - bounds[2 * a]) * i / dims[a];
      PVT_CHECK(std::fabs(cuts[i] - expected) <= 1e-9 * (1 + std::fabs(expected)),
                where << ": cut " << i << " of axis " << a << " is " << cuts[i] << ", expected "
                      << expected);
    }
  }
  return d;
}

/// The points and every numeric point array of `out` (a reader's output: arrays the reader or
/// the point exchange made) are ParaViz range arrays (vtkParaVizRangeArrays.h): ParaView's data
/// information ranges it in one pass. Not for the partition filter, which passes its input's arrays
/// through when nothing moves.
inline void CheckRangeArrays(vtkPolyData* out, const char* where)
{
  PVT_CHECK(!out->GetPoints() || paraviz::IsRangeArray(out->GetPoints()->GetData()),
            where << ": the points (" << out->GetPoints()->GetData()->GetClassName()
                  << ") are not a ParaViz range array");
  vtkPointData* pd = out->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    PVT_CHECK(!a || paraviz::IsRangeArray(a),
              where << ": point array " << a->GetName() << " (" << a->GetClassName()
                    << ") is not a ParaViz range array");
  }
}

/// Every point of `out` lies in box `box` of `d` (closed box) or, outside the domain, clamps to it;
/// for a parallelepiped grid `dom` and the test are in its fractional coordinates.
inline void CheckOwnership(vtkPolyData* out, const paraviz::Decomposition& d, const double dom[6],
                           int box, const char* where)
{
  if (!d.IsValid())
  {
    return;
  }
  int bad = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    // In the decomposition's grid coordinates (a tilted cell's fractions; else the point).
    const std::array<double, 3> g = d.ToGrid(p);
    const int expected = ExpectedBox(d.GetDims(), dom, g.data());
    if (expected != box || d.OwnerOf(p) != box)
    {
      if (bad++ < 3)
      {
        PVT_CHECK(false,
                  where << ": point " << i << " (" << p[0] << ", " << p[1] << ", " << p[2]
                        << ") belongs to box " << expected << " (OwnerOf " << d.OwnerOf(p)
                        << ") but is on rank " << box);
      }
    }
  }
  PVT_CHECK(out->GetNumberOfVerts() == out->GetNumberOfPoints(),
            where << ": " << out->GetNumberOfVerts() << " vertex cells for "
                  << out->GetNumberOfPoints() << " points");
}
} // namespace paraviz_test

#endif
