// Unit tests of the LAMMPS dump index (src/io/LAMMPSDump), free of VTK and MPI: the serial pass
// over blocks with extra items, triclinic and scaled cells; the index from the ranks' scans
// against it at 1 to 7 ranges (same blocks, same seeks, shares of a one-block file at the scanned
// ranges); the damaged files the scan leaves to the serial pass, and what that pass says about
// them; columns, times, unscaling, and the packed index.
#include "LAMMPSDump.h"
#include "LineScan.h"

#include "TextTestFiles.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace paraviz;
using paraviz_test::LineThroughIndex;

namespace
{
std::string WriteFile(const std::string& name, const std::string& text)
{
  return paraviz_test::WriteTextFile("lammpsdump_" + name, text);
}

/// A block of `atoms` atom lines "id type x y z" (x = id / 10), timestep `step`; `extra` goes
/// between the timestep and the atom count (e.g. an ITEM: UNITS item).
std::string Block(long long step, int atoms, const std::string& extra = "",
                  const std::string& box = "ITEM: BOX BOUNDS pp pp pp\n0 10\n0 20\n0 30\n")
{
  std::string text = "ITEM: TIMESTEP\n" + std::to_string(step) + "\n" + extra +
    "ITEM: NUMBER OF ATOMS\n" + std::to_string(atoms) + "\n" + box + "ITEM: ATOMS id type x y z\n";
  for (int id = 1; id <= atoms; ++id)
  {
    text += std::to_string(id) + " 1 " + std::to_string(id / 10.0) + " 1 2\n";
  }
  return text;
}

/// The index from a scan of `path` in P ranges (true when the scan serves).
bool IndexFromScan(const std::string& path, long long size, int P,
                   std::vector<lammps::Frame>& frames, lammps::IndexMessages& messages)
{
  std::vector<text::RangeScan> ranges;
  text::FileLines lines;
  return paraviz_test::ScanInRanges(path, size, P, lines, ranges) &&
    lammps::IndexDumpFromScan(path, lines, frames, messages);
}
} // namespace

TEST(LAMMPSDump, SerialPassRecordsBlocksCellsAndColumns)
{
  const std::string tilted = "ITEM: BOX BOUNDS xy xz yz pp pp pp\n-1 11 1\n0 20 0\n0 30 0\n";
  const std::string text =
    Block(0, 5) + Block(100, 2000, "ITEM: UNITS\nmetal\n") + Block(200, 3, "", tilted);
  const std::string path = WriteFile("serial.dump", text);
  std::vector<lammps::Frame> frames;
  lammps::IndexMessages messages;
  ASSERT_TRUE(lammps::IndexDump(path, frames, messages)) << messages.Error;
  EXPECT_EQ(messages.Warning, "");
  EXPECT_EQ(messages.BytesRead, static_cast<long long>(text.size()));
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[1].Timestep, 100);
  EXPECT_EQ(frames[1].StartLine, 15); // after the 14 lines of the first block
  EXPECT_EQ(frames[1].NumberOfAtoms, 2000);
  EXPECT_EQ(frames[1].Columns, (std::vector<std::string>{ "id", "type", "x", "y", "z" }));
  EXPECT_EQ(frames[1].Atoms.GetFirstLine(), 26);
  EXPECT_EQ(LineThroughIndex(path, frames[1].Atoms, 1500), "1526: 1501 1 150.100000 1 2");
  EXPECT_TRUE(frames[2].Triclinic);
  EXPECT_DOUBLE_EQ(frames[2].Tilt[0], 1);
  EXPECT_DOUBLE_EQ(frames[2].Box[0], -1); // xlo = xlo_bound - min(0, xy, xz, xy + xz)
  EXPECT_DOUBLE_EQ(frames[2].Box[1], 10); // xhi = xhi_bound - max(0, xy, xz, xy + xz)
  EXPECT_EQ(frames[2].Boundary, "pp pp pp");
  std::string warning;
  EXPECT_EQ(lammps::TimesOf(frames, warning), (std::vector<double>{ 0, 100, 200 }));
  EXPECT_EQ(warning, "");
  std::swap(frames[0].Timestep, frames[1].Timestep);
  EXPECT_EQ(lammps::TimesOf(frames, warning), (std::vector<double>{ 0, 1, 2 }));
  EXPECT_NE(warning.find("not strictly increasing"), std::string::npos);
}

