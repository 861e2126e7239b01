// ParaViz: the main of the core's GoogleTest programs that run under mpirun (TestLayoutMPI,
// TestPointTransportMPI): every rank runs every test, only rank 0 prints GoogleTest's report, and
// rank 0 prints "<name>: all ranks passed" only when every test passed on every rank (what CTest
// looks for).
#ifndef paraviz_MPIGTestMain_h
#define paraviz_MPIGTestMain_h

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>

namespace paraviz_test
{
inline int MPIRank()
{
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

inline int MPISize()
{
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

/// The whole main: MPI_Init, the tests, the verdict over all ranks, MPI_Finalize.
inline int RunMPIGTests(int argc, char** argv, const char* name)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (MPIRank() != 0)
  {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int failed = RUN_ALL_TESTS() != 0 ? 1 : 0;
  int anyFailed = 0;
  MPI_Allreduce(&failed, &anyFailed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (MPIRank() == 0)
  {
    std::printf("%s: %s\n", name, anyFailed ? "FAILED on some rank" : "all ranks passed");
  }
  MPI_Finalize();
  return anyFailed;
}
} // namespace paraviz_test

#endif
