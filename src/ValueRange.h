// ParaViz: the range of a column of values skipping flagged tuples, in one branch-free pass (no
// VTK).
//
// ParaView's data information asks every array of a dataset for its range and its finite range,
// skipping the tuples whose ghost flags match a mask (vtkFieldData::GetRange), and does it again
// for every shallow copy of the dataset on the way to the view (the copy's field data starts with
// an empty cache). VTK 9.2 computes a ghost-skipping range element by element through its SMP
// dispatch (16 ns a value on the machine of docs/benchmarks.md: 0.16 s for the range and the
// finite range of each of the 8 arrays of a 4.5 M-atom rank); the loop below does the same in
// under 1 ns a value. vtkParaVizRangeArrays.h puts it under VTK's arrays.
//
// Definitions (VTK's, measured on the installed VTK by TestParaVizRangeArrays): a value counts
// unless its tuple is flagged (ghosts[i] & skip) or, for floating-point types, it is NaN
// (`finite`: NaN or infinite). The minimum starts at `initMin` and the maximum at `initMax`
// (VTK starts from its type traits' Max() and Min(), e.g. 1e299 and -1e299 for double) and
// min = (x < min ? x : min), max = (x > max ? x : max) over the values in order.
#ifndef paraviz_ValueRange_h
#define paraviz_ValueRange_h

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace paraviz
{
template <typename T>
struct ValueRange
{
  T Min;
  T Max;
};

/**
 * Input: n values (one component), the ghost flags of their tuples (nullptr: none) and the
 * flags to skip, whether to skip infinities too, the starting minimum and maximum.
 * Output: the minimum and maximum of the values that count (the starting values when none
 * does).
 */
template <typename T>
ValueRange<T> RangeOfValues(const T* values, std::int64_t n, const std::uint8_t* ghosts,
                            std::uint8_t skip, bool finite, T initMin, T initMax)
{
  T lo = initMin;
  T hi = initMax;
  const auto counts = [finite](T x)
  {
    if constexpr (std::is_floating_point<T>::value)
    {
      return finite ? std::isfinite(x) : !std::isnan(x);
    }
    else
    {
      (void)x;
      (void)finite;
      return true;
    }
  };
  if (!ghosts || skip == 0)
  {
    for (std::int64_t i = 0; i < n; ++i)
    {
      const T x = values[i];
      const bool use = counts(x);
      lo = use && x < lo ? x : lo;
      hi = use && x > hi ? x : hi;
    }
  }
  else
  {
    for (std::int64_t i = 0; i < n; ++i)
    {
      const T x = values[i];
      const bool use = (ghosts[i] & skip) == 0 && counts(x);
      lo = use && x < lo ? x : lo;
      hi = use && x > hi ? x : hi;
    }
  }
  return { lo, hi };
}
} // namespace paraviz

#endif
