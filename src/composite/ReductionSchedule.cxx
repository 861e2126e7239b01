#include "ReductionSchedule.h"

namespace paraviz
{
namespace
{

bool IsActive(const std::vector<char>* active, int box)
{
  return !active || (*active)[box] != 0;
}

int BoxIndexOf(const std::array<int, 3>& dims, int i, int j, int k)
{
  return i + dims[0] * (j + dims[1] * k);
}

/// The box holding the merged image of row (j,k) after the x stage: its first active box.
int RowRepresentative(const std::array<int, 3>& dims, const std::vector<char>* active, int j, int k)
{
  for (int i = 0; i < dims[0]; ++i)
  {
    if (IsActive(active, BoxIndexOf(dims, i, j, k)))
    {
      return BoxIndexOf(dims, i, j, k);
    }
  }
  return -1;
}

/// The box holding the merged image of plane k after the y stage.
int PlaneRepresentative(const std::array<int, 3>& dims, const std::vector<char>* active, int k)
{
  for (int j = 0; j < dims[1]; ++j)
  {
    const int rep = RowRepresentative(dims, active, j, k);
    if (rep >= 0)
    {
      return rep;
    }
  }
  return -1;
}

/**
 * Table 2 along one axis. `members` are the boxes taking part in this stage, in order along the
 * axis; `self` is this box's position among them. Appends the steps and returns true once this
 * box has sent (it is done).
 */
bool ScheduleAxis(const std::vector<int>& members, int self, int axis,
                  std::vector<ReductionStep>& steps)
{
  const int count = static_cast<int>(members.size());
  int level = 1;
  for (int stride = 1; stride < count; stride *= 2, ++level)
  {
    if ((self & stride) == 0)
    {
      if (self + stride < count)
      {
        steps.push_back({ ReductionStep::Receive, members[self + stride], axis, level });
      }
    }
    else
    {
      steps.push_back({ ReductionStep::Send, members[self - stride], axis, level });
      return true;
    }
  }
  return false;
}

/**
 * The members of one axis of the reduction, in axis order: memberAt(n) for n = 0 .. count-1,
 * the ones that are not -1 (no active box there). `self`: the position of `box` among them,
 * -1 when it is not one.
 */
template <typename MemberAt>
std::vector<int> AxisMembers(int count, MemberAt memberAt, int box, int& self)
{
  std::vector<int> members;
  self = -1;
  for (int n = 0; n < count; ++n)
  {
    const int member = memberAt(n);
    if (member >= 0)
    {
      self = member == box ? static_cast<int>(members.size()) : self;
      members.push_back(member);
    }
  }
  return members;
}

} // namespace

std::vector<ReductionStep> ReductionSchedule(const std::array<int, 3>& dims, int box,
                                             const std::vector<char>* active)
{
  std::vector<ReductionStep> steps;
  const int P = dims[0] * dims[1] * dims[2];
  if (box < 0 || box >= P || (active && static_cast<int>(active->size()) != P) ||
      !IsActive(active, box))
  {
    return steps;
  }
  const int j = (box / dims[0]) % dims[1];
  const int k = box / (dims[0] * dims[1]);

  // x: the active boxes of row (j,k).
  int self = -1;
  std::vector<int> members = AxisMembers(
    dims[0],
    [&](int ii)
    {
      const int b = BoxIndexOf(dims, ii, j, k);
      return IsActive(active, b) ? b : -1;
    },
    box, self);
  if (ScheduleAxis(members, self, 0, steps))
  {
    return steps;
  }
  // y: the non-empty rows of plane k, each through its representative (this box is one).
  members = AxisMembers(
    dims[1], [&](int jj) { return RowRepresentative(dims, active, jj, k); }, box, self);
  if (ScheduleAxis(members, self, 1, steps))
  {
    return steps;
  }
  // z: the non-empty planes.
  members = AxisMembers(
    dims[2], [&](int kk) { return PlaneRepresentative(dims, active, kk); }, box, self);
  ScheduleAxis(members, self, 2, steps);
  return steps;
}

int ReductionRoot(const std::array<int, 3>& dims, const std::vector<char>* active)
{
  for (int k = 0; k < dims[2]; ++k)
  {
    const int rep = PlaneRepresentative(dims, active, k);
    if (rep >= 0)
    {
      return rep;
    }
  }
  return -1;
}

} // namespace paraviz
