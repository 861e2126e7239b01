// ParaViz: transparent huge pages for large arrays (see HugePages.h).
#include "HugePages.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace paraviz
{
namespace
{
/// The PMD huge page size the kernel reports, 0 without transparent huge pages or when
/// PARAVIZ_HUGE_PAGES=0 turns the advice off.
size_t ProbeHugePageBytes()
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const char* setting = std::getenv("PARAVIZ_HUGE_PAGES");
  if (setting && std::strcmp(setting, "0") == 0)
  {
    return 0;
  }
  std::ifstream enabled("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(enabled, modes);
  if (modes.find("[never]") != std::string::npos || modes.empty())
  {
    return 0;
  }
  std::ifstream size("/sys/kernel/mm/transparent_hugepage/hpage_pmd_size");
  unsigned long long bytes = 0;
  if (!(size >> bytes) || bytes == 0 || (bytes & (bytes - 1)) != 0)
  {
    bytes = 2u << 20;
  }
  return static_cast<size_t>(bytes);
#else
  return 0;
#endif
}
} // namespace

//------------------------------------------------------------------------------
size_t HugePageBytes()
{
  static const size_t bytes = ProbeHugePageBytes();
  return bytes;
}

//------------------------------------------------------------------------------
size_t AdviseHugePages(void* data, size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const uintptr_t huge = HugePageBytes();
  if (!data || huge == 0)
  {
    return 0;
  }
  const uintptr_t begin = reinterpret_cast<uintptr_t>(data);
  const uintptr_t first = (begin + huge - 1) & ~(huge - 1);
  const uintptr_t last = (begin + bytes) & ~(huge - 1);
  if (last <= first || madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) != 0)
  {
    return 0;
  }
  return static_cast<size_t>(last - first);
#else
  (void)data;
  (void)bytes;
  return 0;
#endif
}
} // namespace paraviz
