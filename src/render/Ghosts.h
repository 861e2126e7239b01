// ParaViz: ghost atoms for exact compositing of spheres that straddle box faces (the rule is the
// core's, GhostRule.h; this adds the copies to the headless renderer's atoms).
#ifndef paraviz_Ghosts_h
#define paraviz_Ghosts_h

#include "Decomposition.h"
#include "GhostRule.h"
#include "SphereRenderer.h"

#include <array>
#include <vector>

namespace paraviz
{

/**
 * Appends to `out` ghost copies of the atoms of `candidates` for box `box`: every atom whose owner
 * (d.OwnerOf(center)) is another box and whose center lies within the reach of box's owned region
 * (Decomposition::OwnedRegion), reach = GhostReach(ghostWidth) (GhostRule.h). Pass the largest
 * radius as ghostWidth (the exchange rule: one width for all), or ghostWidth <= 0 to use each
 * atom's own radius. Candidates may be any atoms (a neighbour's, or all of them); atoms `box` owns
 * are skipped, so its own atoms plus these ghosts hold every sphere that reaches into its region.
 * Copies are exact (same double positions), in the order of `candidates`. Returns the number of
 * ghosts appended.
 */
std::size_t AppendGhostAtoms(const Decomposition& d, int box, const Atoms& candidates,
                             double ghostWidth, Atoms& out);

} // namespace paraviz

#endif
