// ParaViz: random access into gzip-compressed text (see GzipStream.h).
#include "GzipStream.h"

#include "AtomText.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>

#include <sys/types.h>

namespace paraviz
{
namespace text
{
namespace
{
constexpr size_t WindowSize = 32768;
constexpr int GzipWindowBits = 15 + 16; // a gzip header and trailer
constexpr int RawWindowBits = -15;      // deflate data alone (restarts at an access point)

/**
 * The state behind one OpenGzip stream: the compressed file, the inflater, the uncompressed
 * position Out and the last WindowSize bytes of output (a ring, for new access points).
 */
class GzipReader
{
public:
  GzipReader(FILE* in, const std::shared_ptr<GzipIndex>& index)
    : In(in)
    , Index(index)
    , Ring(WindowSize)
  {
    std::memset(&this->Z, 0, sizeof(this->Z));
    this->Ok = inflateInit2(&this->Z, GzipWindowBits) == Z_OK;
  }

  ~GzipReader()
  {
    inflateEnd(&this->Z);
    std::fclose(this->In);
  }

  bool IsOk() const { return this->Ok; }

  /// Inflates up to `size` bytes into `buffer`; the number written (0 at the end of the data).
  size_t Read(char* buffer, size_t size)
  {
    this->Z.next_out = reinterpret_cast<Bytef*>(buffer);
    this->Z.avail_out = static_cast<uInt>(std::min<size_t>(size, 1u << 30));
    const uInt asked = this->Z.avail_out;
    while (this->Z.avail_out > 0 && !this->End)
    {
      if (this->Z.avail_in == 0 && !this->InputEnded)
      {
        this->InputEnded = !this->Refill();
      }
      const uInt before = this->Z.avail_out;
      const uInt inBefore = this->Z.avail_in;
      const int status = inflate(&this->Z, Z_BLOCK);
      this->InOffset += inBefore - this->Z.avail_in;
      const size_t produced = before - this->Z.avail_out;
      this->Produced(reinterpret_cast<const unsigned char*>(this->Z.next_out) - produced, produced);
      if (status == Z_STREAM_END)
      {
        this->NextMember();
      }
      else if (status == Z_BUF_ERROR || (produced == 0 && inBefore == this->Z.avail_in))
      {
        // No progress: more input is needed; a file cut inside its compressed data ends here.
        this->End = this->InputEnded && this->Z.avail_in == 0;
      }
      else if (status != Z_OK)
      {
        this->Index->DamagedAt = this->Index->DamagedAt < 0 ? this->Out : this->Index->DamagedAt;
        this->End = true;
      }
      else if ((this->Z.data_type & 128) && !(this->Z.data_type & 64))
      {
        this->MaybeAddPoint();
      }
    }
    return asked - this->Z.avail_out;
  }

  /// Makes `target` the next uncompressed byte read; false when the data ends before it.
  bool Seek(long long target)
  {
    const std::vector<GzipAccessPoint>& points = this->Index->Points;
    auto after = std::upper_bound(points.begin(), points.end(), target,
                                  [](long long t, const GzipAccessPoint& p) { return t < p.Out; });
    const GzipAccessPoint* point = after == points.begin() ? nullptr : &*(after - 1);
    const long long from = point ? point->Out : 0;
    if (target < this->Out || from > this->Out)
    {
      if (!(point ? this->Restart(*point) : this->Restart()))
      {
        return false;
      }
    }
    char scratch[65536];
    while (this->Out < target)
    {
      const size_t n = this->Read(
        scratch, static_cast<size_t>(std::min<long long>(sizeof(scratch), target - this->Out)));
      if (n == 0)
      {
        return false;
      }
    }
    return true;
  }

  long long GetOut() const { return this->Out; }

private:
  bool Refill()
  {
    const size_t n = std::fread(this->Buffer, 1, sizeof(this->Buffer), this->In);
    this->Z.next_in = this->Buffer;
    this->Z.avail_in = static_cast<uInt>(n);
    return n > 0;
  }

  /// After the end of a member: skips a raw restart's gzip trailer, then reads the next member
  /// (concatenated gzip files are one stream) or ends.
  void NextMember()
  {
    if (this->Raw)
    {
      for (int trailer = 8; trailer > 0; --trailer)
      {
        if (this->Z.avail_in == 0 && !this->Refill())
        {
          this->End = this->InputEnded = true;
          return;
        }
        ++this->Z.next_in;
        --this->Z.avail_in;
        ++this->InOffset;
      }
    }
    if (this->Z.avail_in == 0 && !this->Refill())
    {
      this->End = this->InputEnded = true;
      return;
    }
    this->Raw = false;
    this->End = inflateReset2(&this->Z, GzipWindowBits) != Z_OK;
  }

  /// Records `n` bytes of output at `data`: the position and the window ring.
  void Produced(const unsigned char* data, size_t n)
  {
    this->Out += static_cast<long long>(n);
    if (n >= WindowSize)
    {
      std::memcpy(this->Ring.data(), data + n - WindowSize, WindowSize);
      this->RingEnd = 0;
      return;
    }
    const size_t first = std::min(n, WindowSize - this->RingEnd);
    std::memcpy(this->Ring.data() + this->RingEnd, data, first);
    std::memcpy(this->Ring.data(), data + first, n - first);
    this->RingEnd = (this->RingEnd + n) % WindowSize;
  }

