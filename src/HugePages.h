// ParaViz: transparent huge pages for the large arrays a rank fills once (no VTK).
//
// A rank of a 16.7 M-atom read fills ~300 MiB of fresh arrays; with 4 KiB pages every first
// touch of a page is a fault, and the faults took about a third of the read on the machine of
// docs/data.md ("Huge pages"). Advising the kernel to back the 2 MiB-aligned middle of each array
// with transparent huge pages (Linux, where /sys/kernel/mm/transparent_hugepage/enabled is
// "madvise" or "always") makes that one fault per 2 MiB. Elsewhere, or with the environment
// variable PARAVIZ_HUGE_PAGES=0, nothing is advised.
#ifndef paraviz_HugePages_h
#define paraviz_HugePages_h

#include <cstddef>
#include <vector>

namespace paraviz
{
/// Advises huge pages for the whole huge pages inside [data, data + bytes), before the range is
/// first written. Returns the bytes advised: 0 when the range holds no whole huge page, the
/// system has no transparent huge pages, the kernel refused or PARAVIZ_HUGE_PAGES=0.
size_t AdviseHugePages(void* data, size_t bytes);

/// The huge page size (bytes) AdviseHugePages aligns to; 0 where it advises nothing.
size_t HugePageBytes();

/// Reserves room for `n` elements in an empty `v` and advises huge pages for it (a vector that
/// push_back or resize fills next). Does nothing to a vector that already holds elements.
template <typename T>
void ReserveHugePages(std::vector<T>& v, size_t n)
{
  if (v.empty() && n > v.capacity())
  {
    v.reserve(n);
    AdviseHugePages(v.data(), n * sizeof(T));
  }
}
} // namespace paraviz

#endif
