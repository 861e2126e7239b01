#include "ImageError.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace paraviz
{
namespace bench
{

namespace
{
inline uint32_t Normalized(uint32_t p)
{
  return IsEmptyPixel(p) ? 0u : p;
}
} // namespace

ImageError MeasureImageError(const SubImage& result, const SubImage& reference)
{
  ImageError e;
  if (result.Width != reference.Width || result.Height != reference.Height ||
      result.Color.size() != reference.Color.size() ||
      static_cast<int>(result.Color.size()) != result.NumberOfPixels())
  {
    return e;
  }
  e.Valid = true;
  const std::size_t n = result.Color.size();
  double sumSquares = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const uint32_t a = Normalized(result.Color[i]);
    const uint32_t b = Normalized(reference.Color[i]);
    if (a == b)
    {
      continue;
    }
    ++e.DifferingPixels;
    for (int c = 0; c < 4; ++c)
    {
      const int d =
        std::abs(static_cast<int>((a >> (8 * c)) & 0xff) - static_cast<int>((b >> (8 * c)) & 0xff));
      if (d > e.MaxChannel)
      {
        e.MaxChannel = d;
      }
      sumSquares += static_cast<double>(d) * d;
    }
  }
  e.Fraction = n ? static_cast<double>(e.DifferingPixels) / static_cast<double>(n) : 0.0;
  if (sumSquares == 0)
  {
    e.PSNR = std::numeric_limits<double>::infinity();
  }
  else
  {
    const double mse = sumSquares / (4.0 * static_cast<double>(n));
    e.PSNR = 10.0 * std::log10(255.0 * 255.0 / mse);
  }
  return e;
}

double Coverage(const SubImage& image)
{
  if (image.Color.empty())
  {
    return 0;
  }
  std::size_t full = 0;
  for (uint32_t p : image.Color)
  {
    full += IsEmptyPixel(p) ? 0 : 1;
  }
  return static_cast<double>(full) / static_cast<double>(image.Color.size());
}

std::string FormatNumber(double value, int digits)
{
  if (std::isinf(value))
  {
    return value > 0 ? "inf" : "-inf";
  }
  if (std::isnan(value))
  {
    return "NA";
  }
  std::ostringstream s;
  s.precision(digits);
  s << value;
  return s.str();
}

} // namespace bench
} // namespace paraviz
