// ParaViz core: visibility rank of a box (paper, Table 1) and the front-to-back order of the
// boxes of any decomposition (grid or bisection): the one visibility order of ParaViz.
#ifndef paraviz_VisibilityRank_h
#define paraviz_VisibilityRank_h

#include "Decomposition.h"

#include <array>
#include <vector>

namespace paraviz
{

/**
 * Where the viewer is. For a perspective camera, Position is the eye point. For a parallel
 * (orthographic) projection there is no eye point: Direction is the view direction (from the
 * camera towards the focal point) and the viewer is taken at infinity behind it.
 */
struct Viewpoint
{
  bool Parallel = false;
  std::array<double, 3> Position{ { 0, 0, 0 } };
  std::array<double, 3> Direction{ { 0, 0, -1 } };
};

/**
 * Integer grid coordinates of the viewer (Fig. 1): per axis the slab index of the eye, -1 below
 * the grid and Dims[a] above it (the paper's negative indices). Exactly on a cut plane the eye
 * belongs to the slab above the cut (Decomposition::SlabOf); either choice is a valid visibility
 * ordering, this one is deterministic on every rank. For a parallel projection an axis with a
 * positive direction component gives -1, a negative one Dims[a], and a zero one -1 (no line of
 * sight crosses those planes, so any order is valid).
 */
std::array<int, 3> ViewerCell(const Decomposition& d, const Viewpoint& v); // grid only

/// Table 1: R = sum_a |ijk[a] - viewer[a]|. Lower rank = in front.
int VisibilityRank(const std::array<int, 3>& ijk, const std::array<int, 3>& viewerCell);

/// Rank of box `box` of `d` seen from `v`: Table 1 for a grid, the box's position in
/// FrontToBackBoxes for a bisection.
int VisibilityRank(const Decomposition& d, int box, const Viewpoint& v);

/**
 * The front-to-back order of the boxes of a grid for a viewer cell: box indices sorted by
 * (visibility rank, box index). Boxes of equal visibility rank never cover the same pixel (no ray
 * passes through two boxes that are not ordered along every axis), so any order among them is
 * exact.
 */
std::vector<int> FrontToBackBoxes(const std::array<int, 3>& dims, const std::array<int, 3>& viewer);

/**
 * The boxes of `d` front to back as `v` sees them: no box can occlude one before it.
 * Grid: FrontToBackBoxes(dims, ViewerCell). Bisection: the tree's leaves with the viewer's side
 * of every split first. A plane meets a ray from the eye at most once, so every ray crosses the
 * eye's side of a split before the other; an eye on the split plane counts as above it (the
 * half-open rule; no ray from it enters both sides). For a parallel projection the viewer is at
 * infinity opposite the view direction: below the plane for a positive component, above it for
 * a negative one, below for zero (no line of sight crosses the plane).
 */
std::vector<int> FrontToBackBoxes(const Decomposition& d, const Viewpoint& v);

} // namespace paraviz

#endif
