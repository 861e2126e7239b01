// Pieces shared by the MPI compositing tests (TestCompositeParity, TestExactStraddle): the
// failure counter and check macro, cameras, the non-uniform test decomposition, the options both
// take and the grid they make of them, and the verdict.
#ifndef paraviz_MPITestSupport_h
#define paraviz_MPITestSupport_h

#include "Camera.h"
#include "Decomposition.h"

#include <mpi.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace paraviz
{
namespace test
{

/// Failed checks on this rank (the tests count them on the root and broadcast the verdict).
inline int Failures = 0;
/// This process's rank and the number of ranks in MPI_COMM_WORLD (set by InitMPITest).
inline int Rank = 0;
inline int Size = 1;

/// Not a vacuous pass: the serial render of case `name` must cover at least one pixel and the
/// fraction `minCovered` of the image's `pixels` (the view must show a fair amount of atoms).
#define ROOT_CHECK_COVERED(name, covered, minCovered, pixels)                                      \
  ROOT_CHECK((covered) >= 1 && (covered) >= (minCovered) * (pixels),                               \
             "case %s: only %lld pixels covered, the view misses the atoms", (name),               \
             static_cast<long long>(covered))

/// MPI_Init, then Rank and Size.
inline void InitMPITest(int* argc, char*** argv)
{
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &Rank);
  MPI_Comm_size(MPI_COMM_WORLD, &Size);
}

/**
 * Collective: whether the set-up went well on every rank (`ok` here). Where it failed, the rank
 * prints `errors` ("rank R: setup failed: ..."); when it failed anywhere MPI is finalized and
 * the test should exit 1.
 */
inline bool SetupOnEveryRank(bool ok, const std::string& errors)
{
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (!mine)
  {
    std::fprintf(stderr, "rank %d: setup failed: %s\n", Rank, errors.c_str());
  }
  if (!all)
  {
    MPI_Finalize();
  }
  return all != 0;
}

#define ROOT_CHECK(cond, ...)                                                                      \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      ++paraviz::test::Failures;                                                                   \
      std::printf("  FAIL [%s:%d] %s: ", __FILE__, __LINE__, #cond);                               \
      std::printf(__VA_ARGS__);                                                                    \
      std::printf("\n");                                                                           \
    }                                                                                              \
  } while (0)

