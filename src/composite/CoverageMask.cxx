#include "CoverageMask.h"

#include "SubImage.h"

#include <algorithm>

namespace paraviz
{

void EncodeCoverage(const uint32_t* color, int begin, int end, std::vector<uint32_t>& out,
                    uint32_t minAlpha)
{
  int p = begin;
  while (p < end)
  {
    const int s = NextPixelOfKind(color, p, end, true, minAlpha);
    if (s == end)
    {
      return;
    }
    const int e = NextPixelOfKind(color, s + 1, end, false, minAlpha);
    out.push_back(static_cast<uint32_t>(s - p));
    out.push_back(static_cast<uint32_t>(e - s));
    p = e;
  }
}

bool DecodeCoverage(const uint32_t* runs, size_t count, int begin, int end,
                    std::vector<PixelInterval>& covered)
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

std::vector<PixelInterval> UncoveredIntervals(int begin, int end,
                                              const std::vector<PixelInterval>& covered)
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

void CoveredIntervals(const uint32_t* color, int begin, int end,
                      std::vector<PixelInterval>& covered, uint32_t minAlpha)
{
  covered.clear();
  int p = begin;
  while (p < end)
  {
    const int s = NextPixelOfKind(color, p, end, true, minAlpha);
    if (s == end)
    {
      return;
    }
    p = NextPixelOfKind(color, s + 1, end, false, minAlpha);
    covered.emplace_back(s, p);
  }
}

void UniteIntervals(const std::vector<PixelInterval>& a, const std::vector<PixelInterval>& b,
                    std::vector<PixelInterval>& out)
{
  out.clear();
  out.reserve(a.size() + b.size());
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size())
  {
    const PixelInterval& next =
      j == b.size() || (i < a.size() && a[i].first <= b[j].first) ? a[i++] : b[j++];
    if (!out.empty() && next.first <= out.back().second)
    {
      out.back().second = std::max(out.back().second, next.second);
    }
    else
    {
      out.push_back(next);
    }
  }
}

void SubtractIntervals(const std::vector<PixelInterval>& a, const std::vector<PixelInterval>& b,
                       std::vector<PixelInterval>& out)
{
  out.clear();
  size_t j = 0;
  for (const PixelInterval& u : a)
  {
    int p = u.first;
    while (j < b.size() && b[j].second <= p)
    {
      ++j; // b[j] ends before what is left of u
    }
    for (size_t k = j; k < b.size() && b[k].first < u.second; ++k)
    {
      if (b[k].first > p)
      {
        out.emplace_back(p, b[k].first);
      }
      p = std::max(p, b[k].second);
    }
    if (p < u.second)
    {
      out.emplace_back(p, u.second);
    }
  }
}

void EncodeIntervals(const std::vector<PixelInterval>& intervals, std::vector<uint32_t>& out)
{
  int p = intervals.empty() ? 0 : intervals.front().first;
  for (const PixelInterval& c : intervals)
  {
    out.push_back(static_cast<uint32_t>(c.first - p));
    out.push_back(static_cast<uint32_t>(c.second - c.first));
    p = c.second;
  }
}

void PackVarints(const uint32_t* values, size_t count, std::vector<uint8_t>& out)
{
  for (size_t i = 0; i < count; ++i)
  {
    uint32_t v = values[i];
    while (v >= 0x80u)
    {
      out.push_back(static_cast<uint8_t>(v | 0x80u));
      v >>= 7;
    }
    out.push_back(static_cast<uint8_t>(v));
  }
}

bool UnpackVarints(const uint8_t* bytes, size_t count, std::vector<uint32_t>& out)
{
  out.clear();
  uint64_t v = 0;
  int shift = 0;
  for (size_t i = 0; i < count; ++i)
  {
    v |= static_cast<uint64_t>(bytes[i] & 0x7fu) << shift;
    if ((bytes[i] & 0x80u) == 0)
    {
      if (v > 0xffffffffull)
      {
        return false;
      }
      out.push_back(static_cast<uint32_t>(v));
      v = 0;
      shift = 0;
    }
    else if ((shift += 7) > 28)
    {
      return false;
    }
  }
  return shift == 0;
}

} // namespace paraviz
