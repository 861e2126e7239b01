// Unit tests of the readers' VTK-free text handling (src/io/AtomText): line reading with offsets
// and CRLF, the line index and its seeks, tokens, strict numbers, key=value comments, the
// element table and the indexers' error format.
#include "AtomText.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using namespace paraviz::text;

namespace
{
/// Writes `text` (bytes as given) to a fresh file in the test's temporary directory.
std::string WriteFile(const std::string& name, const std::string& text)
{
  const std::string path = testing::TempDir() + "paraviz_atomtext_" + name;
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

Token T(const char* s)
{
  return Token{ s, std::char_traits<char>::length(s) };
}
} // namespace

TEST(AtomTextLineReader, OffsetsAndNumbersWithCRLF)
{
  const std::string path = WriteFile("crlf.txt", "ab\r\n\r\ncde\nlast");
  LineReader reader;
  ASSERT_TRUE(reader.Open(path));
  std::string line;
  ASSERT_TRUE(reader.Next(line));
  EXPECT_EQ(line, "ab");
  EXPECT_EQ(reader.GetOffset(), 0);
  EXPECT_EQ(reader.GetLineNumber(), 1);
  EXPECT_EQ(reader.GetNextOffset(), 4);
  ASSERT_TRUE(reader.Next(line));
  EXPECT_EQ(line, ""); // a blank CRLF line
  EXPECT_EQ(reader.GetOffset(), 4);
  ASSERT_TRUE(reader.Next(line));
  EXPECT_EQ(line, "cde");
  EXPECT_EQ(reader.GetOffset(), 6);
  EXPECT_EQ(reader.GetLineNumber(), 3);
  ASSERT_TRUE(reader.Next(line)); // no end of line at the end of the file
  EXPECT_EQ(line, "last");
  EXPECT_FALSE(reader.Next(line));
  // Seek back to line 3 by its offset.
  ASSERT_TRUE(reader.Seek(6, 3));
  ASSERT_TRUE(reader.Next(line));
  EXPECT_EQ(line, "cde");
  EXPECT_EQ(reader.GetLineNumber(), 3);
}

TEST(AtomTextLineReader, MissingFile)
{
  LineReader reader;
  EXPECT_FALSE(reader.Open(testing::TempDir() + "paraviz_atomtext_no_such_file"));
  std::string line;
  EXPECT_FALSE(reader.Next(line));
  EXPECT_FALSE(reader.Seek(0, 1));
}

TEST(AtomTextLineIndex, SeeksToAnyLineOfABlock)
{
  // A header line, then 2500 numbered lines (more than two strides), with CRLF line ends.
  std::string text = "header\r\n";
  const long long n = 2500;
  for (long long k = 0; k < n; ++k)
  {
    text += "line " + std::to_string(k) + "\r\n";
  }
  const std::string path = WriteFile("index.txt", text);
  LineReader reader;
  ASSERT_TRUE(reader.Open(path));
  std::string line;
  ASSERT_TRUE(reader.Next(line));
  LineIndex index;
  index.Start(reader.GetLineNumber() + 1, n);
  for (long long k = 0; k < n; ++k)
  {
    ASSERT_TRUE(reader.Next(line));
    index.Record(k, reader.GetOffset());
  }
  EXPECT_EQ(index.GetNumberOfLines(), n);
  EXPECT_EQ(index.GetFirstLine(), 2);
  for (long long k : { 0LL, 1LL, 1023LL, 1024LL, 1025LL, 2048LL, 2499LL })
  {
    LineReader seeker;
    ASSERT_TRUE(seeker.Open(path));
    ASSERT_TRUE(index.SeekTo(seeker, k)) << "line " << k;
    ASSERT_TRUE(seeker.Next(line));
    EXPECT_EQ(line, "line " + std::to_string(k));
    EXPECT_EQ(seeker.GetLineNumber(), 2 + k);
  }
  LineReader seeker;
  ASSERT_TRUE(seeker.Open(path));
  EXPECT_FALSE(index.SeekTo(seeker, -1));
  EXPECT_FALSE(index.SeekTo(seeker, 4096)); // beyond the recorded strides
}

TEST(AtomTextLineIndex, PackedForAnotherRankSeeksTheSameAndCountsBytes)
{
  std::string text;
  for (int k = 0; k < 3000; ++k)
  {
    text += "atom " + std::to_string(k) + "\n";
  }
  const std::string path = WriteFile("packed.txt", text);
  LineIndex index;
  LineReader reader;
  ASSERT_TRUE(reader.Open(path));
  index.Start(1, 3000);
  std::string line;
  for (long long k = 0; k < 3000; ++k)
  {
    ASSERT_TRUE(reader.Next(line));
    index.Record(k, reader.GetOffset());
  }
  index.SetEndOffset(reader.GetNextOffset());
  EXPECT_EQ(reader.GetBytesRead(), static_cast<long long>(text.size()));
  EXPECT_EQ(index.GetNumberOfBytes(), static_cast<long long>(text.size()));

  Packer packer;
  packer.Put(42);
  index.Transfer(packer);
  packer.Put(std::string("tail"));
  packer.Put(std::vector<std::string>{ "a", "", "bc" });
  Unpacker unpacker(packer.Data);
  int answer = 0;
  LineIndex copy;
  std::string tail;
  std::vector<std::string> words;
  unpacker.Get(answer);
  copy.Transfer(unpacker);
  unpacker.Get(tail);
  unpacker.Get(words);
  ASSERT_TRUE(unpacker.Ok());
  EXPECT_EQ(answer, 42);
  EXPECT_EQ(tail, "tail");
  EXPECT_EQ(words, (std::vector<std::string>{ "a", "", "bc" }));
  EXPECT_EQ(copy.GetNumberOfLines(), 3000);
  EXPECT_EQ(copy.GetNumberOfBytes(), index.GetNumberOfBytes());
  LineReader seeker;
  ASSERT_TRUE(seeker.Open(path));
  ASSERT_TRUE(copy.SeekTo(seeker, 2048));
  ASSERT_TRUE(seeker.Next(line));
  EXPECT_EQ(line, "atom 2048");
  EXPECT_EQ(seeker.GetBytesRead(), static_cast<long long>(line.size() + 1)); // no line skipped

  // A truncated message: Ok() turns false, nothing is read past the end.
  Unpacker shortened(packer.Data.substr(0, 10));
  LineIndex broken;
  shortened.Get(answer);
  broken.Transfer(shortened);
  EXPECT_FALSE(shortened.Ok());
}

TEST(AtomTextLineIndex, FileShorterThanIndexed)
{
  const std::string path = WriteFile("short.txt", "a\nb\n");
  LineIndex index;
  index.Start(1, 1000);
  index.Record(0, 0);
  LineReader reader;
  ASSERT_TRUE(reader.Open(path));
  EXPECT_TRUE(index.SeekTo(reader, 2)); // skips a and b, then stands at the end
  std::string line;
  EXPECT_FALSE(reader.Next(line));
  ASSERT_TRUE(reader.Open(path));
  EXPECT_FALSE(index.SeekTo(reader, 5)); // the file ends before line 5
}

TEST(AtomTextTokenize, BlanksAndTabs)
{
  std::vector<Token> tokens;
  const std::string line = " \t12  ab\t3.5e-2 ";
  ASSERT_EQ(Tokenize(line.c_str(), line.size(), tokens), 3u);
  EXPECT_EQ(tokens[0].Str(), "12");
  EXPECT_EQ(tokens[1].Str(), "ab");
  EXPECT_EQ(tokens[2].Str(), "3.5e-2");
  EXPECT_EQ(Tokenize("", 0, tokens), 0u);
  EXPECT_EQ(Tokenize(" \t ", 3, tokens), 0u);
  // Only blanks separate: a stray carriage return stays in its token.
  EXPECT_EQ(Tokenize("a\rb", 3, tokens), 1u);
  EXPECT_EQ(Split("x  y z"), (std::vector<std::string>{ "x", "y", "z" }));
}

TEST(AtomTextNumbers, Doubles)
{
  double v = 0;
  EXPECT_TRUE(ParseDouble(T("1.5"), v));
  EXPECT_EQ(v, 1.5);
  EXPECT_TRUE(ParseDouble(T("-2.5e3"), v));
  EXPECT_EQ(v, -2500.0);
  EXPECT_TRUE(ParseDouble(T("1E-2"), v));
  EXPECT_DOUBLE_EQ(v, 0.01);
  EXPECT_TRUE(ParseDouble(T("1.0D+02"), v)); // Fortran exponent
  EXPECT_EQ(v, 100.0);
  EXPECT_TRUE(ParseDouble(T("3d0"), v));
  EXPECT_EQ(v, 3.0);
  EXPECT_TRUE(ParseDouble(T("nan"), v));
  EXPECT_TRUE(std::isnan(v));
  EXPECT_TRUE(ParseDouble(std::string("42"), v));
  EXPECT_EQ(v, 42.0);
  for (const char* bad : { "", "abc", "1.5x", "1.5 ", "--1", "1e", "1e999" })
  {
    EXPECT_FALSE(ParseDouble(T(bad), v)) << "'" << bad << "'";
  }
  EXPECT_FALSE(ParseDouble(std::string(100, '1'), v)); // longer than any number
}

TEST(AtomTextNumbers, Integers)
{
  long long v = 0;
  EXPECT_TRUE(ParseInteger(T("12"), v));
  EXPECT_EQ(v, 12);
  EXPECT_TRUE(ParseInteger(T("-7"), v));
  EXPECT_EQ(v, -7);
  EXPECT_TRUE(ParseInteger(std::string("9223372036854775807"), v));
  EXPECT_EQ(v, std::numeric_limits<long long>::max());
  for (const char* bad : { "", "1.5", "1e3", "12a", "0x10", "9223372036854775808", "zero" })
  {
    EXPECT_FALSE(ParseInteger(T(bad), v)) << "'" << bad << "'";
  }
}

TEST(AtomTextNumbers, Logicals)
{
  int v = -1;
  for (const char* yes : { "T", "t", "True", "true", "TRUE", "1" })
  {
    EXPECT_TRUE(ParseLogical(T(yes), v));
    EXPECT_EQ(v, 1) << yes;
  }
  for (const char* no : { "F", "f", "False", "false", "FALSE", "0" })
  {
    EXPECT_TRUE(ParseLogical(T(no), v));
    EXPECT_EQ(v, 0) << no;
  }
  EXPECT_FALSE(ParseLogical(T("yes"), v));
  EXPECT_FALSE(ParseLogical(T("2"), v));
}

TEST(AtomTextKeyValues, ExtendedXYZComment)
{
  std::map<std::string, std::string> kv;
  std::string why;
  ASSERT_TRUE(ParseKeyValues(
    "Lattice=\"1 0 0 0 2 0 0 0 3\" Properties=species:S:1:pos:R:3 TIME=1.5 pbc='T T T' bare",
    kv, why));
  EXPECT_EQ(kv["lattice"], "1 0 0 0 2 0 0 0 3");
  EXPECT_EQ(kv["properties"], "species:S:1:pos:R:3");
  EXPECT_EQ(kv["time"], "1.5"); // keys are case-insensitive
  EXPECT_EQ(kv["pbc"], "T T T");
  ASSERT_TRUE(kv.count("bare"));
  EXPECT_EQ(kv["bare"], "");
  kv.clear();
  EXPECT_FALSE(ParseKeyValues("Lattice=\"1 0 0", kv, why));
  EXPECT_EQ(why, "unterminated quote in the value of 'Lattice'");
}

TEST(AtomTextMessages, QuoteAndOrdinal)
{
  EXPECT_EQ(Quote("abc", 3), "'abc'");
  const std::string longLine(100, 'x');
  EXPECT_EQ(Quote(longLine.c_str(), longLine.size()), "'" + std::string(80, 'x') + "...'");
  const char* expected[] = { "1st", "2nd", "3rd", "4th" };
  for (size_t i = 0; i < 4; ++i)
  {
    EXPECT_EQ(Ordinal(i), expected[i]);
  }
  EXPECT_EQ(Ordinal(10), "11th");
  EXPECT_EQ(Ordinal(11), "12th");
  EXPECT_EQ(Ordinal(12), "13th");
  EXPECT_EQ(Ordinal(20), "21st");
  EXPECT_EQ(Ordinal(111), "112th");
}

TEST(AtomTextMessages, FirstNonBlankLine)
{
  std::string line;
  EXPECT_TRUE(FirstNonBlankLine(WriteFile("blank.txt", "\n  \t\r\n ITEM: TIMESTEP\n"), line));
  EXPECT_EQ(line, " ITEM: TIMESTEP");
  EXPECT_FALSE(FirstNonBlankLine(WriteFile("empty.txt", " \n\n"), line));
  EXPECT_FALSE(FirstNonBlankLine(testing::TempDir() + "paraviz_atomtext_missing", line));
}

namespace
{
/// A minimal indexer on FileScan: counts the atom lines after a count line.
class CountScan : public FileScan
{
public:
  CountScan(const std::string& file, std::string& error)
    : FileScan(file, error)
  {
  }
  bool Run(LineIndex& index)
  {
    if (!this->Open() || !this->Reader.Next(this->Line))
    {
      return false;
    }
    long long n = 0;
    if (!ParseInteger(this->Line, n))
    {
      return this->Fail(this->Reader.GetLineNumber(), "expected a count, found " + this->Found());
    }
    index.Start(2, n);
    const char* text;
    size_t length;
    for (long long k = 0; k < n; ++k)
    {
      if (!this->NextAtomLine(index, k, "count at line 1", text, length))
      {
        return false;
      }
    }
    return true;
  }
};
} // namespace

TEST(AtomTextFileScan, ErrorsNameFileAndLine)
{
  LineIndex index;
  std::string error;
  const std::string good = WriteFile("scan_good.txt", "2\na\nb\n");
  EXPECT_TRUE(CountScan(good, error).Run(index));
  EXPECT_EQ(index.GetNumberOfLines(), 2);

  const std::string truncated = WriteFile("scan_short.txt", "3\na\n");
  EXPECT_FALSE(CountScan(truncated, error).Run(index));
  EXPECT_EQ(error, truncated + ":3: unexpected end of file after 1 of 3 atom lines (count at line 1)");

  const std::string bad = WriteFile("scan_bad.txt", "three\n");
  EXPECT_FALSE(CountScan(bad, error).Run(index));
  EXPECT_EQ(error, bad + ":1: expected a count, found 'three'");

  const std::string missing = testing::TempDir() + "paraviz_atomtext_none";
  EXPECT_FALSE(CountScan(missing, error).Run(index));
  EXPECT_EQ(error, "cannot open '" + missing + "'");
}

TEST(AtomTextElements, TableAndLookups)
{
  const std::vector<Element>& table = Elements();
  ASSERT_EQ(table.size(), 92u);
  for (size_t i = 0; i < table.size(); ++i)
  {
    EXPECT_EQ(table[i].AtomicNumber, static_cast<int>(i + 1));
    EXPECT_EQ(AtomicNumber(table[i].Symbol), table[i].AtomicNumber) << table[i].Symbol;
    EXPECT_STREQ(ElementSymbol(table[i].AtomicNumber), table[i].Symbol);
  }
  EXPECT_EQ(AtomicNumber("H"), 1);
  EXPECT_EQ(AtomicNumber("O"), 8);
  EXPECT_EQ(AtomicNumber("Al"), 13);
  EXPECT_EQ(AtomicNumber("Fe"), 26);
  EXPECT_EQ(AtomicNumber("U"), 92);
  EXPECT_EQ(AtomicNumber("AL"), 13); // case-insensitive
  EXPECT_EQ(AtomicNumber("al"), 13);
  for (const char* unknown : { "", "X", "Xx", "Np", "Alu", "Al ", "1" })
  {
    EXPECT_EQ(AtomicNumber(unknown), 0) << "'" << unknown << "'";
  }
  EXPECT_EQ(ElementSymbol(0), nullptr);
  EXPECT_EQ(ElementSymbol(93), nullptr);
}
