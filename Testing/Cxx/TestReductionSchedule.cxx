// Reduction schedule (Table 2): every grid 1..9 on each axis, with and without idle boxes.
#include "ReductionSchedule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <sstream>

using paraviz::ReductionRoot;
using paraviz::ReductionSchedule;
using paraviz::ReductionStep;

namespace
{

/**
 * Checks one grid: partners agree, every active box but the root sends exactly once and as its
 * last step, and executing the steps in (axis, level) order merges every active box into the
 * root, each merge joining two groups that are contiguous along the step's axis (ignoring idle
 * boxes) and identical in the other axes' extents. Returns an error text or "".
 */
std::string CheckGrid(const std::array<int, 3>& dims, const std::vector<char>* active)
{
  const int P = dims[0] * dims[1] * dims[2];
  std::vector<std::vector<ReductionStep>> steps(P);
  int activeCount = 0;
  for (int b = 0; b < P; ++b)
  {
    steps[b] = ReductionSchedule(dims, b, active);
    activeCount += (!active || (*active)[b]) ? 1 : 0;
  }
  const int root = ReductionRoot(dims, active);
  std::ostringstream err;
  if (activeCount == 0)
  {
    if (root != -1)
    {
      err << "no active box but root " << root;
    }
    return err.str();
  }
  if (!active && root != 0)
  {
    err << "root is " << root << ", not box 0";
    return err.str();
  }
  // (axis, level) -> list of (receiver, sender)
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> rounds;
  for (int b = 0; b < P; ++b)
  {
    const bool isActive = !active || (*active)[b];
    int sends = 0;
    for (size_t s = 0; s < steps[b].size(); ++s)
    {
      const auto& st = steps[b][s];
      if (st.Type == ReductionStep::Send)
      {
        ++sends;
        if (s + 1 != steps[b].size())
        {
          err << "box " << b << " has steps after its send";
          return err.str();
        }
        // The partner must list the matching receive.
        const auto& ps = steps[st.Partner];
        const bool match = std::any_of(ps.begin(), ps.end(),
                                       [&](const ReductionStep& q)
                                       {
                                         return q.Type == ReductionStep::Receive &&
                                           q.Partner == b && q.Axis == st.Axis &&
                                           q.Level == st.Level;
                                       });
        if (!match)
        {
          err << "box " << b << " sends to " << st.Partner << " which does not receive it";
          return err.str();
        }
        rounds[{ st.Axis, st.Level }].push_back({ st.Partner, b });
      }
      else
      {
        const auto& ps = steps[st.Partner];
        if (ps.empty() || ps.back().Type != ReductionStep::Send || ps.back().Partner != b)
        {
          err << "box " << b << " receives from " << st.Partner << " which does not send to it";
          return err.str();
        }
      }
    }
    if (!isActive && !steps[b].empty())
    {
      err << "idle box " << b << " has steps";
      return err.str();
    }
    if (isActive && b == root && sends != 0)
    {
      err << "the root box " << b << " sends";
      return err.str();
    }
    if (isActive && b != root && sends != 1)
    {
      err << "box " << b << " sends " << sends << " times";
      return err.str();
    }
  }
  // Execute: each box holds a set of boxes; merges must join adjacent groups.
  std::vector<std::set<int>> holds(P);
  for (int b = 0; b < P; ++b)
  {
    if (!active || (*active)[b])
    {
      holds[b].insert(b);
    }
  }
  auto coord = [&](int b, int a)
  {
    const int c[3] = { b % dims[0], (b / dims[0]) % dims[1], b / (dims[0] * dims[1]) };
    return c[a];
  };
  for (auto& round : rounds)
  {
    const int axis = round.first.first;
    for (auto& rs : round.second)
    {
      auto& to = holds[rs.first];
      auto& from = holds[rs.second];
      if (to.empty() || from.empty())
      {
        err << "merge of an empty holding at axis " << axis;
        return err.str();
      }
      // The receiver's group is entirely before the sender's along the axis.
      int maxTo = -1, minFrom = 1 << 30;
      for (int b : to)
      {
        maxTo = std::max(maxTo, coord(b, axis));
      }
      for (int b : from)
      {
        minFrom = std::min(minFrom, coord(b, axis));
      }
      if (!(maxTo < minFrom))
      {
        err << "merge at axis " << axis << " does not join front-to-back ordered groups";
        return err.str();
      }
      // Later axes are still untouched: the groups share their coordinates there.
      for (int a = axis + 1; a < 3; ++a)
      {
        if (coord(*to.begin(), a) != coord(*from.begin(), a))
        {
          err << "merge at axis " << axis << " mixes coordinates of axis " << a;
          return err.str();
        }
      }
      to.insert(from.begin(), from.end());
      from.clear();
    }
  }
  if (static_cast<int>(holds[root].size()) != activeCount)
  {
    err << "the root holds " << holds[root].size() << " of " << activeCount << " boxes";
  }
  return err.str();
}

} // namespace

