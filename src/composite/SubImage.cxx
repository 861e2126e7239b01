#include "SubImage.h"

#include <algorithm>

namespace paraviz
{

void SubImage::Resize(int width, int height, bool withDepth)
{
  this->Width = std::max(width, 0);
  this->Height = std::max(height, 0);
  this->Color.assign(static_cast<size_t>(this->Width) * this->Height, 0u);
  if (withDepth)
  {
    this->Depth.assign(this->Color.size(), 1.0f);
  }
  else
  {
    this->Depth.clear();
  }
  this->Begin = this->End = 0;
}

void SubImage::Clear()
{
  std::fill(this->Color.begin(), this->Color.end(), 0u);
  std::fill(this->Depth.begin(), this->Depth.end(), 1.0f);
  this->Begin = this->End = 0;
}

void SubImage::ComputeSpan()
{
  const int n = this->NumberOfPixels();
  int b = NextPixelOfKind(this->Color.data(), 0, n, true);
  int e = n;
  while (e > b && IsEmptyPixel(this->Color[e - 1]))
  {
    --e;
  }
  if (b == e)
  {
    b = e = 0;
  }
  this->Begin = b;
  this->End = e;
}

namespace
{
void UniteSpan(SubImage& local, int begin, int end)
{
  if (begin >= end)
  {
    return;
  }
  if (local.IsEmpty())
  {
    local.Begin = begin;
    local.End = end;
  }
  else
  {
    local.Begin = std::min(local.Begin, begin);
    local.End = std::max(local.End, end);
  }
}
} // namespace

int IntegrateByRank(SubImage& local, int localRank, const uint32_t* receivedColor, int begin,
                    int end, int receivedRank)
{
  uint32_t* dst = local.Color.data() + begin;
  const int n = end - begin;
  if (local.Blend)
  {
    if (localRank < receivedRank)
    {
      for (int p = 0; p < n; ++p)
      {
        dst[p] = OverPixel(dst[p], receivedColor[p]);
      }
    }
    else
    {
      for (int p = 0; p < n; ++p)
      {
        dst[p] = OverPixel(receivedColor[p], dst[p]);
      }
    }
  }
  else if (localRank < receivedRank)
  {
    // Local is in front: received pixels only fill the local holes. (Written as a select that
    // stores every pixel, which the compiler vectorizes; a conditional store it does not.)
    for (int p = 0; p < n; ++p)
    {
      dst[p] = IsEmptyPixel(dst[p]) ? receivedColor[p] : dst[p];
    }
  }
  else
  {
    // Received is in front (or tied: equal ranks never overlap): its opaque pixels win.
    for (int p = 0; p < n; ++p)
    {
      dst[p] = IsEmptyPixel(receivedColor[p]) ? dst[p] : receivedColor[p];
    }
  }
  UniteSpan(local, begin, end);
  return std::min(localRank, receivedRank);
}

void IntegrateByDepth(SubImage& local, const uint32_t* receivedColor, const float* receivedDepth,
                      int begin, int end)
{
  uint32_t* color = local.Color.data() + begin;
  float* depth = local.Depth.data() + begin;
  const int n = end - begin;
  for (int p = 0; p < n; ++p)
  {
    const bool nearer = receivedDepth[p] < depth[p];
    depth[p] = nearer ? receivedDepth[p] : depth[p];
    color[p] = nearer ? receivedColor[p] : color[p];
  }
  UniteSpan(local, begin, end);
}

} // namespace paraviz
