// Serial tests of the OSMesa sphere renderer, the scene generator and the image I/O (no MPI
// launcher needed; the MPI parity tests build on these pieces).
//
// Thresholds and why:
//  - silhouette pixel counts vs the analytic projected disk: |count - area| <= perimeter/2 + 4
//    (pixel centers inside a circle differ from its area by less than half the perimeter);
//  - window depth at the center pixel vs the analytic value: 2e-6 (float shader arithmetic);
//  - the same scene shifted by 1e7 (camera too) and a camera 1e6 domain sizes away vs a parallel
//    projection: at most 0.5% differing pixels (float rounding moves a few silhouette pixels; a
//    precision loss would smear whole spheres, i.e. tens of percent);
//  - everything else is exact (determinism, empty images, PNG round trip, scene partition).
#include "Decomposition.h"
#include "ImageIO.h"
#include "Scene.h"
#include "SphereRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <tuple>

using namespace paraviz;

namespace
{

int Failures = 0;

#define CHECK(cond, ...)                                                                           \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      ++Failures;                                                                                  \
      std::printf("FAIL [%s:%d] %s: ", __FILE__, __LINE__, #cond);                                 \
      std::printf(__VA_ARGS__);                                                                    \
      std::printf("\n");                                                                           \
    }                                                                                              \
  } while (0)

const double Pi = 3.14159265358979323846;

Camera OnAxis(double distance, double viewAngle, double nearD, double farD)
{
  Camera c;
  c.Position = { 0, 0, distance };
  c.FocalPoint = { 0, 0, 0 };
  c.ViewUp = { 0, 1, 0 };
  c.ViewAngle = viewAngle;
  c.ClippingRange = { nearD, farD };
  return c;
}