inline std::array<double, 3> Center(const std::array<double, 6>& b)
{
  return { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
}

/// The point at fractions f of the box `b` = {xmin,xmax,...}.
inline std::array<double, 3> FractionPoint(const std::array<double, 6>& b,
                                           const std::array<double, 3>& f)
{
  return { b[0] + f[0] * (b[1] - b[0]), b[2] + f[1] * (b[3] - b[2]), b[4] + f[2] * (b[5] - b[4]) };
}

/// A perspective camera at eye looking at focal, clipping range around bounds.
inline Camera LookAt(const std::array<double, 3>& eye, const std::array<double, 3>& focal,
                     const std::array<double, 3>& up, double angle,
                     const std::array<double, 6>& bounds)
{
  Camera c;
  c.Position = eye;
  c.FocalPoint = focal;
  c.ViewUp = up;
  c.ViewAngle = angle;
  c.ResetClippingRange(bounds);
  return c;
}

/// `count` seeded random perspective views: eyes anywhere in the domain `db` grown by its size on
/// every side (often inside it), looking at a random point of the domain, view angle 40-80
/// degrees, clipping range around `sb`.
inline std::vector<Camera> RandomViews(const std::array<double, 6>& db,
                                       const std::array<double, 6>& sb, int count,
                                       std::uint64_t seed)
{
  std::uint64_t state = 0x9e3779b97f4a7c15ULL * seed;
  auto uniform = [&state]()
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  std::vector<Camera> views;
  for (int k = 0; k < count; ++k)
  {
    std::array<double, 3> eye, look;
    for (int a = 0; a < 3; ++a)
    {
      const double ext = db[2 * a + 1] - db[2 * a];
      eye[a] = db[2 * a] - ext + 3 * ext * uniform();
      look[a] = db[2 * a] + ext * uniform();
    }
    const double angle = 40 + 40 * uniform();
    views.push_back(LookAt(eye, look, { { 0.3, -0.2, 1.0 } }, angle, sb));
  }
  return views;
}

/// Boxes of different sizes (non-uniform cuts) over a domain of roughly 1.6 x 1.2 x 1.0 per box,
/// starting at `offset` on every axis.
inline std::array<std::vector<double>, 3> NonUniformCuts(const std::array<int, 3>& dims,
                                                         double offset)
{
  std::array<std::vector<double>, 3> cuts;
  const double unit[3] = { 1.6, 1.2, 1.0 };
  for (int a = 0; a < 3; ++a)
  {
    double x = offset;
    cuts[a].push_back(x);
    for (int i = 0; i < dims[a]; ++i)
    {
      x += unit[a] * (1.0 + 0.25 * ((i + a) % 3) / 2.0);
      cuts[a].push_back(x);
    }
  }
  return cuts;
}

/// "--grid" value: "auto" (all zero: FactorGrid of the rank count) or AxBxC. False when bad.
inline bool ParseGrid(const char* v, std::array<int, 3>& grid)
{
  if (std::strcmp(v, "auto") == 0)
  {
    grid = { 0, 0, 0 };
    return true;
  }
  return std::sscanf(v, "%dx%dx%d", &grid[0], &grid[1], &grid[2]) == 3 && grid[0] >= 1 &&
    grid[1] >= 1 && grid[2] >= 1;
}

/// The options of every MPI compositing test; the defaults are each test's own.
struct CommonOptions
{
  std::array<int, 3> Grid{ { 0, 0, 0 } }; ///< --grid AxBxC|auto (all zero: FactorGrid)
  bool Permute = false;                   ///< --permute: boxes not in rank order
  int Width = 160;                        ///< --width
  int Height = 120;                       ///< --height
  double AtomsPerBox = 300;               ///< --atoms-per-box
  std::string SaveDirectory;              ///< --save DIR: the root writes the images there
};

/**
 * Parses argv into `o`: the common options, then a test's own, a flag when `flag(name)` takes it
 * and an option with a value when `valued(name, value)` does (either may be empty). False with
 * `error` on an unknown option, a missing value or a bad --grid.
 */
inline bool ParseCommonOptions(
  int argc, char** argv, CommonOptions& o, std::string& error,
  const std::function<bool(const std::string&)>& flag = {},
  const std::function<bool(const std::string&, const char*)>& valued = {})
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--permute" || (flag && flag(a)))
    {
      o.Permute = o.Permute || a == "--permute";
      continue;
    }
    const char* v = i + 1 < argc ? argv[++i] : nullptr;
    if (!v)
    {
      error = "option '" + a + "' needs a value (or is unknown)";
      return false;
    }
    if (a == "--grid")
    {
      if (!ParseGrid(v, o.Grid))
      {
        error = std::string("bad --grid ") + v;
        return false;
      }
    }
    else if (a == "--width" || a == "--height")
    {
      (a == "--width" ? o.Width : o.Height) = std::atoi(v);
    }
    else if (a == "--atoms-per-box")
    {
      o.AtomsPerBox = std::atof(v);
    }
    else if (a == "--save")
    {
      o.SaveDirectory = v;
    }
    else if (!valued || !valued(a, v))
    {
      error = "bad option '" + a + " " + v + "'";
      return false;
    }
  }
  return true;
}

/**
 * Parses the options (as ParseCommonOptions) and finds the grid of boxes: --grid, or
 * FactorGrid(size). False when the options are bad or the grid has not one box per rank: rank 0
 * has printed why ("<test>: ..."), and the test should finalize and exit 1.
 */
inline bool OptionsAndGrid(const char* test, int argc, char** argv, CommonOptions& o,
                           std::array<int, 3>& dims,
                           const std::function<bool(const std::string&)>& flag = {},
                           const std::function<bool(const std::string&, const char*)>& valued = {})
{
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::string error;
  const bool parsed = ParseCommonOptions(argc, argv, o, error, flag, valued);
  dims = o.Grid[0] > 0 ? o.Grid : FactorGrid(size);
  if (parsed && dims[0] * dims[1] * dims[2] != size)
  {
    error = "grid " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
      std::to_string(dims[2]) + " does not have " + std::to_string(size) + " boxes";
  }
  if (!error.empty() && rank == 0)
  {
    std::fprintf(stderr, "%s: %s\n", test, error.c_str());
  }
  return error.empty();
}

/// Collective: the failed checks of `root` (the only rank that checks) to every rank, the
/// verdict printed there, then MPI_Finalize. Returns the exit code (0: passed).
inline int FinishTest(const char* test, std::size_t cases, int root)
{
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int verdict = Failures;
  MPI_Bcast(&verdict, 1, MPI_INT, root, MPI_COMM_WORLD);
  if (rank == root)
  {
    std::printf("%s: %zu cases, %d failed checks -> %s\n", test, cases, verdict,
                verdict == 0 ? "PASSED" : "FAILED");
  }
  MPI_Finalize();
  return verdict == 0 ? 0 : 1;
}

} // namespace test
} // namespace paraviz

#endif
