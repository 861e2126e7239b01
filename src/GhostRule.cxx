// ParaViz core: the ghost rule (see GhostRule.h).
#include "GhostRule.h"

#include <algorithm>

namespace paraviz
{

double GhostReach(double ghostWidth)
{
  return ghostWidth > 0 ? ghostWidth * (1 + GhostReachSlack) : 0.0;
}

bool CenterWithinReach(const std::array<double, 6>& region, const double p[3], double reach)
{
  for (int a = 0; a < 3; ++a)
  {
    if (!(p[a] >= region[2 * a] - reach && p[a] <= region[2 * a + 1] + reach))
    {
      return false;
    }
  }
  return true;
}

std::vector<int> GhostSourceBoxes(const Decomposition& d, int box, double ghostWidth)
{
  std::vector<int> boxes;
  if (!d.IsValid() || box < 0 || box >= d.GetNumberOfBoxes())
  {
    return boxes;
  }
  const double reach = GhostReach(ghostWidth);
  const std::array<double, 6> region = d.OwnedRegion(box);
  // Every box whose own region comes within reach of box's (closed; infinite outer faces).
  for (int b = 0; b < d.GetNumberOfBoxes(); ++b)
  {
    const std::array<double, 6> other = d.OwnedRegion(b);
    bool near = b != box;
    for (int a = 0; a < 3 && near; ++a)
    {
      near = other[2 * a] <= region[2 * a + 1] + reach && other[2 * a + 1] >= region[2 * a] - reach;
    }
    if (near)
    {
      boxes.push_back(b);
    }
  }
  return boxes;
}

} // namespace paraviz
