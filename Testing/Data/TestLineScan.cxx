// Unit tests of the parallel index pass over plain text (src/io/LineScan): ranges that split
// lines anywhere, long lines that cover whole ranges, empty ranges, CRLF, a last line without a
// line end, NUL bytes; the joined lines against a LineReader's reading of the same file; a scan
// packed for another rank; LineIndex checkpoints anywhere, and the shares they give.
#include "AtomText.h"
#include "LineScan.h"

#include "TextTestFiles.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace paraviz::text;

namespace
{
std::string WriteFile(const std::string& name, const std::string& text)
{
  return paraviz_test::WriteTextFile("linescan_" + name, text);
}

/// Every line of `path` as LineReader reads it: where it starts, and whether it is marked.
void ReadAll(const std::string& path, std::vector<LinePosition>& all,
             std::vector<LinePosition>& marked)
{
  LineReader reader;
  ASSERT_TRUE(reader.Open(path));
  std::string line;
  while (reader.Next(line))
  {
    all.push_back({ reader.GetLineNumber(), reader.GetOffset() });
    const size_t b = line.find_first_not_of(" \t");
    if (b != std::string::npos && line.compare(b, 5, "ITEM:") == 0)
    {
      marked.push_back(all.back());
    }
  }
}

/// Lines of very different lengths (1 to 5000 bytes), marked ones among them.
std::string MixedText(const std::string& eol, bool finalEol)
{
  std::string text;
  for (int k = 0; k < 3000; ++k)
  {
    if (k % 97 == 0)
    {
      text += (k % 2 ? "  ITEM: X " : "ITEM: TIMESTEP ") + std::to_string(k);
    }
    else
    {
      text += std::string(k % 500 == 1 ? 5000 : 1 + (k * 37) % 80, 'a' + k % 26);
    }
    text += k + 1 < 3000 || finalEol ? eol : "";
  }
  return text;
}
} // namespace

TEST(LineScan, JoinedRangesNumberTheLinesAsOneReader)
{
  for (const std::string eol : { "\n", "\r\n" })
  {
    for (bool finalEol : { true, false })
    {
      const std::string text = MixedText(eol, finalEol);
      const std::string path = WriteFile("mixed.txt", text);
      std::vector<LinePosition> all, marked;
      ReadAll(path, all, marked);
      ASSERT_EQ(all.size(), 3000u);
      for (int P : { 1, 2, 3, 7, 16, 64, 997 })
      {
        FileLines lines;
        std::vector<RangeScan> ranges;
        ASSERT_TRUE(
          paraviz_test::ScanInRanges(path, static_cast<long long>(text.size()), P, lines, ranges));
        EXPECT_EQ(lines.GetNumberOfLines(), 3000) << "P=" << P;
        EXPECT_EQ(lines.GetEnd(), static_cast<long long>(text.size()));
        ASSERT_EQ(lines.GetMarked().size(), marked.size()) << "P=" << P;
        for (size_t m = 0; m < marked.size(); ++m)
        {
          EXPECT_EQ(lines.GetMarked()[m].Line, marked[m].Line);
          EXPECT_EQ(lines.GetMarked()[m].Offset, marked[m].Offset);
        }
        // Every known position is where the reader found that line, and no two known positions
        // are more than a stride apart.
        const std::vector<LinePosition> known = lines.CheckpointsIn(1, 3000);
        ASSERT_FALSE(known.empty());
        EXPECT_EQ(known.front().Line, 1);
        for (size_t k = 0; k < known.size(); ++k)
        {
          EXPECT_EQ(known[k].Offset, all[known[k].Line - 1].Offset) << "line " << known[k].Line;
          EXPECT_LE((k + 1 < known.size() ? known[k + 1].Line : 3001) - known[k].Line,
                    LineIndex::Stride);
        }
        for (long long line : { 1LL, 2LL, 97LL, 1500LL, 3000LL })
        {
          const LinePosition p = lines.KnownAtOrBefore(line);
          EXPECT_LE(p.Line, line);
          EXPECT_EQ(p.Offset, all[p.Line - 1].Offset);
        }
        EXPECT_EQ(lines.KnownAtOrBefore(3001).Offset, static_cast<long long>(text.size()));
        const LinePosition* next = lines.NextMarkedAfter(98);
        ASSERT_NE(next, nullptr);
        EXPECT_EQ(next->Line, 195);
        EXPECT_EQ(lines.NextMarkedAfter(marked.back().Line), nullptr);
        // Each range's first line starts its range.
        ASSERT_EQ(lines.GetRangeStarts().size(), static_cast<size_t>(P));
        for (int r = 0; r < P; ++r)
        {
          const long long first = lines.GetRangeStarts()[r];
          if (ranges[r].Lines > 0)
          {
            EXPECT_EQ(ranges[r].Begin, all[first - 1].Offset);
          }
        }
      }
    }
  }
}

