// MPI parity test of the two compositors against a serial render.
//
// Every rank renders the atoms of its box (BoxOfRank) with the OSMesa sphere renderer; the same
// sub-images are composited in ParaViz mode (color + visibility rank) and in ZBuffer mode
// (color + depth). On the root the results are compared with a serial render of all atoms by the
// same renderer. Spheres lie inside their own boxes (with a gap), so both compositors must give a
// PIXEL-IDENTICAL image (threshold: zero differing bytes; the renderer is deterministic and each
// atom's pixels depend on that atom only, so any difference is a compositing error).
//
// Cases: eye outside the domain (two directions), inside it, exactly on a cut plane (inside and
// outside the domain), 1e6 domain sizes away, domain offset 1e7 (eye outside and inside), parallel
// projection (oblique and exactly along an axis), a box without atoms, a totally empty frame, and
// a negative control (a sphere straddling a cut plane, which ParaViz must get wrong while ZBuffer
// stays exact: proves that the comparison can fail).
//
//   TestCompositeParity [--grid AxBxC|auto] [--permute] [--root R|last] [--no-skip-empty]
//                       [--width W] [--height H]
//                       [--atoms-per-box N] [--save DIR]
// Exit code 0 when every check passed on the root (the verdict is broadcast to all ranks).
#include "Compositor.h"
#include "Decomposition.h"
#include "FrameStats.h"
#include "ImageIO.h"
#include "MPITestSupport.h"
#include "Scene.h"
#include "SphereRenderer.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace paraviz;
using namespace paraviz::test;

