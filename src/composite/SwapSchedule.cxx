#include "SwapSchedule.h"

#include <algorithm>

namespace paraviz
{
namespace
{

int LargestPowerOfTwoAtMost(int n)
{
  int m = 1;
  while (m * 2 <= n)
  {
    m *= 2;
  }
  return m;
}

/// After folding `extra` pairs, group q spans [SwapGroupLo(q), SwapGroupHi(q)] of the line.
int SwapGroupLo(int q, int extra)
{
  return q < extra ? 2 * q : q + extra;
}

int SwapGroupHi(int q, int extra)
{
  return q < extra ? 2 * q + 1 : q + extra;
}

/**
 * One axis of the swap for the box at `coords`: the line of dims[axis] boxes through it, all
 * holding the pixels [begin, end). Appends this box's steps; narrows [begin, end) to what it
 * holds afterwards. Returns false when the box folded away (it holds nothing afterwards).
 */
bool ScheduleSwapAxis(const std::array<int, 3>& dims, const std::array<int, 3>& coords, int axis,
                      int& begin, int& end, std::vector<SwapStep>& steps)
{
  const int n = dims[axis];
  const int pos = coords[axis];
  const int m = LargestPowerOfTwoAtMost(n);
  const int extra = n - m;
  auto boxAt = [&](int p)
  {
    std::array<int, 3> c = coords;
    c[axis] = p;
    return c[0] + dims[0] * (c[1] + dims[1] * c[2]);
  };
  int q = pos - extra;
  if (pos < 2 * extra)
  {
    const bool sends = (pos % 2) != 0;
    const int partner = sends ? pos - 1 : pos + 1;
    // A fold sender gives its whole region away and keeps nothing; the receiver keeps it all.
    SwapStep step{ sends ? SwapStep::FoldSend : SwapStep::FoldReceive,
                   boxAt(partner),
                   axis,
                   pos,
                   pos,
                   partner,
                   partner,
                   begin,
                   end,
                   end,
                   end };
    if (sends)
    {
      step.KeepBegin = step.KeepEnd = begin;
      step.SendBegin = begin;
      step.SendEnd = end;
      steps.push_back(step);
      return false;
    }
    steps.push_back(step);
    q = pos / 2;
  }
  for (int s = 1; s < m; s *= 2)
  {
    const int pq = q ^ s;
    const int block = q & ~(s - 1), partnerBlock = pq & ~(s - 1);
    const int mid = begin + (end - begin) / 2;
    const bool lower = (q & s) == 0;
    SwapStep step{ SwapStep::Exchange,
                   boxAt(SwapGroupLo(pq, extra)),
                   axis,
                   SwapGroupLo(block, extra),
                   SwapGroupHi(block + s - 1, extra),
                   SwapGroupLo(partnerBlock, extra),
                   SwapGroupHi(partnerBlock + s - 1, extra),
                   lower ? begin : mid,
                   lower ? mid : end,
                   lower ? mid : begin,
                   lower ? end : mid };
    steps.push_back(step);
    begin = step.KeepBegin;
    end = step.KeepEnd;
  }
  return true;
}

} // namespace

SwapPlan SwapSchedule(const std::array<int, 3>& dims, int box, int pixels)
{
  SwapPlan plan;
  const int P = dims[0] * dims[1] * dims[2];
  if (box < 0 || box >= P || pixels < 0)
  {
    return plan;
  }
  const std::array<int, 3> coords{ box % dims[0], (box / dims[0]) % dims[1],
                                   box / (dims[0] * dims[1]) };
  int begin = 0, end = pixels;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!ScheduleSwapAxis(dims, coords, axis, begin, end, plan.Steps))
    {
      return plan;
    }
  }
  plan.HoldsPiece = true;
  plan.PieceBegin = begin;
  plan.PieceEnd = end;
  return plan;
}

int SwapPieceCount(const std::array<int, 3>& dims)
{
  return LargestPowerOfTwoAtMost(dims[0]) * LargestPowerOfTwoAtMost(dims[1]) *
    LargestPowerOfTwoAtMost(dims[2]);
}

std::vector<int> InterlacedRows(int height, int pieces)
{
  std::vector<int> rows(static_cast<size_t>(std::max(height, 0)));
  const int k = std::max(pieces, 1);
  // Rows of class c (r mod k) start after those of classes 0 .. c-1.
  std::vector<int> start(static_cast<size_t>(k) + 1, 0);
  for (int c = 0; c < k; ++c)
  {
    start[c + 1] = start[c] + (c < height ? (height - c + k - 1) / k : 0);
  }
  for (int r = 0; r < height; ++r)
  {
    rows[r] = start[r % k] + r / k;
  }
  return rows;
}

} // namespace paraviz