TEST(LineScan, EmptyFileTinyFileAndNulBytes)
{
  for (const std::string text :
       { std::string(), std::string("x"), std::string("\n\n"), std::string("ITEM: A\nb") })
  {
    const std::string path = WriteFile("tiny.txt", text);
    std::vector<LinePosition> all, marked;
    ReadAll(path, all, marked);
    for (int P : { 1, 2, 5 })
    {
      FileLines lines;
      std::vector<RangeScan> ranges;
      ASSERT_TRUE(
        paraviz_test::ScanInRanges(path, static_cast<long long>(text.size()), P, lines, ranges));
      EXPECT_EQ(lines.GetNumberOfLines(), static_cast<long long>(all.size()))
        << "'" << text << "' P=" << P;
      EXPECT_EQ(lines.GetMarked().size(), marked.size());
    }
  }
  // NUL bytes (a crash artefact): the range that holds them says where, and Join refuses.
  std::string text = MixedText("\n", true);
  const long long at = static_cast<long long>(text.size());
  text += std::string(100, '\0');
  const std::string path = WriteFile("nul.txt", text);
  FileLines lines;
  std::vector<RangeScan> ranges;
  EXPECT_FALSE(
    paraviz_test::ScanInRanges(path, static_cast<long long>(text.size()), 3, lines, ranges));
  EXPECT_EQ(ranges[2].NulOffset, at);
  // A range scanned from another file size (the file grew between scans) does not join.
  ranges[1].Begin += 1;
  std::string why;
  EXPECT_FALSE(lines.Join(ranges, why));
  EXPECT_NE(why.find("range 1"), std::string::npos) << why;
}

