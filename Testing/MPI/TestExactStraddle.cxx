// MPI test of exact visibility-rank compositing when spheres straddle box faces.
//
// The scene keeps every lattice site (Scene KeepInside = false), so spheres cross the cut planes.
// Exact mode: every rank renders its own atoms plus ghost copies of the neighbours' atoms that
// reach into its box (Scene::GetBoxAtomsWithGhosts, ghost width = the largest radius) with its
// owned region as the renderer's clip (SphereRenderer::SetClipRegion(OwnedRegion(box))), and the
// sub-images are composited by visibility rank alone (ParaViz mode, no depth), with both span
// encodings. The root compares each result with a serial render of all atoms without any clip:
// ZERO differing pixels are required in every case (no tolerance: ownership of a hit point is
// exclusive and complete and the order along each ray exact, see SphereRenderer.h; the scene's
// spheres do not overlap, so there are no depth ties).
//
// Negative control: the paper's approximate mode (own atoms only, no clip) on the same scenes and
// cameras must differ from the serial render in at least one case when P > 1, so a regression to
// the approximate mode makes this test fail.
//
// Cases: eye outside (two directions), inside the domain, exactly on a cut plane (looking across
// it and looking along it), along each axis (perspective and parallel: cut planes edge-on), a
// pixel ray lying exactly in a cut plane, an oblique parallel projection, the domain offset by
// 1e7 (outside, inside, on a cut plane, parallel along an axis) and seeded random views.
//
//   TestExactStraddle [--grid AxBxC|auto] [--permute] [--width W] [--height H]
//                     [--atoms-per-box N] [--save DIR]
// Exit code 0 when every check passed on the root (the verdict is broadcast to all ranks).
#include "Compositor.h"
#include "Decomposition.h"
#include "ImageIO.h"
#include "MPITestSupport.h"
#include "Scene.h"
#include "SphereRenderer.h"

#include <cmath>
#include <string>
#include <vector>

using namespace paraviz;
using namespace paraviz::test;

