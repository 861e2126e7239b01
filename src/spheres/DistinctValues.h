// ParaViz: colours of integer scalars through their distinct values (no VTK).
//
// A lookup table maps every value of a one-component array on its own: the colour of a value does
// not depend on where it is. Atom types, grains and elements are integer arrays of a few distinct
// values over millions of atoms, and a categorical table looks every value up among its
// annotations (ParaView's vtkLookupTable with IndexedLookup: a vtkVariant comparison per
// annotation per value: an eighth of the samples of the first ResetCamera of 16.7 M atoms). So the
// sphere mappers map the distinct values once and copy each value's colour
// (vtkParaVizSphereImpostorMapper::MapScalars): the same bytes the table gives for every value, at
// two passes over the values plus one copy per value.
//
// DenseDistinctValues finds the distinct values of a dense span; ScatterColors copies them out.
// Unit test: Testing/Cxx/TestDistinctValues.cxx.
#ifndef paraviz_DistinctValues_h
#define paraviz_DistinctValues_h

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace paraviz
{
/**
 * The distinct values of values[0, n) when they lie in a span of at most `maxSpan` consecutive
 * integers and there are at most `maxDistinct` of them.
 * Output: `lo` the smallest value, `distinct` the distinct values ascending, `slot[v - lo]` the
 * index in `distinct` of each value v of the span (-1 for values absent). Returns false (outputs
 * unspecified) when n is 0, the span is wider or there are more distinct values.
 */
template <typename T>
bool DenseDistinctValues(const T* values, size_t n, size_t maxSpan, size_t maxDistinct, T& lo,
                         std::vector<T>& distinct, std::vector<std::int32_t>& slot)
{
  if (n == 0 || maxSpan == 0)
  {
    return false;
  }
  T low = values[0];
  T high = values[0];
  for (size_t i = 1; i < n; ++i)
  {
    low = std::min(low, values[i]);
    high = std::max(high, values[i]);
  }
  // The span as an unsigned count, without overflow for any integer type.
  const unsigned long long width = static_cast<unsigned long long>(high) -
    static_cast<unsigned long long>(low); // modular: exact for the difference of two T
  if (width >= maxSpan)
  {
    return false;
  }
  lo = low;
  slot.assign(static_cast<size_t>(width) + 1, -1);
  for (size_t i = 0; i < n; ++i)
  {
    slot[static_cast<size_t>(static_cast<unsigned long long>(values[i]) -
                             static_cast<unsigned long long>(low))] = 0;
  }
  distinct.clear();
  for (size_t s = 0; s < slot.size(); ++s)
  {
    if (slot[s] == 0)
    {
      if (distinct.size() >= maxDistinct)
      {
        return false;
      }
      slot[s] = static_cast<std::int32_t>(distinct.size());
      distinct.push_back(static_cast<T>(static_cast<unsigned long long>(low) + s));
    }
  }
  return true;
}

/**
 * Input: values[0, n), `lo` and `slot` from DenseDistinctValues, `colors` the colours of the
 * distinct values, `components` bytes each (distinct value k at colors + k * components).
 * Output: out[i * components, (i + 1) * components) the colour of values[i].
 */
template <typename T>
void ScatterColors(const T* values, size_t n, T lo, const std::vector<std::int32_t>& slot,
                   const unsigned char* colors, int components, unsigned char* out)
{
  const size_t c = static_cast<size_t>(components);
  for (size_t i = 0; i < n; ++i)
  {
    const size_t k = static_cast<size_t>(slot[static_cast<size_t>(
      static_cast<unsigned long long>(values[i]) - static_cast<unsigned long long>(lo))]);
    std::memcpy(out + i * c, colors + k * c, c);
  }
}
} // namespace paraviz

#endif
