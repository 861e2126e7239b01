#include "BenchScene.h"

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
  if (o.Straddle)
  {
    // Move every interior cut onto a lattice plane: atoms then sit on the faces (within the
    // jitter) and their spheres reach into the neighbouring boxes.
    std::array<std::vector<double>, 3> cuts;
    const std::array<double, 3> spacing = setup.TheScene.GetSpacing();
    for (int a = 0; a < 3; ++a)
    {
      cuts[a] = setup.Decomp.GetCuts(a);
      for (std::size_t i = 1; i + 1 < cuts[a].size(); ++i)
      {
        cuts[a][i] += 0.5 * spacing[a];
      }
    }
    if (!setup.Decomp.SetCuts(cuts))
    {
      return fail("straddling decomposition: " + setup.Decomp.GetError());
    }
    if (!setup.TheScene.Initialize(setup.Decomp, sp))
    {
      return fail(setup.TheScene.GetError());
    }
  }
  setup.SphereBounds = setup.TheScene.GetSphereBounds();
  return true;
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
