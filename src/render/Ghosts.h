// ParaViz: ghost atoms for exact compositing of spheres that straddle box faces.
#ifndef paraviz_Ghosts_h
#define paraviz_Ghosts_h

#include "Decomposition.h"
#include "SphereRenderer.h"

#include <array>
#include <vector>

namespace paraviz
{

/**
 * Relative slack added to a ghost width: the shader places a sphere's hit point with float
 * rounding (a few float ulps of the offsets from the focal point, ~1e-6 of the view's size), so a
 * hit may lie a hair outside the exact sphere. Growing the reach by 1e-3 of the width covers that
 * for offsets up to ~1000 radii and adds about 0.1% more ghosts; a ghost that does not reach is
 * harmless (the clip discards all its fragments).
 */
constexpr double GhostWidthSlack = 1e-3;

/**
 * True when the center p lies within `reach` of `region` ({xlo,xhi,...}, infinite bounds allowed)
 * on every axis, i.e. inside the region grown by reach (closed). For a sphere of radius <= reach
 * this includes every sphere that reaches into the region (and some near its edges that do not).
 */
bool CenterWithinReach(const std::array<double, 6>& region, const double p[3], double reach);

/**
 * The boxes of d other than `box` whose own atoms can be ghosts of `box`: those whose bounds come
 * within ghostWidth (with slack) of box's owned region. In box order. Empty for a bad box.
 */
std::vector<int> GhostSourceBoxes(const Decomposition& d, int box, double ghostWidth);

/**
 * Appends to `out` ghost copies of the atoms of `candidates` for box `box`: every atom whose owner
 * (d.OwnerOf(center)) is another box and whose center lies within the reach of box's owned region
 * (Decomposition::OwnedRegion), reach = ghostWidth * (1 + GhostWidthSlack). Pass the largest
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
