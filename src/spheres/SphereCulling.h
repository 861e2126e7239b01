// Occlusion culling of ray-cast sphere impostors against a depth buffer, on the CPU.
//
// A sphere impostor (vtkParaVizSphereMapper's geometry shader: a camera-facing triangle around
// the sphere's silhouette, the fragment shader ray-casting the sphere and writing the hit's
// depth) can only show at the pixel centers inside its silhouette, and no hit of the sphere is
// nearer than its nearest point. So a sphere is hidden, and need not be drawn, when its nearest
// point (below) lies strictly behind the depth buffer at every pixel center of a rectangle that
// contains its silhouette and whose ray meets the sphere, or when there is no such pixel center;
// where a ray passes well inside the silhouette the hit itself is compared (SphereHidden).
// Drawing only the spheres that are not hidden then gives the same image as drawing all of them
// (each fragment left out would have failed the depth test), while a software rasterizer, which
// must shade every fragment of a shader that writes its own depth, shades far fewer.
//
// The rectangle: for OpenGL's frustum and orthographic projections (SphereCullView::StandardForm)
// the window bounding box of the silhouette of the sphere grown by 1e-4 r, in closed form (per
// screen axis the two planes through the eye tangent to the sphere; "2D Polyhedral Bounds of a
// Clipped, Perspective-Projected 3D Sphere", Mara and McGuire, JCGT 2013); for any other
// projection the test replays the geometry shader's construction in double: view position
// c = M p (M the local-to-view matrix), perspective: d = |c|, dir = -c / d,
// up = normalize(dir x e_x), across = up x dir, silhouette circle of radius
// s = r d / sqrt(d^2 - r^2) around c in the plane normal to dir; parallel: across = e_x,
// up = e_y, s = r, and the rectangle is the window bounding box of the square c +- s across
// +- s up. Either contains every pixel center whose ray passes within r (1 + 1e-4) of the
// center. The sphere's "nearest point" is
// c + r e_z, the point nearest to the camera plane (view coordinates look down -z): window depth
// grows with -z, so no hit of the sphere has a smaller window depth. The rectangle is
// widened by Margin pixels against the GPU's float arithmetic; of its pixel centers only those
// whose ray passes within r (1 + 1e-4) of the center count (a superset of the pixels where the
// shader's float hit test succeeds). Anything the test cannot decide (behind the eye, crossing the
// near plane, a rectangle wider or taller than MaxSpan pixels, non-finite values) counts as not
// hidden.
#ifndef paraviz_SphereCulling_h
#define paraviz_SphereCulling_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace paraviz
{

/// What the spheres are tested against: the camera of the draw and its depth buffer.
struct SphereCullView
{
  /// Local (vertex buffer) coordinates -> view coordinates, row-major 4x4 (affine).
  double LocalToView[16];
  /// View coordinates -> clip coordinates (the projection), row-major 4x4.
  double ViewToClip[16];
  bool Parallel = false;
  /// The viewport in pixels; Depth holds Width x Height window depths in [0, 1], row 0 at the
  /// bottom (as glReadPixels returns them).
  int Width = 0;
  int Height = 0;
  const float* Depth = nullptr;
  /// Rectangles wider or taller than this (pixels) are not tested (counted as not hidden).
  int MaxSpan = 32;
  /// Widening of the rectangle, in pixels, on every side.
  double Margin = 0.01;

  /// Filled by PrepareSphereCullView: the ray through the center of pixel (i, j) starts at
  /// RayStart[0] + (i + 0.5) RayStart[1] + (j + 0.5) RayStart[2] (view coordinates, on the near
  /// plane) and runs along RayDir[0] + (i + 0.5) RayDir[1] + (j + 0.5) RayDir[2] (to the far
  /// plane).
  double RayStart[3][3];
  double RayDir[3][3];
  /// The near plane's view z (a sphere wholly on the camera's side of it makes no fragment).
  double NearZ = 0;
  /// Set by PrepareSphereCullView when ViewToClip is OpenGL's frustum (perspective, possibly
  /// off-center) or orthographic form (clip x from view x and z only, y from y and z, w = -z or
  /// 1): the rectangle is then the silhouette's own bounding box, in closed form.
  bool StandardForm = false;
  bool Prepared = false;
};

/**
 * Fills the rays of view (from ViewToClip, Width and Height). False when ViewToClip cannot be
 * inverted or its inverse does not map window positions to view positions affinely (a
 * projection that is neither perspective nor parallel); the view must not be used then.
 */
bool PrepareSphereCullView(SphereCullView& view);

/**
 * Where a sphere can show in a view (the part of the test that does not depend on the depth, so
 * that rounds of culling in one frame compute it once): its view center C and radius R, its
 * nearest point's window depth, and the pixel rectangle [X0, X1] x [Y0, Y1] around its
 * silhouette; Index is the caller's (the sphere's index).
 */
struct SphereFootprint
{
  enum : std::uint8_t
  {
    Undecided, ///< the test cannot decide (behind the eye, near plane, too large, NaN)
    NoPixel,   ///< no pixel center of the viewport, or wholly in front of the near plane
    Pixels     ///< the rectangle below
  } Kind = Undecided;
  double C[3] = { 0, 0, 0 };
  double R = 0;
  double FrontDepth = 0; ///< 0 where undecided
  int X0 = 0, X1 = -1, Y0 = 0, Y1 = -1;
  std::uint32_t Index = 0;
  /// The footprint of a group's ball (SphereGroups; Index: the group), not of a sphere.
  bool Group = false;
};

SphereFootprint SphereFootprintOf(const SphereCullView& view, const float p[3], float r);
/// SphereHidden for a footprint of view (view.Depth may have changed since).
bool FootprintHidden(const SphereCullView& view, const SphereFootprint& footprint);
/// The footprints not hidden behind view.Depth (in place, in order).
void KeepUnhiddenFootprints(const SphereCullView& view, std::vector<SphereFootprint>& footprints);

/**
 * True when sphere (p, r) (local coordinates) is hidden behind view.Depth (prepared): at every
 * pixel center of the rectangle around its silhouette whose ray passes within r (1 + 1e-4) of
 * its center, the sphere's nearest point lies strictly behind the depth, or (rays within 0.9 r
 * of the center, where the hit is well conditioned) the ray's first hit on the sphere lies more
 * than 1e-5 (window depth) behind it; or there is no such pixel; or the sphere lies wholly on
 * the camera's side of the near plane.
 */
bool SphereHidden(const SphereCullView& view, const float p[3], float r);

/// SphereShows for a footprint of view (view.Depth may have changed since).
bool FootprintShows(const SphereCullView& view, const SphereFootprint& footprint, double tolerance,
                    double reach);
/// The footprints that FootprintShows (in place, in order).
void KeepShowingFootprints(const SphereCullView& view, double tolerance, double reach,
                           std::vector<SphereFootprint>& footprints);

/**
 * True when sphere (p, r) may show in view.Depth: at some pixel center of its rectangle whose
 * ray meets it, the ray's first hit on it, brought reach r nearer along the ray, is not behind
 * the depth by more than tolerance (window depth units), or the test cannot decide. For choosing
 * which spheres to draw first next time (a guess: it decides nothing about the image). reach 0:
 * the spheres of the image; reach > 0 also the spheres just behind them, which the next frame's
 * slightly turned camera sees through the gaps between small spheres.
 */
bool SphereShows(const SphereCullView& view, const float p[3], float r, double tolerance,
                 double reach);

/// The entries i of `indices` whose sphere SphereShows (in place, in order); points as in
/// KeepUnhiddenSpheres.
void KeepShowingSpheres(const SphereCullView& view, const float* points, const float* radii,
                        float radius, double tolerance, double reach,
                        std::vector<std::uint32_t>& indices);
void KeepShowingSpheres(const SphereCullView& view, const double* points, const float* radii,
                        float radius, double tolerance, double reach,
                        std::vector<std::uint32_t>& indices);

/**
 * Keeps the entries i of `indices` whose sphere (points[3 i ...], radii[i], or `radius` for all
 * when radii is nullptr) is not hidden, in place and in order. Points given in double are
 * rounded to float first, as a vertex buffer holds them.
 */
void KeepUnhiddenSpheres(const SphereCullView& view, const float* points, const float* radii,
                         float radius, std::vector<std::uint32_t>& indices);
void KeepUnhiddenSpheres(const SphereCullView& view, const double* points, const float* radii,
                         float radius, std::vector<std::uint32_t>& indices);

/**
 * Spheres grouped in space for culling many at once: the spheres sorted by the cell of a
 * uniform grid over their centers (about PerGroup spheres a cell; a fuller cell is cut into
 * runs of PerGroup), each group with a ball that contains every member sphere. A group whose
 * ball is hidden has all its members hidden (a ball inside another has its silhouette inside
 * the other's and its nearest point no nearer), so one test can drop a whole group.
 */
struct SphereGroups
{
  /// Sphere indices, group by group; group g is Order[Begin[g] .. Begin[g + 1]).
  std::vector<std::uint32_t> Order;
  std::vector<std::uint32_t> Begin;
  /// Group g's ball: Center[3 g .. 3 g + 2] (float, the spheres' own coordinates), Radius[g].
  std::vector<float> Center;
  std::vector<float> Radius;
  std::size_t Size() const { return this->Radius.size(); }
};

/// Groups the n spheres (points, radii or the one `radius`; NaN centers go to a group of
/// their own whose ball is NaN, never found hidden). perGroup >= 1.
void BuildSphereGroups(const float* points, const float* radii, float radius, std::int64_t n,
                       int perGroup, SphereGroups& groups);
void BuildSphereGroups(const double* points, const float* radii, float radius, std::int64_t n,
                       int perGroup, SphereGroups& groups);

/**
 * The footprints (Index: the sphere) of the spheres of `groups` with skip[i] == 0 that are not
 * hidden (SphereHidden), appended to `visible` in group order. A group whose ball is hidden is
 * dropped with one test.
 */
void CollectUnhiddenSpheres(const SphereCullView& view, const SphereGroups& groups,
                            const float* points, const float* radii, float radius,
                            const std::vector<char>& skip, std::vector<SphereFootprint>& visible);
void CollectUnhiddenSpheres(const SphereCullView& view, const SphereGroups& groups,
                            const double* points, const float* radii, float radius,
                            const std::vector<char>& skip, std::vector<SphereFootprint>& visible);

/**
 * The balls of the groups that have a sphere with skip[i] == 0 and are not hidden, appended to
 * `balls` as footprints with Group set (Index: the group).
 */
void CollectUnhiddenGroups(const SphereCullView& view, const SphereGroups& groups,
                           const std::vector<char>& skip, std::vector<SphereFootprint>& balls);

/**
 * How the rounds of one frame's culling are cut: at most MaxRounds; each takes the nearest
 * 1 / Fraction of what is left (counting a group's ball as its spheres), at least MinRound
 * spheres; the last takes all.
 */
struct CullRoundRule
{
  int MaxRounds = 10;
  std::size_t Fraction = 8;
  std::size_t MinRound = 2048;
};

/**
 * The state of one frame's culling rounds (see NextCullRound): Left the candidates not drawn yet
 * (footprints of spheres and of group balls), Taken the footprints of the spheres the rounds
 * gave to draw, Round the number of rounds so far.
 */
struct SphereCullRounds
{
  std::vector<SphereFootprint> Left;
  std::vector<SphereFootprint> Taken;
  int Round = 0;
};

/**
 * One round of occlusion culling, to be called after every draw with view.Depth the depth of all
 * drawn so far (the caller draws `draw` between calls; the first call's depth is that of the
 * spheres with skip[i] != 0, drawn before).
 *
 * The first round collects the balls of the groups not hidden (CollectUnhiddenGroups); every
 * round drops the candidates now hidden, then takes the nearest by FrontDepth (rule): a sphere
 * taken is to be drawn; a group taken is opened, its spheres with skip[i] == 0 not hidden being
 * drawn. A group's spheres are thus tested one by one only when the group is among the nearest
 * of a round: before that, holes in the depth (spheres revealed since the previous frame, not
 * yet drawn) keep many balls from being found hidden; after the round that draws the nearest,
 * most are. Output: `draw` (replaced) the sphere indices to draw now, their footprints appended
 * to rounds.Taken. Returns true while candidates are left (call again after drawing).
 */
bool NextCullRound(const SphereCullView& view, const SphereGroups& groups, const float* points,
                   const float* radii, float radius, const std::vector<char>& skip,
                   const CullRoundRule& rule, SphereCullRounds& rounds,
                   std::vector<std::uint32_t>& draw);
bool NextCullRound(const SphereCullView& view, const SphereGroups& groups, const double* points,
                   const float* radii, float radius, const std::vector<char>& skip,
                   const CullRoundRule& rule, SphereCullRounds& rounds,
                   std::vector<std::uint32_t>& draw);

/**
 * Every sphere the rounds have not given to draw yet, appended to `out` (with skip[i] == 0:
 * before the first round all of them; after it the spheres of Left and of its groups), for a
 * caller that cannot go on culling (its depth read failed).
 */
void RemainingCullSpheres(const SphereGroups& groups, const std::vector<char>& skip,
                          const SphereCullRounds& rounds, std::vector<std::uint32_t>& out);

} // namespace paraviz

#endif
