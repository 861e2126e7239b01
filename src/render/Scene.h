// ParaViz: a deterministic, MD-like test scene (a jittered rock-salt crystal with grains) over a
// Decomposition, generated box by box so that every rank can build only its own atoms.
#ifndef paraviz_Scene_h
#define paraviz_Scene_h

#include "Camera.h"
#include "Decomposition.h"
#include "SphereRenderer.h"

#include <array>
#include <cstdint>
#include <string>

namespace paraviz
{

struct SceneParameters
{
  /// Wanted mean number of atoms per box (after the KeepInside cut). The lattice spacing is
  /// derived from it; the real counts differ a little from box to box (GetBoxAtoms tells).
  double AtomsPerBox = 1000;
  std::uint64_t Seed = 1;
  /// Largest displacement of an atom from its lattice site, per coordinate, in lattice spacings
  /// (0 <= Jitter < 0.25).
  double Jitter = 0.05;
  /// Number of grains (Voronoi cells around seeded points), each with its own color (>= 1).
  int Grains = 5;
  /// Radii of the two species (sites with i+j+k even / odd) in lattice spacings (0 < r < 0.5).
  double RadiusA = 0.30;
  double RadiusB = 0.20;
  /// true: an atom is kept only if its whole sphere, grown by Gap lattice spacings, lies inside
  /// the box that owns its center (the condition under which compositing each box's own atoms by
  /// visibility rank is exact). false: every site is kept and spheres may straddle box faces;
  /// exact then needs ghosts and the box clip (GetBoxAtomsWithGhosts).
  bool KeepInside = true;
  double Gap = 0.02;
};

/**
 * A simple-cubic lattice with alternating species (rock salt) filling the decomposition's domain:
 * site (i,j,k) at lo + (i + 0.5 + jitter) * spacing per axis, jitter a hash of (seed, site), so the
 * scene is the same whichever rank or order generates it. An atom belongs to the box that owns its
 * center (Decomposition::OwnerOf). Species A atoms take their grain's color, species B a lighter
 * tint of it.
 */
class Scene
{
public:
  /// False with GetError() on bad parameters or an invalid decomposition.
  bool Initialize(const Decomposition& decomposition, const SceneParameters& parameters);
  const std::string& GetError() const { return this->Error; }

  const Decomposition& GetDecomposition() const { return this->Decomp; }
  const SceneParameters& GetParameters() const { return this->Params; }
  const std::array<int, 3>& GetLatticeDims() const { return this->Sites; }
  const std::array<double, 3>& GetSpacing() const { return this->Spacing; }
  double GetMaxRadius() const;
  /// The domain bounds grown by the largest radius (encloses every sphere).
  std::array<double, 6> GetSphereBounds() const;

  /// The atoms of one box, in lattice order (k, j, i). Empty for a box index out of range.
  void GetBoxAtoms(int box, Atoms& atoms) const;
  Atoms GetBoxAtoms(int box) const;
  /// The atoms of one box followed by ghost copies of the other boxes' atoms that reach into its
  /// owned region (AppendGhostAtoms over the boxes of GhostSourceBoxes, in box order). ghostWidth:
  /// the rule is GetMaxRadius(); <= 0 uses each atom's radius. What a box renders with
  /// SphereRenderer::SetClipRegion(Decomposition::OwnedRegion(box)) for an exact image when
  /// spheres straddle box faces (KeepInside false).
  void GetBoxAtomsWithGhosts(int box, double ghostWidth, Atoms& atoms) const;
  /// All atoms, box 0 first, then box 1, ... (each box in its own order): the serial reference.
  Atoms GetAllAtoms() const;

private:
  bool SiteAtom(const std::array<long long, 3>& ijk, double p[3], float& radius,
                unsigned char rgb[3]) const;

  Decomposition Decomp;
  SceneParameters Params;
  std::array<int, 3> Sites{ { 0, 0, 0 } };
  std::array<double, 3> Spacing{ { 0, 0, 0 } };
  double Unit = 0; ///< smallest spacing: radii, jitter and gap are multiples of it
  std::vector<std::array<double, 3>> GrainCenters;
  std::string Error;
};

/**
 * A perspective camera looking at the center of `bounds` from the direction given by azimuth
 * (about +z, from +x) and elevation (above the xy plane), in degrees, with view up +z (or +y when
 * looking along z). The distance makes the bounding sphere of `bounds` fill the vertical view
 * angle, times distanceFactor. The clipping range encloses `bounds`.
 */
Camera OrbitCamera(const std::array<double, 6>& bounds, double azimuth, double elevation,
                   double viewAngle = 30.0, double distanceFactor = 1.0);

} // namespace paraviz

#endif
