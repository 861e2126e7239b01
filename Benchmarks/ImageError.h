// ParaViz benchmarks: how far a composited image is from the serial reference render.
#ifndef paraviz_bench_ImageError_h
#define paraviz_bench_ImageError_h

#include "SubImage.h"

#include <cstdint>
#include <string>

namespace paraviz
{
namespace bench
{

/**
 * Pixel-wise difference of two RGBA8 images of the same size. Every empty pixel (alpha 0)
 * counts as 0x00000000 whatever its RGB bytes, in both images.
 * Fraction: pixels where any channel differs, over all pixels. MaxChannel: largest absolute
 * difference of one channel (0-255). PSNR: 10 log10(255^2 / MSE), MSE over the four channels of
 * all pixels; +infinity for identical images.
 */
struct ImageError
{
  std::uint64_t DifferingPixels = 0;
  double Fraction = 0;
  int MaxChannel = 0;
  double PSNR = 0;
  bool Valid = false; ///< false when the sizes differ (then the other fields are meaningless)
};

ImageError MeasureImageError(const SubImage& result, const SubImage& reference);

/// Fraction of non-empty pixels (how much of the image the scene covers).
double Coverage(const SubImage& image);

/// "inf" for infinity, otherwise the value with `digits` significant digits.
std::string FormatNumber(double value, int digits = 6);

} // namespace bench
} // namespace paraviz

#endif
