// ParaViz core: visibility rank of a box (paper, Table 1).
#ifndef paraviz_VisibilityRank_h
#define paraviz_VisibilityRank_h

#include "Decomposition.h"

#include <array>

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
std::array<int, 3> ViewerCell(const Decomposition& d, const Viewpoint& v);

/// Table 1: R = sum_a |ijk[a] - viewer[a]|. Lower rank = in front.
int VisibilityRank(const std::array<int, 3>& ijk, const std::array<int, 3>& viewerCell);

/// Convenience: rank of box `box` of `d` seen from `v`.
int VisibilityRank(const Decomposition& d, int box, const Viewpoint& v);

} // namespace paraviz

#endif
