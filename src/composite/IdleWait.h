// ParaViz core: MPI waits that sleep instead of spinning.
//
// Open MPI's blocking calls poll: a rank waiting in MPI_Barrier or MPI_Wait keeps its core busy.
// With more ranks than cores (4 pvbatch ranks on 2 cores) the ranks that are done steal the core
// of the ranks still rendering or reading back. These waits test their requests with sleeps in
// between (from MinSleepMicroseconds, doubling up to MaxSleepMicroseconds), so a long wait costs
// a few thousand wake-ups a second and a short one little latency.
#ifndef paraviz_IdleWait_h
#define paraviz_IdleWait_h

#include <mpi.h>

namespace paraviz
{

constexpr int MinSleepMicroseconds = 20;
constexpr int MaxSleepMicroseconds = 500;

/// Completes the `count` requests, sleeping between tests.
void SleepyWaitAll(int count, MPI_Request* requests);

/// MPI_Ibarrier over comm, completed by SleepyWaitAll: every rank sleeps while it waits.
void SleepyBarrier(MPI_Comm comm);

/**
 * A barrier through `root` for a root that usually arrives last: every other rank sends the
 * root a zero-byte message and sleeps until the root's zero-byte answer; the root receives the
 * others' messages (sleeping while some are missing) and answers them. When the root arrives
 * last it passes at once, not after the sleeping ranks took their turns in a dissemination
 * barrier (MPI_Ibarrier). Collective over comm.
 */
void SleepyRootBarrier(MPI_Comm comm, int root);

/**
 * The release half of SleepyRootBarrier: the root sends every other rank a zero-byte message
 * and goes on (the sends are eager); the others sleep until theirs arrives. Collective over
 * comm.
 */
void SleepyRelease(MPI_Comm comm, int root);

} // namespace paraviz

#endif
