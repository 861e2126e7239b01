#include "IdleWait.h"

#include <chrono>
#include <thread>

namespace paraviz
{

void SleepyWait(MPI_Request* request, int sleepMicroseconds)
{
  int done = 0;
  MPI_Test(request, &done, MPI_STATUS_IGNORE);
  while (!done)
  {
    std::this_thread::sleep_for(std::chrono::microseconds(sleepMicroseconds));
    MPI_Test(request, &done, MPI_STATUS_IGNORE);
  }
}

void SleepyBarrier(MPI_Comm comm, int sleepMicroseconds)
{
  MPI_Request request;
  MPI_Ibarrier(comm, &request);
  SleepyWait(&request, sleepMicroseconds);
}

} // namespace paraviz
