// ParaViz data tests: what a read costs in memory, from /proc/self (Linux), shared by the memory
// test (TestParaVizReadMemory) and the measurement program (MeasureParaVizRead).
#ifndef ParaVizReadMemory_h
#define ParaVizReadMemory_h

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkMultiProcessController.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <fstream>
#include <iostream>
#include <string>

namespace paraviz_test
{
/// The value of `key` in a /proc/self file ("rchar:", "VmHWM:" in KiB), 0 when absent.
inline long long ProcValue(const char* file, const std::string& key)
{
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, key.size(), key) == 0)
    {
      return std::stoll(line.substr(key.size()));
    }
  }
  return 0;
}

/// Resets the process's peak resident memory (VmHWM) to its current one (Linux >= 4.0: "5" into
/// /proc/self/clear_refs); false when the kernel refuses.
inline bool ResetPeakMemory()
{
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.close();
  return static_cast<bool>(out);
}

/// Bytes of a data array's values (its size, not its capacity).
inline long long ArrayBytes(vtkDataArray* a)
{
  return a ? static_cast<long long>(a->GetNumberOfValues()) * a->GetDataTypeSize() : 0;
}

/// Bytes of the atoms' own arrays of `atoms`: the points and every point array (the "radius"
/// and the ghost array included, ghost copies included); the vertex cells apart.
inline long long OwnArrayBytes(vtkPolyData* atoms)
{
  long long bytes = atoms->GetPoints() ? ArrayBytes(atoms->GetPoints()->GetData()) : 0;
  vtkPointData* pd = atoms->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    bytes += ArrayBytes(pd->GetArray(i));
  }
  return bytes;
}

/// Bytes of the vertex cells (offsets and connectivity).
inline long long VertexCellBytes(vtkPolyData* atoms)
{
  vtkCellArray* verts = atoms->GetVerts();
  return verts ? ArrayBytes(verts->GetOffsetsArray()) + ArrayBytes(verts->GetConnectivityArray())
               : 0;
}
/// Collective: every rank prints `text` to stdout, rank 0 first.
inline void PrintInRankOrder(vtkMultiProcessController* c, const std::string& text)
{
  for (int r = 0; r < c->GetNumberOfProcesses(); ++r)
  {
    c->Barrier();
    if (r == c->GetLocalProcessId())
    {
      std::cout << text << std::flush;
    }
  }
}
} // namespace paraviz_test

#endif
