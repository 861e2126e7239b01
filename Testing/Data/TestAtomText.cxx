// Unit tests of the readers' VTK-free text handling (src/io/AtomText): line reading with offsets
// and CRLF, the line index and its seeks, tokens, strict numbers, key=value comments, the
// element table with its covalent radii, the indexers' error format, and the atom radius rules
// (src/io/AtomRadius: the TypeElements / TypeRadii maps, their refusals, the precedence), and
// gzip-compressed text read and sought as its text (src/io/GzipStream).
#include "AtomRadius.h"
#include "AtomText.h"
#include "Elements.h"
#include "GzipStream.h"
#include "TextTestFiles.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace paraviz::text;

namespace
{
std::string WriteFile(const std::string& name, const std::string& text)
{
  return paraviz_test::WriteTextFile("atomtext_" + name, text);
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
  // Forms only the strtod path takes: a leading '+', hexadecimal.
  EXPECT_TRUE(ParseDouble(T("+1.25"), v));
  EXPECT_EQ(v, 1.25);
  EXPECT_TRUE(ParseDouble(T("0x10"), v));
  EXPECT_EQ(v, 16.0);
  // A subnormal is a number (strtod alone flagged it as out of range); below it, out of range.
  EXPECT_TRUE(ParseDouble(T("1e-310"), v));
  EXPECT_EQ(v, std::strtod("1e-310", nullptr));
  EXPECT_FALSE(ParseDouble(T("1e-400"), v));
  EXPECT_FALSE(ParseDouble(T("-1e999"), v));
}

TEST(AtomTextNumbers, DoublesAreStrtodsValues)
{
  // The fast path (std::from_chars) gives the bit-identical double strtod gives, for the forms
  // dump writers print: fixed with few digits, %g, %.17g round trips, %e with signs.
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  const char* const formats[] = { "%.3f", "%.4f", "%g", "%.17g", "%e", "%.8E" };
  char text[64];
  for (int k = 0; k < 20000; ++k)
  {
    const double x = mantissa(random) * std::pow(10.0, exponent(random));
    const int n = std::snprintf(text, sizeof(text), formats[k % 6], x);
    double v = 0;
    ASSERT_TRUE(ParseDouble(Token{ text, static_cast<size_t>(n) }, v)) << text;
    const double expected = std::strtod(text, nullptr);
    EXPECT_EQ(std::memcmp(&v, &expected, sizeof(v)), 0) << text;
  }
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
  EXPECT_TRUE(ParseInteger(std::string("-9223372036854775808"), v));
  EXPECT_EQ(v, std::numeric_limits<long long>::min());
  EXPECT_TRUE(ParseInteger(T("+5"), v)); // strtoll's form
  EXPECT_EQ(v, 5);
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
    "Lattice=\"1 0 0 0 2 0 0 0 3\" Properties=species:S:1:pos:R:3 TIME=1.5 pbc='T T T' bare", kv,
    why));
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
  EXPECT_EQ(Quote(longLine.c_str(), longLine.size()), "'" + std::string(40, 'x') + "...'");
  // Binary bytes as \xNN (a NUL would end the message, control codes reach the terminal).
  const char binary[] = { 'a', 0, '\x1b', '\xff', 'b' };
  EXPECT_EQ(Quote(binary, 5), "'a\\x00\\x1b\\xffb'");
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
  EXPECT_EQ(error,
            truncated + ":3: unexpected end of file after 1 of 3 atom lines (count at line 1)");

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

