// paraviz::PointTransport (src/PointTransport.h) under mpirun at any rank count: copies of
// numbered points sent to every rank (owner and ghost copies, none to some ranks), moved in one
// round and in many small rounds, arrive complete, in the order of their source ranks, with their
// ghost flags; the local compaction; the counts. Prints "point transport MPI test: all ranks
// passed" on rank 0 when every test passed on every rank.
#include "MPIGTestMain.h"
#include "PointTransport.h"

#include <gtest/gtest.h>

#include <vector>

using paraviz::PointTransport;
using paraviz::SendList;
using paraviz_test::MPIRank;
using paraviz_test::MPISize;

namespace
{
/// The value of point i of rank r (distinct over all ranks).
long long Value(int r, long long i)
{
  return 1000000LL * r + i;
}

/// Rank r's plan: point i goes (owner copy) to rank i % P, and (ghost copy) to rank (i + 1) % P
/// when i % 3 == 0; rank P - 1 sends nothing to rank 0 but ghosts. 200 + 37 r points.
SendList Plan(int r, int P, long long& points)
{
  points = 200 + 37 * r;
  SendList sends;
  for (long long i = 0; i < points; ++i)
  {
    const int owner = static_cast<int>(i % P);
    if (!(r == P - 1 && owner == 0 && P > 1))
    {
      sends.Add(owner, i, false);
    }
    if (i % 3 == 0)
    {
      sends.Add(static_cast<int>((i + 1) % P), i, true);
    }
  }
  return sends;
}

/// What rank `me` must receive, in order: for each source rank, its copies to `me`.
void Expected(int me, int P, std::vector<long long>& values, std::vector<unsigned char>& ghosts)
{
  values.clear();
  ghosts.clear();
  for (int r = 0; r < P; ++r)
  {
    long long points = 0;
    const SendList sends = Plan(r, P, points);
    for (size_t k = 0; k < sends.Dest.size(); ++k)
    {
      if (sends.Dest[k] == me)
      {
        values.push_back(Value(r, sends.Source[k]));
        ghosts.push_back(sends.Ghost[k] ? 7 : 0);
      }
    }
  }
}
} // namespace

TEST(PointTransport, CopiesArriveInSourceOrderInOneOrManyRounds)
{
  const int P = MPISize();
  const int me = MPIRank();
  std::vector<long long> expected;
  std::vector<unsigned char> expectedGhosts;
  Expected(me, P, expected, expectedGhosts);
  for (long long roundBytes : { PointTransport::DefaultRoundBytes, 48LL, 1LL })
  {
    long long points = 0;
    const PointTransport transport(Plan(me, P, points), P, MPI_COMM_WORLD, false, roundBytes);
    ASSERT_EQ(transport.GetOutCount(), static_cast<long long>(expected.size()));
    std::vector<long long> in(points);
    std::vector<double> coords(3 * points);
    for (long long i = 0; i < points; ++i)
    {
      in[i] = Value(me, i);
      coords[3 * i] = static_cast<double>(in[i]);
      coords[3 * i + 1] = -1;
      coords[3 * i + 2] = 0.5 * i;
    }
    std::vector<long long> out(transport.GetOutCount(), -1);
    std::vector<double> outCoords(3 * transport.GetOutCount(), -2);
    std::vector<unsigned char> flags(transport.GetOutCount(), 99);
    transport.Move(in.data(), out.data(), sizeof(long long));
    transport.Move(coords.data(), outCoords.data(), 3 * sizeof(double));
    transport.MoveGhostFlags(flags.data(), 7);
    EXPECT_EQ(out, expected) << "round bytes " << roundBytes;
    EXPECT_EQ(flags, expectedGhosts) << "round bytes " << roundBytes;
    for (size_t k = 0; k < out.size(); ++k)
    {
      ASSERT_EQ(outCoords[3 * k], static_cast<double>(expected[k]));
      ASSERT_EQ(outCoords[3 * k + 1], -1);
    }
    EXPECT_TRUE(transport.Fits(3 * sizeof(double)));
    long long sent = 0;
    long long received = 0;
    transport.Count(me, sent, received);
    long long sentAll = 0;
    long long receivedAll = 0;
    MPI_Allreduce(&sent, &sentAll, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    MPI_Allreduce(&received, &receivedAll, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_EQ(sentAll, receivedAll); // what leaves a rank arrives at another
  }
}

TEST(PointTransport, LocalOnlyCompactsWithoutCommunicating)
{
  // Every copy stays on this rank (slot 0 of a one-rank transport); only rank 0 runs it here,
  // which would hang if it communicated.
  if (MPIRank() == 0)
  {
    SendList sends;
    for (long long i = 9; i >= 0; --i)
    {
      sends.Add(0, i, i % 2 == 1);
    }
    const PointTransport transport(std::move(sends), 1, MPI_COMM_NULL, true);
    ASSERT_EQ(transport.GetOutCount(), 10);
    std::vector<int> in = { 0, 10, 20, 30, 40, 50, 60, 70, 80, 90 };
    std::vector<int> out(10, -1);
    std::vector<unsigned char> flags(10, 99);
    transport.Move(in.data(), out.data(), sizeof(int));
    transport.MoveGhostFlags(flags.data(), 1);
    EXPECT_EQ(out, (std::vector<int>{ 90, 80, 70, 60, 50, 40, 30, 20, 10, 0 }));
    EXPECT_EQ(flags, (std::vector<unsigned char>{ 1, 0, 1, 0, 1, 0, 1, 0, 1, 0 }));
    EXPECT_TRUE(transport.Fits(1 << 30)); // local: no MPI limit applies
  }
}

int main(int argc, char** argv)
{
  return paraviz_test::RunMPIGTests(argc, argv, "point transport MPI test");
}
