#include "ImageIO.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

namespace paraviz
{

namespace
{

bool Fail(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}

void PutU32(std::vector<unsigned char>& out, uint32_t v)
{
  out.push_back(static_cast<unsigned char>(v >> 24));
  out.push_back(static_cast<unsigned char>(v >> 16));
  out.push_back(static_cast<unsigned char>(v >> 8));
  out.push_back(static_cast<unsigned char>(v));
}

uint32_t GetU32(const unsigned char* p)
{
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

void PutChunk(std::vector<unsigned char>& out, const char type[4],
              const std::vector<unsigned char>& data)
{
  PutU32(out, static_cast<uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, out.data() + start, static_cast<uInt>(out.size() - start));
  PutU32(out, static_cast<uint32_t>(crc));
}

const unsigned char PngSignature[8] = { 137, 80, 78, 71, 13, 10, 26, 10 };

int Paeth(int a, int b, int c)
{
  const int p = a + b - c;
  const int pa = std::abs(p - a);
  const int pb = std::abs(p - b);
  const int pc = std::abs(p - c);
  if (pa <= pb && pa <= pc)
  {
    return a;
  }
  return pb <= pc ? b : c;
}

bool EndsWith(const std::string& s, const char* suffix)
{
  const std::size_t n = std::strlen(suffix);
  if (s.size() < n)
  {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    char c = s[s.size() - n + i];
    if (c >= 'A' && c <= 'Z')
    {
      c = static_cast<char>(c - 'A' + 'a');
    }
    if (c != suffix[i])
    {
      return false;
    }
  }
  return true;
}

} // namespace

ImageDifference CompareImages(const SubImage& a, const SubImage& b)
{
  ImageDifference d;
  d.SameSize = a.Width == b.Width && a.Height == b.Height && a.Color.size() == b.Color.size() &&
    a.Color.size() == static_cast<std::size_t>(a.Width) * a.Height;
  if (!d.SameSize)
  {
    return d;
  }
  d.Pixels = static_cast<long long>(a.Color.size());
  for (std::size_t i = 0; i < a.Color.size(); ++i)
  {
    const uint32_t p = a.Color[i], q = b.Color[i];
    if (p != q)
    {
      ++d.DifferingPixels;
      for (int c = 0; c < 4; ++c)
      {
        const int u = static_cast<int>((p >> (8 * c)) & 0xffu);
        const int v = static_cast<int>((q >> (8 * c)) & 0xffu);
        d.MaxChannelDifference = std::max(d.MaxChannelDifference, std::abs(u - v));
      }
    }
  }
  return d;
}

long long CountCoveredPixels(const SubImage& image)
{
  long long n = 0;
  for (uint32_t p : image.Color)
  {
    n += IsEmptyPixel(p) ? 0 : 1;
  }
  return n;
}

bool ToByteImage(const SubImage& image, const std::array<unsigned char, 3>& background,
                 int channels, ByteImage& out)
{
  if ((channels != 3 && channels != 4) || image.Width < 0 || image.Height < 0 ||
      image.Color.size() != static_cast<std::size_t>(image.Width) * image.Height)
  {
    return false;
  }
  out.Width = image.Width;
  out.Height = image.Height;
  out.Channels = channels;
  out.Pixels.resize(static_cast<std::size_t>(image.Width) * image.Height * channels);
  for (int y = 0; y < image.Height; ++y)
  {
    const uint32_t* src =
      image.Color.data() + static_cast<std::size_t>(image.Height - 1 - y) * image.Width;
    unsigned char* dst = out.Pixels.data() + static_cast<std::size_t>(y) * image.Width * channels;
    for (int x = 0; x < image.Width; ++x)
    {
      const uint32_t p = src[x];
      const unsigned a = p >> 24;
      for (int c = 0; c < 3; ++c)
      {
        const unsigned v = (p >> (8 * c)) & 0xffu;
        dst[c] = channels == 4
          ? static_cast<unsigned char>(v)
          : static_cast<unsigned char>((v * a + background[c] * (255u - a) + 127u) / 255u);
      }
      if (channels == 4)
      {
        dst[3] = static_cast<unsigned char>(a);
      }
      dst += channels;
    }
  }
  return true;
}

bool WritePNG(const std::string& fileName, const ByteImage& image, std::string* error)
{
  if ((image.Channels != 3 && image.Channels != 4) || image.Width < 1 || image.Height < 1 ||
      image.Pixels.size() != static_cast<std::size_t>(image.Width) * image.Height * image.Channels)
  {
    return Fail(error, "WritePNG: invalid image (need width, height >= 1, 3 or 4 channels)");
  }
  const std::size_t rowBytes = static_cast<std::size_t>(image.Width) * image.Channels;
  std::vector<unsigned char> raw;
  raw.reserve((rowBytes + 1) * image.Height);
  for (int y = 0; y < image.Height; ++y)
  {
    raw.push_back(0); // filter type None
    const unsigned char* row = image.Pixels.data() + y * rowBytes;
    raw.insert(raw.end(), row, row + rowBytes);
  }
  uLongf zsize = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> z(zsize);
  if (compress2(z.data(), &zsize, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
  {
    return Fail(error, "WritePNG: zlib compression failed");
  }
  z.resize(zsize);

  std::vector<unsigned char> file(PngSignature, PngSignature + 8);
  std::vector<unsigned char> ihdr;
  PutU32(ihdr, static_cast<uint32_t>(image.Width));
  PutU32(ihdr, static_cast<uint32_t>(image.Height));
  ihdr.push_back(8);                           // bit depth
  ihdr.push_back(image.Channels == 4 ? 6 : 2); // color type RGBA / RGB
  ihdr.push_back(0);                           // deflate
  ihdr.push_back(0);                           // adaptive filtering
  ihdr.push_back(0);                           // no interlace
  PutChunk(file, "IHDR", ihdr);
  PutChunk(file, "IDAT", z);
  PutChunk(file, "IEND", {});

  std::ofstream out(fileName, std::ios::binary);
  if (!out)
  {
    return Fail(error, "WritePNG: cannot open '" + fileName + "' for writing");
  }
  out.write(reinterpret_cast<const char*>(file.data()), static_cast<std::streamsize>(file.size()));
  if (!out)
  {
    return Fail(error, "WritePNG: write to '" + fileName + "' failed");
  }
  return true;
}

bool WritePPM(const std::string& fileName, const ByteImage& image, std::string* error)
{
  if ((image.Channels != 3 && image.Channels != 4) || image.Width < 1 || image.Height < 1 ||
      image.Pixels.size() != static_cast<std::size_t>(image.Width) * image.Height * image.Channels)
  {
    return Fail(error, "WritePPM: invalid image (need width, height >= 1, 3 or 4 channels)");
  }
  std::ofstream out(fileName, std::ios::binary);
  if (!out)
  {
    return Fail(error, "WritePPM: cannot open '" + fileName + "' for writing");
  }
  out << "P6\n" << image.Width << " " << image.Height << "\n255\n";
  if (image.Channels == 3)
  {
    out.write(reinterpret_cast<const char*>(image.Pixels.data()),
              static_cast<std::streamsize>(image.Pixels.size()));
  }
  else
  {
    std::vector<unsigned char> rgb;
    rgb.reserve(static_cast<std::size_t>(image.Width) * image.Height * 3);
    for (std::size_t i = 0; i < image.Pixels.size(); i += 4)
    {
      rgb.insert(rgb.end(), image.Pixels.begin() + i, image.Pixels.begin() + i + 3);
    }
    out.write(reinterpret_cast<const char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
  }
  if (!out)
  {
    return Fail(error, "WritePPM: write to '" + fileName + "' failed");
  }
  return true;
}

bool WriteImage(const std::string& fileName, const SubImage& image,
                const std::array<unsigned char, 3>& background, std::string* error)
{
  ByteImage bytes;
  if (!ToByteImage(image, background, 3, bytes))
  {
    return Fail(error, "WriteImage: invalid SubImage");
  }
  if (EndsWith(fileName, ".png"))
  {
    return WritePNG(fileName, bytes, error);
  }
  if (EndsWith(fileName, ".ppm"))
  {
    return WritePPM(fileName, bytes, error);
  }
  return Fail(error, "WriteImage: unknown image format of '" + fileName + "' (use .png or .ppm)");
}

bool ReadPNG(const std::string& fileName, ByteImage& image, std::string* error)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    return Fail(error, "ReadPNG: cannot open '" + fileName + "'");
  }
  const std::vector<unsigned char> file((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  if (file.size() < 8 || std::memcmp(file.data(), PngSignature, 8) != 0)
  {
    return Fail(error, "ReadPNG: '" + fileName + "' is not a PNG file");
  }
  std::size_t pos = 8;
  uint32_t width = 0, height = 0;
  int depth = 0, colorType = -1, interlace = 0;
  bool haveHeader = false, ended = false;
  std::vector<unsigned char> z;
  while (pos + 12 <= file.size())
  {
    const uint32_t len = GetU32(file.data() + pos);
    if (len > file.size() - pos - 12)
    {
      return Fail(error, "ReadPNG: truncated chunk in '" + fileName + "'");
    }
    const unsigned char* type = file.data() + pos + 4;
    const unsigned char* data = type + 4;
    uLong crc = crc32(0L, Z_NULL, 0);
    crc = crc32(crc, type, len + 4);
    if (static_cast<uint32_t>(crc) != GetU32(data + len))
    {
      return Fail(error, "ReadPNG: CRC mismatch in '" + fileName + "'");
    }
    if (std::memcmp(type, "IHDR", 4) == 0 && len == 13)
    {
      width = GetU32(data);
      height = GetU32(data + 4);
      depth = data[8];
      colorType = data[9];
      interlace = data[12];
      haveHeader = true;
    }
    else if (std::memcmp(type, "IDAT", 4) == 0)
    {
      z.insert(z.end(), data, data + len);
    }
    else if (std::memcmp(type, "IEND", 4) == 0)
    {
      ended = true;
      break;
    }
    pos += 12 + len;
  }
  if (!haveHeader || !ended)
  {
    return Fail(error, "ReadPNG: '" + fileName + "' lacks IHDR or IEND");
  }
  int inChannels = 0;
  switch (colorType)
  {
    case 0:
      inChannels = 1;
      break;
    case 2:
      inChannels = 3;
      break;
    case 4:
      inChannels = 2;
      break;
    case 6:
      inChannels = 4;
      break;
    default:
      break;
  }
  if (depth != 8 || inChannels == 0 || interlace != 0 || width == 0 || height == 0 ||
      width > 65536 || height > 65536)
  {
    return Fail(error,
                "ReadPNG: unsupported PNG '" + fileName +
                  "' (only 8-bit gray/RGB/gray+alpha/RGBA, non-interlaced)");
  }
  const std::size_t rowBytes = static_cast<std::size_t>(width) * inChannels;
  std::vector<unsigned char> raw((rowBytes + 1) * height);
  uLongf rawSize = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &rawSize, z.data(), static_cast<uLong>(z.size())) != Z_OK ||
      rawSize != raw.size())
  {
    return Fail(error, "ReadPNG: corrupt image data in '" + fileName + "'");
  }
  std::vector<unsigned char> pixels(rowBytes * height);
  for (uint32_t y = 0; y < height; ++y)
  {
    const unsigned char filter = raw[y * (rowBytes + 1)];
    const unsigned char* src = raw.data() + y * (rowBytes + 1) + 1;
    unsigned char* dst = pixels.data() + y * rowBytes;
    const unsigned char* prev = y > 0 ? dst - rowBytes : nullptr;
    for (std::size_t i = 0; i < rowBytes; ++i)
    {
      const int a = i >= static_cast<std::size_t>(inChannels) ? dst[i - inChannels] : 0;
      const int b = prev ? prev[i] : 0;
      const int c = (prev && i >= static_cast<std::size_t>(inChannels)) ? prev[i - inChannels] : 0;
      int v = src[i];
      switch (filter)
      {
        case 0:
          break;
        case 1:
          v += a;
          break;
        case 2:
          v += b;
          break;
        case 3:
          v += (a + b) / 2;
          break;
        case 4:
          v += Paeth(a, b, c);
          break;
        default:
          return Fail(error, "ReadPNG: bad filter type in '" + fileName + "'");
      }
      dst[i] = static_cast<unsigned char>(v);
    }
  }
  image.Width = static_cast<int>(width);
  image.Height = static_cast<int>(height);
  image.Channels = (inChannels == 2 || inChannels == 4) ? 4 : 3;
  image.Pixels.resize(static_cast<std::size_t>(width) * height * image.Channels);
  for (std::size_t p = 0; p < static_cast<std::size_t>(width) * height; ++p)
  {
    const unsigned char* s = pixels.data() + p * inChannels;
    unsigned char* d = image.Pixels.data() + p * image.Channels;
    if (inChannels <= 2)
    {
      d[0] = d[1] = d[2] = s[0];
      if (inChannels == 2)
      {
        d[3] = s[1];
      }
    }
    else
    {
      std::memcpy(d, s, image.Channels);
    }
  }
  return true;
}

} // namespace paraviz