TEST(AtomTextElements, CovalentRadii)
{
  // Cordero et al. 2008, single bond (C sp3; Mn, Fe, Co low spin).
  EXPECT_DOUBLE_EQ(CovalentRadius(1), 0.31);
  EXPECT_DOUBLE_EQ(CovalentRadius(6), 0.76);
  EXPECT_DOUBLE_EQ(CovalentRadius(8), 0.66);
  EXPECT_DOUBLE_EQ(CovalentRadius(13), 1.21);
  EXPECT_DOUBLE_EQ(CovalentRadius(26), 1.32);
  EXPECT_DOUBLE_EQ(CovalentRadius(46), 1.39);
  EXPECT_DOUBLE_EQ(CovalentRadius(87), 2.60);
  EXPECT_DOUBLE_EQ(CovalentRadius(92), 1.96);
  EXPECT_EQ(CovalentRadius(0), 0.0);
  EXPECT_EQ(CovalentRadius(93), 0.0);
  for (const Element& e : Elements())
  {
    EXPECT_GT(e.CovalentRadius, 0.25) << e.Symbol;
    EXPECT_LT(e.CovalentRadius, 2.7) << e.Symbol;
  }
}

namespace
{
using paraviz::radius::Atom;
using paraviz::radius::DefaultRadius;
using paraviz::radius::Rules;

Atom Typed(long long type, int z = 0)
{
  Atom a;
  a.HasType = true;
  a.Type = type;
  a.AtomicNumber = z;
  return a;
}

/// Parses and expects success.
Rules Parsed(const std::string& elements, const std::string& radii, double scale = 1.0)
{
  Rules rules;
  std::string error;
  EXPECT_TRUE(rules.Parse(elements, radii, scale, error)) << error;
  EXPECT_EQ(error, "");
  return rules;
}

/// Parses and expects a refusal whose message holds every one of `parts`.
void ExpectRefused(const std::string& elements, const std::string& radii, double scale,
                   const std::vector<std::string>& parts)
{
  Rules rules = Parsed("1:Al", "");
  std::string error;
  EXPECT_FALSE(rules.Parse(elements, radii, scale, error))
    << "'" << elements << "' '" << radii << "' " << scale;
  for (const std::string& part : parts)
  {
    EXPECT_NE(error.find(part), std::string::npos) << "'" << part << "' not in: " << error;
  }
  // A refused parse leaves the rules as they were.
  EXPECT_EQ(rules.GetTypeElements().size(), 1u);
  EXPECT_EQ(rules.GetTypeElements().at(1), 13);
}
} // namespace

TEST(AtomRadius, ParsesTheMaps)
{
  Rules r = Parsed("1:Al 2:O", "");
  EXPECT_EQ(r.GetTypeElements(), (std::map<long long, int>{ { 1, 13 }, { 2, 8 } }));
  // Commas, semicolons, blanks around ':', case-insensitive symbols.
  r = Parsed(" 1 : al, 2:O;3:fe\t", "O:0.7, 1: 1.2 ;2:7e-1");
  EXPECT_EQ(r.GetTypeElements(), (std::map<long long, int>{ { 1, 13 }, { 2, 8 }, { 3, 26 } }));
  EXPECT_EQ(r.GetTypeRadii(), (std::map<long long, double>{ { 1, 1.2 }, { 2, 0.7 } }));
  EXPECT_EQ(r.GetElementRadii(), (std::map<int, double>{ { 8, 0.7 } }));
  r = Parsed("", "", 2.5);
  EXPECT_TRUE(r.GetTypeElements().empty());
  EXPECT_FALSE(r.HasTypeMap());
  EXPECT_EQ(r.GetScale(), 2.5);
  EXPECT_TRUE(Parsed("", "2:0.5").HasTypeMap());
  EXPECT_FALSE(Parsed("", "O:0.5").HasTypeMap());
}

