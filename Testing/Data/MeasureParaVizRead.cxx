// ParaViz: measures one parallel read with the ParaViz readers (not a test; docs/data.md).
//
// usage: mpirun -np P MeasureParaVizRead FILE
// Prints per rank: index and read times, the reader's byte counters, the bytes the process read
// from files (/proc/self/io rchar), the atoms it holds and its peak resident memory (VmHWM).
#include "vtkParaVizLAMMPSReader.h"
#include "vtkParaVizXYZReader.h"

#include <vtkMPIController.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTimerLog.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
/// The value of `key` in a /proc/self file ("rchar:", "VmHWM:"), 0 when absent.
long long ProcValue(const char* file, const std::string& key)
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
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> c;
  c->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(c);
  const int rank = c->GetLocalProcessId();
  const int P = c->GetNumberOfProcesses();
  const std::string file = argc > 1 ? argv[1] : "";
  const bool xyz = file.size() > 4 && file.find("xyz") != std::string::npos;
  vtkSmartPointer<vtkParaVizAtomReader> reader;
  if (xyz)
  {
    reader = vtkSmartPointer<vtkParaVizXYZReader>::New();
  }
  else
  {
    reader = vtkSmartPointer<vtkParaVizLAMMPSReader>::New();
  }
  reader->SetFileName(file.c_str());
  const long long rchar0 = ProcValue("/proc/self/io", "rchar:");
  c->Barrier();
  const double t0 = vtkTimerLog::GetUniversalTime();
  reader->UpdateInformation();
  c->Barrier();
  const double t1 = vtkTimerLog::GetUniversalTime();
  reader->UpdatePiece(rank, P, 0);
  c->Barrier();
  const double t2 = vtkTimerLog::GetUniversalTime();
  const long long rchar = ProcValue("/proc/self/io", "rchar:") - rchar0;
  std::ostringstream s;
  s << "rank " << rank << "/" << P << ": index " << t1 - t0 << " s, read " << t2 - t1
    << " s, index bytes " << reader->GetBytesReadForIndex() << ", step bytes "
    << reader->GetBytesReadForStep() << " of " << reader->GetStepBytes() << ", rchar " << rchar
    << ", atoms " << reader->GetOutput()->GetNumberOfPoints() << ", VmHWM "
    << ProcValue("/proc/self/status", "VmHWM:") / 1024 << " MiB\n";
  for (int r = 0; r < P; ++r)
  {
    c->Barrier();
    if (r == rank)
    {
      std::cout << s.str() << std::flush;
    }
  }
  c->Finalize();
  return 0;
}
