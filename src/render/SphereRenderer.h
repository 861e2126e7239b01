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
  void Add(double x,
    double y,
    double z,
    float radius,
    unsigned char r,
    unsigned char g,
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