TEST(LAMMPSDump, IndexFromScansEqualsTheSerialPass)
{
  for (const bool oneBlock : { false, true })
  {
    const std::string text = oneBlock
      ? Block(7, 5000)
      : Block(0, 1500) + Block(10, 0) + Block(20, 3000, "ITEM: TIME\n0.5\n") + Block(30, 1);
    const std::string path = WriteFile("scan.dump", text);
    std::vector<lammps::Frame> serial;
    lammps::IndexMessages messages;
    ASSERT_TRUE(lammps::IndexDump(path, serial, messages));
    for (int P : { 1, 2, 3, 7 })
    {
      std::vector<lammps::Frame> frames;
      lammps::IndexMessages found;
      ASSERT_TRUE(IndexFromScan(path, static_cast<long long>(text.size()), P, frames, found))
        << "P=" << P;
      EXPECT_LT(found.BytesRead, 200 * static_cast<long long>(frames.size())); // headers only
      ASSERT_EQ(frames.size(), serial.size());
      for (size_t f = 0; f < frames.size(); ++f)
      {
        const text::LineIndex& a = frames[f].Atoms;
        const text::LineIndex& b = serial[f].Atoms;
        EXPECT_EQ(frames[f].Timestep, serial[f].Timestep);
        EXPECT_EQ(frames[f].StartLine, serial[f].StartLine);
        EXPECT_EQ(frames[f].Columns, serial[f].Columns);
        EXPECT_EQ(a.GetFirstLine(), b.GetFirstLine());
        EXPECT_EQ(a.GetNumberOfLines(), b.GetNumberOfLines());
        EXPECT_EQ(a.GetNumberOfBytes(), b.GetNumberOfBytes()) << "block " << f << " P=" << P;
        for (long long k : { 0LL, 1LL, 1023LL, 1024LL, 1499LL, 2999LL, 4999LL })
        {
          if (k < a.GetNumberOfLines())
          {
            EXPECT_EQ(LineThroughIndex(path, a, k), LineThroughIndex(path, b, k)) << "line " << k;
          }
        }
        // Shares: a rank never starts before the one before it; with one block and P ranges,
        // rank p starts at the first atom line of range p.
        for (int p = 0; p < P; ++p)
        {
          EXPECT_LE(a.ShareStart(p, P), a.ShareStart(p + 1, P));
        }
      }
      if (oneBlock && P > 1)
      {
        const text::LineIndex& a = frames[0].Atoms;
        long long begin, end;
        text::RangeOfRank(static_cast<long long>(text.size()), 1, P, begin, end);
        EXPECT_GE(a.OffsetOf(a.ShareStart(1, P)), begin);
        EXPECT_LT(a.OffsetOf(a.ShareStart(1, P)) - begin, 40); // the next line start
      }
    }
  }
}

TEST(LAMMPSDump, DamagedDumpsGoToTheSerialPass)
{
  struct Case
  {
    const char* Name;
    std::string Text;
    std::string Serial; // what the serial pass says (error or warning)
  };
  std::string cut = Block(0, 10) + Block(10, 10);
  cut.resize(cut.size() - 40);
  std::string more = Block(0, 10);
  more.replace(more.find("\n10\n"), 4, "\n12\n"); // a count above the lines there are
  const std::vector<Case> cases = {
    { "junk.dump", Block(0, 10) + "junk\n" + Block(10, 10), ":20: skipped text" },
    { "cut.dump", cut, "unexpected end of file" },
    { "more.dump", more + Block(10, 10), "expected atom line 11 of 12" },
    { "less.dump", Block(0, 10) + "1 1 0 0 0\n" + Block(10, 10), "more atom lines than" },
  };
  for (const Case& k : cases)
  {
    const std::string path = WriteFile(k.Name, k.Text);
    std::vector<lammps::Frame> frames;
    lammps::IndexMessages found;
    EXPECT_FALSE(IndexFromScan(path, static_cast<long long>(k.Text.size()), 2, frames, found))
      << k.Name;
    EXPECT_TRUE(frames.empty());
    lammps::IndexMessages serial;
    lammps::IndexDump(path, frames, serial);
    std::string said = serial.Error + serial.Warning;
    for (const auto& f : frames)
    {
      said += f.Error;
    }
    EXPECT_NE(said.find(k.Serial), std::string::npos) << k.Name << ": " << said;
  }
}

TEST(LAMMPSDump, ColumnsUnscalingAndPackedIndex)
{
  std::vector<lammps::Role> roles;
  lammps::PositionMode mode;
  std::string names;
  ASSERT_TRUE(lammps::PlanColumns({ "id", "element", "xs", "ys", "zs", "q" }, roles, mode, names));
  EXPECT_EQ(mode, lammps::PositionMode::Scaled);
  EXPECT_EQ(names, "xs ys zs");
  EXPECT_EQ(roles[0], lammps::Role::IdArray);
  EXPECT_EQ(roles[1], lammps::Role::ElementArray);
  EXPECT_EQ(roles[5], lammps::Role::DoubleArray);
  EXPECT_FALSE(lammps::PlanColumns({ "id", "x", "y" }, roles, mode, names));
  EXPECT_TRUE(lammps::IsItemLine("  ITEM: TIMESTEP"));
  EXPECT_FALSE(lammps::IsItemLine("1 2 3"));

  const std::string text =
    Block(5, 3, "", "ITEM: BOX BOUNDS xy xz yz pp pp pp\n0 10 2\n0 20 0\n0 30 0\n");
  const std::string path = WriteFile("packed.dump", text);
  std::vector<lammps::Frame> frames;
  lammps::IndexMessages messages;
  ASSERT_TRUE(lammps::IndexDump(path, frames, messages));
  double p[3] = { 0.5, 0.5, 0.5 };
  lammps::Unscale(frames[0], p); // corner + A/2 + B/2 + C/2, B = (xy, ly, 0)
  EXPECT_DOUBLE_EQ(p[0], 0 + 0.5 * 8 + 0.5 * 2);
  EXPECT_DOUBLE_EQ(p[1], 10);
  EXPECT_DOUBLE_EQ(p[2], 15);
  EXPECT_EQ(lammps::ColumnCountError(frames[0], 4, "1 1 0", 5),
            "expected 5 values (id type x y z), found 4 in '1 1 0'");
  text::Packer packer;
  lammps::TransferFrames(packer, frames);
  text::Unpacker unpacker(packer.Data);
  std::vector<lammps::Frame> copy;
  lammps::TransferFrames(unpacker, copy);
  ASSERT_TRUE(unpacker.Ok());
  ASSERT_EQ(copy.size(), 1u);
  EXPECT_EQ(copy[0].Timestep, 5);
  EXPECT_EQ(copy[0].Columns, frames[0].Columns);
  EXPECT_DOUBLE_EQ(copy[0].Tilt[0], 2);
  EXPECT_EQ(LineThroughIndex(path, copy[0].Atoms, 2), LineThroughIndex(path, frames[0].Atoms, 2));
}
