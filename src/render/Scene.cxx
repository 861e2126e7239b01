#include "Scene.h"

#include "Ghosts.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace paraviz
{

namespace
{

std::uint64_t SplitMix64(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Uniform in [-1, 1), a pure function of (seed, key, channel).
double HashSigned(std::uint64_t seed, std::uint64_t key, int channel)
{
  const std::uint64_t h = SplitMix64(SplitMix64(seed * 0x2545f4914f6cdd1dULL + key) +
                                     static_cast<std::uint64_t>(channel));
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

const unsigned char Palette[][3] = { { 215, 60, 50 },  { 50, 110, 215 },  { 60, 170, 70 },
                                     { 230, 160, 30 }, { 150, 70, 190 },  { 40, 175, 175 },
                                     { 200, 80, 140 }, { 140, 140, 40 },  { 90, 90, 200 },
                                     { 180, 110, 60 }, { 100, 180, 120 }, { 170, 40, 80 } };
const int PaletteSize = sizeof(Palette) / sizeof(Palette[0]);

} // namespace

bool Scene::Initialize(const Decomposition& decomposition, const SceneParameters& p)
{
  this->Error.clear();
  std::ostringstream why;
  if (!decomposition.IsValid())
  {
    why << "invalid decomposition: " << decomposition.GetError();
  }
  else if (!(p.AtomsPerBox >= 1) || !std::isfinite(p.AtomsPerBox))
  {
    why << "AtomsPerBox must be >= 1 (got " << p.AtomsPerBox << ")";
  }
  else if (!(p.Jitter >= 0 && p.Jitter < 0.25))
  {
    why << "Jitter must be in [0, 0.25) (got " << p.Jitter << ")";
  }
  else if (p.Grains < 1)
  {
    why << "Grains must be >= 1 (got " << p.Grains << ")";
  }
  else if (!(p.RadiusA > 0 && p.RadiusA < 0.5 && p.RadiusB > 0 && p.RadiusB < 0.5))
  {
    why << "radii must be in (0, 0.5) lattice spacings";
  }
  else if (!(p.Gap >= 0 && p.Gap < 1))
  {
    why << "Gap must be in [0, 1)";
  }
  if (!why.str().empty())
  {
    this->Error = "Scene: " + why.str();
    return false;
  }
  this->Decomp = decomposition;
  this->Params = p;

  const std::array<double, 6> b = decomposition.GetBounds();
  const std::array<int, 3>& dims = decomposition.GetDims();
  const double boxes = decomposition.GetNumberOfBoxes();
  double len[3], box[3];
  for (int a = 0; a < 3; ++a)
  {
    len[a] = b[2 * a + 1] - b[2 * a];
    box[a] = len[a] / dims[a];
  }
  // Expected atoms per (mean) box for a spacing s: per axis the sites whose spheres fit.
  const double margin = p.KeepInside ? 2 * (0.5 * (p.RadiusA + p.RadiusB) + p.Gap) : 0.0;
  auto expected = [&](double s)
  {
    double n = 1;
    for (int a = 0; a < 3; ++a)
    {
      n *= std::max(box[a] / s - margin, 0.0);
    }
    return n;
  };
  double lo = 1e-9 * std::max({ box[0], box[1], box[2] });
  double hi = std::max({ box[0], box[1], box[2] });
  for (int it = 0; it < 200; ++it)
  {
    const double mid = std::sqrt(lo * hi);
    (expected(mid) > p.AtomsPerBox ? lo : hi) = mid;
  }
  const double s = std::sqrt(lo * hi);
  for (int a = 0; a < 3; ++a)
  {
    const double n = std::max(1.0, std::round(len[a] / s));
    if (n > 1e8 || n * boxes > 1e12)
    {
      this->Error = "Scene: lattice too large";
      return false;
    }
    this->Sites[a] = static_cast<int>(n);
    this->Spacing[a] = len[a] / n;
  }
  this->Unit = std::min({ this->Spacing[0], this->Spacing[1], this->Spacing[2] });

  this->GrainCenters.resize(p.Grains);
  for (int g = 0; g < p.Grains; ++g)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double u = 0.5 * (HashSigned(p.Seed, 0xfffffffff0000000ULL + g, a) + 1.0);
      this->GrainCenters[g][a] = b[2 * a] + u * len[a];
    }
  }
  return true;
}

double Scene::GetMaxRadius() const
{
  return std::max(this->Params.RadiusA, this->Params.RadiusB) * this->Unit;
}

std::array<double, 6> Scene::GetSphereBounds() const
{
  std::array<double, 6> b = this->Decomp.GetBounds();
  const double r = this->GetMaxRadius();
  for (int a = 0; a < 3; ++a)
  {
    b[2 * a] -= r;
    b[2 * a + 1] += r;
  }
  return b;
}

bool Scene::SiteAtom(const std::array<long long, 3>& ijk, double p[3], float& radius,
                     unsigned char rgb[3]) const
{
  const std::array<double, 6> b = this->Decomp.GetBounds();
  const std::uint64_t key = static_cast<std::uint64_t>(ijk[0]) +
    static_cast<std::uint64_t>(this->Sites[0]) *
      (static_cast<std::uint64_t>(ijk[1]) +
       static_cast<std::uint64_t>(this->Sites[1]) * static_cast<std::uint64_t>(ijk[2]));
  for (int a = 0; a < 3; ++a)
  {
    const double jitter = this->Params.Jitter * this->Unit * HashSigned(this->Params.Seed, key, a);
    p[a] = b[2 * a] + (static_cast<double>(ijk[a]) + 0.5) * this->Spacing[a] + jitter;
  }
  const bool speciesA = ((ijk[0] + ijk[1] + ijk[2]) & 1) == 0;
  radius =
    static_cast<float>((speciesA ? this->Params.RadiusA : this->Params.RadiusB) * this->Unit);
  // Nearest grain center (distances relative to the domain size, so any offset works).
  int grain = 0;
  double best = HUGE_VAL;
  for (std::size_t g = 0; g < this->GrainCenters.size(); ++g)
  {
    double d2 = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double d = p[a] - this->GrainCenters[g][a];
      d2 += d * d;
    }
    if (d2 < best)
    {
      best = d2;
      grain = static_cast<int>(g);
    }
  }
  const unsigned char* c = Palette[grain % PaletteSize];
  for (int a = 0; a < 3; ++a)
  {
    rgb[a] = speciesA ? c[a] : static_cast<unsigned char>((c[a] + 2 * 235) / 3);
  }
  return true;
}

