#include "VisibilityRank.h"

#include <algorithm>
#include <cstdlib>
#include <utility>

namespace paraviz
{

std::array<int, 3> ViewerCell(const Decomposition& d, const Viewpoint& v)
{
  // In grid coordinates (a parallelepiped grid's fractional ones: an affine map keeps the
  // planes, the order of the slabs along a ray and the side a direction comes from).
  const std::array<double, 3> eye = d.ToGrid(v.Position.data());
  const std::array<double, 3> dir = d.DirectionToGrid(v.Direction);
  std::array<int, 3> cell{};
  for (int a = 0; a < 3; ++a)
  {
    if (v.Parallel)
    {
      // The viewer sits at infinity opposite to the view direction.
      cell[a] = dir[a] < 0 ? d.GetDims()[a] : -1;
    }
    else
    {
      cell[a] = d.SlabOf(a, eye[a]);
    }
  }
  return cell;
}

int VisibilityRank(const std::array<int, 3>& ijk, const std::array<int, 3>& viewerCell)
{
  return std::abs(ijk[0] - viewerCell[0]) + std::abs(ijk[1] - viewerCell[1]) +
    std::abs(ijk[2] - viewerCell[2]);
}

int VisibilityRank(const Decomposition& d, int box, const Viewpoint& v)
{
  if (d.IsGrid())
  {
    return VisibilityRank(d.BoxCoords(box), ViewerCell(d, v));
  }
  const std::vector<int> order = FrontToBackBoxes(d, v);
  return static_cast<int>(std::find(order.begin(), order.end(), box) - order.begin());
}

std::vector<int> FrontToBackBoxes(const std::array<int, 3>& dims, const std::array<int, 3>& viewer)
{
  const int P = dims[0] * dims[1] * dims[2];
  std::vector<std::pair<int, int>> keyed(static_cast<size_t>(std::max(P, 0)));
  for (int b = 0; b < P; ++b)
  {
    const std::array<int, 3> ijk{ b % dims[0], (b / dims[0]) % dims[1], b / (dims[0] * dims[1]) };
    keyed[b] = { VisibilityRank(ijk, viewer), b };
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> boxes(keyed.size());
  for (size_t v = 0; v < keyed.size(); ++v)
  {
    boxes[v] = keyed[v].second;
  }
  return boxes;
}

std::vector<int> FrontToBackBoxes(const Decomposition& d, const Viewpoint& v)
{
  std::vector<int> order;
  if (!d.IsValid())
  {
    return order;
  }
  if (d.IsGrid())
  {
    return FrontToBackBoxes(d.GetDims(), ViewerCell(d, v));
  }
  const std::vector<BisectionNode>& nodes = d.GetBisection();
  order.reserve(static_cast<size_t>(d.GetNumberOfBoxes()));
  std::vector<int> stack{ 0 };
  while (!stack.empty())
  {
    const BisectionNode& node = nodes[stack.back()];
    stack.pop_back();
    if (node.Axis < 0)
    {
      order.push_back(node.Box);
      continue;
    }
    const double dir = v.Direction[node.Axis];
    const bool highFirst = v.Parallel ? dir < 0 : v.Position[node.Axis] >= node.Split;
    // The stack pops the near side first.
    stack.push_back(highFirst ? node.Low : node.High);
    stack.push_back(highFirst ? node.High : node.Low);
  }
  return order;
}

} // namespace paraviz