void TestSilhouetteAndDepth(SphereRenderer& r, int W, int H)
{
  Atoms one;
  const double radius = 1.0;
  one.Add(0, 0, 0, static_cast<float>(radius), 200, 100, 50);
  SubImage img;

  // Perspective, on axis.
  const double d = 10, n = 2, f = 20, angle = 30;
  CHECK(r.Render(OnAxis(d, angle, n, f), one, img, true), "%s", r.GetError().c_str());
  const double pixel = 2 * std::tan(0.5 * angle * Pi / 180) / H;
  const double rho = std::tan(std::asin(radius / d)) / pixel;
  const double area = Pi * rho * rho;
  const long long covered = CountCoveredPixels(img);
  std::printf("perspective: covered %lld, analytic %.1f (radius %.2f px)\n", covered, area, rho);
  CHECK(std::abs(covered - area) <= Pi * rho + 4, "covered %lld vs %.1f", covered, area);
  const int center = (H / 2) * W + W / 2;
  const double zw = f / (f - n) * (1 - n / (d - radius));
  CHECK(!IsEmptyPixel(img.Color[center]), "center pixel empty");
  CHECK(std::abs(img.Depth[center] - zw) < 2e-6, "center depth %.8f vs %.8f", img.Depth[center],
        zw);
  CHECK((img.Color[center] >> 24) == 255, "alpha of a covered pixel is %u",
        img.Color[center] >> 24);
  // Headlight on the sphere's front point: full diffuse + specular, so brighter than the color.
  CHECK((img.Color[center] & 0xff) >= 200, "center red %u", img.Color[center] & 0xffu);
  bool emptyOk = true;
  for (std::size_t i = 0; i < img.Color.size(); ++i)
  {
    if (IsEmptyPixel(img.Color[i]) && (img.Color[i] != 0 || img.Depth[i] != 1.0f))
    {
      emptyOk = false;
    }
  }
  CHECK(emptyOk, "empty pixels must be 0 with depth 1");
  CHECK(img.Begin < img.End && IsEmptyPixel(img.Color[img.Begin - 1]) &&
          !IsEmptyPixel(img.Color[img.Begin]) && !IsEmptyPixel(img.Color[img.End - 1]),
        "span [%d,%d)", img.Begin, img.End);

  // Determinism: the same call twice gives the same bytes.
  SubImage again;
  r.Render(OnAxis(d, angle, n, f), one, again, true);
  CHECK(again.Color == img.Color && again.Depth == img.Depth, "render is not repeatable");

  // Parallel projection.
  Camera par = OnAxis(d, angle, n, f);
  par.Parallel = true;
  par.ParallelScale = 3.0;
  CHECK(r.Render(par, one, img, true), "%s", r.GetError().c_str());
  const double rp = radius / (2 * par.ParallelScale / H);
  const long long coveredP = CountCoveredPixels(img);
  std::printf("parallel: covered %lld, analytic %.1f\n", coveredP, Pi * rp * rp);
  CHECK(std::abs(coveredP - Pi * rp * rp) <= Pi * rp + 4, "covered %lld", coveredP);
  CHECK(std::abs(img.Depth[center] - (d - radius - n) / (f - n)) < 2e-6, "parallel depth %.8f",
        img.Depth[center]);

  // A big sphere right in front of the eye: silhouette far larger than any point sprite
  // (hundreds of pixels of radius); the whole image is covered.
  CHECK(r.Render(OnAxis(1.5, angle, 0.1, 10), one, img, true), "%s", r.GetError().c_str());
  const double bigRho = std::tan(std::asin(radius / 1.5)) / pixel;
  std::printf("near sphere: silhouette radius %.0f px, covered %lld of %d\n", bigRho,
              CountCoveredPixels(img), W * H);
  CHECK(CountCoveredPixels(img) == static_cast<long long>(W) * H, "near sphere leaves holes");
  CHECK(std::abs(img.Depth[center] - 10 / 9.9 * (1 - 0.1 / 0.5)) < 2e-6, "near depth %.8f",
        img.Depth[center]);

  // Cut by the near plane: the front cap is clipped away (no back faces), the rim remains.
  CHECK(r.Render(OnAxis(3.0, angle, 2.5, 10), one, img, true), "%s", r.GetError().c_str());
  CHECK(IsEmptyPixel(img.Color[center]), "the clipped cap must be empty");
  CHECK(CountCoveredPixels(img) > 0, "the rim beyond the near plane must remain");
  // Behind the far plane / behind the eye: nothing.
  CHECK(r.Render(OnAxis(30, angle, 1, 20), one, img, true) && img.IsEmpty(), "beyond far");
  Camera behind = OnAxis(5, angle, 1, 20);
  behind.FocalPoint = { 0, 0, 10 }; // looking away
  CHECK(r.Render(behind, one, img, true) && img.IsEmpty() && CountCoveredPixels(img) == 0,
        "sphere behind the eye must not show");
  // The eye inside a sphere: the sphere is invisible (its front surface is behind the eye).
  CHECK(r.Render(OnAxis(0.5, angle, 0.01, 10), one, img, true) && img.IsEmpty(),
        "eye inside the sphere");
}

