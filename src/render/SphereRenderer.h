// ParaViz headless sphere renderer (OSMesa). Kept out of the core library and out of the
// ParaView plugin: ParaView renders through GLX and two GL implementations in one process collide.
#ifndef paraviz_SphereRenderer_h
#define paraviz_SphereRenderer_h

#include "Camera.h"
#include "SubImage.h"

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace paraviz
{

/// Atoms of one rank: 3 doubles of position, one radius and an RGB color (bytes) per atom.
struct Atoms
{
  std::vector<double> Positions; ///< x0 y0 z0 x1 y1 z1 ...
  std::vector<float> Radii;
  std::vector<unsigned char> Colors; ///< r0 g0 b0 r1 ...
  std::size_t Size() const { return this->Radii.size(); }
  void Clear();
  void Reserve(std::size_t n);
  void Add(double x, double y, double z, float radius, unsigned char r, unsigned char g,
           unsigned char b);
  /// Appends all atoms of `other` (in their order) after the atoms already here.
  void Append(const Atoms& other);
  /// True when the three arrays have consistent sizes (3n, n, 3n).
  bool IsConsistent() const;
  /// Bounds of the spheres (centers +- radius) {xmin,xmax,ymin,ymax,zmin,zmax}; an inverted box
  /// (min > max) when there are no atoms.
  std::array<double, 6> GetSphereBounds() const;
};

/**
 * Renders atoms as lit, opaque spheres into a SubImage with an off-screen OSMesa context
 * (OpenGL 3.3 core profile, Mesa llvmpipe).
 *
 * Every atom is drawn as one screen-aligned rectangle that covers its projected sphere (a point
 * sprite, or an instanced quad for big atoms and atoms on the image border); the fragment shader
 * intersects the pixel's viewing ray with the sphere, so the silhouette, the normal (headlight
 * Lambert + specular) and the depth are those of the true sphere, for perspective and parallel
 * projections alike, big spheres near the eye included. The parts of a sphere in front of the near
 * plane or behind the far plane are clipped away (no back faces). Color and depth go to an RGBA8 +
 * 32-bit float depth framebuffer object: no multisampling, no blending, GL_LESS depth test, so
 * among equally deep fragments the atom drawn first wins.
 *
 * Empty pixels get 0 (alpha 0), covered pixels alpha 255. The result depends only on the camera,
 * the image size and the atoms (same atoms in the same order -> same pixels), and each atom's
 * pixels depend on that atom alone, so a serial render of all atoms is a valid reference for a
 * composited one.
 *
 * Per-atom projection is done on the CPU in double precision relative to the camera's focal
 * point, and only small, well-conditioned quantities reach the GPU in float: a domain offset 1e7
 * from the origin, or an eye 1e6 domain sizes away, renders as well as a view near the origin.
 *
 * One context per object; Render() makes it current, so several renderers may live in one
 * process (each MPI rank creates its own). Not thread-safe.
 */
class SphereRenderer
{
public:
  SphereRenderer();
  ~SphereRenderer();
  SphereRenderer(const SphereRenderer&) = delete;
  SphereRenderer& operator=(const SphereRenderer&) = delete;

  /// Creates (or resizes) the context. Returns false with GetError() on failure.
  bool Initialize(int width, int height);

  /// Renders; with withDepth the image's Depth is filled too (window depth in [0,1], 1 = empty).
  /// Sets the image size and span. Returns false with GetError() on failure (no context, bad
  /// camera, inconsistent atoms).
  bool Render(const Camera& camera, const Atoms& atoms, SubImage& image, bool withDepth);

  const std::string& GetError() const;

  /// "GL_VERSION | GL_RENDERER" of the context (empty before Initialize).
  const std::string& GetGLInfo() const;

  ///@{
  /// Small atoms whose rectangle lies inside the image are drawn as point sprites (one vertex,
  /// cheaper than two triangles in llvmpipe), the others as instanced quads; off: all quads. Pixels
  /// are the same either way (the fragment shader alone decides coverage and values), except that
  /// points are drawn before quads, which matters only for exactly equal depths. Default on.
  void SetPointSprites(bool on);
  bool GetPointSprites() const;
  ///@}

  ///@{
  /**
   * Box clip for exact compositing of spheres that straddle box faces (off by default).
   *
   * region = {xlo,xhi,ylo,yhi,zlo,zhi}, usually Decomposition::OwnedRegion(box) (infinite on
   * faces that lie on the domain boundary). A fragment is kept only where the pixel ray's FIRST
   * hit on the sphere satisfies lo <= x < hi on every axis; otherwise it is discarded, and the
   * sphere leaves that pixel to the spheres behind it (its back hit is never used). Each rank
   * draws its own atoms plus ghost copies of the neighbours' atoms that reach into its box
   * (Ghosts.h) with its own region as the clip.
   *
   * Why every visible surface point is then drawn by exactly one box, and the visibility-rank
   * order is exact (no depth needed):
   *  - Same float hit point everywhere. The shader places the hit on the pixel's ray as
   *    X = P + delta * Dw, relative to the camera's focal point: P and Dw come from the pixel
   *    and the camera uniforms only, delta (hit depth minus focal distance) from the sphere's
   *    instance record, which the CPU computes in double from the same atom (the owner's copy
   *    and a ghost are equal). Same shader, same inputs: every rank holding the sphere gets
   *    the same float X at a given pixel.
   *  - Same float planes everywhere. Each plane is rounded once, float(cut - focal point)
   *    computed in double (infinite faces as +-FLT_MAX), so two boxes that share a cut compare
   *    against the same float, and rounding is monotonic, so the float planes keep the cuts'
   *    order. The half-open tests lo <= X < hi then split the float line of each axis into
   *    disjoint intervals that cover it (as SlabOf splits the reals: a hit on a cut belongs to
   *    the box above), and their products tile float space: each non-NaN X is inside exactly
   *    one box's region. Exclusive: at most one box keeps it. Complete: the box that does holds
   *    the sphere, because X lies within the radius (plus float error, covered by the ghost
   *    width's slack) of the sphere's center, so the sphere reaches into that box and is its
   *    own atom or one of its ghosts. The precision does not depend on where the domain is:
   *    only offsets from the focal point reach the GPU.
   *  - Order. Along one ray each coordinate of X is monotonic in delta (float a*b+c is monotonic
   *    in a), so the boxes met along a ray, with every rounding, move away from the eye's cell
   *    one slab at a time per axis, as on an exact ray; their visibility ranks (Table 1) grow
   *    strictly along the ray. At a pixel the box owning the front-most hit therefore has a
   *    lower rank than every other box with a fragment there, and within that box the depth
   *    test picks that hit as the serial render does. A ray exactly parallel to a cut plane
   *    (edge-on, Dw[a] == 0) has a constant X[a]: the whole ray is in one slab, whatever the
   *    order of the slabs on that axis.
   *  Left to chance: only exact depth ties between two different spheres (as in any renderer)
   *  and, where the eye lies within float rounding of a cut plane, hits closer to the eye than
   *  that rounding (far inside the near plane in practice).
   *
   * SetClipRegion returns false (and keeps the previous state) for a NaN bound.
   */
  bool SetClipRegion(const std::array<double, 6>& region);
  void RemoveClipRegion();
  /// True when a clip region is set (then region is filled).
  bool GetClipRegion(std::array<double, 6>& region) const;
  ///@}

  /// Atoms drawn by the last Render (those not culled as entirely off-screen or clipped).
  std::size_t GetNumberOfDrawnAtoms() const;

  /// Wall-clock split of the last Render: per-atom projection on the CPU (double precision), GL
  /// upload + draw (to glFinish), and reading the color (and depth) back into the SubImage.
  struct Timings
  {
    double PrepareSeconds = 0;
    double DrawSeconds = 0;
    double ReadSeconds = 0;
  };
  const Timings& GetLastTimings() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace paraviz

#endif