TEST(AtomRadius, RefusesWhatItCannotRead)
{
  ExpectRefused("1:Xx", "", 1, { "TypeElements", "'1:Xx'", "'Xx' is not an element symbol" });
  ExpectRefused("a:Al", "", 1, { "TypeElements", "'a:Al'", "'a' is not an atom type" });
  ExpectRefused("1:Al 2", "", 1, { "TypeElements", "'2'", "not one key:value pair" });
  ExpectRefused("1:Al:O", "", 1, { "TypeElements", "'1:Al:O'" });
  ExpectRefused("1:Al 1:O", "", 1, { "TypeElements", "'1:O'", "twice" });
  ExpectRefused("", "1:0", 1, { "TypeRadii", "'1:0'", "not a positive radius" });
  ExpectRefused("", "1:-0.5", 1, { "TypeRadii", "'1:-0.5'", "not a positive radius" });
  ExpectRefused("", "O:nan", 1, { "TypeRadii", "'O:nan'", "not a positive radius" });
  ExpectRefused("", "O:inf", 1, { "TypeRadii", "'O:inf'" });
  ExpectRefused("", "1:big", 1, { "TypeRadii", "'1:big'" });
  ExpectRefused("", "a:0.7", 1, { "TypeRadii", "'a:0.7'", "neither an atom type" });
  ExpectRefused("", "O:0.7 o:0.8", 1, { "TypeRadii", "'o:0.8'", "twice" });
  ExpectRefused("", "", 0, { "RadiusScale", "not a positive number" });
  ExpectRefused("", "", -1, { "RadiusScale" });
  ExpectRefused("", "", std::nan(""), { "RadiusScale" });
}

TEST(AtomRadius, Precedence)
{
  const Rules r = Parsed("1:Al 2:O 4:Fe", "1:0.9 Fe:2.0", 2.0);
  bool known = false;
  // 1. The type's entry, over the element column and the file radius.
  Atom a = Typed(1, 8);
  a.HasFileRadius = true;
  a.FileRadius = 5.0;
  EXPECT_DOUBLE_EQ(r.Radius(a, &known), 1.8);
  EXPECT_TRUE(known);
  // 2. The file's radius column, over the element.
  a = Typed(2, 8);
  a.HasFileRadius = true;
  a.FileRadius = 0.25;
  EXPECT_DOUBLE_EQ(r.Radius(a), 0.5);
  // 3. The element: the file's atomic number wins over TypeElements (type 2 is O).
  EXPECT_DOUBLE_EQ(r.Radius(Typed(2, 13)), 2 * 1.21);
  EXPECT_DOUBLE_EQ(r.Radius(Typed(2)), 2 * 0.66);
  EXPECT_DOUBLE_EQ(r.Radius(Typed(4)), 2 * 2.0); // Fe by symbol
  Atom untyped;
  untyped.AtomicNumber = 26;
  EXPECT_DOUBLE_EQ(r.Radius(untyped), 2 * 2.0);
  // 4. Nothing known: the default radius, and `known` says so.
  EXPECT_DOUBLE_EQ(r.Radius(Typed(3), &known), 2 * DefaultRadius);
  EXPECT_FALSE(known);
  EXPECT_DOUBLE_EQ(r.Radius(Atom(), &known), 2 * DefaultRadius);
  EXPECT_FALSE(known);
  // Without any rule: the covalent radius of the file's element, else 1.
  const Rules none = Parsed("", "");
  EXPECT_DOUBLE_EQ(none.Radius(Typed(1, 13)), 1.21);
  EXPECT_DOUBLE_EQ(none.Radius(Typed(1)), DefaultRadius);
}

TEST(AtomRadius, MissingTypesWarning)
{
  EXPECT_EQ(paraviz::radius::MissingTypesWarning({}, 1.0), "");
  const std::string one = paraviz::radius::MissingTypesWarning({ 3 }, 1.0);
  EXPECT_NE(one.find("type 3 has no element in TypeElements"), std::string::npos) << one;
  const std::string two = paraviz::radius::MissingTypesWarning({ 5, 3 }, 0.5);
  EXPECT_NE(two.find("types 3 5 have"), std::string::npos) << two;
  EXPECT_NE(two.find("radius 0.5"), std::string::npos) << two;
}