void TestPrecision(SphereRenderer& r)
{
  Decomposition d0, d1;
  d0.SetUniform({ 2, 1, 1 }, { 0, 2, 0, 1, 0, 1 });
  d1.SetUniform({ 2, 1, 1 }, { 1e7, 1e7 + 2, 1e7, 1e7 + 1, 1e7, 1e7 + 1 });
  SceneParameters p;
  p.AtomsPerBox = 400;
  Scene s0, s1;
  CHECK(s0.Initialize(d0, p) && s1.Initialize(d1, p), "scene init");
  const Atoms a0 = s0.GetAllAtoms(), a1 = s1.GetAllAtoms();
  CHECK(a0.Size() == a1.Size() && a0.Size() > 0, "sizes %zu %zu", a0.Size(), a1.Size());
  const Camera c0 = OrbitCamera(s0.GetSphereBounds(), 30, 20);
  const Camera c1 = OrbitCamera(s1.GetSphereBounds(), 30, 20);
  SubImage i0, i1;
  CHECK(r.Render(c0, a0, i0, false) && r.Render(c1, a1, i1, false), "%s", r.GetError().c_str());
  ImageDifference diff = CompareImages(i0, i1);
  std::printf("offset 1e7: %lld of %lld pixels differ (covered %lld)\n", diff.DifferingPixels,
              diff.Pixels, CountCoveredPixels(i0));
  CHECK(CountCoveredPixels(i0) > i0.NumberOfPixels() / 20, "too few covered pixels");
  CHECK(diff.Fraction() <= 0.005, "offset image differs in %lld pixels", diff.DifferingPixels);

  // Point sprites vs quads only: the fragment shader alone decides coverage and color, so the
  // images must be identical (no two atoms of this scene have equal depths) -- for a view from
  // outside, one from inside (big atoms, atoms across the image border) and a parallel one.
  {
    Camera inside;
    inside.Position = { 0.7, 0.45, 0.5 };
    inside.FocalPoint = { 1.9, 0.9, 0.3 };
    inside.ViewUp = { 0, 0, 1 };
    inside.ViewAngle = 75;
    inside.ResetClippingRange(s0.GetSphereBounds());
    Camera par = c0;
    par.Parallel = true;
    par.ParallelScale = 0.6;
    for (const Camera& cam : { c0, inside, par })
    {
      SubImage sprites, quads;
      r.SetPointSprites(true);
      const bool a = r.Render(cam, a0, sprites, true);
      r.SetPointSprites(false);
      const bool b = r.Render(cam, a0, quads, true);
      r.SetPointSprites(true);
      CHECK(a && b && sprites.Color == quads.Color && sprites.Depth == quads.Depth &&
              CountCoveredPixels(quads) > 0,
            "point sprites and quads differ in %lld pixels",
            CompareImages(sprites, quads).DifferingPixels);
    }
  }

  // 1e6 domain sizes away (tiny view angle) vs the parallel projection of the same view.
  const std::array<double, 6> b = s0.GetSphereBounds();
  const double angle = 2.0 * std::asin(0.5 / 1e6) * 180.0 / Pi;
  const Camera far = OrbitCamera(b, 30, 20, angle);
  Camera par = far;
  par.Parallel = true;
  double dist = 0;
  for (int a = 0; a < 3; ++a)
  {
    dist += (far.Position[a] - far.FocalPoint[a]) * (far.Position[a] - far.FocalPoint[a]);
  }
  par.ParallelScale = std::sqrt(dist) * std::tan(0.5 * angle * Pi / 180.0);
  CHECK(r.Render(far, a0, i0, true) && r.Render(par, a0, i1, true), "%s", r.GetError().c_str());
  diff = CompareImages(i0, i1);
  std::printf("1e6 away vs parallel: %lld of %lld pixels differ (covered %lld)\n",
              diff.DifferingPixels, diff.Pixels, CountCoveredPixels(i0));
  CHECK(CountCoveredPixels(i0) > i0.NumberOfPixels() / 20, "too few covered pixels (far)");
  CHECK(diff.Fraction() <= 0.005, "far image differs in %lld pixels", diff.DifferingPixels);
  // Depth keeps resolving the scene 1e6 sizes away: the far image has many distinct depths.
  std::set<float> depths(i0.Depth.begin(), i0.Depth.end());
  CHECK(depths.size() > 1000, "only %zu distinct depth values", depths.size());
}

