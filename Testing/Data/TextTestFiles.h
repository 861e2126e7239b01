// ParaViz: what the text unit tests (TestAtomText, TestLineScan, TestLAMMPSDump, TestXYZIndex)
// share: writing a test file, reading one line of a block through its index, scanning a file in
// ranges as the ranks would.
#ifndef paraviz_TextTestFiles_h
#define paraviz_TextTestFiles_h

#include "AtomText.h"
#include "LineScan.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace paraviz_test
{
/// Writes `text` (bytes as given) to a fresh file "paraviz_<name>" in the test's temporary
/// directory; returns its path.
inline std::string WriteTextFile(const std::string& name, const std::string& text)
{
  const std::string path = testing::TempDir() + "paraviz_" + name;
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

/// Line k of the block that `index` describes in `path`, as "number: text" ("(none)" when the
/// seek or the read fails).
inline std::string LineThroughIndex(const std::string& path, const paraviz::text::LineIndex& index,
                                    long long k)
{
  paraviz::text::LineReader reader;
  std::string line;
  if (!reader.Open(path) || !index.SeekTo(reader, k) || !reader.Next(line))
  {
    return "(none)";
  }
  return std::to_string(reader.GetLineNumber()) + ": " + line;
}
/// Scans `path` (`size` bytes) for `ITEM:` lines in the P ranges of P ranks (RangeOfRank, each
/// scan expected to succeed) into `ranges`, and joins them into `lines`; false when Join refuses.
inline bool ScanInRanges(const std::string& path, long long size, int P,
                         paraviz::text::FileLines& lines,
                         std::vector<paraviz::text::RangeScan>& ranges)
{
  ranges.assign(P, paraviz::text::RangeScan());
  for (int r = 0; r < P; ++r)
  {
    long long begin, end;
    paraviz::text::RangeOfRank(size, r, P, begin, end);
    std::string error;
    EXPECT_TRUE(paraviz::text::ScanRange(path, begin, end, "ITEM:", ranges[r], error)) << error;
  }
  std::string why;
  return lines.Join(ranges, why);
}
} // namespace paraviz_test

#endif
