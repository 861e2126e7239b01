// ParaViz: the parallel index pass over a plain text file (see LineScan.h).
#include "LineScan.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace paraviz
{
namespace text
{
namespace
{
/// Bytes read at a time.
constexpr size_t ScanChunk = size_t(1) << 20;

/// A file read forward in chunks into a buffer that holds the bytes from file offset `Base` on.
struct ScanBuffer
{
  FILE* File = nullptr;
  std::string Bytes;
  long long Base = 0;
  bool AtEnd = false;

  ~ScanBuffer()
  {
    if (this->File)
    {
      std::fclose(this->File);
    }
  }

  /// Appends the next chunk; false at the end of the file.
  bool Fill()
  {
    if (this->AtEnd)
    {
      return false;
    }
    const size_t old = this->Bytes.size();
    this->Bytes.resize(old + ScanChunk);
    const size_t n = std::fread(&this->Bytes[old], 1, ScanChunk, this->File);
    this->Bytes.resize(old + n);
    this->AtEnd = n < ScanChunk;
    return n > 0;
  }

  /// Forgets the bytes before `i` (which becomes 0).
  void Drop(size_t& i)
  {
    if (i > 0)
    {
      this->Bytes.erase(0, i);
      this->Base += static_cast<long long>(i);
      i = 0;
    }
  }

  /// The index just after the '\n' that ends the line starting at `i` (the buffer's end when the
  /// file ends first), reading on as needed.
  size_t LineEnd(size_t& i)
  {
    size_t from = i;
    while (true)
    {
      const void* nl = std::memchr(this->Bytes.data() + from, '\n', this->Bytes.size() - from);
      if (nl)
      {
        return static_cast<size_t>(static_cast<const char*>(nl) - this->Bytes.data()) + 1;
      }
      const size_t scanned = this->Bytes.size() - i;
      this->Drop(i);
      if (!this->Fill())
      {
        return this->Bytes.size();
      }
      from = i + scanned;
    }
  }
};

/// Whether the line at `text` (`length` bytes) has a first word that starts with `mark`.
bool StartsWithMark(const char* text, size_t length, const std::string& mark)
{
  size_t b = 0;
  while (b < length && (text[b] == ' ' || text[b] == '\t'))
  {
    ++b;
  }
  return !mark.empty() && length - b >= mark.size() &&
    std::memcmp(text + b, mark.data(), mark.size()) == 0;
}

bool ByLine(const LinePosition& a, const LinePosition& b)
{
  return a.Line < b.Line;
}
} // namespace

//------------------------------------------------------------------------------
void RangeScan::Transfer(Packer& p) const
{
  p.Put(this->Begin);
  p.Put(this->End);
  p.Put(this->Lines);
  p.Put(this->NulOffset);
  p.Put(this->Marked); // LinePosition is a plain value
  p.Put(this->Checkpoints);
}

//------------------------------------------------------------------------------
void RangeScan::Transfer(Unpacker& u)
{
  u.Get(this->Begin);
  u.Get(this->End);
  u.Get(this->Lines);
  u.Get(this->NulOffset);
  u.Get(this->Marked);
  u.Get(this->Checkpoints);
}

//------------------------------------------------------------------------------
void RangeOfRank(long long size, int r, int P, long long& begin, long long& end)
{
  const auto at = [&](int q)
  { return q >= P ? size : static_cast<long long>(static_cast<long double>(size) * q / P); };
  begin = at(r);
  end = at(r + 1);
}

//------------------------------------------------------------------------------
bool ScanRange(const std::string& file, long long begin, long long end, const std::string& mark,
               RangeScan& scan, std::string& error)
{
  scan = RangeScan();
  ScanBuffer in;
  in.File = std::fopen(file.c_str(), "rb");
  if (!in.File)
  {
    error = "cannot open '" + file + "'";
    return false;
  }
  // The first line that starts at or after `begin`: the bytes before it end the line of the
  // range before.
  long long start = std::max(0LL, begin);
  if (start > 0)
  {
    if (fseeko(in.File, static_cast<off_t>(start - 1), SEEK_SET) != 0)
    {
      error = "cannot seek in '" + file + "'";
      return false;
    }
    in.Base = start - 1;
    size_t i = 0;
    in.Fill();
    if (!in.Bytes.empty() && in.Bytes[0] != '\n')
    {
      i = in.LineEnd(i);
    }
    else
    {
      i = std::min<size_t>(1, in.Bytes.size());
    }
    in.Drop(i);
    start = in.Base;
  }
  else
  {
    in.Base = 0;
  }
  scan.Begin = start;
  size_t i = 0;
  while (true)
  {
    if (i >= in.Bytes.size())
    {
      in.Drop(i);
      if (!in.Fill())
      {
        break;
      }
    }
    const long long lineStart = in.Base + static_cast<long long>(i);
    if (lineStart >= end)
    {
      break;
    }
    const size_t lineEnd = in.LineEnd(i);
    const char* text = in.Bytes.data() + i;
    const size_t length = lineEnd - i;
    if (const void* nul = std::memchr(text, '\0', length))
    {
      scan.NulOffset = lineStart + (static_cast<const char*>(nul) - text);
      break;
    }
    if (scan.Lines % LineIndex::Stride == 0)
    {
      scan.Checkpoints.push_back({ scan.Lines, lineStart });
    }
    if (StartsWithMark(text, length, mark))
    {
      scan.Marked.push_back({ scan.Lines, lineStart });
    }
    ++scan.Lines;
    i = lineEnd;
  }
  scan.End = in.Base + static_cast<long long>(i);
  if (std::ferror(in.File))
  {
    error = "cannot read '" + file + "'";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool FileLines::Join(const std::vector<RangeScan>& ranges, std::string& why)
{
  *this = FileLines();
  for (size_t r = 0; r < ranges.size(); ++r)
  {
    const RangeScan& range = ranges[r];
    if (range.Begin != (r ? ranges[r - 1].End : 0))
    {
      why = "range " + std::to_string(r) + " starts at byte " + std::to_string(range.Begin) +
        ", the one before ends at " + std::to_string(r ? ranges[r - 1].End : 0);
      return false;
    }
    if (range.NulOffset >= 0)
    {
      why = "NUL bytes from byte " + std::to_string(range.NulOffset) + " on";
      return false;
    }
    this->RangeStarts.push_back(this->Lines + 1);
    for (const LinePosition& m : range.Marked)
    {
      this->Marked.push_back({ this->Lines + 1 + m.Line, m.Offset });
      this->Known.push_back(this->Marked.back());
    }
    for (const LinePosition& k : range.Checkpoints)
    {
      this->Known.push_back({ this->Lines + 1 + k.Line, k.Offset });
    }
    this->Lines += range.Lines;
    this->End = range.End;
  }
  this->Known.push_back({ this->Lines + 1, this->End });
  std::stable_sort(this->Known.begin(), this->Known.end(), ByLine);
  this->Known.erase(std::unique(this->Known.begin(), this->Known.end(),
                                [](const LinePosition& a, const LinePosition& b)
                                { return a.Line == b.Line; }),
                    this->Known.end());
  return true;
}

//------------------------------------------------------------------------------
const LinePosition* FileLines::NextMarkedAfter(long long line) const
{
  const auto it =
    std::upper_bound(this->Marked.begin(), this->Marked.end(), LinePosition{ line, 0 }, ByLine);
  return it == this->Marked.end() ? nullptr : &*it;
}

//------------------------------------------------------------------------------
std::vector<LinePosition> FileLines::CheckpointsIn(long long first, long long last) const
{
  const auto from =
    std::lower_bound(this->Known.begin(), this->Known.end(), LinePosition{ first, 0 }, ByLine);
  const auto to =
    std::upper_bound(this->Known.begin(), this->Known.end(), LinePosition{ last, 0 }, ByLine);
  return std::vector<LinePosition>(from, std::max(from, to));
}

//------------------------------------------------------------------------------
LinePosition FileLines::KnownAtOrBefore(long long line) const
{
  const auto it =
    std::upper_bound(this->Known.begin(), this->Known.end(), LinePosition{ line, 0 }, ByLine);
  return it == this->Known.begin() ? LinePosition{ 1, 0 } : *(it - 1);
}

} // namespace text
} // namespace paraviz