void TestErrorsAndContexts(int W, int H)
{
  SphereRenderer r;
  Atoms one;
  one.Add(0, 0, 0, 1, 255, 0, 0);
  SubImage img;
  CHECK(!r.Render(OnAxis(5, 30, 1, 10), one, img, false) && !r.GetError().empty(),
        "render before Initialize must fail");
  CHECK(!r.Initialize(0, 10) && !r.GetError().empty(), "zero width must fail");
  CHECK(r.Initialize(W, H), "%s", r.GetError().c_str());
  Camera bad = OnAxis(5, 30, 1, 10);
  bad.FocalPoint = bad.Position;
  CHECK(!r.Render(bad, one, img, false), "camera without direction must fail");
  bad = OnAxis(5, 30, 1, 10);
  bad.ViewUp = { 0, 0, 1 };
  CHECK(!r.Render(bad, one, img, false), "view up along the view must fail");
  bad = OnAxis(5, 30, 0, 10);
  CHECK(!r.Render(bad, one, img, false), "perspective near 0 must fail");
  Atoms broken = one;
  broken.Radii.push_back(1);
  CHECK(!r.Render(OnAxis(5, 30, 1, 10), broken, img, false), "inconsistent atoms must fail");
  CHECK(r.Render(OnAxis(5, 30, 1, 10), Atoms(), img, true) && img.IsEmpty() && img.Width == W &&
          img.HasDepth(),
        "no atoms: empty image");

  // Two contexts in one process, used alternately, and a resize.
  SphereRenderer other;
  CHECK(other.Initialize(W / 2, H / 2), "%s", other.GetError().c_str());
  SubImage a, b, c, small;
  r.Render(OnAxis(5, 30, 1, 10), one, a, false);
  other.Render(OnAxis(4, 30, 1, 10), one, small, false);
  r.Render(OnAxis(5, 30, 1, 10), one, b, false);
  CHECK(a.Color == b.Color && small.Width == W / 2, "contexts interfere");
  CHECK(r.Initialize(W + 10, H), "%s", r.GetError().c_str());
  r.Render(OnAxis(5, 30, 1, 10), one, c, false);
  CHECK(c.Width == W + 10 && CountCoveredPixels(c) == CountCoveredPixels(a),
        "resize changed the sphere");
}

void TestScene()
{
  Decomposition d;
  d.SetCuts({ { { 0, 1.0, 2.5, 3.0 }, { -1, 0, 1.2 }, { 5, 6.5 } } });
  SceneParameters p;
  p.AtomsPerBox = 500;
  p.Seed = 3;
  Scene s;
  CHECK(s.Initialize(d, p), "%s", s.GetError().c_str());
  Atoms all = s.GetAllAtoms();
  std::size_t total = 0;
  bool inside = true, owned = true;
  std::set<std::tuple<double, double, double>> seen;
  for (int b = 0; b < d.GetNumberOfBoxes(); ++b)
  {
    const Atoms a = s.GetBoxAtoms(b);
    total += a.Size();
    const std::array<double, 6> bb = d.GetBoxBounds(b);
    for (std::size_t i = 0; i < a.Size(); ++i)
    {
      const double* x = &a.Positions[3 * i];
      owned = owned && d.OwnerOf(x) == b;
      for (int k = 0; k < 3; ++k)
      {
        inside = inside && x[k] - a.Radii[i] > bb[2 * k] && x[k] + a.Radii[i] < bb[2 * k + 1];
      }
      seen.insert(std::make_tuple(x[0], x[1], x[2]));
    }
  }
  std::printf("scene: %zu atoms in %d boxes, lattice %dx%dx%d\n", total, d.GetNumberOfBoxes(),
              s.GetLatticeDims()[0], s.GetLatticeDims()[1], s.GetLatticeDims()[2]);
  CHECK(total == all.Size() && seen.size() == total, "box atoms do not partition the scene");
  CHECK(owned, "an atom is not in the box owning its center");
  CHECK(inside, "KeepInside let a sphere cross its box");
  CHECK(total > 0.6 * 500 * d.GetNumberOfBoxes() && total < 1.5 * 500 * d.GetNumberOfBoxes(),
        "atom count %zu far from the target", total);
  Scene same, other;
  same.Initialize(d, p);
  SceneParameters q = p;
  q.Seed = 4;
  other.Initialize(d, q);
  CHECK(same.GetAllAtoms().Positions == all.Positions, "scene not deterministic");
  CHECK(other.GetAllAtoms().Positions != all.Positions, "seed has no effect");
  std::set<int> colors;
  for (std::size_t i = 0; i < all.Size(); ++i)
  {
    colors.insert(all.Colors[3 * i] << 16 | all.Colors[3 * i + 1] << 8 | all.Colors[3 * i + 2]);
  }
  CHECK(colors.size() >= 4, "only %zu colors (grains x species)", colors.size());
  // Straddling allowed: every site is kept, so some spheres cross the faces of their box.
  q = p;
  q.KeepInside = false;
  Scene straddle;
  straddle.Initialize(d, q);
  std::size_t crossing = 0, kept = 0;
  for (int b = 0; b < d.GetNumberOfBoxes(); ++b)
  {
    const Atoms a = straddle.GetBoxAtoms(b);
    kept += a.Size();
    const std::array<double, 6> bb = d.GetBoxBounds(b);
    for (std::size_t i = 0; i < a.Size(); ++i)
    {
      bool in = true;
      for (int k = 0; k < 3; ++k)
      {
        in = in && a.Positions[3 * i + k] - a.Radii[i] > bb[2 * k] &&
          a.Positions[3 * i + k] + a.Radii[i] < bb[2 * k + 1];
      }
      crossing += in ? 0 : 1;
    }
  }
  const int sites =
    straddle.GetLatticeDims()[0] * straddle.GetLatticeDims()[1] * straddle.GetLatticeDims()[2];
  CHECK(kept == static_cast<std::size_t>(sites) && crossing > 0,
        "KeepInside=false: %zu atoms of %d sites, %zu crossing", kept, sites, crossing);
  // Bad input.
  q = p;
  q.AtomsPerBox = 0;
  CHECK(!straddle.Initialize(d, q) && !straddle.GetError().empty(), "AtomsPerBox 0 accepted");
  CHECK(!straddle.Initialize(Decomposition(), p), "invalid decomposition accepted");
}

