// Pieces shared by the core's MPI tests (TestCompositorMPI, TestExchangeMPI): the failure count,
// the check that reports on rank 0, a sum over ranks, and the verdict line CTest matches.
#ifndef paraviz_CoreMPITestSupport_h
#define paraviz_CoreMPITestSupport_h

#include <mpi.h>

#include <array>
#include <cstdio>
#include <string>

namespace coretest
{

/// Failed checks on this rank.
inline int Failures = 0;

/// Counts a failed check on this rank; rank 0 prints it.
inline void Expect(bool ok, int rank, const std::string& what)
{
  if (!ok)
  {
    ++Failures;
    if (rank == 0)
    {
      std::fprintf(stderr, "FAIL: %s\n", what.c_str());
    }
  }
}

/// The sum of v over the ranks of comm (on every rank).
inline unsigned long long SumOver(MPI_Comm comm, unsigned long long v)
{
  unsigned long long total = 0;
  MPI_Allreduce(&v, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  return total;
}

/**
 * Sums the failures over MPI_COMM_WORLD, prints "PASSED|FAILED: <P> ranks, grid AxBxC, <n>
 * failures" (or the `layout` named instead of the grid) on rank 0 (the line CTest's
 * PASS_REGULAR_EXPRESSION looks for), finalizes MPI and returns the process exit code.
 */
inline int FinishMPITest(const std::array<int, 3>& dims, const std::string& layout = "")
{
  int me = 0, size = 0, all = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Allreduce(&Failures, &all, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (me == 0)
  {
    if (layout.empty())
    {
      std::printf("%s: %d ranks, grid %dx%dx%d, %d failures\n", all ? "FAILED" : "PASSED", size,
                  dims[0], dims[1], dims[2], all);
    }
    else
    {
      std::printf("%s: %d ranks, %s, %d failures\n", all ? "FAILED" : "PASSED", size,
                  layout.c_str(), all);
    }
  }
  MPI_Finalize();
  return all ? 1 : 0;
}

} // namespace coretest

#endif
