// ParaViz: which step to read ahead (see the header).
#include "ReadAhead.h"

#include <sched.h>

#include <algorithm>
#include <thread>

namespace paraviz
{
namespace io
{
//------------------------------------------------------------------------------
long long NextStepToReadAhead(long long previous, long long step, long long count)
{
  if (count < 2 || step < 0 || step >= count)
  {
    return -1;
  }
  // One step back from the one before (the GUI's "previous frame", a backward play): backward;
  // anything else, a jump to the first step too (a loop played again): forward.
  const long long next = previous == step + 1 ? step - 1 : step + 1;
  return next >= 0 && next < count ? next : -1;
}
//------------------------------------------------------------------------------
int CpusOfThisProcess()
{
  cpu_set_t mask;
  CPU_ZERO(&mask);
  if (sched_getaffinity(0, sizeof(mask), &mask) == 0)
  {
    return std::max(1, CPU_COUNT(&mask));
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

//------------------------------------------------------------------------------
bool ReadAheadHasACpu(int cpusOfThisRank, int ranksOnNode)
{
  return cpusOfThisRank >= 2 && cpusOfThisRank > ranksOnNode;
}
} // namespace io
} // namespace paraviz