// Decomposition::OwnedRegion against OwnerOf, and the ghosts of Scene::GetBoxAtomsWithGhosts:
// own atoms first, then every other box's atom whose sphere reaches into the region, no atom
// twice, none that the box owns.
void TestOwnedRegionAndGhosts(double offset)
{
  Decomposition d;
  d.SetCuts({ { { offset - 1, offset + 0.7, offset + 2.1, offset + 3 },
                { offset, offset + 1.3, offset + 2.2 },
                { offset - 0.5, offset + 0.4, offset + 1.5 } } });
  std::uint64_t state = 12345;
  auto uniform = [&state]()
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  int misplaced = 0;
  for (int t = 0; t < 2000; ++t)
  {
    double p[3];
    for (int a = 0; a < 3; ++a)
    {
      const std::vector<double>& c = d.GetCuts(a);
      // A third of the coordinates exactly on a cut, the others anywhere around the domain.
      p[a] = t % 3 == a ? c[t % c.size()] : c.front() - 1 + (c.back() - c.front() + 2) * uniform();
    }
    int inside = 0, in = -1;
    for (int b = 0; b < d.GetNumberOfBoxes(); ++b)
    {
      const std::array<double, 6> r = d.OwnedRegion(b);
      bool contains = true;
      for (int a = 0; a < 3; ++a)
      {
        contains = contains && r[2 * a] <= p[a] && p[a] < r[2 * a + 1];
      }
      inside += contains ? 1 : 0;
      in = contains ? b : in;
    }
    misplaced += (inside != 1 || in != d.OwnerOf(p)) ? 1 : 0;
  }
  CHECK(misplaced == 0, "offset %g: %d points not in exactly the OwnerOf box's region", offset,
        misplaced);
  CHECK(d.OwnedRegion(0)[0] == -HUGE_VAL && d.OwnedRegion(d.GetNumberOfBoxes() - 1)[5] == HUGE_VAL,
        "boundary faces must be unbounded");

  SceneParameters q;
  q.AtomsPerBox = 150;
  q.KeepInside = false;
  q.RadiusA = 0.45;
  Scene scene;
  CHECK(scene.Initialize(d, q), "%s", scene.GetError().c_str());
  const Atoms all = scene.GetAllAtoms();
  std::size_t ghostsTotal = 0;
  for (int b = 0; b < d.GetNumberOfBoxes(); ++b)
  {
    const Atoms own = scene.GetBoxAtoms(b);
    Atoms with, perAtom;
    scene.GetBoxAtomsWithGhosts(b, scene.GetMaxRadius(), with);
    scene.GetBoxAtomsWithGhosts(b, 0, perAtom);
    std::set<std::tuple<double, double, double>> listed;
    bool prefix = with.Size() >= own.Size(), ownedGhost = false;
    for (std::size_t i = 0; i < with.Size(); ++i)
    {
      const double* p = &with.Positions[3 * i];
      listed.insert({ p[0], p[1], p[2] });
      prefix = prefix && (i >= own.Size() || std::equal(p, p + 3, &own.Positions[3 * i]));
      ownedGhost = ownedGhost || (i >= own.Size() && d.OwnerOf(p) == b);
    }
    ghostsTotal += with.Size() - own.Size();
    const std::array<double, 6> r = d.OwnedRegion(b);
    std::size_t missing = 0;
    for (std::size_t i = 0; i < all.Size(); ++i)
    {
      // Exact sphere-box test: distance from the center to the region <= radius.
      double d2 = 0;
      for (int a = 0; a < 3; ++a)
      {
        const double x = all.Positions[3 * i + a];
        const double e = std::max({ r[2 * a] - x, x - r[2 * a + 1], 0.0 });
        d2 += e * e;
      }
      const double* p = &all.Positions[3 * i];
      missing += d2 <= double(all.Radii[i]) * all.Radii[i] && !listed.count({ p[0], p[1], p[2] });
    }
    CHECK(
      prefix && !ownedGhost && listed.size() == with.Size() && missing == 0 &&
        perAtom.Size() <= with.Size() && perAtom.Size() >= own.Size(),
      "offset %g box %d: own first %d, an own atom as ghost %d, %zu distinct of %zu, %zu reaching "
      "spheres missing, per-atom %zu",
      offset, b, prefix, ownedGhost, listed.size(), with.Size(), missing, perAtom.Size());
  }
  CHECK(ghostsTotal > 0, "no ghosts in a straddling scene");
}

