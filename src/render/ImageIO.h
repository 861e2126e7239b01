// ParaViz: writing (and reading back) rendered images: PNG (zlib) and binary PPM.
#ifndef paraviz_ImageIO_h
#define paraviz_ImageIO_h

#include "SubImage.h"

#include <array>
#include <string>
#include <vector>

namespace paraviz
{

/// How two sub-images of the same size differ, over all RGBA bytes of every pixel.
struct ImageDifference
{
  bool SameSize = false;         ///< false: sizes differ, nothing else is meaningful
  long long DifferingPixels = 0; ///< pixels whose RGBA differ in any byte
  long long Pixels = 0;
  int MaxChannelDifference = 0; ///< largest |a - b| over the four bytes of all pixels
  double Fraction() const
  {
    return this->Pixels ? double(this->DifferingPixels) / this->Pixels : 0;
  }
  bool Identical() const { return this->SameSize && this->DifferingPixels == 0; }
};
ImageDifference CompareImages(const SubImage& a, const SubImage& b);

/// Number of non-empty (alpha != 0) pixels.
long long CountCoveredPixels(const SubImage& image);

/// An 8-bit image in file order: rows top to bottom, Channels (3 = RGB, 4 = RGBA) bytes a pixel.
struct ByteImage
{
  int Width = 0;
  int Height = 0;
  int Channels = 3;
  std::vector<unsigned char> Pixels;
};

/**
 * Converts a SubImage (rows bottom to top, RGBA) to a top-to-bottom image. With channels 3 every
 * pixel is composited over `background` by its alpha (c*a + bg*(255-a))/255, rounded; with
 * channels 4 the RGBA bytes are kept as they are. Returns false for channels other than 3 or 4 or
 * an image whose Color array does not match its size.
 */
bool ToByteImage(const SubImage& image, const std::array<unsigned char, 3>& background,
                 int channels, ByteImage& out);

/// Writes an 8-bit RGB or RGBA PNG (zlib-compressed, filter type 0). False with *error on failure.
bool WritePNG(const std::string& fileName, const ByteImage& image, std::string* error = nullptr);
/// Writes a binary PPM (P6, RGB; an RGBA image loses its alpha).
bool WritePPM(const std::string& fileName, const ByteImage& image, std::string* error = nullptr);

/// Convenience: SubImage over a background, format chosen by the extension (.png or .ppm).
bool WriteImage(const std::string& fileName, const SubImage& image,
                const std::array<unsigned char, 3>& background, std::string* error = nullptr);

/**
 * Reads a PNG of 8-bit gray, gray+alpha, RGB or RGBA, non-interlaced (what WritePNG and most tools
 * write; palette, 16-bit and interlaced files are refused with an error). Channels of the result:
 * 3 for gray/RGB, 4 for gray+alpha/RGBA (gray expanded).
 */
bool ReadPNG(const std::string& fileName, ByteImage& image, std::string* error = nullptr);

} // namespace paraviz

#endif
