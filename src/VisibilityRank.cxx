#include "VisibilityRank.h"

#include <cstdlib>

namespace paraviz
{

std::array<int, 3> ViewerCell(const Decomposition& d, const Viewpoint& v)
{
  std::array<int, 3> cell{};
  for (int a = 0; a < 3; ++a)
  {
    if (v.Parallel)
    {
      // The viewer sits at infinity opposite to the view direction.
      cell[a] = v.Direction[a] < 0 ? d.GetDims()[a] : -1;
    }
    else
    {
      cell[a] = d.SlabOf(a, v.Position[a]);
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
  return VisibilityRank(d.BoxCoords(box), ViewerCell(d, v));
}

} // namespace paraviz