// The box clip: one sphere straddling the cut x = c of two boxes. Every pixel the unclipped
// sphere covers is covered, with the same color, by exactly one of the two clipped renders, for
// oblique and edge-on views, the eye on the cut plane, and a pixel column whose rays lie exactly
// in the plane (odd width, focal point on the plane), at the origin and 1e7 away.
void TestBoxClip(SphereRenderer& r, double c)
{
  Decomposition d;
  d.SetCuts({ { { c - 2, c, c + 2 }, { -2, 2 }, { -2, 2 } } });
  Atoms one;
  one.Add(c + 0.3, 0.1, -0.05, 1.0f, 200, 120, 60);
  std::vector<std::pair<std::string, Camera>> cams;
  Camera cam;
  cam.Position = { c - 3, -4, 2 };
  cam.FocalPoint = { c, 0, 0 };
  cam.ViewUp = { 0, 0, 1 };
  cam.ClippingRange = { 0.5, 20 };
  cams.push_back({ "oblique", cam });
  cam.Position = { c, -5, 0.5 };
  cams.push_back({ "eye-on-plane", cam });
  cam.Parallel = true;
  cam.ParallelScale = 1.5;
  cams.push_back({ "parallel-in-plane", cam });
  cam.Position = { c + 2, -4, 1 };
  cams.push_back({ "parallel-oblique", cam });
  for (const auto& named : cams)
  {
    SubImage whole, part[2];
    r.RemoveClipRegion();
    bool ok = r.Render(named.second, one, whole, false);
    for (int b = 0; b < 2; ++b)
    {
      ok = ok && r.SetClipRegion(d.OwnedRegion(b)) && r.Render(named.second, one, part[b], false);
    }
    r.RemoveClipRegion();
    CHECK(ok, "%s", r.GetError().c_str());
    if (!ok)
    {
      continue;
    }
    long long covered = 0, wrong = 0, split[2] = { 0, 0 };
    for (int i = 0; i < whole.NumberOfPixels(); ++i)
    {
      const bool in[2] = { !IsEmptyPixel(part[0].Color[i]), !IsEmptyPixel(part[1].Color[i]) };
      const std::uint32_t kept = in[0] ? part[0].Color[i] : part[1].Color[i];
      covered += IsEmptyPixel(whole.Color[i]) ? 0 : 1;
      split[0] += in[0];
      split[1] += in[1];
      wrong += IsEmptyPixel(whole.Color[i]) ? (in[0] || in[1])
                                            : (in[0] == in[1] || kept != whole.Color[i]);
    }
    CHECK(wrong == 0 && covered > 1000 && split[0] > 0 && split[1] > 0,
          "clip at %g, %s: %lld of %lld covered pixels not drawn by exactly one box (%lld + %lld)",
          c, named.first.c_str(), wrong, covered, split[0], split[1]);
  }
  std::array<double, 6> region;
  CHECK(!r.GetClipRegion(region) && !r.SetClipRegion({ { 0, NAN, 0, 1, 0, 1 } }),
        "clip state / NaN bound");
}