TEST(LineScan, PackedScanMeetsItsNeighbours)
{
  const std::string text = MixedText("\r\n", true);
  const std::string path = WriteFile("packed.txt", text);
  std::vector<RangeScan> ranges(3);
  for (int r = 0; r < 3; ++r)
  {
    long long begin, end;
    RangeOfRank(static_cast<long long>(text.size()), r, 3, begin, end);
    RangeScan scan;
    std::string error;
    ASSERT_TRUE(ScanRange(path, begin, end, "ITEM:", scan, error)) << error;
    Packer packer;
    scan.Transfer(packer);
    Unpacker unpacker(packer.Data);
    ranges[r].Transfer(unpacker);
    ASSERT_TRUE(unpacker.Ok());
    EXPECT_EQ(ranges[r].Lines, scan.Lines);
    EXPECT_EQ(ranges[r].Begin, scan.Begin);
    EXPECT_EQ(ranges[r].End, scan.End);
    EXPECT_EQ(ranges[r].Checkpoints.size(), scan.Checkpoints.size());
    EXPECT_EQ(ranges[r].Marked.size(), scan.Marked.size());
  }
  FileLines lines;
  std::string why;
  ASSERT_TRUE(lines.Join(ranges, why)) << why;
  EXPECT_EQ(lines.GetNumberOfLines(), 3000);
  // A scan cannot be read from a file that is not there.
  RangeScan none;
  std::string error;
  EXPECT_FALSE(ScanRange(path + ".missing", 0, 10, "ITEM:", none, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

TEST(LineScan, LineIndexCheckpointsAnywhereAndShares)
{
  // 5000 lines "line k"; checkpoints where a scan might put them (0, 700, 1200, 2224, ...).
  std::string text;
  for (int k = 0; k < 5000; ++k)
  {
    text += "line " + std::to_string(k) + "\n";
  }
  const std::string path = WriteFile("index.txt", text);
  std::vector<long long> offsets;
  for (size_t at = 0; at < text.size(); at = text.find('\n', at) + 1)
  {
    offsets.push_back(static_cast<long long>(at));
  }
  LineIndex index;
  index.Start(1, 5000);
  const std::vector<long long> at = { 0, 700, 1200, 2224, 3248, 4000, 4999 };
  for (long long k : at)
  {
    index.AddCheckpoint(k, offsets[k]);
  }
  index.AddCheckpoint(10, offsets[10]); // out of order: ignored
  index.SetEndOffset(static_cast<long long>(text.size()));
  for (long long k : { 0LL, 1LL, 699LL, 700LL, 1201LL, 4999LL })
  {
    LineReader reader;
    ASSERT_TRUE(reader.Open(path));
    ASSERT_TRUE(index.SeekTo(reader, k));
    std::string line;
    ASSERT_TRUE(reader.Next(line));
    EXPECT_EQ(line, "line " + std::to_string(k));
    EXPECT_EQ(reader.GetLineNumber(), 1 + k);
  }
  EXPECT_EQ(index.OffsetOf(1200), offsets[1200]);
  EXPECT_EQ(index.OffsetOf(1201), -1);
  EXPECT_EQ(index.OffsetOf(5000), static_cast<long long>(text.size()));
  // Even shares at the nearest checkpoints: 1250 -> 1200, 2500 -> 2224, 3750 -> 4000.
  EXPECT_EQ(index.ShareStart(0, 4), 0);
  EXPECT_EQ(index.ShareStart(1, 4), 1200);
  EXPECT_EQ(index.ShareStart(2, 4), 2224);
  EXPECT_EQ(index.ShareStart(3, 4), 4000);
  EXPECT_EQ(index.ShareStart(4, 4), 5000);
  // Given share starts serve their rank count only.
  index.SetShareStarts({ 0, 700, 3248, 5000 });
  EXPECT_EQ(index.ShareStart(1, 3), 700);
  EXPECT_EQ(index.ShareStart(2, 3), 3248);
  EXPECT_EQ(index.ShareStart(1, 4), 1200);
  Packer packer;
  index.Transfer(packer);
  Unpacker unpacker(packer.Data);
  LineIndex copy;
  copy.Transfer(unpacker);
  ASSERT_TRUE(unpacker.Ok());
  EXPECT_EQ(copy.ShareStart(2, 3), 3248);
  EXPECT_EQ(copy.OffsetOf(4000), offsets[4000]);
}

TEST(LineScan, LinesLongerThanTheReadChunk)
{
  // A 2.5 MiB line (more than two of ScanRange's 1 MiB reads) between short ones.
  const std::string text =
    "ITEM: A\nshort\n" + std::string(5 << 19, 'x') + "\nITEM: B\n" + std::string(3 << 19, 'y');
  const std::string path = WriteFile("long.txt", text);
  std::vector<LinePosition> all, marked;
  ReadAll(path, all, marked);
  for (int P : { 1, 2, 3, 8 })
  {
    FileLines lines;
    std::vector<RangeScan> ranges;
    ASSERT_TRUE(
      paraviz_test::ScanInRanges(path, static_cast<long long>(text.size()), P, lines, ranges));
    EXPECT_EQ(lines.GetNumberOfLines(), 5) << "P=" << P;
    ASSERT_EQ(lines.GetMarked().size(), 2u);
    EXPECT_EQ(lines.GetMarked()[1].Offset, all[3].Offset);
    EXPECT_EQ(lines.GetEnd(), static_cast<long long>(text.size()));
  }
}
