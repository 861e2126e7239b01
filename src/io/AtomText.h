// ParaViz: the text handling of the atom readers, free of VTK and MPI (namespace paraviz::text).
//
// - LineReader: buffered line reading with byte offsets and 1-based line numbers, so an index can
//   remember where lines start and an error can name its line (LF and CRLF line ends).
// - LineIndex: the byte offsets of lines of a block at most Stride apart, to seek to any line
//   of it and to split it among ranks.
// - Tokenize / Split: blank-separated tokens (space, tab).
// - ParseDouble / ParseInteger / ParseLogical: strict whole-token parsing.
// - ParseKeyValues: the key=value pairs of an extended XYZ comment line.
// - Quote / Ordinal / FirstNonBlankLine / ReadHead / LooksLikeXYZ: the pieces of error messages
//   and file sniffing.
// - FileScan / IndexMessages: the base of the formats' index passes (LAMMPSDump.h, XYZIndex.h).
// The element table is Elements.h, the ranks' scan of a file LineScan.h.
//
// Used by the VTK readers in VTKModule/IO; unit tests in Testing/Data/TestAtomText.cxx.
#ifndef paraviz_AtomText_h
#define paraviz_AtomText_h

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace paraviz
{
namespace text
{
class GzipIndex;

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

  /**
   * Opens `name` (closing any open file). False when it cannot be opened. A gzip file is read
   * as its uncompressed text (offsets and seeks too: GzipStream.h), through the access points
   * of UseGzipIndex's index (a new, empty one when none was given), which the read fills.
   */
  bool Open(const std::string& name);
  /// The access points to use for the next gzip file opened (another rank's index pass).
  void UseGzipIndex(const std::shared_ptr<GzipIndex>& index) { this->Gzip = index; }
  /// The access points of the open file when it is gzip-compressed, else null.
  std::shared_ptr<GzipIndex> GetGzipIndex() const
  {
    return this->Compressed ? this->Gzip : nullptr;
  }
  void Close();
  /// Positions the reader so that the next line read starts at `offset` and is numbered `line`.
  bool Seek(long long offset, long long line);
  /// Reads the next line; `text` stays valid until the next call. False at end of file.
  bool Next(const char*& text, size_t& length);
  bool Next(std::string& line);
  /**
   * With `stop` on, a line that holds a NUL byte ends the file for Next (a crash or a full disk
   * leaves preallocated NUL bytes after the last complete write); GetNulOffset() then says at
   * which byte the first NUL is (-1 while none was met) and GetNulLine() the number of its line.
   * Seek starts reading again.
   */
  void SetStopAtNul(bool stop) { this->StopAtNul = stop; }
  long long GetNulOffset() const { return this->NulOffset; }
  long long GetNulLine() const { return this->NulLine; }
  /// While `*cancel` is true (a read-ahead that is no longer wanted: ReadAhead.h), Next returns
  /// false as at the end of the file. Null (the default): never.
  void SetCancel(const std::atomic<bool>* cancel) { this->Cancel = cancel; }

  long long GetOffset() const { return this->Offset; }
  long long GetLineNumber() const { return this->LineNumber; }
  long long GetNextOffset() const { return this->NextOffset; }
  /// Bytes of the lines read since Open (end-of-line characters included).
  long long GetBytesRead() const { return this->BytesRead; }

private:
  FILE* File = nullptr;
  char* Buffer = nullptr;
  size_t Capacity = 0;
  long long Offset = 0;
  long long NextOffset = 0;
  long long LineNumber = 0;
  long long BytesRead = 0;
  bool StopAtNul = false;
  bool AtNul = false;
  bool Compressed = false;
  std::shared_ptr<GzipIndex> Gzip;
  const std::atomic<bool>* Cancel = nullptr;
  long long NulOffset = -1;
  long long NulLine = 0;
};

/// Appends values to a byte string (one rank's index, to broadcast): trivially copyable values,
/// strings and vectors of either. Read back in the same order with Unpacker. Io is Put of each
/// value in turn, so that one template `Transfer(archive, object)` can both pack (Packer) and
/// unpack (Unpacker).
class Packer
{
public:
  template <typename... T>
  void Io(const T&... v)
  {
    (this->Put(v), ...);
  }
  template <typename T>
  void Put(const T& v)
  {
    static_assert(std::is_trivially_copyable<T>::value, "Put: plain values only");
    this->Data.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void Put(const std::string& s)
  {
    this->Put(static_cast<unsigned long long>(s.size()));
    this->Data.append(s);
  }
  template <typename T>
  void Put(const std::vector<T>& v)
  {
    this->Put(static_cast<unsigned long long>(v.size()));
    for (const T& x : v)
    {
      this->Put(x);
    }
  }
  std::string Data;
};

/// Reads what a Packer wrote; Ok() turns false (and values stay as they were) past the end.
class Unpacker
{
public:
  explicit Unpacker(const std::string& data)
    : Data(data)
  {
  }
  template <typename... T>
  void Io(T&... v)
  {
    (this->Get(v), ...);
  }
  template <typename T>
  void Get(T& v)
  {
    static_assert(std::is_trivially_copyable<T>::value, "Get: plain values only");
    if (this->Take(sizeof(T)))
    {
      std::memcpy(&v, this->Data.data() + this->Position - sizeof(T), sizeof(T));
    }
  }
  void Get(std::string& s)
  {
    unsigned long long n = 0;
    this->Get(n);
    if (this->Take(n))
    {
      s.assign(this->Data, this->Position - n, n);
    }
  }
  template <typename T>
  void Get(std::vector<T>& v)
  {
    unsigned long long n = 0;
    this->Get(n);
    v.clear();
    for (unsigned long long i = 0; this->Good && i < n; ++i)
    {
      v.emplace_back();
      this->Get(v.back());
    }
  }
  bool Ok() const { return this->Good; }
  /// Whether `n` more items (of at least a byte each) can follow.
  bool CanHold(unsigned long long n) const
  {
    return this->Good && n <= this->Data.size() - this->Position;
  }

private:
  bool Take(unsigned long long n)
  {
    this->Good = this->Good && n <= this->Data.size() - this->Position;
    this->Position += this->Good ? n : 0;
    return this->Good;
  }
  const std::string& Data;
  size_t Position = 0;
  bool Good = true;
};

/// Packs the items of `v`, each with `transfer(packer, item)`, after their count.
template <typename T, typename F>
void TransferAll(Packer& p, const std::vector<T>& v, F transfer)
{
  p.Put(static_cast<unsigned long long>(v.size()));
  for (const T& x : v)
  {
    transfer(p, x);
  }
}

/// Unpacks what TransferAll(Packer&, ...) wrote into `v`.
template <typename T, typename F>
void TransferAll(Unpacker& u, std::vector<T>& v, F transfer)
{
  unsigned long long n = 0;
  u.Get(n);
  v.assign(u.CanHold(n) ? n : 0, T());
  for (T& x : v)
  {
    transfer(u, x);
  }
}

/**
 * Where the lines of a block (e.g. the atom lines of one time step) are: their count, the number
 * of the first one, and checkpoints, the byte offsets of some of its lines, at most Stride lines
 * apart: lines 0, Stride, 2*Stride, ... when built while reading every line (Start, then Record
 * for every line in order), or wherever a parallel scan found them (AddCheckpoint; LineScan.h).
 * SeekTo then positions a LineReader on any line of the block with one seek and fewer than
 * Stride reads; ShareStart splits the block among ranks at checkpoints.
 */
class LineIndex
{
public:
  static constexpr long long Stride = 1024;

  /// Starts the index of `numberOfLines` lines, the first of which is numbered `firstLine`.
  void Start(long long firstLine, long long numberOfLines);
  /// Records line k (0-based within the block) starting at byte `offset`; call for k = 0, 1, ...
  void Record(long long k, long long offset);
  /// Records that line k starts at byte `offset` (k above every checkpoint so far; line 0 first).
  void AddCheckpoint(long long k, long long offset);
  /// Records where the block ends (the byte after its last line).
  void SetEndOffset(long long offset) { this->EndOffset = offset; }
  /**
   * Where the ranks' shares start when the block is read by `starts.size() - 1` ranks: rank p
   * reads lines [starts[p], starts[p + 1]), each a checkpoint (0 first, the line count last).
   * Without them (or for another rank count) ShareStart splits evenly.
   */
  void SetShareStarts(const std::vector<long long>& starts) { this->ShareStarts = starts; }

  long long GetNumberOfLines() const { return this->NumberOfLines; }
  long long GetFirstLine() const { return this->FirstLine; }
  /// The block's size in bytes (0 before its end is recorded).
  long long GetNumberOfBytes() const
  {
    return this->Offsets.empty() ? 0 : std::max(0LL, this->EndOffset - this->Offsets[0]);
  }
  /// The byte offset of line k when it is a checkpoint (k = the line count: the block's end);
  /// -1 otherwise.
  long long OffsetOf(long long k) const;
  /**
   * The first line of rank p's share of the block among P ranks (0 for p = 0, the line count for
   * p = P): SetShareStarts's when they are for P ranks, else the checkpoint nearest to
   * lines * p / P (or the line count), so that a rank reads no line before its own.
   */
  long long ShareStart(int p, int P) const;

  /// The index, for another rank: packs it (Packer) or replaces it by a packed one (Unpacker).
  void Transfer(Packer& p) const;
  void Transfer(Unpacker& u);

  /// Makes line k of the block the next line `reader` reads. False when the seek fails or the
  /// file ends before line k (it changed since it was indexed).
  bool SeekTo(LineReader& reader, long long k) const;

private:
  long long FirstLine = 0;
  long long NumberOfLines = 0;
  long long EndOffset = 0;
  std::vector<long long> Lines;   // the checkpoints' lines (0-based, increasing)
  std::vector<long long> Offsets; // and where they start
  std::vector<long long> ShareStarts;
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
bool ParseKeyValues(const std::string& line, std::map<std::string, std::string>& values,
                    std::string& why);

/// What a format's index pass reports (the readers' indexers: LAMMPSDump.h, XYZIndex.h).
struct IndexMessages
{
  std::string Error;   // "file:line: what" when nothing can be kept
  std::string Warning; // what the user should know (a dropped incomplete step, skipped text, ...)
  /// Bytes the pass read from the file.
  long long BytesRead = 0;
  /// For a gzip file, the access points that the pass recorded (for the ranks' seeks); null for
  /// plain text.
  std::shared_ptr<GzipIndex> Gzip;
};

/**
 * The state of one indexing pass over a text file, for the readers' indexers to derive from:
 * the file name, a LineReader on it, the current line and its tokens, and the error that Fail
 * writes as "file:line: what".
 */
class FileScan
{
public:
  FileScan(const std::string& file, std::string& error);

  /**
   * Opens the file for the scan (a line with a NUL byte ends it: LineReader::SetStopAtNul);
   * false with the error "cannot open 'file'" or "'file' is a directory, not a file".
   */
  bool Open();
  /**
   * Empty, or (when the scan stopped at NUL bytes) the warning "file:line: NUL bytes from byte B
   * on (a crash can leave them): the last N bytes are not read. ", or (a gzip file whose
   * compressed data is damaged) "file: the compressed data is damaged after byte B of its text;
   * the rest is not read. ".
   */
  std::string NulWarning() const;
  /**
   * Moves the reader to the first line of the block `index` describes, reads up to `lines` lines
   * from there and returns the number of the first whose blank-separated token count is not
   * `tokens` (0 when all have it), that line (unquoted) in `found`; the reader is then put back
   * where it was. For telling where a block whose line count does not match its header went wrong.
   */
  long long FirstLineWithout(size_t tokens, const LineIndex& index, long long lines,
                             std::string& found);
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
  /// Bytes read from the file so far.
  long long GetBytesRead() const { return this->Reader.GetBytesRead(); }
  /// The file's size in bytes (after Open); -1 for a gzip file (its text's size is not known).
  long long GetFileSize() const { return this->FileSize; }
  /// The access points that the scan of a gzip file recorded (null for plain text).
  std::shared_ptr<GzipIndex> GetGzipIndex() const { return this->Reader.GetGzipIndex(); }
  /**
   * Reads line k of the block of lines that `index` describes into `text` / `length` and records
   * its offset (and the block's end after its last line). False at end of file, with the error
   * "unexpected end of file after k of N atom lines (<context>)" (Truncated).
   */
  bool NextAtomLine(LineIndex& index, long long k, const std::string& context, const char*& text,
                    size_t& length);

protected:
  const std::string& File;
  std::string& Error;
  LineReader Reader;
  std::string Line;
  std::vector<Token> Tokens;
  /// The last failure was the end of the file inside a step.
  bool Truncated = false;
  long long FileSize = 0;
};

/**
 * `text` in single quotes for a message: at most QuoteLength bytes of it ("..." after them when
 * there are more), bytes that are not printable ASCII written as \xNN (so binary junk neither
 * ends the message at a NUL nor sends terminal control codes).
 */
constexpr size_t QuoteLength = 40;
std::string Quote(const char* text, size_t length);
/// "1st", "2nd", "3rd", "4th", ..., "11th", "12th", "13th", "21st" for index i = 0, 1, ...
std::string Ordinal(size_t i);
/// The first line of `file` that holds more than blanks. False when there is none or the file
/// cannot be opened.
bool FirstNonBlankLine(const std::string& file, std::string& line);
/// The first `maxBytes` bytes of `file` (fewer when it is shorter; of its text when it is
/// gzip-compressed). False when it cannot be opened. Cheap whatever the file (no line reading: a
/// binary file may have no line end).
bool ReadHead(const std::string& file, size_t maxBytes, std::string& head);
/**
 * Whether `head` (the start of a file, ReadHead) is XYZ text: after blank lines, a count line
 * (one non-negative integer), a comment line, and (count > 0) a first atom line that is
 * `species x y z ...` (three numbers after the species), or anything non-blank when the comment
 * is an extended XYZ one (`Properties=`). False for binary data (a NUL byte) and for a PLOT3D
 * ASCII multi-grid file, which also starts with a count (the number of grids), then grid
 * dimensions (2 or 3 positive integers per grid) and numbers.
 */
bool LooksLikeXYZ(const std::string& head);

} // namespace text
} // namespace paraviz

#endif