TEST(ReductionSchedule, EveryGridUpTo9x9x9)
{
  for (int px = 1; px <= 9; ++px)
    for (int py = 1; py <= 9; ++py)
      for (int pz = 1; pz <= 9; ++pz)
      {
        const std::string e = CheckGrid({ px, py, pz }, nullptr);
        ASSERT_TRUE(e.empty()) << px << "x" << py << "x" << pz << ": " << e;
      }
}

TEST(ReductionSchedule, IdleBoxesLeftOut)
{
  std::mt19937 rng(99);
  for (int px = 1; px <= 6; ++px)
    for (int py = 1; py <= 6; ++py)
      for (int pz = 1; pz <= 6; ++pz)
      {
        for (double fill : { 0.0, 0.2, 0.6, 1.0 })
        {
          std::bernoulli_distribution on(fill);
          std::vector<char> active(px * py * pz);
          for (auto& a : active)
          {
            a = on(rng) ? 1 : 0;
          }
          const std::string e = CheckGrid({ px, py, pz }, &active);
          ASSERT_TRUE(e.empty()) << px << "x" << py << "x" << pz << " fill " << fill << ": " << e;
        }
      }
}

TEST(ReductionSchedule, MatchesThePaperForPowersOfTwo)
{
  // Fig. 2: eight boxes in 1D; box 0 receives from 1, 2, 4; box 6 receives from 7 then sends to 4.
  const auto s0 = ReductionSchedule({ 8, 1, 1 }, 0);
  ASSERT_EQ(s0.size(), 3u);
  EXPECT_EQ(s0[0].Partner, 1);
  EXPECT_EQ(s0[1].Partner, 2);
  EXPECT_EQ(s0[2].Partner, 4);
  for (const auto& s : s0)
  {
    EXPECT_EQ(s.Type, ReductionStep::Receive);
  }
  const auto s6 = ReductionSchedule({ 8, 1, 1 }, 6);
  ASSERT_EQ(s6.size(), 2u);
  EXPECT_EQ(s6[0].Type, ReductionStep::Receive);
  EXPECT_EQ(s6[0].Partner, 7);
  EXPECT_EQ(s6[1].Type, ReductionStep::Send);
  EXPECT_EQ(s6[1].Partner, 4);
  EXPECT_EQ(s6[1].Level, 2);
  // Three boxes: the last level the paper's "2^n <= P" would skip is present.
  const auto s2 = ReductionSchedule({ 3, 1, 1 }, 2);
  ASSERT_EQ(s2.size(), 1u);
  EXPECT_EQ(s2[0].Type, ReductionStep::Send);
  EXPECT_EQ(s2[0].Partner, 0);
  // y and z follow x: box (0,1,0) of 2x2x1 receives from (1,1,0) then sends to (0,0,0).
  const auto s = ReductionSchedule({ 2, 2, 1 }, 2);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].Axis, 0);
  EXPECT_EQ(s[0].Partner, 3);
  EXPECT_EQ(s[1].Axis, 1);
  EXPECT_EQ(s[1].Partner, 0);
}

TEST(ReductionSchedule, BadArguments)
{
  EXPECT_TRUE(ReductionSchedule({ 2, 2, 2 }, 8).empty());
  EXPECT_TRUE(ReductionSchedule({ 2, 2, 2 }, -1).empty());
  std::vector<char> wrongSize(3, 1);
  EXPECT_TRUE(ReductionSchedule({ 2, 2, 2 }, 1, &wrongSize).empty());
}