namespace
{

/// The common options; --save DIR writes <dir>/<case>-{exact,approximate,serial}.png.
struct Options : CommonOptions
{
  Options() { AtomsPerBox = 500; }
};

struct Case
{
  std::string Name;
  const Scene* Source;
  Camera Cam;
  double MinCovered = 0.02; ///< the serial render must cover this fraction of the image
  int Width = 0;            ///< 0: the default image size
  int Height = 0;
};

/// What one case gave on the root.
struct Outcome
{
  long long ExactDiff[2] = { 0, 0 }; ///< Span, Runs
  long long ApproximateDiff = 0;
};

/// Composites a copy of `rendered` by visibility rank with `encoding`; false on failure.
bool CompositeCopy(const SubImage& rendered, const Decomposition& d, CompositeLayout layout,
                   SpanEncoding encoding, const Camera& cam, SubImage& result)
{
  result = rendered;
  layout.Encoding = encoding;
  FrameStats local;
  std::string why;
  const bool ok = Composite(CompositeMode::ParaViz, MPI_COMM_WORLD, d, layout, cam.GetViewpoint(),
                            result, local, &why);
  if (!ok && Rank == layout.Root)
  {
    std::printf("  compositing (%s) failed: %s\n", SpanEncodingName(encoding), why.c_str());
  }
  return ok;
}

/// Renders the case on every rank (exact and approximate), composites, compares on the root.
bool RunCase(const Case& c, const CompositeLayout& layout, const Options& opt,
             SphereRenderer& renderer, Outcome& out)
{
  const Scene& scene = *c.Source;
  const Decomposition& d = scene.GetDecomposition();
  const int box = layout.BoxOfRank.empty() ? Rank : layout.BoxOfRank[Rank];
  Atoms withGhosts;
  scene.GetBoxAtomsWithGhosts(box, scene.GetMaxRadius(), withGhosts);
  const Atoms own = scene.GetBoxAtoms(box);
  const int W = c.Width > 0 ? c.Width : opt.Width, H = c.Height > 0 ? c.Height : opt.Height;
  SubImage exact, approximate;
  int ok = renderer.Initialize(W, H) && renderer.SetClipRegion(d.OwnedRegion(box)) &&
      renderer.Render(c.Cam, withGhosts, exact, false)
    ? 1
    : 0;
  renderer.RemoveClipRegion();
  ok = ok && renderer.Render(c.Cam, own, approximate, false) ? 1 : 0;
  if (!ok)
  {
    std::printf("rank %d: case %s: render failed: %s\n", Rank, c.Name.c_str(),
                renderer.GetError().c_str());
  }
  int allOk = 0;
  MPI_Allreduce(&ok, &allOk, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  long long ghosts = static_cast<long long>(withGhosts.Size() - own.Size()), allGhosts = 0;
  MPI_Allreduce(&ghosts, &allGhosts, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  if (!allOk)
  {
    return false;
  }
  SubImage results[3];
  const bool composited = CompositeCopy(exact, d, layout, SpanEncoding::Span, c.Cam, results[0]) &&
    CompositeCopy(exact, d, layout, SpanEncoding::Runs, c.Cam, results[1]) &&
    CompositeCopy(approximate, d, layout, SpanEncoding::Runs, c.Cam, results[2]);
  if (!composited || Rank != layout.Root)
  {
    return composited;
  }

  SubImage reference;
  if (!renderer.Render(c.Cam, scene.GetAllAtoms(), reference, false))
  {
    std::printf("  case %s: reference render failed: %s\n", c.Name.c_str(),
                renderer.GetError().c_str());
    return false;
  }
  if (!opt.SaveDirectory.empty())
  {
    const std::array<unsigned char, 3> bg{ { 38, 40, 48 } };
    WriteImage(opt.SaveDirectory + "/" + c.Name + "-exact.png", results[1], bg);
    WriteImage(opt.SaveDirectory + "/" + c.Name + "-approximate.png", results[2], bg);
    WriteImage(opt.SaveDirectory + "/" + c.Name + "-serial.png", reference, bg);
  }
  const long long covered = CountCoveredPixels(reference);
  const ImageDifference span = CompareImages(results[0], reference);
  const ImageDifference runs = CompareImages(results[1], reference);
  const ImageDifference approx = CompareImages(results[2], reference);
  out.ExactDiff[0] = span.DifferingPixels;
  out.ExactDiff[1] = runs.DifferingPixels;
  out.ApproximateDiff = approx.DifferingPixels;
  std::printf("  %-20s %3dx%-3d atoms %5zu ghosts %5lld covered %5lld | exact diff span %lld runs "
              "%lld | approximate diff %lld\n",
              c.Name.c_str(), W, H, scene.GetAllAtoms().Size(), allGhosts, covered,
              span.DifferingPixels, runs.DifferingPixels, approx.DifferingPixels);
  ROOT_CHECK(span.SameSize && runs.SameSize, "case %s: image sizes differ", c.Name.c_str());
  ROOT_CHECK(
    span.Identical() && runs.Identical(),
    "case %s: exact compositing differs from the serial render in %lld (span) / %lld (runs) "
    "pixels",
    c.Name.c_str(), span.DifferingPixels, runs.DifferingPixels);
  ROOT_CHECK_COVERED(c.Name.c_str(), covered, c.MinCovered, reference.NumberOfPixels());
  ROOT_CHECK(Size == 1 || allGhosts > 0, "case %s: no ghost atoms at all", c.Name.c_str());
  return true;
}

/// The axis with the most boxes (x on ties) and its middle interior cut (the middle of the
/// domain for a single box).
int SplitAxis(const Decomposition& d, double& cut)
{
  const std::array<int, 3>& dims = d.GetDims();
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    axis = dims[a] > dims[axis] ? a : axis;
  }
  const std::vector<double>& cuts = d.GetCuts(axis);
  cut = dims[axis] > 1 ? cuts[(dims[axis] + 1) / 2] : 0.5 * (cuts.front() + cuts.back());
  return axis;
}

std::array<double, 3> Unit(int axis)
{
  std::array<double, 3> e{ { 0, 0, 0 } };
  e[axis] = 1;
  return e;
}

/// A camera looking exactly along -axis at the domain center, from outside; parallel or not.
Camera AxisCamera(const Scene& s, int axis, bool parallel, double aspect)
{
  const std::array<double, 6> db = s.GetDecomposition().GetBounds();
  const std::array<double, 6> sb = s.GetSphereBounds();
  const std::array<double, 3> ctr = Center(db);
  std::array<double, 3> eye = ctr;
  const double ext[3] = { db[1] - db[0], db[3] - db[2], db[5] - db[4] };
  const double diag = std::sqrt(ext[0] * ext[0] + ext[1] * ext[1] + ext[2] * ext[2]);
  eye[axis] = db[2 * axis + 1] + 1.5 * diag;
  const int upAxis = axis == 2 ? 1 : 2, side = 3 - axis - upAxis;
  Camera c = LookAt(eye, ctr, Unit(upAxis), 40, sb);
  c.Parallel = parallel;
  c.ParallelScale = 0.55 * std::max(ext[upAxis], ext[side] / aspect);
  return c;
}

/// Eye inside the domain at fractions `eye` of its bounds, looking at fractions `look`.
Camera InsideCamera(const Scene& s, const std::array<double, 3>& eye,
                    const std::array<double, 3>& look)
{
  const std::array<double, 6> db = s.GetDecomposition().GetBounds();
  return LookAt(FractionPoint(db, eye), FractionPoint(db, look), { 0, 0, 1 }, 70,
                s.GetSphereBounds());
}

/// The cameras that use the cut planes: eye on the split cut looking across it and along it.
void AddCutPlaneCases(const std::string& prefix, const Scene& s, std::vector<Case>& cases)
{
  const std::array<double, 6> db = s.GetDecomposition().GetBounds();
  const std::array<double, 6> sb = s.GetSphereBounds();
  const double ext[3] = { db[1] - db[0], db[3] - db[2], db[5] - db[4] };
  double cut = 0;
  const int axis = SplitAxis(s.GetDecomposition(), cut);
  const int next = (axis + 1) % 3, third = (axis + 2) % 3;
  std::array<double, 3> eye = FractionPoint(db, { 0.3, 0.45, 0.55 });
  eye[axis] = cut;
  std::array<double, 3> across = Center(db);
  across[axis] = cut + 0.3 * ext[axis] + 0.2;
  across[next] += 0.25 * ext[next];
  cases.push_back({ prefix + "cutplane-across", &s, LookAt(eye, across, Unit(third), 75, sb) });
  // View direction inside the plane: the plane is edge-on through the eye.
  std::array<double, 3> along = eye;
  along[next] = db[2 * next + 1];
  along[third] += 0.1 * ext[third];
  cases.push_back({ prefix + "cutplane-along", &s, LookAt(eye, along, Unit(axis), 80, sb) });
}

/// Parallel view along `viewAxis` whose middle pixel column lies exactly in the split cut plane
/// (odd width, focal point on the cut): one pixel ray per row is inside the plane.
Case RayInPlaneCase(const std::string& prefix, const Scene& s, int height)
{
  double cut = 0;
  const int axis = SplitAxis(s.GetDecomposition(), cut);
  const int viewAxis = (axis + 1) % 3, upAxis = (axis + 2) % 3;
  const std::array<double, 6> db = s.GetDecomposition().GetBounds();
  std::array<double, 3> focal = Center(db);
  focal[axis] = cut;
  std::array<double, 3> eye = focal;
  eye[viewAxis] = db[2 * viewAxis + 1] + 3.0;
  Camera c = LookAt(eye, focal, Unit(upAxis), 30, s.GetSphereBounds());
  c.Parallel = true;
  c.ParallelScale = 0.55 * (db[2 * upAxis + 1] - db[2 * upAxis]);
  // Right = Forward x Up must be +-axis so that image columns run along `axis`.
  Case rc{ prefix + "ray-in-plane", &s, c };
  rc.Width = height | 1;
  rc.Height = height | 1;
  return rc;
}

std::vector<Case> MakeCases(const Scene& scene, const Scene& offsetScene, const Options& opt)
{
  std::vector<Case> cases;
  const std::array<double, 6> sb = scene.GetSphereBounds();
  const std::array<double, 6> db = scene.GetDecomposition().GetBounds();
  const double ext[3] = { db[1] - db[0], db[3] - db[2], db[5] - db[4] };
  const double diag = std::sqrt(ext[0] * ext[0] + ext[1] * ext[1] + ext[2] * ext[2]);
  const double aspect = opt.Width / static_cast<double>(opt.Height);
  cases.push_back({ "outside", &scene, OrbitCamera(sb, 35, 28, 30) });
  cases.push_back({ "outside-below", &scene, OrbitCamera(sb, 200, -40, 30) });
  cases.push_back(
    { "inside", &scene, InsideCamera(scene, { 0.37, 0.41, 0.53 }, { 0.9, 0.8, 0.2 }) });
  AddCutPlaneCases("", scene, cases);
  for (int a = 0; a < 3; ++a)
  {
    cases.push_back(
      { std::string("axis-") + "xyz"[a], &scene, AxisCamera(scene, a, false, aspect) });
    cases.push_back(
      { std::string("parallel-") + "xyz"[a], &scene, AxisCamera(scene, a, true, aspect) });
  }
  cases.push_back(RayInPlaneCase("", scene, opt.Height));
  Camera oblique = OrbitCamera(sb, -50, 35, 30);
  oblique.Parallel = true;
  oblique.ParallelScale = 0.45 * diag;
  cases.push_back({ "parallel-oblique", &scene, oblique });

  const std::array<double, 6> osb = offsetScene.GetSphereBounds();
  cases.push_back({ "offset-outside", &offsetScene, OrbitCamera(osb, 120, 30, 30) });
  cases.push_back({ "offset-inside", &offsetScene,
                    InsideCamera(offsetScene, { 0.61, 0.33, 0.47 }, { 0.1, 0.9, 0.7 }) });
  AddCutPlaneCases("offset-", offsetScene, cases);
  cases.push_back({ "offset-parallel-z", &offsetScene, AxisCamera(offsetScene, 2, true, aspect) });
  cases.push_back(RayInPlaneCase("offset-", offsetScene, opt.Height));

  // Seeded random views (often inside the domain).
  const std::vector<Camera> views = RandomViews(db, sb, 3, static_cast<std::uint64_t>(Size + 5));
  for (std::size_t k = 0; k < views.size(); ++k)
  {
    Case rc{ "random-" + std::to_string(k), &scene, views[k] };
    rc.MinCovered = 0;
    cases.push_back(rc);
  }
  return cases;
}

/**
 * The non-uniform test decomposition starting at `offset` with its interior cuts moved halfway
 * between two lattice planes (the spacing depends on the domain only, so it is the same before
 * and after): every cut has the same, known neighbourhood whatever the grid, with jittered A
 * spheres from both sides poking across it.
 */
bool MakeStraddlingScene(const std::array<int, 3>& dims, double offset,
                         const SceneParameters& params, Decomposition& d, Scene& scene)
{
  std::array<std::vector<double>, 3> cuts = NonUniformCuts(dims, offset);
  if (!d.SetCuts(cuts) || !scene.Initialize(d, params))
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    const double s = scene.GetSpacing()[a], lo = cuts[a].front();
    for (std::size_t i = 1; i + 1 < cuts[a].size(); ++i)
    {
      const double site = std::round((cuts[a][i] - lo) / s - 0.85);
      cuts[a][i] = lo + (site + 0.85) * s;
    }
  }
  return d.SetCuts(cuts) && scene.Initialize(d, params);
}

} // namespace

