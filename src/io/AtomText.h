// ParaViz: the text handling of the atom readers, free of VTK and MPI (namespace paraviz::text).
//
// - LineReader: buffered line reading with byte offsets and 1-based line numbers, so an index can
//   remember where lines start and an error can name its line (LF and CRLF line ends).
// - LineIndex: the byte offset of every Stride-th line of a block, to seek to any line of it.
// - Tokenize / Split: blank-separated tokens (space, tab).
// - ParseDouble / ParseInteger / ParseLogical: strict whole-token parsing.
// - ParseKeyValues: the key=value pairs of an extended XYZ comment line.
// - Quote / Ordinal / FirstNonBlankLine: the pieces of error messages and file sniffing.
// - The element table: symbol <-> atomic number.
//
// Used by the VTK readers in VTKModule/IO; unit tests in Testing/Data/TestAtomText.cxx.
#ifndef paraviz_AtomText_h
#define paraviz_AtomText_h

#include <cstddef>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace paraviz
{
namespace text
{

/**
 * Reads a text file line by line. Next() returns each line without its end-of-line characters
 * (any trailing '\n' and '\r'); GetOffset() / GetLineNumber() say where that line starts (byte
 * offset, 1-based number), GetNextOffset() where the next one starts.
 */
class LineReader
{
public:
  LineReader() = default;
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;
  ~LineReader();

  /// Opens `name` (closing any open file). False when it cannot be opened.
  bool Open(const std::string& name);
  void Close();
  /// Positions the reader so that the next line read starts at `offset` and is numbered `line`.
  bool Seek(long long offset, long long line);
  /// Reads the next line; `text` stays valid until the next call. False at end of file.
  bool Next(const char*& text, size_t& length);
  bool Next(std::string& line);

  long long GetOffset() const { return this->Offset; }
  long long GetLineNumber() const { return this->LineNumber; }
  long long GetNextOffset() const { return this->NextOffset; }

private:
  FILE* File = nullptr;
  char* Buffer = nullptr;
  size_t Capacity = 0;
  long long Offset = 0;
  long long NextOffset = 0;
  long long LineNumber = 0;
};

/**
 * Where the lines of a block (e.g. the atom lines of one time step) are: their count, the number
 * of the first one, and the byte offset of lines 0, Stride, 2*Stride, ... Built while indexing
 * (Start, then Record for every line in order); SeekTo then positions a LineReader on any line of
 * the block with one seek and fewer than Stride reads.
 */
class LineIndex
{
public:
  static constexpr long long Stride = 1024;

  /// Starts the index of `numberOfLines` lines, the first of which is numbered `firstLine`.
  void Start(long long firstLine, long long numberOfLines);
  /// Records line k (0-based within the block) starting at byte `offset`; call for k = 0, 1, ...
  void Record(long long k, long long offset);

  long long GetNumberOfLines() const { return this->NumberOfLines; }
  long long GetFirstLine() const { return this->FirstLine; }

  /// Makes line k of the block the next line `reader` reads. False when the seek fails or the
  /// file ends before line k (it changed since it was indexed).
  bool SeekTo(LineReader& reader, long long k) const;

private:
  long long FirstLine = 0;
  long long NumberOfLines = 0;
  std::vector<long long> Offsets;
};

/// A token: pointer into the line and its length.
struct Token
{
  const char* Begin;
  size_t Length;
  std::string Str() const { return std::string(this->Begin, this->Length); }
};

/// Splits `text` on blanks (space, tab) into `tokens`. Returns the number of tokens.
size_t Tokenize(const char* text, size_t length, std::vector<Token>& tokens);
/// The blank-separated words of `line`.
std::vector<std::string> Split(const std::string& line);

/// Whole-token floating-point parse (scientific notation, Fortran 'D' exponents); false on
/// trailing characters, an empty token or overflow.
bool ParseDouble(const Token& t, double& value);
bool ParseDouble(const std::string& s, double& value);
/// Whole-token base-10 integer parse; false on trailing characters, an empty token or overflow.
bool ParseInteger(const Token& t, long long& value);
bool ParseInteger(const std::string& s, long long& value);
/// Extended XYZ logical: T t True true TRUE 1 -> 1, F f False false FALSE 0 -> 0.
bool ParseLogical(const Token& t, int& value);

/**
 * The key=value pairs of `line` (values optionally in double or single quotes; a bare key has
 * an empty value). Keys are lower-cased (extended XYZ keys are case-insensitive); a later key
 * replaces an earlier one. False with `why` set on an unterminated quote.
 */
bool ParseKeyValues(const std::string& line,
  std::map<std::string, std::string>& values,
  std::string& why);

/**
 * The state of one indexing pass over a text file, for the readers' indexers to derive from:
 * the file name, a LineReader on it, the current line and its tokens, and the error that Fail
 * writes as "file:line: what".
 */
class FileScan
{
public:
  FileScan(const std::string& file, std::string& error);

  /// Opens the file; false with the error "cannot open 'file'".
  bool Open();
  /// Sets the error to "file:line: what"; returns false.
  bool Fail(long long line, const std::string& what);
  /// As Fail, for input that ends too early: also sets Truncated.
  bool FailAtEnd(long long line, const std::string& what);
  /**
   * After a failure: when the file ended inside the last step (Truncated) and `completeSteps`
   * steps before it are whole, moves the error into `warning` (the incomplete step is left out)
   * and returns true. Otherwise false, the error kept.
   */
  bool DropIncompleteEnd(size_t completeSteps, std::string& warning);
  /// The current line, quoted for an error message.
  std::string Found() const;
  /**
   * Reads line k of the block of lines that `index` describes into `text` / `length` and records
   * its offset. False at end of file, with the error "unexpected end of file after k of N atom
   * lines (<context>)" (Truncated).
   */
  bool NextAtomLine(LineIndex& index,
    long long k,
    const std::string& context,
    const char*& text,
    size_t& length);

protected:
  const std::string& File;
  std::string& Error;
  LineReader Reader;
  std::string Line;
  std::vector<Token> Tokens;
  /// The last failure was the end of the file inside a step.
  bool Truncated = false;
};

/// `text` in single quotes for an error message, cut to 80 characters ("...").
std::string Quote(const char* text, size_t length);
/// "1st", "2nd", "3rd", "4th", ..., "11th", "12th", "13th", "21st" for index i = 0, 1, ...
std::string Ordinal(size_t i);
/// The first line of `file` that holds more than blanks. False when there is none or the file
/// cannot be opened.
bool FirstNonBlankLine(const std::string& file, std::string& line);

/// One chemical element.
struct Element
{
  const char* Symbol;
  int AtomicNumber;
};
/// The elements H (1) to U (92), in order of atomic number.
const std::vector<Element>& Elements();
/// Atomic number of an element symbol (case-insensitive); 0 when it is not an element.
int AtomicNumber(const std::string& symbol);
/// Symbol of atomic number z; nullptr when z is not in the table.
const char* ElementSymbol(int z);

} // namespace text
} // namespace paraviz

#endif
