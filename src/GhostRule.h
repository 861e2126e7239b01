// ParaViz core: the ghost rule, which boxes receive a copy of an atom (one rule for the partition
// filter, the readers, the in situ adaptor, the headless scene and the benchmarks).
#ifndef paraviz_GhostRule_h
#define paraviz_GhostRule_h

#include "Decomposition.h"

#include <array>
#include <vector>

namespace paraviz
{

/**
 * The slack of the ghost rule, relative to the ghost width: a renderer places a sphere's hit
 * point with float rounding (a few float ulps of its offsets from a local origin or the focal
 * point, about 1e-6 of the view's size), so a hit may lie a hair outside the exact sphere, and
 * the box that clips it must hold a copy. Growing the reach by 1e-3 of the width covers that for
 * offsets up to about 1000 radii and adds about 0.1% more ghosts; a ghost that does not reach is
 * harmless (the box clip discards all its fragments). The layout check of the view allows the
 * same reach (layout::Resolve: a rank's points within GhostReach of its box).
 */
constexpr double GhostReachSlack = 1e-3;

/// How far from its box's owned region an atom's centre may lie and still be copied there as a
/// ghost: ghostWidth (the largest radius) x (1 + GhostReachSlack); 0 for a width <= 0.
double GhostReach(double ghostWidth);

/**
 * True when the center p lies within `reach` of `region` ({xlo,xhi,...}, infinite bounds allowed)
 * on every axis, i.e. inside the region grown by reach (closed). For a sphere of radius <= reach
 * this includes every sphere that reaches into the region (and some near its edges that do not).
 */
bool CenterWithinReach(const std::array<double, 6>& region, const double p[3], double reach);

/**
 * The boxes of d other than `box` whose own atoms can be ghosts of `box`: those whose bounds come
 * within GhostReach(ghostWidth) of box's owned region. In box order. Empty for a bad box.
 */
std::vector<int> GhostSourceBoxes(const Decomposition& d, int box, double ghostWidth);

} // namespace paraviz

#endif
