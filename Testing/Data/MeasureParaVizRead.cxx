// ParaViz: measures one parallel read with the ParaViz readers (not a test; docs/data.md).
//
// usage: mpirun -np P MeasureParaVizRead FILE
// Prints per rank: index and read times (of the read: this rank's parse and the exchange to the
// boxes with the ghosts), the reader's byte counters, the bytes the process read
// from files (/proc/self/io rchar), the atoms it holds, its resident memory before the read
// (VmRSS), its peak resident memory (VmHWM), the bytes of the atoms' own arrays in the output
// (points and point arrays; vertex cells apart) and the ratio (VmHWM - VmRSS before) / own arrays.
#include "ParaVizReadMemory.h"
#include "vtkParaVizLAMMPSReader.h"
#include "vtkParaVizMetadata.h"
#include "vtkParaVizXYZReader.h"

#include <vtkMPIController.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTimerLog.h>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

using namespace paraviz_test;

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
  const long long rss0 = ProcValue("/proc/self/status", "VmRSS:"); // KiB
  c->Barrier();
  const double t0 = vtkTimerLog::GetUniversalTime();
  reader->UpdateInformation();
  c->Barrier();
  const double t1 = vtkTimerLog::GetUniversalTime();
  reader->UpdatePiece(rank, P, 0);
  c->Barrier();
  const double t2 = vtkTimerLog::GetUniversalTime();
  const long long rchar = ProcValue("/proc/self/io", "rchar:") - rchar0;
  const long long hwm = ProcValue("/proc/self/status", "VmHWM:"); // KiB
  vtkPolyData* atoms = reader->GetOutput();
  const long long own = OwnArrayBytes(atoms);
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  vtkIdType ghosts = 0;
  double exchange = 0;
  paraviz::metadata::ReadGhostStatistics(atoms, ghosts, exchange);
  s << "rank " << rank << "/" << P << ": index " << t1 - t0 << " s, read " << t2 - t1
    << " s (of it the parse " << reader->GetLastParseSeconds() << " s, the exchange " << exchange
    << " s), index bytes " << reader->GetBytesReadForIndex() << ", step bytes "
    << reader->GetBytesReadForStep() << " of " << reader->GetStepBytes() << ", rchar " << rchar
    << ", atoms " << atoms->GetNumberOfPoints() << ", VmRSS before " << rss0 / 1024
    << " MiB, VmHWM " << hwm / 1024 << " MiB, own arrays " << own / 1048576.0
    << " MiB (+ vertex cells " << VertexCellBytes(atoms) / 1048576.0 << " MiB), (VmHWM - before) "
    << "/ own arrays " << (own > 0 ? (hwm - rss0) * 1024.0 / own : 0.0) << "\n";
  PrintInRankOrder(c, s.str());
  c->Finalize();
  return 0;
}
