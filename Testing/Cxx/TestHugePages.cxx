// Unit tests of src/HugePages: the advice covers exactly the whole huge pages inside a range, and
// pages it covers come back as huge pages once touched (where the kernel has them to give).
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

TEST(HugePages, TouchedPagesAreHuge)
{
  const size_t huge = paraviz::HugePageBytes();
  if (huge == 0 || AnonHugePagesKiB() < 0)
  {
    GTEST_SKIP() << "no transparent huge pages or no /proc/self/smaps_rollup here";
  }
  // A fresh 64-huge-page allocation (mmap'd by malloc: untouched), advised, then written: the
  // process's AnonHugePages grows by most of it. With the kernel short of free huge pages the
  // fault falls back to small pages; then this test only reports.
  const size_t bytes = 64 * huge;
  const long long before = AnonHugePagesKiB();
  char* data = static_cast<char*>(std::malloc(bytes));
  ASSERT_NE(data, nullptr);
  const size_t advised = paraviz::AdviseHugePages(data, bytes);
  EXPECT_GE(advised, bytes - 2 * huge);
  for (size_t i = 0; i < bytes; i += 4096)
  {
    data[i] = 1;
  }
  const long long grown = AnonHugePagesKiB() - before;
  std::free(data);
  std::cout << "AnonHugePages grew by " << grown << " KiB of " << advised / 1024 << " advised\n";
  if (grown == 0)
  {
    GTEST_SKIP() << "the kernel gave no huge page (none free): nothing to check";
  }
  EXPECT_GE(grown * 1024, static_cast<long long>(advised / 2));
}
