#include "BenchScene.h"

#include "Ghosts.h"

#include <mpi.h>

#include <cmath>
#include <sstream>

namespace paraviz
{
namespace bench
{

std::string Setup::GridString() const
{
  const std::array<int, 3>& d = this->Decomp.GetDims();
  std::ostringstream s;
  s << d[0] << "x" << d[1] << "x" << d[2];
  return s.str();
}

namespace
{

/// The cuts of d with every interior cut moved to the nearest position half-way between two
/// lattice planes (onPlanes false: i + 0 spacings from the domain's low face) or to the nearest
/// lattice plane (onPlanes true: i + 0.5 spacings). The domain's faces stay.
std::array<std::vector<double>, 3> LatticeCuts(const Decomposition& d,
                                               const std::array<double, 3>& spacing, bool onPlanes)
{
  // Tolerance for a cut that lies on a half-way position up to rounding (the uniform cuts of a
  // whole number of sites per box): it keeps the straddling cut half a spacing above it.
  const double eps = 1e-9;
  std::array<std::vector<double>, 3> cuts;
  for (int a = 0; a < 3; ++a)
  {
    cuts[a] = d.GetCuts(a);
    const double lo = cuts[a].front();
    for (std::size_t i = 1; i + 1 < cuts[a].size(); ++i)
    {
      const double x = (cuts[a][i] - lo) / spacing[a];
      const double k = onPlanes ? std::floor(x + eps) + 0.5 : std::floor(x + 0.5);
      cuts[a][i] = lo + k * spacing[a];
    }
  }
  return cuts;
}

} // namespace

bool BuildSetup(const SetupOptions& o, Setup& setup, std::string* error)
{
  auto fail = [&](const std::string& why)
  {
    if (error)
    {
      *error = why;
    }
    return false;
  };
  if (o.Ranks < 1)
  {
    return fail("the number of ranks must be >= 1");
  }
  std::array<int, 3> grid = o.Grid;
  if (grid[0] == 0 && grid[1] == 0 && grid[2] == 0)
  {
    grid = FactorGrid(o.Ranks);
  }
  if (grid[0] < 1 || grid[1] < 1 || grid[2] < 1 ||
      static_cast<long long>(grid[0]) * grid[1] * grid[2] != o.Ranks)
  {
    std::ostringstream s;
    s << "grid " << grid[0] << "x" << grid[1] << "x" << grid[2] << " does not have " << o.Ranks
      << " boxes (one box per rank)";
    return fail(s.str());
  }
  const bool strong = o.TotalAtoms > 0;
  const double perBox = strong ? o.TotalAtoms / o.Ranks : o.AtomsPerRank;
  if (!(perBox >= 1) || !std::isfinite(perBox))
  {
    return fail("at least one atom per rank is needed (--atoms-per-rank / --total-atoms)");
  }
  std::array<double, 6> bounds{ { 0, 1, 0, 1, 0, 1 } };
  if (!strong)
  {
    bounds = { { 0, double(grid[0]), 0, double(grid[1]), 0, double(grid[2]) } };
  }
  setup.Options = o;
  setup.Options.Grid = grid;
  if (!setup.Decomp.SetUniform(grid, bounds))
  {
    return fail("decomposition: " + setup.Decomp.GetError());
  }
  SceneParameters sp;
  sp.AtomsPerBox = perBox;
  sp.Seed = o.Seed;
  sp.KeepInside = false; // the same atoms for every grid (strong scaling keeps its system)
  if (o.Straddle)
  {
    sp.RadiusA = 0.45;
    sp.RadiusB = 0.40;
  }
  if (!setup.TheScene.Initialize(setup.Decomp, sp))
  {
    return fail(setup.TheScene.GetError());
  }
  // Put every interior cut on the lattice, so that each scene is what it says for any atom
  // count (the uniform cuts fall anywhere between lattice planes when the sites per box are not
  // a whole number): half-way between two lattice planes for the in-box scene (the nearest sphere
  // then keeps 0.5 - 0.30 - 0.05 spacings from the face), on a lattice plane for the straddling
  // one (the atoms of that plane sit on the face, within the jitter, and their spheres reach
  // into both boxes). The lattice does not change: it depends on the domain and the grid only.
  if (!setup.Decomp.SetCuts(LatticeCuts(setup.Decomp, setup.TheScene.GetSpacing(), o.Straddle)))
  {
    return fail("the box faces cannot be put on the lattice (too few atoms per box?): " +
                setup.Decomp.GetError());
  }
  if (!setup.TheScene.Initialize(setup.Decomp, sp))
  {
    return fail(setup.TheScene.GetError());
  }
  setup.SphereBounds = setup.TheScene.GetSphereBounds();
  return true;
}

void LoadRankAtoms(const Setup& setup, int box, bool exact, RankAtoms& atoms)
{
  const Scene& scene = setup.TheScene;
  atoms.Exact = exact;
  atoms.Box = box;
  scene.GetBoxAtoms(box, atoms.Own);
  atoms.Candidates.Clear();
  if (exact)
  {
    Atoms one;
    for (int source : GhostSourceBoxes(setup.Decomp, box, scene.GetMaxRadius()))
    {
      scene.GetBoxAtoms(source, one);
      atoms.Candidates.Append(one);
    }
  }
}

void SelectRenderAtoms(const Setup& setup, RankAtoms& atoms)
{
  atoms.Render = atoms.Own;
  atoms.Ghosts = 0;
  atoms.GhostSeconds = 0;
  if (atoms.Exact)
  {
    const double t0 = MPI_Wtime();
    atoms.Ghosts = AppendGhostAtoms(setup.Decomp, atoms.Box, atoms.Candidates,
                                    setup.TheScene.GetMaxRadius(), atoms.Render);
    atoms.GhostSeconds = MPI_Wtime() - t0;
  }
}

bool ApplyRankClip(const Setup& setup, const RankAtoms& atoms, SphereRenderer& renderer)
{
  if (!atoms.Exact)
  {
    renderer.RemoveClipRegion();
    return true;
  }
  return renderer.SetClipRegion(setup.Decomp.OwnedRegion(atoms.Box));
}

Camera FrameCamera(const Setup& setup, int frame, int frames, int width, int height,
                   double hfovDegrees, double sweepDegrees, double elevationDegrees)
{
  const double deg = 3.14159265358979323846 / 180.0;
  const std::array<double, 6> b = setup.Decomp.GetBounds();
  Camera cam;
  for (int a = 0; a < 3; ++a)
  {
    cam.FocalPoint[a] = 0.5 * (b[2 * a] + b[2 * a + 1]);
  }
  const double halfTan = std::tan(0.5 * hfovDegrees * deg);
  const double front = 1.25 * 0.5 * (b[1] - b[0]) / halfTan;
  const double distance = (cam.FocalPoint[1] - b[2]) + front;
  const double t = frames > 1 ? static_cast<double>(frame) / (frames - 1) : 0.5;
  const double azimuth = (-90.0 + sweepDegrees * (t - 0.5)) * deg;
  const double elevation = elevationDegrees * deg;
  const double dir[3] = { std::cos(elevation) * std::cos(azimuth),
                          std::cos(elevation) * std::sin(azimuth), std::sin(elevation) };
  for (int a = 0; a < 3; ++a)
  {
    cam.Position[a] = cam.FocalPoint[a] + distance * dir[a];
  }
  cam.ViewUp = { { 0, 0, 1 } };
  cam.Parallel = false;
  // Camera::ViewAngle is vertical: the one that gives hfov across the image width.
  cam.ViewAngle = 2.0 * std::atan(halfTan * height / width) / deg;
  cam.ResetClippingRange(setup.SphereBounds);
  return cam;
}

} // namespace bench
} // namespace paraviz