int main(int argc, char** argv)
{
  InitMPITest(&argc, &argv);
  Options opt;
  std::array<int, 3> dims;
  if (!OptionsAndGrid("TestExactStraddle", argc, argv, opt, dims))
  {
    MPI_Finalize();
    return 1;
  }
  CompositeLayout layout;
  if (opt.Permute)
  {
    layout.BoxOfRank.resize(Size);
    for (int r = 0; r < Size; ++r)
    {
      layout.BoxOfRank[r] = (r + 1) % Size;
    }
  }
  Decomposition decomp, offsetDecomp;
  SceneParameters params;
  params.AtomsPerBox = opt.AtomsPerBox;
  params.Seed = 11;
  params.KeepInside = false;
  // Big A atoms and a strong jitter, yet no two spheres intersect (no depth ties): nearest
  // neighbours (A-B) are >= 1 - 2 * 0.2 = 0.6 > 0.4 + 0.18 spacings apart, second neighbours
  // (A-A) >= 0.6 * sqrt(2) = 0.85 > 0.8. The x-ranges of A spheres on the two sides of a cut
  // overlap by up to 0.2 spacings, so spheres that poke across a cut interleave in depth with the
  // neighbour box's spheres: the approximate mode goes wrong where such a plane is seen at a
  // grazing angle.
  params.Jitter = 0.2;
  params.RadiusA = 0.4;
  params.RadiusB = 0.18;
  Scene scene, offsetScene;
  SphereRenderer renderer;
  const bool setup = MakeStraddlingScene(dims, 0.0, params, decomp, scene) &&
    MakeStraddlingScene(dims, 1e7, params, offsetDecomp, offsetScene) &&
    renderer.Initialize(opt.Width, opt.Height);
  if (!SetupOnEveryRank(setup, decomp.GetError() + scene.GetError() + renderer.GetError()))
  {
    return 1;
  }
  if (Rank == layout.Root)
  {
    std::printf("TestExactStraddle: P=%d grid %dx%dx%d, %s BoxOfRank, image %dx%d, %s\n", Size,
                dims[0], dims[1], dims[2], opt.Permute ? "rotated" : "identity", opt.Width,
                opt.Height, renderer.GetGLInfo().c_str());
  }

  const std::vector<Case> cases = MakeCases(scene, offsetScene, opt);
  long long approximateTotal = 0;
  for (const Case& c : cases)
  {
    Outcome out;
    const bool ran = RunCase(c, layout, opt, renderer, out);
    if (Rank == layout.Root)
    {
      ROOT_CHECK(ran, "case %s did not run", c.Name.c_str());
    }
    approximateTotal += out.ApproximateDiff;
  }
  if (Rank == layout.Root)
  {
    std::printf("  approximate mode (own atoms, no clip): %lld differing pixels over all cases\n",
                approximateTotal);
    ROOT_CHECK(
      Size == 1 || approximateTotal > 0,
      "the approximate mode matched the serial render in every case: the scene does not test "
      "straddling spheres");
  }
  return FinishTest("TestExactStraddle", cases.size(), layout.Root);
}
