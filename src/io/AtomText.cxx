// ParaViz: text handling of the atom readers (see AtomText.h).
#include "AtomText.h"

#include "GzipStream.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>

#include <sys/stat.h>
#include <sys/types.h>

namespace paraviz
{
namespace text
{

//------------------------------------------------------------------------------
LineReader::~LineReader()
{
  this->Close();
}

//------------------------------------------------------------------------------
bool LineReader::Open(const std::string& name)
{
  this->Close();
  this->Compressed = IsGzipFile(name);
  if (this->Compressed)
  {
    if (!this->Gzip)
    {
      this->Gzip = std::make_shared<GzipIndex>();
    }
    this->File = OpenGzip(name, this->Gzip);
  }
  else
  {
    this->File = std::fopen(name.c_str(), "rb");
  }
  this->Offset = 0;
  this->NextOffset = 0;
  this->LineNumber = 0;
  this->BytesRead = 0;
  return this->File != nullptr;
}

//------------------------------------------------------------------------------
void LineReader::Close()
{
  if (this->File)
  {
    std::fclose(this->File);
    this->File = nullptr;
  }
  std::free(this->Buffer);
  this->Buffer = nullptr;
  this->Capacity = 0;
}

//------------------------------------------------------------------------------
bool LineReader::Seek(long long offset, long long line)
{
  if (!this->File || fseeko(this->File, static_cast<off_t>(offset), SEEK_SET) != 0)
  {
    return false;
  }
  this->NextOffset = offset;
  this->LineNumber = line - 1;
  this->AtNul = false;
  return true;
}

//------------------------------------------------------------------------------
bool LineReader::Next(const char*& text, size_t& length)
{
  if (!this->File)
  {
    return false;
  }
  if (this->AtNul || (this->Cancel && this->Cancel->load(std::memory_order_relaxed)))
  {
    return false;
  }
  const ssize_t n = getline(&this->Buffer, &this->Capacity, this->File);
  if (n < 0)
  {
    return false;
  }
  if (this->StopAtNul)
  {
    const void* nul = std::memchr(this->Buffer, '\0', static_cast<size_t>(n));
    if (nul)
    {
      this->AtNul = true;
      this->NulOffset = this->NextOffset + (static_cast<const char*>(nul) - this->Buffer);
      this->NulLine = this->LineNumber + 1;
      return false;
    }
  }
  this->Offset = this->NextOffset;
  this->NextOffset += n;
  this->BytesRead += n;
  ++this->LineNumber;
  size_t len = static_cast<size_t>(n);
  while (len > 0 && (this->Buffer[len - 1] == '\n' || this->Buffer[len - 1] == '\r'))
  {
    --len;
  }
  this->Buffer[len] = '\0';
  text = this->Buffer;
  length = len;
  return true;
}

//------------------------------------------------------------------------------
bool LineReader::Next(std::string& line)
{
  const char* text;
  size_t length;
  if (!this->Next(text, length))
  {
    return false;
  }
  line.assign(text, length);
  return true;
}

//------------------------------------------------------------------------------
void LineIndex::Start(long long firstLine, long long numberOfLines)
{
  this->FirstLine = firstLine;
  this->NumberOfLines = numberOfLines;
  this->Lines.clear();
  this->Offsets.clear();
  this->ShareStarts.clear();
  const size_t expected = static_cast<size_t>(std::max(0LL, numberOfLines) / Stride + 1);
  this->Lines.reserve(expected);
  this->Offsets.reserve(expected);
}

//------------------------------------------------------------------------------
void LineIndex::Record(long long k, long long offset)
{
  if (k % Stride == 0)
  {
    this->AddCheckpoint(k, offset);
  }
}

//------------------------------------------------------------------------------
void LineIndex::AddCheckpoint(long long k, long long offset)
{
  if (this->Lines.empty() ? k == 0 : k > this->Lines.back())
  {
    this->Lines.push_back(k);
    this->Offsets.push_back(offset);
  }
}

//------------------------------------------------------------------------------
long long LineIndex::OffsetOf(long long k) const
{
  if (k == this->NumberOfLines)
  {
    return this->EndOffset;
  }
  const auto it = std::lower_bound(this->Lines.begin(), this->Lines.end(), k);
  return it != this->Lines.end() && *it == k ? this->Offsets[it - this->Lines.begin()] : -1;
}

//------------------------------------------------------------------------------
long long LineIndex::ShareStart(int p, int P) const
{
  const long long n = this->NumberOfLines;
  if (p <= 0 || P <= 1 || n <= 0)
  {
    return p >= P ? n : 0;
  }
  if (p >= P)
  {
    return n;
  }
  if (this->ShareStarts.size() == static_cast<size_t>(P) + 1)
  {
    return this->ShareStarts[static_cast<size_t>(p)];
  }
  const long long even = static_cast<long long>(static_cast<long double>(n) * p / P);
  long long best = n;
  const auto it = std::lower_bound(this->Lines.begin(), this->Lines.end(), even);
  if (it != this->Lines.end() && *it - even < best - even)
  {
    best = *it;
  }
  if (it != this->Lines.begin() && even - *(it - 1) <= best - even)
  {
    best = *(it - 1);
  }
  return best;
}

//------------------------------------------------------------------------------
void LineIndex::Transfer(Packer& p) const
{
  p.Put(this->FirstLine);
  p.Put(this->NumberOfLines);
  p.Put(this->EndOffset);
  p.Put(this->Lines);
  p.Put(this->Offsets);
  p.Put(this->ShareStarts);
}

//------------------------------------------------------------------------------
void LineIndex::Transfer(Unpacker& u)
{
  u.Get(this->FirstLine);
  u.Get(this->NumberOfLines);
  u.Get(this->EndOffset);
  u.Get(this->Lines);
  u.Get(this->Offsets);
  u.Get(this->ShareStarts);
  if (this->Lines.size() != this->Offsets.size())
  {
    this->Lines.clear();
    this->Offsets.clear();
  }
}

//------------------------------------------------------------------------------
bool LineIndex::SeekTo(LineReader& reader, long long k) const
{
  const auto it = std::upper_bound(this->Lines.begin(), this->Lines.end(), k);
  if (k < 0 || k > this->NumberOfLines || it == this->Lines.begin())
  {
    return false;
  }
  const size_t c = static_cast<size_t>(it - this->Lines.begin()) - 1;
  if (!reader.Seek(this->Offsets[c], this->FirstLine + this->Lines[c]))
  {
    return false;
  }
  const char* text = nullptr;
  size_t length = 0;
  for (long long skip = this->Lines[c]; skip < k; ++skip)
  {
    if (!reader.Next(text, length))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
size_t Tokenize(const char* text, size_t length, std::vector<Token>& tokens)
{
  tokens.clear();
  size_t i = 0;
  while (i < length)
  {
    while (i < length && (text[i] == ' ' || text[i] == '\t'))
    {
      ++i;
    }
    if (i >= length)
    {
      break;
    }
    const size_t b = i;
    while (i < length && text[i] != ' ' && text[i] != '\t')
    {
      ++i;
    }
    tokens.push_back({ text + b, i - b });
  }
  return tokens.size();
}

//------------------------------------------------------------------------------
std::vector<std::string> Split(const std::string& line)
{
  std::vector<Token> tokens;
  Tokenize(line.c_str(), line.size(), tokens);
  std::vector<std::string> result;
  for (const auto& t : tokens)
  {
    result.push_back(t.Str());
  }
  return result;
}

namespace
{
/// Copies a token into `local` (NUL-terminated); false when it is empty or does not fit.
template <size_t N>
bool CopyToken(const Token& t, char (&local)[N])
{
  if (t.Length == 0 || t.Length >= N)
  {
    return false;
  }
  std::memcpy(local, t.Begin, t.Length);
  local[t.Length] = '\0';
  return true;
}

/**
 * The strict parsers' fast path: std::from_chars reads the plain decimal and scientific forms
 * without a copy, a locale or a strlen, rounding as strtod does. True when it takes the whole
 * token, which is shorter than `limit` (the copy's size: longer tokens are refused on both
 * paths). Whatever it does not take whole (a leading '+', a Fortran 'D' exponent, hexadecimal,
 * an out-of-range value) goes through strtod / strtoll, so the accepted tokens and their values
 * are theirs (but for subnormals, which strtod flags as out of range).
 */
template <typename T>
bool WholeFromChars(const Token& t, size_t limit, T& value)
{
  const char* end = t.Begin + t.Length;
  if (t.Length == 0 || t.Length >= limit)
  {
    return false;
  }
  const std::from_chars_result fast = std::from_chars(t.Begin, end, value);
  return fast.ec == std::errc() && fast.ptr == end;
}
} // namespace

//------------------------------------------------------------------------------
bool ParseDouble(const Token& t, double& value)
{
  char local[64];
  if (WholeFromChars(t, sizeof(local), value))
  {
    return true;
  }
  if (!CopyToken(t, local))
  {
    return false;
  }
  for (size_t i = 0; i < t.Length; ++i)
  {
    if (local[i] == 'd' || local[i] == 'D')
    {
      local[i] = 'e';
    }
  }
  char* stop = nullptr;
  errno = 0;
  value = std::strtod(local, &stop);
  return stop == local + t.Length && errno != ERANGE;
}

//------------------------------------------------------------------------------
bool ParseInteger(const Token& t, long long& value)
{
  char local[32];
  if (WholeFromChars(t, sizeof(local), value)) // '+' and overflow: strtoll below
  {
    return true;
  }
  if (!CopyToken(t, local))
  {
    return false;
  }
  char* stop = nullptr;
  errno = 0;
  value = std::strtoll(local, &stop, 10);
  return stop == local + t.Length && errno != ERANGE;
}

//------------------------------------------------------------------------------
bool ParseDouble(const std::string& s, double& value)
{
  return ParseDouble(Token{ s.c_str(), s.size() }, value);
}

//------------------------------------------------------------------------------
bool ParseInteger(const std::string& s, long long& value)
{
  return ParseInteger(Token{ s.c_str(), s.size() }, value);
}

//------------------------------------------------------------------------------
bool ParseLogical(const Token& t, int& value)
{
  static const char* const truths[] = { "T", "t", "True", "true", "TRUE", "1" };
  static const char* const falsehoods[] = { "F", "f", "False", "false", "FALSE", "0" };
  const std::string s = t.Str();
  for (const char* word : truths)
  {
    if (s == word)
    {
      value = 1;
      return true;
    }
  }
  for (const char* word : falsehoods)
  {
    if (s == word)
    {
      value = 0;
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool ParseKeyValues(const std::string& c, std::map<std::string, std::string>& values,
                    std::string& why)
{
  size_t i = 0;
  const size_t n = c.size();
  auto blank = [&](size_t k) { return c[k] == ' ' || c[k] == '\t'; };
  while (i < n)
  {
    while (i < n && blank(i))
    {
      ++i;
    }
    if (i >= n)
    {
      break;
    }
    const size_t k = i;
    while (i < n && c[i] != '=' && !blank(i))
    {
      ++i;
    }
    std::string key = c.substr(k, i - k);
    std::string value;
    if (i < n && c[i] == '=')
    {
      ++i;
      if (i < n && (c[i] == '"' || c[i] == '\''))
      {
        const char q = c[i++];
        const size_t e = c.find(q, i);
        if (e == std::string::npos)
        {
          why = "unterminated quote in the value of '" + key + "'";
          return false;
        }
        value = c.substr(i, e - i);
        i = e + 1;
      }
      else
      {
        const size_t b = i;
        while (i < n && !blank(i))
        {
          ++i;
        }
        value = c.substr(b, i - b);
      }
    }
    for (auto& ch : key)
    {
      ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    values[key] = value;
  }
  return true;
}

//------------------------------------------------------------------------------
std::string Quote(const char* text, size_t length)
{
  static const char hex[] = "0123456789abcdef";
  std::string s = "'";
  for (size_t i = 0; i < std::min(length, QuoteLength); ++i)
  {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f)
    {
      s += static_cast<char>(c);
    }
    else
    {
      s += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
  }
  return s + (length > QuoteLength ? "...'" : "'");
}

//------------------------------------------------------------------------------
std::string Ordinal(size_t i)
{
  const size_t n = i + 1;
  const char* suffix = "th";
  if (n % 100 < 11 || n % 100 > 13)
  {
    suffix = n % 10 == 1 ? "st" : n % 10 == 2 ? "nd" : n % 10 == 3 ? "rd" : "th";
  }
  return std::to_string(n) + suffix;
}

//------------------------------------------------------------------------------
FileScan::FileScan(const std::string& file, std::string& error)
  : File(file)
  , Error(error)
{
}

//------------------------------------------------------------------------------
bool FileScan::Open()
{
  struct stat st;
  if (::stat(this->File.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
  {
    this->Error = "'" + this->File + "' is a directory, not a file";
    return false;
  }
  if (!this->Reader.Open(this->File))
  {
    this->Error = "cannot open '" + this->File + "'";
    return false;
  }
  this->FileSize = this->Reader.GetGzipIndex() ? -1 : static_cast<long long>(st.st_size);
  this->Reader.SetStopAtNul(true);
  return true;
}

//------------------------------------------------------------------------------
std::string FileScan::NulWarning() const
{
  std::string warning;
  const std::shared_ptr<GzipIndex> gzip = this->Reader.GetGzipIndex();
  if (gzip && gzip->DamagedAt >= 0)
  {
    warning = this->File + ": the compressed data is damaged after byte " +
      std::to_string(gzip->DamagedAt) + " of its text; the rest is not read. ";
  }
  const long long at = this->Reader.GetNulOffset();
  if (at < 0)
  {
    return warning;
  }
  return warning + this->File + ":" + std::to_string(this->Reader.GetNulLine()) +
    ": NUL bytes from byte " + std::to_string(at) + " on (a crash or a full disk leaves them): " +
    (this->FileSize < 0
       ? std::string("the rest of the file is")
       : "the last " + std::to_string(std::max(0LL, this->FileSize - at)) + " bytes are") +
    " not read. ";
}

//------------------------------------------------------------------------------
long long FileScan::FirstLineWithout(size_t tokens, const LineIndex& index, long long lines,
                                     std::string& found)
{
  const long long resumeOffset = this->Reader.GetNextOffset();
  const long long resumeLine = this->Reader.GetLineNumber() + 1;
  long long bad = 0;
  std::vector<Token> words;
  const char* text;
  size_t length;
  if (lines > 0 && index.SeekTo(this->Reader, 0))
  {
    for (long long k = 0; k < lines && this->Reader.Next(text, length); ++k)
    {
      if (Tokenize(text, length, words) != tokens)
      {
        bad = this->Reader.GetLineNumber();
        found.assign(text, length);
        break;
      }
    }
  }
  this->Reader.Seek(resumeOffset, resumeLine);
  return bad;
}

//------------------------------------------------------------------------------
bool FileScan::Fail(long long line, const std::string& what)
{
  this->Error = this->File + ":" + std::to_string(line) + ": " + what;
  return false;
}

//------------------------------------------------------------------------------
bool FileScan::FailAtEnd(long long line, const std::string& what)
{
  this->Truncated = true;
  return this->Fail(line, what);
}

//------------------------------------------------------------------------------
bool FileScan::DropIncompleteEnd(size_t completeSteps, std::string& warning)
{
  if (!this->Truncated || completeSteps == 0)
  {
    return false;
  }
  warning += this->Error + "; this incomplete last step is left out of the time steps. ";
  this->Error.clear();
  return true;
}

//------------------------------------------------------------------------------
std::string FileScan::Found() const
{
  return Quote(this->Line.c_str(), this->Line.size());
}

//------------------------------------------------------------------------------
bool FileScan::NextAtomLine(LineIndex& index, long long k, const std::string& context,
                            const char*& text, size_t& length)
{
  if (!this->Reader.Next(text, length))
  {
    return this->FailAtEnd(this->Reader.GetLineNumber() + 1,
                           "unexpected end of file after " + std::to_string(k) + " of " +
                             std::to_string(index.GetNumberOfLines()) + " atom lines (" + context +
                             ")");
  }
  index.Record(k, this->Reader.GetOffset());
  if (k + 1 == index.GetNumberOfLines())
  {
    index.SetEndOffset(this->Reader.GetNextOffset());
  }
  return true;
}

//------------------------------------------------------------------------------
bool FirstNonBlankLine(const std::string& file, std::string& line)
{
  LineReader reader;
  if (!reader.Open(file))
  {
    return false;
  }
  while (reader.Next(line))
  {
    if (line.find_first_not_of(" \t") != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool ReadHead(const std::string& file, size_t maxBytes, std::string& head)
{
  FILE* f = IsGzipFile(file) ? OpenGzip(file, std::make_shared<GzipIndex>())
                             : std::fopen(file.c_str(), "rb");
  if (!f)
  {
    return false;
  }
  head.assign(maxBytes, '\0');
  head.resize(std::fread(&head[0], 1, maxBytes, f));
  std::fclose(f);
  return true;
}

namespace
{
/// The lines of `head` without their end-of-line characters (the last one may be cut off).
std::vector<std::string> HeadLines(const std::string& head)
{
  std::vector<std::string> lines;
  size_t b = 0;
  while (b < head.size())
  {
    const size_t e = head.find('\n', b);
    std::string line = head.substr(b, e == std::string::npos ? std::string::npos : e - b);
    while (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    lines.push_back(line);
    b = e == std::string::npos ? head.size() : e + 1;
  }
  return lines;
}

/// Whether every word of `words` is an integer of at least 1.
bool AllPositiveIntegers(const std::vector<std::string>& words)
{
  for (const std::string& w : words)
  {
    long long v = 0;
    if (!ParseInteger(w, v) || v < 1)
    {
      return false;
    }
  }
  return !words.empty();
}

/// Whether every word of `words` is a number.
bool AllNumbers(const std::vector<std::string>& words)
{
  for (const std::string& w : words)
  {
    double v = 0;
    if (!ParseDouble(w, v))
    {
      return false;
    }
  }
  return !words.empty();
}

/// PLOT3D ASCII multi-grid: the count is the number of grids, the next line their dimensions
/// (2 or 3 positive integers per grid, or one grid's per line), then numbers.
bool LooksLikePLOT3D(long long grids, const std::vector<std::string>& second,
                     const std::vector<std::string>& third)
{
  const long long n = static_cast<long long>(second.size());
  const bool dimensions =
    AllPositiveIntegers(second) && (n == 2 || n == 3 || n == 2 * grids || n == 3 * grids);
  return dimensions && AllNumbers(third);
}
} // namespace

//------------------------------------------------------------------------------
bool LooksLikeXYZ(const std::string& head)
{
  if (head.find('\0') != std::string::npos)
  {
    return false; // binary
  }
  const std::vector<std::string> all = HeadLines(head);
  size_t first = 0;
  while (first < all.size() && all[first].find_first_not_of(" \t") == std::string::npos)
  {
    ++first;
  }
  const std::vector<std::string> count =
    first < all.size() ? Split(all[first]) : std::vector<std::string>();
  long long atoms = -1;
  if (count.size() != 1 || !ParseInteger(count[0], atoms) || atoms < 0)
  {
    return false;
  }
  if (atoms == 0)
  {
    return true;
  }
  if (first + 2 >= all.size())
  {
    return false; // no atom line in the head
  }
  const std::string& comment = all[first + 1];
  const std::vector<std::string> atom = Split(all[first + 2]);
  std::map<std::string, std::string> keys;
  std::string why;
  if (ParseKeyValues(comment, keys, why) && keys.count("properties"))
  {
    return !atom.empty(); // extended XYZ: the columns are the Properties'
  }
  if (LooksLikePLOT3D(atoms, Split(comment), atom))
  {
    return false;
  }
  return atom.size() >= 4 && AllNumbers({ atom[1], atom[2], atom[3] });
}

} // namespace text
} // namespace paraviz
