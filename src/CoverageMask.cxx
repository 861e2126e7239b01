#include "CoverageMask.h"

#include "SubImage.h"

#include <algorithm>

namespace paraviz
{

void EncodeCoverage(const uint32_t* color, int begin, int end, std::vector<uint32_t>& out)
{
  int p = begin;
  while (p < end)
  {
    int s = p;
    while (s < end && IsEmptyPixel(color[s]))
    {
      ++s;
    }
    if (s == end)
    {
      return;
    }
    int e = s + 1;
    while (e < end && !IsEmptyPixel(color[e]))
    {
      ++e;
    }
    out.push_back(static_cast<uint32_t>(s - p));
    out.push_back(static_cast<uint32_t>(e - s));
    p = e;
  }
}

bool DecodeCoverage(
  const uint32_t* runs, size_t count, int begin, int end, std::vector<PixelInterval>& covered)
{
  covered.clear();
  if (count % 2 != 0)
  {
    return false;
  }
  long long p = begin;
  for (size_t w = 0; w < count; w += 2)
  {
    const long long s = p + runs[w];
    const long long e = s + runs[w + 1];
    if (runs[w + 1] == 0 || e > end || (w > 0 && runs[w] == 0))
    {
      return false;
    }
    covered.emplace_back(static_cast<int>(s), static_cast<int>(e));
    p = e;
  }
  return true;
}

std::vector<PixelInterval> UncoveredIntervals(
  int begin, int end, const std::vector<PixelInterval>& covered)
{
  std::vector<PixelInterval> out;
  int p = begin;
  for (const PixelInterval& c : covered)
  {
    if (c.first >= end)
    {
      break;
    }
    if (c.first > p)
    {
      out.emplace_back(p, c.first);
    }
    p = std::max(p, c.second);
  }
  if (p < end)
  {
    out.emplace_back(p, end);
  }
  return out;
}

} // namespace paraviz