TEST(AtomTextSniffing, XYZTextOrNot)
{
  // XYZ text: plain, extended, numeric species, CRLF, leading blank lines, an empty frame.
  EXPECT_TRUE(LooksLikeXYZ("3\ncomment\nAl 0 0 0\nO 1 0 0\nO 0 1 0\n"));
  EXPECT_TRUE(LooksLikeXYZ("2\r\n\r\nC 0.0 0.0 0.0\r\nH 1.09 0 0\r\n"));
  EXPECT_TRUE(LooksLikeXYZ("\n  \n1\nwater\n8 0 0 0\n"));
  EXPECT_TRUE(LooksLikeXYZ("0\nempty frame\n"));
  EXPECT_TRUE(
    LooksLikeXYZ("1\nLattice=\"1 0 0 0 1 0 0 0 1\" Properties=pos:R:3:species:S:1\n0 0 0 Al\n"));
  EXPECT_TRUE(LooksLikeXYZ("2\n10 10 10\nAl 0 0 0\nO 1 1 1\n")); // species not a number
  // Not XYZ: binary, a count that is not one integer, no atom line, bad atom lines.
  EXPECT_FALSE(LooksLikeXYZ(std::string("\x01\x00\x00\x00\x03\x00\x00\x00", 8)));
  EXPECT_FALSE(LooksLikeXYZ(""));
  EXPECT_FALSE(LooksLikeXYZ("3 3 3\n0 1 2 0 1 2 0 1 2\n")); // PLOT3D single grid
  EXPECT_FALSE(LooksLikeXYZ("-1\ncomment\nAl 0 0 0\n"));
  EXPECT_FALSE(LooksLikeXYZ("2\ncomment\n"));
  EXPECT_FALSE(LooksLikeXYZ("2\ncomment\nAl 0 0\n"));
  EXPECT_FALSE(LooksLikeXYZ("2\ncomment\nAl zero 0 0\n"));
  // PLOT3D ASCII multi-grid files: grid count, dimensions, numbers.
  EXPECT_FALSE(LooksLikeXYZ("1\n2 2 2\n0.0 1.0 0.0 1.0 0.0 1.0 0.0 1.0\n"));
  EXPECT_FALSE(LooksLikeXYZ("2\n2 2 1 3 2 1\n0 1 0 1 0 1 2 0 1 2\n"));
  EXPECT_FALSE(LooksLikeXYZ("2\n2 2 1\n3 2 1\n0 1 0 1\n"));
  EXPECT_FALSE(LooksLikeXYZ("1\n4 3\n0 1 2 3 0 1 2 3 0 1 2 3\n")); // 2D
}

TEST(AtomTextSniffing, ReadHead)
{
  const std::string path = WriteFile("head.txt", "0123456789");
  std::string head;
  ASSERT_TRUE(ReadHead(path, 4, head));
  EXPECT_EQ(head, "0123");
  ASSERT_TRUE(ReadHead(path, 100, head));
  EXPECT_EQ(head, "0123456789");
  EXPECT_FALSE(ReadHead(path + ".missing", 4, head));
}

namespace
{
/// Writes `text` gzip-compressed to `name` (in the test's temporary directory), as `members`
/// concatenated gzip members (gzip's own way of appending).
std::string WriteGzip(const std::string& name, const std::string& text, int members = 1)
{
  const std::string path = testing::TempDir() + "paraviz_atomtext_" + name;
  std::remove(path.c_str());
  const size_t part = text.size() / members + 1;
  for (int m = 0; m < members; ++m)
  {
    gzFile out = gzopen(path.c_str(), "ab6");
    const std::string piece = text.substr(std::min(text.size(), m * part), part);
    gzwrite(out, piece.data(), static_cast<unsigned>(piece.size()));
    gzclose(out);
  }
  return path;
}

/// Line i of NumberedLines (without its end of line).
std::string NumberedLine(long long i)
{
  return std::to_string(i) + " " +
    std::string(static_cast<size_t>(i * 7919 % 53), static_cast<char>('a' + i % 26));
}

/// A text of `lines` numbered lines of different lengths (about 30 bytes each).
std::string NumberedLines(long long lines)
{
  std::string text;
  for (long long i = 0; i < lines; ++i)
  {
    text += NumberedLine(i) + "\n";
  }
  return text;
}

/// Every line of `path` with its offset, read by a LineReader.
std::vector<std::pair<long long, std::string>> AllLines(LineReader& reader, const std::string& path)
{
  std::vector<std::pair<long long, std::string>> lines;
  EXPECT_TRUE(reader.Open(path));
  std::string line;
  while (reader.Next(line))
  {
    lines.emplace_back(reader.GetOffset(), line);
  }
  return lines;
}
} // namespace