void Scene::GetBoxAtoms(int box, Atoms& atoms) const
{
  atoms.Clear();
  if (!this->Decomp.IsValid() || box < 0 || box >= this->Decomp.GetNumberOfBoxes() ||
      this->Unit <= 0)
  {
    return;
  }
  const std::array<double, 6> domain = this->Decomp.GetBounds();
  const std::array<double, 6> bb = this->Decomp.GetBoxBounds(box);
  const double slack = this->Params.Jitter * this->Unit;
  long long first[3], last[3];
  for (int a = 0; a < 3; ++a)
  {
    const double s = this->Spacing[a];
    first[a] =
      static_cast<long long>(std::floor((bb[2 * a] - slack - domain[2 * a]) / s - 0.5)) - 1;
    last[a] =
      static_cast<long long>(std::ceil((bb[2 * a + 1] + slack - domain[2 * a]) / s - 0.5)) + 1;
    first[a] = std::max(first[a], 0LL);
    last[a] = std::min(last[a], static_cast<long long>(this->Sites[a]) - 1);
  }
  const double gap = this->Params.Gap * this->Unit;
  for (long long k = first[2]; k <= last[2]; ++k)
  {
    for (long long j = first[1]; j <= last[1]; ++j)
    {
      for (long long i = first[0]; i <= last[0]; ++i)
      {
        double p[3];
        float r;
        unsigned char rgb[3];
        this->SiteAtom({ { i, j, k } }, p, r, rgb);
        if (this->Decomp.OwnerOf(p) != box)
        {
          continue;
        }
        if (this->Params.KeepInside)
        {
          bool inside = true;
          for (int a = 0; a < 3 && inside; ++a)
          {
            inside = p[a] - r - gap >= bb[2 * a] && p[a] + r + gap <= bb[2 * a + 1];
          }
          if (!inside)
          {
            continue;
          }
        }
        atoms.Add(p[0], p[1], p[2], r, rgb[0], rgb[1], rgb[2]);
      }
    }
  }
}

Atoms Scene::GetBoxAtoms(int box) const
{
  Atoms atoms;
  this->GetBoxAtoms(box, atoms);
  return atoms;
}

void Scene::GetBoxAtomsWithGhosts(int box, double ghostWidth, Atoms& atoms) const
{
  this->GetBoxAtoms(box, atoms);
  const double sourceWidth = ghostWidth > 0 ? ghostWidth : this->GetMaxRadius();
  Atoms neighbour;
  for (int source : GhostSourceBoxes(this->Decomp, box, sourceWidth))
  {
    this->GetBoxAtoms(source, neighbour);
    AppendGhostAtoms(this->Decomp, box, neighbour, ghostWidth, atoms);
  }
}

Atoms Scene::GetAllAtoms() const
{
  Atoms all, one;
  for (int box = 0; box < this->Decomp.GetNumberOfBoxes(); ++box)
  {
    this->GetBoxAtoms(box, one);
    all.Append(one);
  }
  return all;
}

Camera OrbitCamera(const std::array<double, 6>& bounds, double azimuth, double elevation,
                   double viewAngle, double distanceFactor)
{
  const double deg = 3.14159265358979323846 / 180.0;
  Camera cam;
  double radius2 = 0;
  for (int a = 0; a < 3; ++a)
  {
    cam.FocalPoint[a] = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
    const double h = 0.5 * (bounds[2 * a + 1] - bounds[2 * a]);
    radius2 += h * h;
  }
  const double radius = std::sqrt(radius2);
  const double distance = distanceFactor * radius / std::sin(0.5 * viewAngle * deg);
  const double dir[3] = { std::cos(elevation * deg) * std::cos(azimuth * deg),
                          std::cos(elevation * deg) * std::sin(azimuth * deg),
                          std::sin(elevation * deg) };
  for (int a = 0; a < 3; ++a)
  {
    cam.Position[a] = cam.FocalPoint[a] + distance * dir[a];
  }
  cam.ViewUp = std::abs(dir[2]) > 0.99 ? std::array<double, 3>{ { 0, 1, 0 } }
                                       : std::array<double, 3>{ { 0, 0, 1 } };
  cam.ViewAngle = viewAngle;
  cam.Parallel = false;
  cam.ParallelScale = radius;
  cam.ResetClippingRange(bounds);
  return cam;
}

} // namespace paraviz
