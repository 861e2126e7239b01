#include "Ghosts.h"

#include <algorithm>

namespace paraviz
{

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
  const double reach = std::max(ghostWidth, 0.0) * (1 + GhostWidthSlack);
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

std::size_t AppendGhostAtoms(const Decomposition& d, int box, const Atoms& candidates,
                             double ghostWidth, Atoms& out)
{
  if (!d.IsValid() || box < 0 || box >= d.GetNumberOfBoxes() || !candidates.IsConsistent())
  {
    return 0;
  }
  const std::array<double, 6> region = d.OwnedRegion(box);
  const double fixedReach = ghostWidth * (1 + GhostWidthSlack);
  std::size_t added = 0;
  for (std::size_t i = 0; i < candidates.Size(); ++i)
  {
    const double* p = &candidates.Positions[3 * i];
    const double reach = ghostWidth > 0 ? fixedReach : candidates.Radii[i] * (1 + GhostWidthSlack);
    // The reach test first: six comparisons reject most candidates (a neighbour box's atoms
    // beyond the ghost width), before OwnerOf's three binary searches.
    if (!CenterWithinReach(region, p, reach) || d.OwnerOf(p) == box)
    {
      continue;
    }
    const unsigned char* c = &candidates.Colors[3 * i];
    out.Add(p[0], p[1], p[2], candidates.Radii[i], c[0], c[1], c[2]);
    ++added;
  }
  return added;
}

} // namespace paraviz
