// layout::Resolve (src/Layout.h) over MPI: every rank describes its own piece, every rank gets
// the same partition. Run under mpirun at any rank count; prints "layout MPI test: all ranks
// passed" on rank 0 only when every test passed on every rank.
#include "Layout.h"
#include "MPIGTestMain.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>
#include <string>
#include <vector>

namespace layout = paraviz::layout;

namespace
{

/// N boxes along x over [0, N] x [0, 1] x [0, 1].
paraviz::Decomposition Row(int n)
{
  paraviz::Decomposition d;
  d.SetUniform({ { n, 1, 1 } }, { { 0, static_cast<double>(n), 0, 1, 0, 1 } });
  return d;
}

/// Points well inside box `box` of Row(n).
layout::LocalPiece Inside(int box)
{
  layout::LocalPiece piece;
  piece.HasData = true;
  const double b[6] = { box + 0.2, box + 0.8, 0.2, 0.8, 0.2, 0.8 };
  std::copy(b, b + 6, piece.Bounds);
  return piece;
}

/// Fails on every rank unless `p` is the same everywhere (source, validity, grid, mapping).
void ExpectSameEverywhere(const layout::Partition& p)
{
  const int n = paraviz_test::MPISize();
  std::vector<double> mine{ static_cast<double>(p.From), p.Valid ? 1.0 : 0.0,
                            p.Valid ? layout::Hash(p.Boxes) : 0.0 };
  for (int b : p.BoxOfRank)
  {
    mine.push_back(b);
  }
  mine.resize(3 + n, -2);
  std::vector<double> lo(mine.size()), hi(mine.size());
  MPI_Allreduce(mine.data(), lo.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_MIN,
                MPI_COMM_WORLD);
  MPI_Allreduce(mine.data(), hi.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_MAX,
                MPI_COMM_WORLD);
  EXPECT_EQ(lo, hi) << "the ranks disagree on the partition";
}
} // namespace

TEST(LayoutMPI, MetadataBoxesWinAndReachEveryRank)
{
  const int n = paraviz_test::MPISize();
  const paraviz::Decomposition d = Row(n);
  // Rank r renders box n-1-r: only the metadata knows that mapping.
  const int box = n - 1 - paraviz_test::MPIRank();
  layout::LocalPiece piece = Inside(box);
  piece.HasMetadata = true;
  piece.Metadata = d;
  piece.Box = box;
  const layout::Partition p = layout::Resolve(MPI_COMM_WORLD, piece);
  ASSERT_TRUE(p.Valid) << p.Reason;
  EXPECT_EQ(p.From, layout::Source::Metadata);
  EXPECT_EQ(layout::Hash(p.Boxes), layout::Hash(d));
  for (int r = 0; r < n; ++r)
  {
    EXPECT_EQ(p.BoxOfRank[r], n - 1 - r);
  }
  ExpectSameEverywhere(p);
}

TEST(LayoutMPI, MetadataOnOneRankOnlyReachesTheOthers)
{
  // Only the last rank has data (with metadata): the others get the cuts by broadcast and the
  // boxes left over.
  const int n = paraviz_test::MPISize();
  const paraviz::Decomposition d = Row(n);
  layout::LocalPiece piece;
  if (paraviz_test::MPIRank() == n - 1)
  {
    piece = Inside(0);
    piece.HasMetadata = true;
    piece.Metadata = d;
    piece.Box = 0;
  }
  const layout::Partition p = layout::Resolve(MPI_COMM_WORLD, piece);
  ASSERT_TRUE(p.Valid) << p.Reason;
  EXPECT_EQ(p.From, layout::Source::Metadata);
  EXPECT_EQ(layout::Hash(p.Boxes), layout::Hash(d));
  EXPECT_EQ(p.BoxOfRank[n - 1], 0);
  ExpectSameEverywhere(p);
}

TEST(LayoutMPI, BoundsWithoutMetadata)
{
  const layout::Partition p = layout::Resolve(MPI_COMM_WORLD, Inside(paraviz_test::MPIRank()));
  ASSERT_TRUE(p.Valid) << p.Reason;
  EXPECT_EQ(p.From, layout::Source::Bounds);
  EXPECT_EQ(p.Boxes.GetDims()[0], paraviz_test::MPISize());
  EXPECT_EQ(p.BoxOfRank[paraviz_test::MPIRank()], paraviz_test::MPIRank());
  ExpectSameEverywhere(p);
}

TEST(LayoutMPI, ConflictingMetadataFallsBackToBounds)
{
  layout::LocalPiece piece = Inside(paraviz_test::MPIRank());
  piece.MetadataConflict = paraviz_test::MPIRank() == 0;
  const layout::Partition p = layout::Resolve(MPI_COMM_WORLD, piece);
  ASSERT_TRUE(p.Valid) << p.Reason;
  EXPECT_EQ(p.From, layout::Source::Bounds);
  ExpectSameEverywhere(p);
}

TEST(LayoutMPI, NeitherSourceGivesBothReasons)
{
  if (paraviz_test::MPISize() < 2)
  {
    GTEST_SKIP() << "needs two ranks";
  }
  // Every rank holds the same region, and carries metadata that puts it in box 0.
  const paraviz::Decomposition d = Row(paraviz_test::MPISize());
  layout::LocalPiece piece = Inside(0);
  piece.HasMetadata = true;
  piece.Metadata = d;
  piece.Box = 0;
  const layout::Partition p = layout::Resolve(MPI_COMM_WORLD, piece);
  EXPECT_FALSE(p.Valid);
  EXPECT_NE(p.Reason.find("decomposition metadata unusable (two ranks hold data of box 0"),
            std::string::npos)
    << p.Reason;
  EXPECT_NE(p.Reason.find("local bounds unusable"), std::string::npos) << p.Reason;
  ExpectSameEverywhere(p);
}

int main(int argc, char** argv)
{
  return paraviz_test::RunMPIGTests(argc, argv, "layout MPI test");
}