// A gzip file reads as its text: the same lines at the same offsets (of the text) as the plain
// file, with access points about every GzipIndex::Span bytes recorded on the way.
TEST(AtomTextGzip, ReadsAsItsText)
{
  const std::string text = NumberedLines(400000); // about 12 MB: two or three access points
  const std::string plain = WriteFile("numbers.txt", text);
  const std::string gz = WriteGzip("numbers.txt.gz", text);
  EXPECT_TRUE(IsGzipFile(gz));
  EXPECT_FALSE(IsGzipFile(plain));
  LineReader a, b;
  const auto expected = AllLines(a, plain);
  const auto got = AllLines(b, gz);
  ASSERT_EQ(got.size(), expected.size());
  EXPECT_TRUE(got == expected);
  EXPECT_EQ(a.GetGzipIndex(), nullptr);
  ASSERT_NE(b.GetGzipIndex(), nullptr);
  // One access point at the first deflate block boundary Span or more after the last one.
  const long long spans = static_cast<long long>(text.size()) / GzipIndex::Span;
  const long long points = static_cast<long long>(b.GetGzipIndex()->Points.size());
  EXPECT_TRUE(points >= spans - 1 && points <= spans) << points << " access points";
  for (const GzipAccessPoint& point : b.GetGzipIndex()->Points)
  {
    EXPECT_EQ(point.Window.size(), 32768u);
  }
  std::string head;
  ASSERT_TRUE(ReadHead(gz, 100, head));
  EXPECT_EQ(head, text.substr(0, 100));
}

// Another reader with the first one's access points (as another rank gets them) seeks to any
// line, before, between and after the access points, backwards too, and reads what the plain
// file holds there; several concatenated members read as one text.
TEST(AtomTextGzip, SeeksThroughAccessPoints)
{
  const std::string text = NumberedLines(400000);
  for (int members : { 1, 3 })
  {
    const std::string gz = WriteGzip("seek" + std::to_string(members) + ".txt.gz", text, members);
    LineReader first;
    const auto lines = AllLines(first, gz);
    ASSERT_EQ(lines.size(), 400000u);
    // The index travels as bytes.
    Packer p;
    first.GetGzipIndex()->Transfer(p);
    auto index = std::make_shared<GzipIndex>();
    Unpacker u(p.Data);
    index->Transfer(u);
    ASSERT_TRUE(u.Ok());
    ASSERT_EQ(index->Points.size(), first.GetGzipIndex()->Points.size());
    LineReader other;
    other.UseGzipIndex(index);
    ASSERT_TRUE(other.Open(gz));
    for (size_t k : { 399999u, 7u, 250000u, 150000u, 150001u, 0u, 333333u, 100000u })
    {
      ASSERT_TRUE(other.Seek(lines[k].first, static_cast<long long>(k) + 1)) << k;
      std::string line;
      ASSERT_TRUE(other.Next(line)) << k;
      EXPECT_EQ(line, lines[k].second) << "line " << k << " of " << members << " member(s)";
      EXPECT_EQ(other.GetOffset(), lines[k].first);
    }
  }
}

// A gzip file cut inside its compressed data (a crash while compressing) reads up to the cut.
TEST(AtomTextGzip, CutFileReadsUpToTheCut)
{
  const std::string text = NumberedLines(20000);
  const std::string gz = WriteGzip("cut.txt.gz", text);
  std::ifstream in(gz, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = WriteFile("cut.txt.gz.part", bytes.substr(0, bytes.size() / 2));
  LineReader reader;
  const auto lines = AllLines(reader, cut);
  ASSERT_GT(lines.size(), 100u);
  EXPECT_LT(lines.size(), 20000u);
  for (size_t k = 0; k + 1 < lines.size(); ++k)
  {
    ASSERT_EQ(lines[k].second, NumberedLine(static_cast<long long>(k)));
  }
}
