// ParaViz benchmarks: the experiment geometry (domain, decomposition, scene, camera path).
#ifndef paraviz_bench_BenchScene_h
#define paraviz_bench_BenchScene_h

#include "Camera.h"
#include "Decomposition.h"
#include "Scene.h"
#include "SphereRenderer.h"

#include <array>
#include <cstdint>
#include <string>

namespace paraviz
{
namespace bench
{

struct SetupOptions
{
  int Ranks = 1;
  /// Px, Py, Pz; all 0 means FactorGrid(Ranks) (x, y, z grow cyclically: width, depth, height).
  std::array<int, 3> Grid{ { 0, 0, 0 } };
  /// Weak scaling (TotalAtoms == 0): every box is a unit cube holding AtomsPerRank atoms, so the
  /// domain grows with the grid. Strong scaling (TotalAtoms > 0): a fixed unit-cube domain with
  /// TotalAtoms atoms split over the boxes.
  double AtomsPerRank = 64000;
  double TotalAtoms = 0;
  /// false: every interior cut is moved to the nearest position half-way between lattice planes
  /// and the radii (0.30 / 0.20 lattice spacings) keep every sphere inside the box owning its
  /// center. true: every interior cut is moved onto the nearest lattice plane and the radii are
  /// 0.45 / 0.40 spacings (nearly touching spheres, the largest the scene allows), so the spheres
  /// of the atoms on a face straddle it. Both hold for any atom count (the moved cuts make the
  /// boxes' atom counts differ by up to about half a lattice layer).
  bool Straddle = false;
  std::uint64_t Seed = 1;
};

struct Setup
{
  SetupOptions Options;
  Decomposition Decomp;
  Scene TheScene;
  std::array<double, 6> SphereBounds{ { 0, 0, 0, 0, 0, 0 } };
  /// "2x2x1"
  std::string GridString() const;
};

/// False with *error on bad options (grid that does not multiply to Ranks, bad counts, ...).
bool BuildSetup(const SetupOptions& options, Setup& setup, std::string* error);

/**
 * What one rank renders, exact or approximate (the paper's mode).
 * Approximate: the box's own atoms, no clip (spheres that straddle a face are cut off where the
 * ordering compositors lay the box in front over them). Exact: the own atoms plus ghost copies of
 * the other boxes' atoms that reach into the box's owned region, ghost width = the largest radius
 * (AppendGhostAtoms), rendered with the owned region as the renderer's clip
 * (SphereRenderer::SetClipRegion(Decomposition::OwnedRegion(box))): every hit point is drawn by
 * exactly one rank, so visibility-order compositing is exact, and depth compositing stays exact.
 */
struct RankAtoms
{
  bool Exact = true;
  int Box = 0;
  Atoms Own;        ///< the box's atoms
  Atoms Candidates; ///< exact: the atoms of the boxes ghosts can come from (GhostSourceBoxes)
  Atoms Render;     ///< what SelectRenderAtoms chose: Own, or Own + ghosts
  std::size_t Ghosts = 0;
  double GhostSeconds = 0; ///< time of the last ghost selection (0 when approximate)
};

/// Fills atoms.Own (and, exact, atoms.Candidates) for `box` of the setup's scene.
void LoadRankAtoms(const Setup& setup, int box, bool exact, RankAtoms& atoms);
/// atoms.Render = atoms.Own, followed (exact) by the ghosts selected from atoms.Candidates; the
/// selection (not the copy of Own) is timed into GhostSeconds. Run once per time step, as the
/// data path refreshes its ghosts (the bench's frames are one time step seen from K cameras).
void SelectRenderAtoms(const Setup& setup, RankAtoms& atoms);
/// The renderer's clip for atoms: the owned region (exact) or none. False on a bad region.
bool ApplyRankClip(const Setup& setup, const RankAtoms& atoms, SphereRenderer& renderer);

/**
 * The camera of frame `frame` (0 <= frame < frames) as in the paper's weak-scaling runs: a fixed
 * horizontal view angle (hfovDegrees across the image width), looking at the domain center from
 * in front (-y, view up +z) and `elevationDegrees` above, with the eye
 * 1.25 * (width/2) / tan(hfov/2) in front of the front face: the eye moves back only when the
 * domain grows in width (x). Over the frames the eye orbits the vertical axis through the
 * center, azimuth from -sweep/2 to +sweep/2 about the front direction. The clipping range
 * encloses every sphere. Identical on every rank.
 */
Camera FrameCamera(const Setup& setup, int frame, int frames, int width, int height,
                   double hfovDegrees = 50.0, double sweepDegrees = 30.0,
                   double elevationDegrees = 20.0);

} // namespace bench
} // namespace paraviz

#endif
