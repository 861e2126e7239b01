// ParaViz core: coverage masks for occlusion-aware sending.
#ifndef paraviz_CoverageMask_h
#define paraviz_CoverageMask_h

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace paraviz
{

/// A half-open interval [first, second) of pixel indices.
using PixelInterval = std::pair<int, int>;

/**
 * Run-length encodes which pixels of [begin, end) of `color` are covered: alpha >= minAlpha
 * (1: non-empty; SubImage::HidingAlpha() for the pixels that hide what is behind them).
 *
 * Input: color points at pixel 0 of an image; [begin, end) is the range to describe.
 * Output: appended to `out`, alternating run lengths "uncovered, covered, uncovered, covered,
 * ..." starting at `begin` with an uncovered run (0 when pixel `begin` is covered); the trailing
 * uncovered run is left out, so the count is always even. A dense image gives two words.
 */
void EncodeCoverage(const uint32_t* color, int begin, int end, std::vector<uint32_t>& out,
                    uint32_t minAlpha = 1);

/**
 * Decodes EncodeCoverage's runs for the range [begin, end) into the covered intervals (sorted,
 * disjoint, absolute pixel indices). Returns false, with `covered` unspecified, when the runs
 * are malformed (odd count, a covered run of length 0 after the first pair, or past `end`).
 */
bool DecodeCoverage(const uint32_t* runs, size_t count, int begin, int end,
                    std::vector<PixelInterval>& covered);

/**
 * The sub-intervals of [begin, end) that `covered` (sorted, disjoint) leaves out, in order.
 * Without covered intervals this is [begin, end) itself (nothing when begin >= end).
 */
std::vector<PixelInterval> UncoveredIntervals(int begin, int end,
                                              const std::vector<PixelInterval>& covered);

/**
 * The covered intervals of an image's pixels [begin, end): its runs of pixels of alpha >=
 * minAlpha (1: non-empty), in order (what EncodeCoverage describes, as intervals). Replaces the
 * contents of `covered`.
 */
void CoveredIntervals(const uint32_t* color, int begin, int end,
                      std::vector<PixelInterval>& covered, uint32_t minAlpha = 1);

/**
 * The union of two sorted, disjoint interval lists, sorted and disjoint (touching intervals
 * merged). `out` must not alias a or b.
 */
void UniteIntervals(const std::vector<PixelInterval>& a, const std::vector<PixelInterval>& b,
                    std::vector<PixelInterval>& out);

/**
 * The parts of `a` outside `b` (both sorted, disjoint), sorted and disjoint: a \ b. `out` must
 * not alias a or b.
 */
void SubtractIntervals(const std::vector<PixelInterval>& a, const std::vector<PixelInterval>& b,
                       std::vector<PixelInterval>& out);

/**
 * EncodeCoverage's runs for covered intervals (sorted, disjoint, non-empty) instead of an image,
 * starting at intervals.front().first (the range [first start, last end), which is what the
 * decoder must be given). Appends to `out`; nothing for no intervals.
 */
void EncodeIntervals(const std::vector<PixelInterval>& intervals, std::vector<uint32_t>& out);

/**
 * The wire form of mask runs: each value as a little-endian base-128 varint (7 bits per byte,
 * high bit set on all but the last byte), so the short runs of a mask cost one or two bytes
 * instead of four. PackVarints appends to `out`; UnpackVarints replaces `out` and returns false
 * when the bytes end inside a value or a value does not fit 32 bits.
 */
void PackVarints(const uint32_t* values, size_t count, std::vector<uint8_t>& out);
bool UnpackVarints(const uint8_t* bytes, size_t count, std::vector<uint32_t>& out);

} // namespace paraviz

#endif
