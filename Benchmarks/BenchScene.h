// ParaViz benchmarks: the experiment geometry (domain, decomposition, scene, camera path).
#ifndef paraviz_bench_BenchScene_h
#define paraviz_bench_BenchScene_h

#include "Camera.h"
#include "Decomposition.h"
#include "Scene.h"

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
  /// false: box faces lie half-way between lattice planes and the radii (0.30 / 0.20 lattice
  /// spacings) keep every sphere inside the box owning its center. true: every interior cut is
  /// moved half a lattice spacing, onto a lattice plane, and the radii are 0.45 / 0.40 spacings
  /// (nearly touching spheres, the largest the scene allows), so spheres straddle box faces.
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
 * The camera of frame `frame` (0 <= frame < frames) as in the paper's weak-scaling runs: a fixed
 * horizontal view angle (hfovDegrees across the image width), looking at the domain center from
 * in front (-y, view up +z) and `elevationDegrees` above, with the eye
 * 1.25 * (width/2) / tan(hfov/2) in front of the front face: the eye moves back only when the
 * domain grows in width (x). Over the frames the eye orbits the vertical axis through the
 * center, azimuth from -sweep/2 to +sweep/2 about the front direction. The clipping range
 * encloses every sphere. Identical on every rank.
 */
Camera FrameCamera(const Setup& setup, int frame, int frames, int width, int height,
  double hfovDegrees = 50.0, double sweepDegrees = 30.0, double elevationDegrees = 20.0);

} // namespace bench
} // namespace paraviz

#endif