  /// At a deflate block boundary (not after the last block): an access point when the last one
  /// is Span or more behind.
  void MaybeAddPoint()
  {
    std::vector<GzipAccessPoint>& points = this->Index->Points;
    const long long last = points.empty() ? 0 : points.back().Out;
    if (this->Out < last + GzipIndex::Span)
    {
      return;
    }
    GzipAccessPoint p;
    p.Out = this->Out;
    p.In = this->InOffset;
    p.Bits = this->Z.data_type & 7;
    const size_t have = static_cast<size_t>(std::min<long long>(this->Out, WindowSize));
    p.Window.resize(have);
    for (size_t i = 0; i < have; ++i)
    {
      p.Window[i] =
        static_cast<char>(this->Ring[(this->RingEnd + WindowSize - have + i) % WindowSize]);
    }
    points.push_back(std::move(p));
  }

  /// Starts again at the beginning of the file.
  bool Restart()
  {
    if (fseeko(this->In, 0, SEEK_SET) != 0 || inflateReset2(&this->Z, GzipWindowBits) != Z_OK)
    {
      return false;
    }
    this->Z.avail_in = 0;
    this->InOffset = 0;
    this->Out = 0;
    this->RingEnd = 0;
    this->Raw = false;
    this->End = false;
    this->InputEnded = false;
    return true;
  }

  /// Starts again at access point `p`.
  bool Restart(const GzipAccessPoint& p)
  {
    const long long at = p.In - (p.Bits ? 1 : 0);
    if (fseeko(this->In, static_cast<off_t>(at), SEEK_SET) != 0 ||
        inflateReset2(&this->Z, RawWindowBits) != Z_OK)
    {
      return false;
    }
    this->Z.avail_in = 0;
    this->InOffset = at;
    if (p.Bits)
    {
      const int c = std::fgetc(this->In);
      if (c == EOF)
      {
        return false;
      }
      ++this->InOffset;
      inflatePrime(&this->Z, p.Bits, c >> (8 - p.Bits));
    }
    if (inflateSetDictionary(&this->Z, reinterpret_cast<const Bytef*>(p.Window.data()),
                             static_cast<uInt>(p.Window.size())) != Z_OK)
    {
      return false;
    }
    this->Out = p.Out;
    this->RingEnd = 0;
    std::fill(this->Ring.begin(), this->Ring.end(), 0);
    std::memcpy(this->Ring.data() + WindowSize - p.Window.size(), p.Window.data(), p.Window.size());
    this->Raw = true;
    this->End = false;
    this->InputEnded = false;
    return true;
  }

  FILE* In;
  std::shared_ptr<GzipIndex> Index;
  z_stream Z;
  bool Ok = false;
  bool Raw = false;
  bool End = false;
  bool InputEnded = false; ///< the compressed file has no more bytes
  long long InOffset = 0;  ///< compressed bytes consumed
  long long Out = 0;       ///< uncompressed bytes produced
  std::vector<unsigned char> Ring;
  size_t RingEnd = 0; ///< where the next output byte goes in Ring
  unsigned char Buffer[1 << 16];
};

ssize_t ReadGzip(void* cookie, char* buffer, size_t size)
{
  return static_cast<ssize_t>(static_cast<GzipReader*>(cookie)->Read(buffer, size));
}

int SeekGzip(void* cookie, off64_t* offset, int whence)
{
  auto* reader = static_cast<GzipReader*>(cookie);
  long long target = *offset;
  if (whence == SEEK_CUR)
  {
    target += reader->GetOut();
  }
  else if (whence != SEEK_SET)
  {
    return -1; // the uncompressed size is not known
  }
  if (target < 0 || !reader->Seek(target))
  {
    return -1;
  }
  *offset = reader->GetOut();
  return 0;
}

int CloseGzip(void* cookie)
{
  delete static_cast<GzipReader*>(cookie);
  return 0;
}
} // namespace

//------------------------------------------------------------------------------
void GzipIndex::Transfer(Packer& p) const
{
  p.Put(this->DamagedAt);
  p.Put(static_cast<unsigned long long>(this->Points.size()));
  for (const GzipAccessPoint& point : this->Points)
  {
    p.Put(point.Out);
    p.Put(point.In);
    p.Put(point.Bits);
    p.Put(point.Window);
  }
}

//------------------------------------------------------------------------------
void GzipIndex::Transfer(Unpacker& u)
{
  u.Get(this->DamagedAt);
  unsigned long long n = 0;
  u.Get(n);
  this->Points.assign(u.CanHold(n) ? n : 0, GzipAccessPoint());
  for (GzipAccessPoint& point : this->Points)
  {
    u.Get(point.Out);
    u.Get(point.In);
    u.Get(point.Bits);
    u.Get(point.Window);
  }
}

//------------------------------------------------------------------------------
bool IsGzipFile(const std::string& file)
{
  FILE* f = std::fopen(file.c_str(), "rb");
  if (!f)
  {
    return false;
  }
  unsigned char magic[2] = { 0, 0 };
  const bool gzip = std::fread(magic, 1, 2, f) == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
  std::fclose(f);
  return gzip;
}

//------------------------------------------------------------------------------
FILE* OpenGzip(const std::string& file, const std::shared_ptr<GzipIndex>& index)
{
  FILE* in = std::fopen(file.c_str(), "rb");
  if (!in || !index)
  {
    if (in)
    {
      std::fclose(in);
    }
    return nullptr;
  }
  auto* reader = new GzipReader(in, index);
  if (!reader->IsOk())
  {
    delete reader;
    return nullptr;
  }
  cookie_io_functions_t io;
  io.read = ReadGzip;
  io.write = nullptr;
  io.seek = SeekGzip;
  io.close = CloseGzip;
  FILE* stream = fopencookie(reader, "r", io);
  if (!stream)
  {
    delete reader;
    return nullptr;
  }
  std::setvbuf(stream, nullptr, _IOFBF, 1 << 16); // inflate in 64 KiB pieces, not BUFSIZ
  return stream;
}
} // namespace text
} // namespace paraviz
