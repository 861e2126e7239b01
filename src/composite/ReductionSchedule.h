// ParaViz core: the hierarchical image reduction schedule (paper, Table 2).
#ifndef paraviz_ReductionSchedule_h
#define paraviz_ReductionSchedule_h

#include <array>
#include <vector>

namespace paraviz
{

/// One step of a box's reduction: it either receives from Partner and integrates, or sends to
/// Partner and is done. Partner is a box index (i + Px*(j + Py*k)).
struct ReductionStep
{
  enum Kind
  {
    Receive,
    Send
  };
  Kind Type;
  int Partner;
  int Axis;  ///< 0 = x, 1 = y, 2 = z
  int Level; ///< n of Table 2 (1-based): partners differ by 2^(n-1) along Axis
};

/**
 * Table 2 for box `box` of a dims grid, any dims (not only powers of two).
 *
 * Along x, then y, then z, for n = 1, 2, ... while 2^(n-1) < P_a: a box whose n-th bit is 0
 * receives from the box 2^(n-1) above it (if that exists); otherwise it sends to the box 2^(n-1)
 * below and stops. The paper's loop condition "2^n <= P_a" skips the last level when P_a is not
 * a power of two (P_a = 3 would leave box 2 unreduced), so the loop runs while 2^(n-1) < P_a,
 * which equals the paper's for powers of two. Every box but (0,0,0) sends exactly once; all
 * steps of a box are listed in the order they must execute.
 *
 * `active` (optional, one flag per box) leaves idle boxes out of the exchange: along each axis
 * the schedule runs over the active members of a row only (their positions in the row replace
 * the index z_i of Table 2), and a row takes part in the next axis only through its first active
 * box, which holds the row's merged image. Merging stays in front-to-back order because every
 * merge still joins two groups that are contiguous along one axis once empty boxes are removed.
 * With every box active the schedule is exactly Table 2. An inactive box gets no steps.
 */
std::vector<ReductionStep> ReductionSchedule(const std::array<int, 3>& dims, int box,
                                             const std::vector<char>* active = nullptr);

/// The box that holds the final image once the schedule has run: box 0 when every box is
/// active, otherwise the first active box of the first active plane and row; -1 if none is active.
int ReductionRoot(const std::array<int, 3>& dims, const std::vector<char>* active = nullptr);

} // namespace paraviz

#endif