namespace
{

/// The common options (--save DIR: <dir>/<case>-{paraviz,zbuffer,serial}.png), then this
/// test's: --root R|last (-1: the last rank), --no-skip-empty.
struct Options : CommonOptions
{
  bool SkipEmpty = true;
  int Root = 0;
  Options()
  {
    Width = 192;
    Height = 144;
  }
};

std::string SaveDirectory;

/// What a case expects of the images.
enum class Expect
{
  Identical,     ///< both compositors == serial render, image not empty
  Empty,         ///< both compositors == serial render == empty image
  ParaVizDiffers ///< negative control: ZBuffer == serial, ParaViz != serial
};

struct Case
{
  std::string Name;
  const Decomposition* Decomp;
  Camera Cam;
  /// Atoms of a box (the serial reference is their concatenation in box order).
  std::function<Atoms(int box)> BoxAtoms;
  Expect Expected = Expect::Identical;
  /// Identical: the serial render must cover at least this fraction of the image.
  double MinCovered = 0.02;
};

/// Runs one case on every rank; checks on the root.
void RunCase(const Case& c, const CompositeLayout& layout, SphereRenderer& renderer)
{
  const int box = layout.BoxOfRank.empty() ? Rank : layout.BoxOfRank[Rank];
  const Atoms mine = c.BoxAtoms(box);
  SubImage rendered;
  int ok = renderer.Render(c.Cam, mine, rendered, true) ? 1 : 0;
  int allOk = 0;
  MPI_Allreduce(&ok, &allOk, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (!allOk)
  {
    if (!ok)
    {
      std::printf("rank %d: render failed: %s\n", Rank, renderer.GetError().c_str());
    }
    if (Rank == layout.Root)
    {
      ROOT_CHECK(false, "case %s: a rank failed to render", c.Name.c_str());
    }
    return;
  }

  // Ranks other than the root with something to send: then pixels must travel.
  int sender = (Rank != layout.Root && !rendered.IsEmpty()) ? 1 : 0, senders = 0;
  MPI_Allreduce(&sender, &senders, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);

  SubImage results[2];
  GlobalFrameStats stats[2];
  const CompositeMode modes[2] = { CompositeMode::ParaViz, CompositeMode::ZBuffer };
  for (int m = 0; m < 2; ++m)
  {
    SubImage& work = results[m];
    work.Width = rendered.Width;
    work.Height = rendered.Height;
    work.Color = rendered.Color;
    work.Begin = rendered.Begin;
    work.End = rendered.End;
    if (modes[m] == CompositeMode::ZBuffer)
    {
      work.Depth = rendered.Depth;
    }
    FrameStats local;
    std::string why;
    MPI_Barrier(MPI_COMM_WORLD);
    const bool composited = Composite(modes[m], MPI_COMM_WORLD, *c.Decomp, layout,
                                      c.Cam.GetViewpoint(), work, local, &why);
    if (Rank == layout.Root)
    {
      ROOT_CHECK(composited, "case %s: %s compositing failed: %s", c.Name.c_str(),
                 CompositeModeName(modes[m]), why.c_str());
    }
    if (!composited)
    {
      return; // failed on every rank alike (validation happens before any communication)
    }
    stats[m] = ReduceFrameStats(MPI_COMM_WORLD, local, layout.Root);
  }

  if (Rank != layout.Root)
  {
    return;
  }
  // Serial reference: all atoms, box 0 first, rendered on the root by the same renderer.
  Atoms all;
  for (int b = 0; b < c.Decomp->GetNumberOfBoxes(); ++b)
  {
    all.Append(c.BoxAtoms(b));
  }
  SubImage reference;
  if (!renderer.Render(c.Cam, all, reference, false))
  {
    ROOT_CHECK(false, "case %s: reference render failed: %s", c.Name.c_str(),
               renderer.GetError().c_str());
    return;
  }
  if (!SaveDirectory.empty())
  {
    const std::array<unsigned char, 3> bg{ { 38, 40, 48 } };
    WriteImage(SaveDirectory + "/" + c.Name + "-paraviz.png", results[0], bg);
    WriteImage(SaveDirectory + "/" + c.Name + "-zbuffer.png", results[1], bg);
    WriteImage(SaveDirectory + "/" + c.Name + "-serial.png", reference, bg);
  }
  const long long covered = CountCoveredPixels(reference);
  const ImageDifference dp = CompareImages(results[0], reference);
  const ImageDifference dz = CompareImages(results[1], reference);
  std::printf("  %-18s atoms %5zu senders %2d covered %5lld | ParaViz diff %4lld px (max %3d) "
              "sent %7llu B in %3llu msg | ZBuffer diff %4lld px (max %3d) sent %7llu B\n",
              c.Name.c_str(), all.Size(), senders, covered, dp.DifferingPixels,
              dp.MaxChannelDifference, static_cast<unsigned long long>(stats[0].BytesSentTotal),
              static_cast<unsigned long long>(stats[0].MessagesTotal), dz.DifferingPixels,
              dz.MaxChannelDifference, static_cast<unsigned long long>(stats[1].BytesSentTotal));
  ROOT_CHECK(dp.SameSize && dz.SameSize, "case %s: image sizes differ", c.Name.c_str());
  ROOT_CHECK(dz.Identical(),
             "case %s: ZBuffer image differs from the serial render in %lld "
             "pixels",
             c.Name.c_str(), dz.DifferingPixels);
  // The final span must describe the image: every pixel outside [Begin, End) empty.
  for (int m = 0; m < 2; ++m)
  {
    const SubImage& r = results[m];
    bool spanOk = r.Begin >= 0 && r.End <= r.NumberOfPixels() && r.Begin <= r.End;
    for (int i = 0; spanOk && i < r.NumberOfPixels(); ++i)
    {
      spanOk = (i >= r.Begin && i < r.End) || IsEmptyPixel(r.Color[i]);
    }
    ROOT_CHECK(spanOk, "case %s: %s final span [%d,%d) does not cover the non-empty pixels",
               c.Name.c_str(), CompositeModeName(modes[m]), r.Begin, r.End);
  }
  switch (c.Expected)
  {
    case Expect::Identical:
      ROOT_CHECK(dp.Identical(),
                 "case %s: ParaViz image differs from the serial render in %lld "
                 "pixels (max channel diff %d)",
                 c.Name.c_str(), dp.DifferingPixels, dp.MaxChannelDifference);
      ROOT_CHECK_COVERED(c.Name.c_str(), covered, c.MinCovered, reference.NumberOfPixels());
      if (senders > 0)
      {
        ROOT_CHECK(stats[0].BytesSentTotal < stats[1].BytesSentTotal,
                   "case %s: ParaViz sent %llu bytes, not fewer than ZBuffer's %llu",
                   c.Name.c_str(), static_cast<unsigned long long>(stats[0].BytesSentTotal),
                   static_cast<unsigned long long>(stats[1].BytesSentTotal));
        ROOT_CHECK(stats[0].MessagesTotal > 0, "case %s: ParaViz sent no message", c.Name.c_str());
      }
      break;
    case Expect::Empty:
      ROOT_CHECK(covered == 0, "case %s: the reference has %lld covered pixels", c.Name.c_str(),
                 covered);
      ROOT_CHECK(dp.Identical() && CountCoveredPixels(results[0]) == 0 && results[0].IsEmpty(),
                 "case %s: the ParaViz image is not empty", c.Name.c_str());
      ROOT_CHECK(CountCoveredPixels(results[1]) == 0 && results[1].IsEmpty(),
                 "case %s: the ZBuffer image is not empty", c.Name.c_str());
      break;
    case Expect::ParaVizDiffers:
      ROOT_CHECK(covered > 0, "case %s: nothing visible", c.Name.c_str());
      ROOT_CHECK(dp.SameSize && dp.DifferingPixels > 0,
                 "case %s: a straddling sphere should make ParaViz differ from the serial render",
                 c.Name.c_str());
      break;
  }
}

} // namespace

int main(int argc, char** argv)
{
  InitMPITest(&argc, &argv);

  Options opt;
  std::array<int, 3> dims;
  const auto flag = [&opt](const std::string& a)
  {
    opt.SkipEmpty = opt.SkipEmpty && a != "--no-skip-empty";
    return a == "--no-skip-empty";
  };
  const auto valued = [&opt](const std::string& a, const char* v)
  {
    opt.Root = a == "--root" ? (std::strcmp(v, "last") == 0 ? -1 : std::atoi(v)) : opt.Root;
    return a == "--root";
  };
  if (!OptionsAndGrid("TestCompositeParity", argc, argv, opt, dims, flag, valued))
  {
    MPI_Finalize();
    return 1;
  }
  SaveDirectory = opt.SaveDirectory;

  CompositeLayout layout;
  layout.Root = opt.Root < 0 ? Size - 1 : opt.Root;
  layout.SkipEmpty = opt.SkipEmpty;
  if (layout.Root >= Size)
  {
    layout.Root = Size - 1;
  }
  if (opt.Permute)
  {
    // Reversed, then rotated: box 0 lives on rank Size-1 (never the default root 0 when P > 1).
    layout.BoxOfRank.resize(Size);
    for (int r = 0; r < Size; ++r)
    {
      layout.BoxOfRank[r] = Size - 1 - r;
    }
  }
  const int rootBox = layout.BoxOfRank.empty() ? layout.Root : layout.BoxOfRank[layout.Root];

  auto makeCuts = [&](double offset) { return NonUniformCuts(dims, offset); };
  Decomposition decomp, offsetDecomp;
  SceneParameters params;
  params.AtomsPerBox = opt.AtomsPerBox;
  params.Seed = 7;
  Scene scene, offsetScene;
  const bool setup = decomp.SetCuts(makeCuts(0.0)) && offsetDecomp.SetCuts(makeCuts(1e7)) &&
    scene.Initialize(decomp, params) && offsetScene.Initialize(offsetDecomp, params);
  SphereRenderer renderer;
  if (!SetupOnEveryRank(setup && renderer.Initialize(opt.Width, opt.Height),
                        decomp.GetError() + scene.GetError() + renderer.GetError()))
  {
    return 1;
  }
  if (Rank == layout.Root)
  {
    std::printf("TestCompositeParity: P=%d grid %dx%dx%d, root rank %d (box %d), %s BoxOfRank, "
                "SkipEmpty %s, image %dx%d, %s\n",
                Size, dims[0], dims[1], dims[2], layout.Root, rootBox,
                opt.Permute ? "reversed" : "identity", opt.SkipEmpty ? "on" : "off", opt.Width,
                opt.Height, renderer.GetGLInfo().c_str());
  }

  const std::array<double, 6> sb = scene.GetSphereBounds();
  const std::array<double, 6> db = decomp.GetBounds();
  const std::array<double, 3> ctr = Center(db);
  const double ext[3] = { db[1] - db[0], db[3] - db[2], db[5] - db[4] };
  const double diag = std::sqrt(ext[0] * ext[0] + ext[1] * ext[1] + ext[2] * ext[2]);
  auto boxAtoms = [&](int b) { return scene.GetBoxAtoms(b); };
  std::vector<Case> cases;

  cases.push_back({ "outside", &decomp, OrbitCamera(sb, 35, 28, 30), boxAtoms });
  cases.push_back({ "outside-below", &decomp, OrbitCamera(sb, 200, -40, 30), boxAtoms });
  {
    const std::array<double, 3> eye{ { db[0] + 0.37 * ext[0], db[2] + 0.41 * ext[1],
                                       db[4] + 0.53 * ext[2] } };
    const std::array<double, 3> look{ { db[0] + 0.9 * ext[0], db[2] + 0.8 * ext[1],
                                        db[4] + 0.2 * ext[2] } };
    cases.push_back({ "inside", &decomp, LookAt(eye, look, { 0, 0, 1 }, 70, sb), boxAtoms });
  }
  {
    // The axis with the most boxes; its middle cut (the domain face if it has a single box).
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
      axis = dims[a] > dims[axis] ? a : axis;
    }
    const double cut = decomp.GetCuts(axis)[dims[axis] / 2];
    std::array<double, 3> eye{ { db[0] + 0.3 * ext[0], db[2] + 0.45 * ext[1],
                                 db[4] + 0.55 * ext[2] } };
    eye[axis] = cut;
    std::array<double, 3> look = ctr;
    look[axis] = cut + 0.3 * ext[axis] + 0.2;
    look[(axis + 1) % 3] += 0.25 * ext[(axis + 1) % 3];
    const std::array<double, 3> up =
      axis == 2 ? std::array<double, 3>{ { 0, 1, 0 } } : std::array<double, 3>{ { 0, 0, 1 } };
    cases.push_back({ "cutplane-inside", &decomp, LookAt(eye, look, up, 75, sb), boxAtoms });
    // On the plane's extension outside the domain, looking at the center across the plane.
    std::array<double, 3> eye2 = ctr;
    eye2[axis] = cut;
    const int other = (axis + 1) % 3;
    eye2[other] = db[2 * other] - 1.5 * ext[other] - 1.0;
    eye2[(axis + 2) % 3] += 0.3 * ext[(axis + 2) % 3];
    std::array<double, 3> look2 = ctr;
    look2[axis] = cut + 0.1 * ext[axis];
    cases.push_back({ "cutplane-outside", &decomp, LookAt(eye2, look2, up, 45, sb), boxAtoms });
  }
  {
    // 1e6 domain sizes away: the bounding sphere (radius diag/2) fills the view angle.
    const double angle = 2.0 * std::asin(0.5 / 1e6) * 180.0 / 3.14159265358979323846;
    Camera far = OrbitCamera(sb, 60, 20, angle, 1.0);
    cases.push_back({ "far-1e6", &decomp, far, boxAtoms });
  }
  {
    const std::array<double, 6> osb = offsetScene.GetSphereBounds();
    const std::array<double, 6> odb = offsetDecomp.GetBounds();
    auto offsetAtoms = [&](int b) { return offsetScene.GetBoxAtoms(b); };
    cases.push_back({ "offset-1e7", &offsetDecomp, OrbitCamera(osb, 120, 30, 30), offsetAtoms });
    const std::array<double, 3> eye{ { odb[0] + 0.61 * ext[0], odb[2] + 0.33 * ext[1],
                                       odb[4] + 0.47 * ext[2] } };
    const std::array<double, 3> look{ { odb[0] + 0.1 * ext[0], odb[2] + 0.9 * ext[1],
                                        odb[4] + 0.7 * ext[2] } };
    cases.push_back(
      { "offset-1e7-inside", &offsetDecomp, LookAt(eye, look, { 0, 0, 1 }, 70, osb), offsetAtoms });
  }
  {
    Camera par = OrbitCamera(sb, -50, 35, 30);
    par.Parallel = true;
    par.ParallelScale = 0.45 * diag;
    cases.push_back({ "parallel", &decomp, par, boxAtoms });
    // Exactly along -z: two direction components are zero.
    Camera top = LookAt({ ctr[0], ctr[1], db[5] + 2 * diag }, ctr, { 0, 1, 0 }, 30, sb);
    top.Parallel = true;
    top.ParallelScale = 0.6 * std::max(ext[1], ext[0] * opt.Height / double(opt.Width));
    cases.push_back({ "parallel-axis", &decomp, top, boxAtoms });
  }
  {
    // A box without atoms (the middle one): its rank renders nothing.
    const int emptyBox = decomp.GetNumberOfBoxes() / 2;
    auto withHole = [&, emptyBox](int b) { return b == emptyBox ? Atoms() : scene.GetBoxAtoms(b); };
    cases.push_back({ "empty-box", &decomp, OrbitCamera(sb, 10, 50, 30), withHole,
                      Size == 1 ? Expect::Empty : Expect::Identical });
  }
  {
    // Looking away from the domain: nothing at all is visible.
    const std::array<double, 3> eye{ { db[1] + diag, ctr[1], ctr[2] } };
    const std::array<double, 3> away{ { db[1] + 3 * diag, ctr[1] + 0.1, ctr[2] } };
    cases.push_back(
      { "empty-frame", &decomp, LookAt(eye, away, { 0, 0, 1 }, 30, sb), boxAtoms, Expect::Empty });
  }
  {
    // Seeded random views (often inside the domain).
    const std::vector<Camera> views = RandomViews(db, sb, 4, static_cast<std::uint64_t>(Size + 11));
    for (std::size_t k = 0; k < views.size(); ++k)
    {
      Case rc{ "random-" + std::to_string(k), &decomp, views[k], boxAtoms };
      rc.MinCovered = 0; // any view, even a sparse one, must match
      cases.push_back(rc);
    }
  }
  if (Size > 1)
  {
    // Negative control: boxes A and B adjacent along an axis with 2+ boxes. The eye sits in A's
    // slab, beside the domain, looking along the cut plane: A is in front by visibility rank. A
    // big sphere of B pokes across the cut into A and, seen from the eye, hides A's small sphere;
    // ParaViz lets A's pixels win and must differ from the serial render; ZBuffer must not.
    int axis = 0;
    while (dims[axis] < 2)
    {
      ++axis;
    }
    const int lat = (axis + 1) % 3, third = (axis + 2) % 3;
    std::array<int, 3> ia{ { 0, 0, 0 } }, ib = ia;
    ib[axis] = 1;
    const int boxA = decomp.BoxIndex(ia), boxB = decomp.BoxIndex(ib);
    const std::array<double, 6> ba = decomp.GetBoxBounds(boxA);
    const double cut = decomp.GetCuts(axis)[1];
    const double s = std::min(ba[2 * axis + 1] - ba[2 * axis], ba[2 * lat + 1] - ba[2 * lat]);
    const std::array<double, 3> c = Center(ba);
    std::array<double, 3> pa = c, pb = c, eye = c;
    pb[axis] = cut + 0.05 * s;
    pa[axis] = cut - 0.1 * s;
    pa[lat] = c[lat] + 0.4 * s;
    eye[axis] = cut - 0.1 * s;
    eye[lat] = c[lat] - 3.0 * s;
    Atoms a, b;
    a.Add(pa[0], pa[1], pa[2], static_cast<float>(0.06 * s), 250, 250, 40);
    b.Add(pb[0], pb[1], pb[2], static_cast<float>(0.3 * s), 40, 90, 250);
    auto straddle = [=](int box) { return box == boxA ? a : (box == boxB ? b : Atoms()); };
    std::array<double, 3> up{ { 0, 0, 0 } };
    up[third] = 1;
    cases.push_back({ "control-straddle", &decomp, LookAt(eye, pa, up, 20, sb), straddle,
                      Expect::ParaVizDiffers });
  }

  for (const Case& c : cases)
  {
    RunCase(c, layout, renderer);
  }

  return FinishTest("TestCompositeParity", cases.size(), layout.Root);
}
