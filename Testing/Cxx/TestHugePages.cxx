// Unit tests of src/HugePages: the advice covers exactly the whole huge pages inside a range, and
// the kernel then counts the mapping eligible for huge pages (/proc/self/smaps, THPeligible).
#include "HugePages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// AnonHugePages of this process (KiB), -1 when /proc/self/smaps_rollup is not readable.
long long AnonHugePagesKiB()
{
  std::ifstream in("/proc/self/smaps_rollup");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind("AnonHugePages:", 0) == 0)
    {
      std::istringstream s(line.substr(14));
      long long kib = -1;
      s >> kib;
      return kib;
    }
  }
  return -1;
}

/// smaps' THPeligible of the mapping that holds `address`: 1 or 0, -1 when not found.
int EligibleForHugePages(const void* address)
{
  const uintptr_t a = reinterpret_cast<uintptr_t>(address);
  std::ifstream in("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(in, line))
  {
    unsigned long long lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-' && line.find(':') > line.find(' '))
    {
      inside = a >= lo && a < hi;
      continue;
    }
    if (inside && line.rfind("THPeligible:", 0) == 0)
    {
      return std::stoi(line.substr(12));
    }
  }
  return -1;
}
} // namespace

TEST(HugePages, AdvisesTheWholeHugePagesInside)
{
  const size_t huge = paraviz::HugePageBytes();
  if (huge == 0)
  {
    GTEST_SKIP() << "no transparent huge pages here (or PARAVIZ_HUGE_PAGES=0)";
  }
  EXPECT_EQ(huge & (huge - 1), 0u) << "not a power of two";
  EXPECT_EQ(paraviz::AdviseHugePages(nullptr, 8 * huge), 0u);
  std::vector<char> room(8 * huge);
  char* data = room.data();
  const uintptr_t start = reinterpret_cast<uintptr_t>(data);
  char* aligned = data + ((huge - start % huge) % huge);
  // Less than one whole huge page: nothing.
  EXPECT_EQ(paraviz::AdviseHugePages(aligned + 1, huge), 0u);
  EXPECT_EQ(paraviz::AdviseHugePages(aligned, huge - 1), 0u);
  // Exactly the aligned whole pages, whatever the ragged ends.
  EXPECT_EQ(paraviz::AdviseHugePages(aligned, huge), huge);
  EXPECT_EQ(paraviz::AdviseHugePages(aligned + 1, 3 * huge), 2 * huge);
  EXPECT_EQ(paraviz::AdviseHugePages(aligned + huge / 2, 3 * huge), 2 * huge);
  EXPECT_EQ(paraviz::AdviseHugePages(aligned, 5 * huge + huge / 3), 5 * huge);
}

TEST(HugePages, ReserveAdvisesAnEmptyVectorOnly)
{
  std::vector<long long> v;
  paraviz::ReserveHugePages(v, 1000);
  EXPECT_GE(v.capacity(), 1000u);
  EXPECT_TRUE(v.empty());
  v.push_back(1);
  const long long* before = v.data();
  paraviz::ReserveHugePages(v, 100000); // holds an element: left alone
  EXPECT_EQ(v.data(), before);
  EXPECT_EQ(v.size(), 1u);
}

TEST(HugePages, AdvisedPagesAreEligibleAndTouchedOnesHuge)
{
  const size_t huge = paraviz::HugePageBytes();
  if (huge == 0 || AnonHugePagesKiB() < 0 || EligibleForHugePages(&huge) < 0)
  {
    GTEST_SKIP() << "no transparent huge pages or no /proc/self/smaps here";
  }
  // A fresh 64-huge-page allocation (mmap'd by malloc: untouched). In the kernel's "madvise"
  // mode its pages are not eligible for huge pages until advised; once advised the mapping of
  // its aligned middle is (smaps' THPeligible: the kernel's own answer, whatever memory is free).
  const size_t bytes = 64 * huge;
  char* data = static_cast<char*>(std::malloc(bytes));
  ASSERT_NE(data, nullptr);
  char* middle = data + ((huge - reinterpret_cast<uintptr_t>(data) % huge) % huge) + huge;
  std::ifstream enabled("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(enabled, modes);
  if (modes.find("[madvise]") != std::string::npos)
  {
    EXPECT_EQ(EligibleForHugePages(middle), 0) << "eligible before the advice";
  }
  const long long before = AnonHugePagesKiB();
  const size_t advised = paraviz::AdviseHugePages(data, bytes);
  EXPECT_GE(advised, bytes - 2 * huge);
  EXPECT_EQ(EligibleForHugePages(middle), 1) << "not eligible after the advice";
  for (size_t i = 0; i < bytes; i += 4096)
  {
    data[i] = 1;
  }
  // Whether the faults got huge pages depends on free memory: reported, not required.
  std::cout << "AnonHugePages grew by " << AnonHugePagesKiB() - before << " KiB of "
            << advised / 1024 << " advised\n";
  std::free(data);
}
