// ParaViz core: MPI waits that sleep instead of spinning.
//
// Open MPI's blocking calls poll: a rank waiting in MPI_Barrier or MPI_Wait keeps its core busy.
// With more ranks than cores (4 pvbatch ranks on 2 cores) the ranks that are done steal the core
// of the ranks still rendering or reading back. These waits poll MPI_Test with short sleeps
// instead, which costs at most one sleep of latency when every rank has its own core.
#ifndef paraviz_IdleWait_h
#define paraviz_IdleWait_h

#include <mpi.h>

namespace paraviz
{

/// Completes `request`, sleeping `sleepMicroseconds` between tests.
void SleepyWait(MPI_Request* request, int sleepMicroseconds = 50);

/// MPI_Ibarrier over comm, completed by SleepyWait.
void SleepyBarrier(MPI_Comm comm, int sleepMicroseconds = 50);

} // namespace paraviz

#endif
