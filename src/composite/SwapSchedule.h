// ParaViz core: the visibility-ordered binary-swap schedule over the grid's contiguous groups.
#ifndef paraviz_SwapSchedule_h
#define paraviz_SwapSchedule_h

#include <array>
#include <vector>

namespace paraviz
{

/**
 * One step of a box's swap exchange. Partner is a box index (i + Px*(j + Py*k)) that differs from
 * this box along Axis only. [Lo, Hi] and [PartnerLo, PartnerHi] are the index intervals along
 * Axis of the two groups that merge (adjacent: Hi + 1 == PartnerLo or PartnerHi + 1 == Lo); on
 * the axes before Axis both groups span the whole grid, on the axes after it their box's slab.
 *
 * FoldSend: send the pixels [SendBegin, SendEnd) to Partner and stop (this box is folded away).
 * FoldReceive: receive Partner's pixels of this box's region and integrate them; region unchanged.
 * Exchange: send [SendBegin, SendEnd) to Partner, receive Partner's pixels of [KeepBegin,
 * KeepEnd) and integrate them; from now on this box holds only [KeepBegin, KeepEnd).
 */
struct SwapStep
{
  enum Kind
  {
    FoldSend,
    FoldReceive,
    Exchange
  };
  Kind Type;
  int Partner;
  int Axis;
  int Lo, Hi;
  int PartnerLo, PartnerHi;
  int KeepBegin, KeepEnd;
  int SendBegin, SendEnd;
};

/// What one box does in the swap: its steps in execution order and, unless it was folded away,
/// the piece [PieceBegin, PieceEnd) of the final image it holds at the end.
struct SwapPlan
{
  std::vector<SwapStep> Steps;
  bool HoldsPiece = false;
  int PieceBegin = 0;
  int PieceEnd = 0;
};

/**
 * Binary swap with folding along x, then y, then z, for box `box` of a dims grid (any dims,
 * primes included) over an image of `pixels` pixels.
 *
 * Along each axis the n boxes of a line (all holding the same pixel region) first fold to a power
 * of two m <= n: for t < n - m, box 2t+1 sends its region to box 2t (its neighbour, so the
 * group {2t, 2t+1} stays contiguous) and is done. The m groups then swap in log2(m) levels: at
 * stride s group q pairs with q ^ s (the two adjacent blocks of s groups), the region is halved
 * at its middle pixel, the lower group keeps the first half, the upper the second. The next axis
 * runs over the boxes that hold the same region in the neighbouring lines (same position along
 * the reduced axes). Every pixel ends in exactly one holder's piece. Which group of a pair is
 * in front follows from the two intervals (they never tie), so the schedule needs no depth.
 */
SwapPlan SwapSchedule(const std::array<int, 3>& dims, int box, int pixels);

/// The number of pieces the swap leaves (prod over the axes of the largest power of two <=
/// dims[a]): the holders of the final image before the gather.
int SwapPieceCount(const std::array<int, 3>& dims);

/**
 * The interlaced row order of the swap (IceT interlaces images for the same reason): row r of a
 * `height`-row image goes to row InterlacedRows(height, pieces)[r], rows sorted by (r mod
 * pieces, r / pieces). Every contiguous range of the interlaced image (each half the swap keeps,
 * each final piece) then holds rows spread evenly over the screen, so a box whose pixels fill a
 * band of the screen splits them evenly between the two halves of every step instead of sending
 * all of them one way: the busiest sender sends about half as much. A permutation of 0..height-1;
 * the identity when pieces <= 1.
 */
std::vector<int> InterlacedRows(int height, int pieces);

} // namespace paraviz

#endif
