// Unit tests of the read-ahead (src/io/ReadAhead.h): the step it reads ahead in every direction
// of play, its job taken for the right key only, a job cancelled by another request, an
// exception in the job refused, Finish keeping the result, the destructor stopping a job that
// waits for its cancel flag; and LineReader's cancel flag.
#include "AtomText.h"
#include "ReadAhead.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

using paraviz::io::BackgroundJob;
using paraviz::io::NextStepToReadAhead;

namespace
{
/// A job that runs until it is cancelled (or `limit` seconds, so that a broken cancel fails
/// the test instead of hanging it) and returns how it ended.
std::string UntilCancelled(const std::atomic<bool>& cancel, double limit = 20)
{
  const auto t0 = std::chrono::steady_clock::now();
  while (!cancel.load())
  {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > limit)
    {
      return "not cancelled";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return "cancelled";
}
} // namespace

TEST(ReadAhead, NextStep)
{
  EXPECT_EQ(NextStepToReadAhead(-1, 0, 5), 1);  // the first read
  EXPECT_EQ(NextStepToReadAhead(2, 3, 5), 4);   // forward
  EXPECT_EQ(NextStepToReadAhead(3, 4, 5), -1);  // the last step, forward
  EXPECT_EQ(NextStepToReadAhead(4, 3, 5), 2);   // one step back: backward
  EXPECT_EQ(NextStepToReadAhead(1, 0, 5), -1);  // the first step, backward
  EXPECT_EQ(NextStepToReadAhead(4, 0, 5), 1);   // a loop played again: forward
  EXPECT_EQ(NextStepToReadAhead(4, 2, 5), 3);   // a jump back: forward
  EXPECT_EQ(NextStepToReadAhead(0, 3, 5), 4);   // a jump forward
  EXPECT_EQ(NextStepToReadAhead(-1, 0, 1), -1); // one step: nothing to read ahead
  EXPECT_EQ(NextStepToReadAhead(-1, 5, 5), -1); // out of range
  EXPECT_EQ(NextStepToReadAhead(-1, -1, 5), -1);
}

TEST(ReadAhead, Automatic)
{
  EXPECT_FALSE(paraviz::io::ReadAheadHasACpu(1, 1)); // bound to one core
  EXPECT_FALSE(paraviz::io::ReadAheadHasACpu(2, 2)); // as many ranks as CPUs
  EXPECT_FALSE(paraviz::io::ReadAheadHasACpu(2, 4)); // oversubscribed
  EXPECT_TRUE(paraviz::io::ReadAheadHasACpu(2, 1));  // one rank, two cores
  EXPECT_TRUE(paraviz::io::ReadAheadHasACpu(64, 8)); // 8 ranks, each on a 64-core node's mask
  EXPECT_GE(paraviz::io::CpusOfThisProcess(), 1);
}

TEST(ReadAhead, TakesOnlyItsKey)
{
  BackgroundJob<int, std::string> job;
  std::string result;
  EXPECT_FALSE(job.Take(1, result)); // nothing started
  job.Start(7, [](const std::atomic<bool>&) { return std::string("seven"); });
  EXPECT_TRUE(job.Has(7));
  EXPECT_FALSE(job.Has(8));
  double waited = -1;
  EXPECT_TRUE(job.Take(7, result, &waited));
  EXPECT_EQ(result, "seven");
  EXPECT_GE(waited, 0);
  EXPECT_FALSE(job.Has(7));
  EXPECT_FALSE(job.Take(7, result)); // taken once only

  // Another key: the job is cancelled (it would run 20 s otherwise) and dropped.
  std::string how;
  job.Start(1, [&how](const std::atomic<bool>& cancel) { return how = UntilCancelled(cancel); });
  const auto t0 = std::chrono::steady_clock::now();
  result = "untouched";
  EXPECT_FALSE(job.Take(2, result));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5);
  EXPECT_EQ(how, "cancelled");
  EXPECT_EQ(result, "untouched");
  EXPECT_FALSE(job.Has(1));
}

TEST(ReadAhead, StartStopsTheJobBefore)
{
  BackgroundJob<int, std::string> job;
  std::string first;
  job.Start(1, [&first](const std::atomic<bool>& c) { return first = UntilCancelled(c); });
  job.Start(2, [](const std::atomic<bool>& c) { return std::string(c ? "cancel set" : "two"); });
  EXPECT_EQ(first, "cancelled");
  std::string result;
  EXPECT_FALSE(job.Take(1, result));
  job.Start(2, [](const std::atomic<bool>& c) { return std::string(c ? "cancel set" : "two"); });
  EXPECT_TRUE(job.Take(2, result));
  EXPECT_EQ(result, "two"); // a new job's cancel flag starts clear
}

TEST(ReadAhead, FinishKeepsStopDrops)
{
  BackgroundJob<int, int> job;
  job.Start(3, [](const std::atomic<bool>&) { return 42; });
  job.Finish();
  EXPECT_TRUE(job.Has(3));
  int result = 0;
  EXPECT_TRUE(job.Take(3, result));
  EXPECT_EQ(result, 42);
  job.Start(3, [](const std::atomic<bool>&) { return 43; });
  job.Stop();
  EXPECT_FALSE(job.Has(3));
  EXPECT_FALSE(job.Take(3, result));
  EXPECT_EQ(result, 42);
}

TEST(ReadAhead, ExceptionRefused)
{
  BackgroundJob<int, int> job;
  job.Start(1, [](const std::atomic<bool>&) -> int { throw std::runtime_error("no memory"); });
  int result = 5;
  EXPECT_FALSE(job.Take(1, result));
  EXPECT_EQ(result, 5);
  job.Start(1, [](const std::atomic<bool>&) { return 6; }); // usable again
  EXPECT_TRUE(job.Take(1, result));
  EXPECT_EQ(result, 6);
}

TEST(ReadAhead, DestructorStops)
{
  std::string how;
  const auto t0 = std::chrono::steady_clock::now();
  {
    BackgroundJob<int, std::string> job;
    job.Start(1, [&how](const std::atomic<bool>& cancel) { return how = UntilCancelled(cancel); });
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5);
  EXPECT_EQ(how, "cancelled");
}

TEST(ReadAhead, LineReaderCancel)
{
  const std::string name = "paraviz_read_ahead_lines.txt";
  {
    std::ofstream out(name, std::ios::binary);
    out << "one\ntwo\nthree\n";
  }
  std::atomic<bool> cancel{ false };
  paraviz::text::LineReader lines;
  ASSERT_TRUE(lines.Open(name));
  lines.SetCancel(&cancel);
  std::string line;
  ASSERT_TRUE(lines.Next(line));
  EXPECT_EQ(line, "one");
  cancel = true;
  EXPECT_FALSE(lines.Next(line)); // as at the end of the file
  cancel = false;
  ASSERT_TRUE(lines.Next(line));
  EXPECT_EQ(line, "two");
  lines.SetCancel(nullptr);
  cancel = true;
  ASSERT_TRUE(lines.Next(line));
  EXPECT_EQ(line, "three");
  std::remove(name.c_str());
}
