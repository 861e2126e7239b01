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

namespace valuerange
{
/// Whether value x counts: floating-point NaN never does, infinities not when `finite`.
template <typename T>
bool Counts(T x, bool finite)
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
}
} // namespace valuerange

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
  if (!ghosts || skip == 0)
  {
    for (std::int64_t i = 0; i < n; ++i)
    {
      const T x = values[i];
      const bool use = valuerange::Counts(x, finite);
      lo = use && x < lo ? x : lo;
      hi = use && x > hi ? x : hi;
    }
  }
  else
  {
    for (std::int64_t i = 0; i < n; ++i)
    {
      const T x = values[i];
      const bool use = (ghosts[i] & skip) == 0 && valuerange::Counts(x, finite);
      lo = use && x < lo ? x : lo;
      hi = use && x > hi ? x : hi;
    }
  }
  return { lo, hi };
}

namespace valuerange
{
/// RangeOfComponents for NC components a tuple (NC = 0: `components` of them).
template <typename T, int NC>
void Components(const T* values, std::int64_t n, int components, const std::uint8_t* ghosts,
                std::uint8_t skip, bool finite, ValueRange<T>* ranges)
{
  const int nc = NC > 0 ? NC : components;
  for (std::int64_t i = 0; i < n; ++i)
  {
    const bool tupleCounts = !ghosts || (ghosts[i] & skip) == 0;
    const T* tuple = values + i * nc;
    for (int c = 0; c < nc; ++c)
    {
      const T x = tuple[c];
      const bool use = tupleCounts && Counts(x, finite);
      ranges[c].Min = use && x < ranges[c].Min ? x : ranges[c].Min;
      ranges[c].Max = use && x > ranges[c].Max ? x : ranges[c].Max;
    }
  }
}
} // namespace valuerange

/**
 * The same for each of the `components` components of n tuples stored tuple by tuple (the
 * flags are per tuple): ranges[c] for component c, each counted on its own.
 */
template <typename T>
void RangeOfComponents(const T* values, std::int64_t n, int components, const std::uint8_t* ghosts,
                       std::uint8_t skip, bool finite, T initMin, T initMax, ValueRange<T>* ranges)
{
  if (components == 1)
  {
    ranges[0] = RangeOfValues(values, n, ghosts, skip, finite, initMin, initMax);
    return;
  }
  for (int c = 0; c < components; ++c)
  {
    ranges[c] = { initMin, initMax };
  }
  const std::uint8_t* flags = skip != 0 ? ghosts : nullptr;
  switch (components)
  {
    case 2:
      valuerange::Components<T, 2>(values, n, 2, flags, skip, finite, ranges);
      break;
    case 3:
      valuerange::Components<T, 3>(values, n, 3, flags, skip, finite, ranges);
      break;
    case 4:
      valuerange::Components<T, 4>(values, n, 4, flags, skip, finite, ranges);
      break;
    default:
      valuerange::Components<T, 0>(values, n, components, flags, skip, finite, ranges);
  }
}

/**
 * The range of the tuples' magnitudes (VTK's "vector range"): per tuple that counts the sum of
 * the squares of its components in double, in component order; sums that are NaN (`finite`: not
 * finite) do not count; the smallest and largest sum, starting from initMin and initMax, then
 * their square roots (so a start of -1e299 that nothing replaced gives NaN, as in VTK).
 */
template <typename T>
ValueRange<double> RangeOfMagnitudes(const T* values, std::int64_t n, int components,
                                     const std::uint8_t* ghosts, std::uint8_t skip, bool finite,
                                     double initMin, double initMax)
{
  double lo = initMin;
  double hi = initMax;
  for (std::int64_t i = 0; i < n; ++i)
  {
    if (ghosts && (ghosts[i] & skip) != 0)
    {
      continue;
    }
    const T* tuple = values + i * components;
    double squares = 0.0;
    for (int c = 0; c < components; ++c)
    {
      const double x = static_cast<double>(tuple[c]);
      squares += x * x;
    }
    const bool use = finite ? std::isfinite(squares) : !std::isnan(squares);
    lo = use && squares < lo ? squares : lo;
    hi = use && squares > hi ? squares : hi;
  }
  return { std::sqrt(lo), std::sqrt(hi) };
}
} // namespace paraviz

#endif
