#include "Ghosts.h"

#include <algorithm>

namespace paraviz
{

std::size_t AppendGhostAtoms(const Decomposition& d, int box, const Atoms& candidates,
                             double ghostWidth, Atoms& out)
{
  if (!d.IsValid() || box < 0 || box >= d.GetNumberOfBoxes() || !candidates.IsConsistent())
  {
    return 0;
  }
  const std::array<double, 6> region = d.OwnedRegion(box);
  const double fixedReach = GhostReach(ghostWidth);
  std::size_t added = 0;
  for (std::size_t i = 0; i < candidates.Size(); ++i)
  {
    const double* p = &candidates.Positions[3 * i];
    const double reach = ghostWidth > 0 ? fixedReach : GhostReach(candidates.Radii[i]);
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
