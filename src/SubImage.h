// ParaViz core: sub-images and their integration (paper, Table 3).
#ifndef paraviz_SubImage_h
#define paraviz_SubImage_h

#include <cstdint>
#include <vector>

namespace paraviz
{

/**
 * One rank's rendered image: Width x Height RGBA8 pixels packed in a uint32_t each (byte 0 = R,
 * byte 3 = A, i.e. the memory layout of glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE)), rows bottom to
 * top. Alpha 0 means empty. Depth (one float in [0,1] per pixel, 1 = far) is only present for the
 * Z-buffer baseline; the ParaViz compositor never reads or sends it.
 *
 * [Begin, End) is the span of pixel indices between the first and last non-empty pixel
 * (Begin == End when the image is empty). Pixels outside the span are empty.
 */
struct SubImage
{
  int Width = 0;
  int Height = 0;
  std::vector<uint32_t> Color;
  std::vector<float> Depth;
  int Begin = 0;
  int End = 0;

  void Resize(int width, int height, bool withDepth);
  /// Sets every pixel empty (and depth to 1).
  void Clear();
  int NumberOfPixels() const { return this->Width * this->Height; }
  bool HasDepth() const { return !this->Depth.empty(); }
  bool IsEmpty() const { return this->Begin >= this->End; }
  /// Recomputes [Begin, End) by scanning from both ends for non-empty pixels.
  void ComputeSpan();
};

inline bool IsEmptyPixel(uint32_t rgba)
{
  return (rgba >> 24) == 0;
}

/**
 * The first pixel index in [p, end) that is non-empty (nonEmpty true) or empty (false), end when
 * there is none. Tests 16 pixels at a time (a count the compiler vectorizes), then pixel by pixel
 * inside the block that holds the answer: the scans of the composite step (spans, coverage
 * intervals, run packing) read every pixel of the span once, and most blocks of a dense or an
 * empty region are all of one kind.
 */
inline int NextPixelOfKind(const uint32_t* color, int p, int end, bool nonEmpty)
{
  const int block = 16;
  while (end - p >= block)
  {
    int n = 0;
    for (int k = 0; k < block; ++k)
    {
      n += (color[p + k] >> 24) != 0;
    }
    if (nonEmpty ? n != 0 : n != block)
    {
      break;
    }
    p += block;
  }
  while (p < end && IsEmptyPixel(color[p]) == nonEmpty)
  {
    ++p;
  }
  return p;
}

/**
 * Table 3. Integrates `received` pixels (the span [begin, end) of a sub-image of the same size,
 * with visibility rank receivedRank) into `local` (visibility rank localRank). Where the local
 * image is in front (localRank < receivedRank) only its empty pixels take the received pixel;
 * otherwise every non-empty received pixel replaces the local one. Updates local's span to the
 * union and returns min(localRank, receivedRank). receivedColor points at the first pixel of
 * the span (pixel `begin`), not at pixel 0.
 */
int IntegrateByRank(SubImage& local, int localRank, const uint32_t* receivedColor, int begin,
                    int end, int receivedRank);

/**
 * The Z-buffer baseline: for every pixel of the span the nearer (smaller depth) of the two wins;
 * on equal depth the local pixel stays. Both color and depth of the winner are kept.
 */
void IntegrateByDepth(SubImage& local, const uint32_t* receivedColor, const float* receivedDepth,
                      int begin, int end);

} // namespace paraviz

#endif