void TestImageIO(SphereRenderer& r, const std::string& dir)
{
  Atoms one;
  one.Add(0, 0, 0, 1, 10, 200, 30);
  SubImage img;
  r.Render(OnAxis(4, 30, 1, 10), one, img, false);
  const std::array<unsigned char, 3> bg{ { 7, 8, 9 } };
  std::string err;
  const std::string png = dir + "/TestRenderer.png", ppm = dir + "/TestRenderer.ppm";
  CHECK(WriteImage(png, img, bg, &err), "%s", err.c_str());
  CHECK(WriteImage(ppm, img, bg, &err), "%s", err.c_str());
  ByteImage expected, back;
  ToByteImage(img, bg, 3, expected);
  CHECK(ReadPNG(png, back, &err), "%s", err.c_str());
  CHECK(back.Width == img.Width && back.Height == img.Height && back.Channels == 3 &&
          back.Pixels == expected.Pixels,
        "PNG round trip differs");
  // Top-left file pixel is the image's last row: empty there, so the background.
  CHECK(back.Pixels[0] == 7 && back.Pixels[1] == 8 && back.Pixels[2] == 9, "background");
  ByteImage rgba;
  ToByteImage(img, bg, 4, rgba);
  CHECK(WritePNG(png, rgba, &err) && ReadPNG(png, back, &err) && back.Channels == 4 &&
          back.Pixels == rgba.Pixels,
        "RGBA PNG round trip");
  std::FILE* fp = std::fopen(ppm.c_str(), "rb");
  char magic[3] = { 0, 0, 0 };
  int w = 0, h = 0, maxv = 0;
  CHECK(fp && std::fscanf(fp, "%2s %d %d %d", magic, &w, &h, &maxv) == 4 &&
          std::string(magic) == "P6" && w == img.Width && h == img.Height && maxv == 255,
        "PPM header");
  if (fp)
  {
    std::fclose(fp);
  }
  CHECK(!WriteImage(dir + "/x.tiff", img, bg, &err) && !err.empty(), "unknown format accepted");
  CHECK(!ReadPNG(ppm, back, &err), "a PPM read as PNG");
}

} // namespace

int main(int argc, char** argv)
{
  const std::string dir = argc > 1 ? argv[1] : ".";
  const int W = 201, H = 161;
  SphereRenderer r;
  if (!r.Initialize(W, H))
  {
    std::printf("FAIL: cannot initialize the renderer: %s\n", r.GetError().c_str());
    return 1;
  }
  std::printf("%s\n", r.GetGLInfo().c_str());
  TestSilhouetteAndDepth(r, W, H);
  TestPrecision(r);
  TestErrorsAndContexts(W, H);
  TestScene();
  TestOwnedRegionAndGhosts(0);
  TestOwnedRegionAndGhosts(1e7);
  TestBoxClip(r, 0);
  TestBoxClip(r, 1e7);
  TestImageIO(r, dir);
  std::printf("TestRenderer: %d failed checks -> %s\n", Failures, Failures ? "FAILED" : "PASSED");
  return Failures ? 1 : 0;
}
