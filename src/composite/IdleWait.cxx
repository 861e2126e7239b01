#include "IdleWait.h"

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

namespace paraviz
{

namespace
{
const int ArrivedTag = 0x5059;
const int ReleaseTag = 0x505A;

/// The root's zero-byte message to every other rank, or every other rank's to the root (`in`:
/// receive them on the root), as requests appended to `requests`.
void ToOrFromOthers(MPI_Comm comm, int root, int tag, bool in, std::vector<MPI_Request>& requests)
{
  int size = 1;
  MPI_Comm_size(comm, &size);
  for (int r = 0; r < size; ++r)
  {
    if (r != root)
    {
      requests.emplace_back();
      if (in)
      {
        MPI_Irecv(nullptr, 0, MPI_BYTE, r, tag, comm, &requests.back());
      }
      else
      {
        MPI_Isend(nullptr, 0, MPI_BYTE, r, tag, comm, &requests.back());
      }
    }
  }
}

/// A non-root rank's zero-byte message to the root (`send`) or from it, completed asleep.
void WithRoot(MPI_Comm comm, int root, int tag, bool send)
{
  MPI_Request request;
  if (send)
  {
    MPI_Isend(nullptr, 0, MPI_BYTE, root, tag, comm, &request);
  }
  else
  {
    MPI_Irecv(nullptr, 0, MPI_BYTE, root, tag, comm, &request);
  }
  SleepyWaitAll(1, &request);
}
} // namespace

void SleepyWaitAll(int count, MPI_Request* requests)
{
  int done = 0;
  MPI_Testall(count, requests, &done, MPI_STATUSES_IGNORE);
  for (int sleep = MinSleepMicroseconds; !done; sleep = std::min(2 * sleep, MaxSleepMicroseconds))
  {
    std::this_thread::sleep_for(std::chrono::microseconds(sleep));
    MPI_Testall(count, requests, &done, MPI_STATUSES_IGNORE);
  }
}

void SleepyBarrier(MPI_Comm comm)
{
  MPI_Request request;
  MPI_Ibarrier(comm, &request);
  SleepyWaitAll(1, &request);
}

void SleepyRootBarrier(MPI_Comm comm, int root)
{
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != root)
  {
    WithRoot(comm, root, ArrivedTag, true);
    WithRoot(comm, root, ReleaseTag, false);
    return;
  }
  std::vector<MPI_Request> requests;
  ToOrFromOthers(comm, root, ArrivedTag, true, requests);
  SleepyWaitAll(static_cast<int>(requests.size()), requests.data());
  SleepyRelease(comm, root);
}

void SleepyRelease(MPI_Comm comm, int root)
{
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != root)
  {
    WithRoot(comm, root, ReleaseTag, false);
    return;
  }
  std::vector<MPI_Request> requests;
  ToOrFromOthers(comm, root, ReleaseTag, false, requests);
  // Zero-byte sends are eager: they complete without the receivers' progress.
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

} // namespace paraviz
