// Pieces shared by the core's MPI tests (TestCompositorMPI, TestExchangeMPI): the failure count,
// the check that reports on rank 0, a sum over ranks, the grid of the run and its uneven cuts,
// random idle boxes, and the verdict line CTest matches.
#ifndef paraviz_CoreMPITestSupport_h
#define paraviz_CoreMPITestSupport_h

#include <mpi.h>

#include "Decomposition.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace coretest
{

/// Failed checks on this rank.
inline int Failures = 0;

/// This process's rank in comm.
inline int RankOf(MPI_Comm comm)
{
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

/// The number of ranks of comm.
inline int SizeOf(MPI_Comm comm)
{
  int size = 0;
  MPI_Comm_size(comm, &size);
  return size;
}

/// Whether `boxes` lists `box`.
inline bool Lists(const std::vector<int>& boxes, int box)
{
  return std::find(boxes.begin(), boxes.end(), box) != boxes.end();
}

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

/// The grid of the run: "A B C" on the command line, else FactorGrid(size).
inline std::array<int, 3> GridOfArgs(int argc, char** argv, int size)
{
  if (argc == 4)
  {
    return { std::atoi(argv[1]), std::atoi(argv[2]), std::atoi(argv[3]) };
  }
  return paraviz::FactorGrid(size);
}

/**
 * Cuts of a dims grid whose box widths vary: on every axis from `start` over about `length`,
 * box i of axis a `length / dims[a]` times a factor from `base` to `base + spread` that cycles
 * with (i * stride + a) % 3.
 */
inline std::array<std::vector<double>, 3> UnevenCuts(const std::array<int, 3>& dims, double start,
                                                     double length, double base, double spread,
                                                     int stride)
{
  std::array<std::vector<double>, 3> cuts;
  for (int a = 0; a < 3; ++a)
  {
    cuts[a].push_back(start);
    for (int i = 0; i < dims[a]; ++i)
    {
      const double factor = base + spread * ((i * stride + a) % 3) / 2.0;
      cuts[a].push_back(cuts[a].back() + length / dims[a] * factor);
    }
  }
  return cuts;
}

/// Rank 0 says that the grid does not fit the ranks; finalizes MPI. Returns the exit code (2).
inline int RefuseGrid(const std::array<int, 3>& dims)
{
  int me = 0, size = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (me == 0)
  {
    std::fprintf(stderr, "grid %dx%dx%d does not fit %d ranks\n", dims[0], dims[1], dims[2], size);
  }
  MPI_Finalize();
  return 2;
}

/// A seeded random half (about) of the boxes 0 .. size-1: the idle ones of a case.
inline std::vector<int> RandomIdleBoxes(unsigned seed, int size)
{
  std::mt19937 rng(seed);
  std::vector<int> idle;
  for (int bx = 0; bx < size; ++bx)
  {
    if (rng() % 2)
    {
      idle.push_back(bx);
    }
  }
  return idle;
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
