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
  const int i = box % dims[0];
  const int j = (box / dims[0]) % dims[1];
  const int k = box / (dims[0] * dims[1]);

  // x: the active boxes of row (j,k).
  std::vector<int> members;
  int self = -1;
  for (int ii = 0; ii < dims[0]; ++ii)
  {
    const int b = BoxIndexOf(dims, ii, j, k);
    if (IsActive(active, b))
    {
      if (ii == i)
      {
        self = static_cast<int>(members.size());
      }
      members.push_back(b);
    }
  }
  if (ScheduleAxis(members, self, 0, steps))
  {
    return steps;
  }

  // y: the non-empty rows of plane k, each through its representative (this box is one).
  members.clear();
  self = -1;
  for (int jj = 0; jj < dims[1]; ++jj)
  {
    const int rep = RowRepresentative(dims, active, jj, k);
    if (rep >= 0)
    {
      if (rep == box)
      {
        self = static_cast<int>(members.size());
      }
      members.push_back(rep);
    }
  }
  if (ScheduleAxis(members, self, 1, steps))
  {
    return steps;
  }

  // z: the non-empty planes.
  members.clear();
  self = -1;
  for (int kk = 0; kk < dims[2]; ++kk)
  {
    const int rep = PlaneRepresentative(dims, active, kk);
    if (rep >= 0)
    {
      if (rep == box)
      {
        self = static_cast<int>(members.size());
      }
      members.push_back(rep);
    }
  }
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
