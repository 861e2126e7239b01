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
 * Blend says how pixels meet (the same on every rank of a frame). Off (opaque frames): a
 * non-empty pixel hides everything behind it, so Table 3 keeps the front one. On (translucent
 * frames): pixels are premultiplied colour + alpha (what OpenGL's blending and depth peeling
 * leave over a transparent black background) and meet by the "over" operator, front over back;
 * only a pixel of alpha 255 hides what is behind it (HidingAlpha), which is what the coverage
 * masks and the direct exchange then leave out. Opaque pixels (alpha 255) give the same result
 * either way; Blend costs a multiply per channel where Off costs a select.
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
  bool Blend = false;

  /// The least alpha of a pixel that hides what is behind it: 1 (any non-empty pixel) without
  /// Blend, 255 with it.
  uint32_t HidingAlpha() const { return this->Blend ? 255u : 1u; }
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
 * The first pixel index in [p, end) whose alpha is at least minAlpha (nonEmpty true) or below it
 * (false), end when there is none; minAlpha 1 (the default) asks for non-empty / empty pixels,
 * SubImage::HidingAlpha() for pixels that hide / let through. Tests 16 pixels at a time (a count
 * the compiler vectorizes), then pixel by pixel inside the block that holds the answer: the scans
 * of the composite step (spans, coverage intervals, run packing) read every pixel of the span once,
 * and most blocks of a dense or an empty region are all of one kind.
 */
inline int NextPixelOfKind(const uint32_t* color, int p, int end, bool nonEmpty,
                           uint32_t minAlpha = 1)
{
  const int block = 16;
  while (end - p >= block)
  {
    int n = 0;
    for (int k = 0; k < block; ++k)
    {
      n += (color[p + k] >> 24) >= minAlpha;
    }
    if (nonEmpty ? n != 0 : n != block)
    {
      break;
    }
    p += block;
  }
  while (p < end && ((color[p] >> 24) >= minAlpha) != nonEmpty)
  {
    ++p;
  }
  return p;
}

/**
 * Premultiplied "over": front + back * (255 - alpha(front)) / 255 per channel (alpha too),
 * rounded to nearest, saturated at 255 (premultiplied inputs never reach it). An empty front
 * gives back, an opaque front gives front.
 */
inline uint32_t OverPixel(uint32_t front, uint32_t back)
{
  const uint32_t k = 255u - (front >> 24);
  // Two channels per 32-bit word, 16 bits each: R and B, then G and A.
  auto scale = [k](uint32_t lanes)
  {
    uint32_t t = lanes * k + 0x00800080u;
    return ((t + ((t >> 8) & 0x00FF00FFu)) >> 8) & 0x00FF00FFu;
  };
  auto add = [](uint32_t a, uint32_t b)
  {
    uint32_t s = a + b; // <= 0x01FE01FE
    const uint32_t carry = s & 0x01000100u;
    return (s | (carry - (carry >> 8))) & 0x00FF00FFu;
  };
  const uint32_t rb = add(front & 0x00FF00FFu, scale(back & 0x00FF00FFu));
  const uint32_t ga = add((front >> 8) & 0x00FF00FFu, scale((back >> 8) & 0x00FF00FFu));
  return rb | (ga << 8);
}

/**
 * Table 3. Integrates `received` pixels (the span [begin, end) of a sub-image of the same size,
 * with visibility rank receivedRank) into `local` (visibility rank localRank). Where the local
 * image is in front (localRank < receivedRank) only its empty pixels take the received pixel;
 * otherwise every non-empty received pixel replaces the local one. With local.Blend the two
 * meet by OverPixel instead, the one of lower rank in front. Updates local's span to the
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
