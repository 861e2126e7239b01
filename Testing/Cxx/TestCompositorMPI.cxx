// The two compositors over MPI, independent of any GL: every rank ray-casts the spheres of its
// own box on the CPU (exact, deterministic), the sub-images are composited, and rank 0 compares
// the result with a ray-cast of all spheres at once. For spheres inside their boxes the ParaViz
// image must be pixel-identical (the nearest hit along a pixel's ray is in the front-most box
// that the ray hits), and so must the Z-buffer image.
//
// The same for a bisection (k-d tree) layout: random trees of one leaf per rank, with the tree
// exchange, the direct exchange, the swap (which a bisection runs as its tree) and Auto, with
// and without occlusion masks. Every scene also translucent (RunBlendCase): every exchange
// against a serial front-to-back cast, up to rounding.
//
// Usage: paraviz_compositor_mpi_test [Px Py Pz]   (default: FactorGrid of the rank count)
//        paraviz_compositor_mpi_test bisection    (random bisection trees over the ranks)
#include "BisectionTestSupport.h"
#include "Camera.h"
#include "Compositor.h"
#include "CoreMPITestSupport.h"
#include "CpuRayCast.h"
#include "Decomposition.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
using raycast::Cast;
using raycast::Sphere;
using raycast::SpheresOf;

using coretest::Expect;
/// The reversed map: rank r renders box P-1-r, and a middle rank receives the image.
void Reverse(paraviz::CompositeLayout& layout, int size)
{
  layout.BoxOfRank.resize(size);
  for (int r = 0; r < size; ++r)
  {
    layout.BoxOfRank[r] = size - 1 - r;
  }
  layout.Root = size / 2;
}

/**
 * One scene: composite with both modes (and with idle ranks left out or kept, and a permuted
 * box->rank map) and compare with the serial cast on rank 0.
 */
void RunCase(MPI_Comm comm, const paraviz::Decomposition& d, const paraviz::Camera& cam,
             const char* name, int spheresPerBox, const std::vector<int>& emptyBoxes)
{
  const int me = coretest::RankOf(comm), size = coretest::SizeOf(comm);
  const int W = 72, H = 54;

  std::vector<Sphere> all;
  for (int b = 0; b < size; ++b)
  {
    bool empty = false;
    for (int e : emptyBoxes)
    {
      empty = empty || e == b;
    }
    if (!empty)
    {
      const auto s = SpheresOf(d, b, spheresPerBox);
      all.insert(all.end(), s.begin(), s.end());
    }
  }
  paraviz::SubImage reference;
  if (me == 0)
  {
    reference.Resize(W, H, false);
    Cast(cam, all, reference);
  }

  // Bytes sent over all ranks, per [mode][encoding], summed over the variants.
  unsigned long long bytesSent[2][2] = { { 0, 0 }, { 0, 0 } };
  unsigned long long pixelsMerged[2][2] = { { 0, 0 }, { 0, 0 } };
  // A grid runs the Table-2 tree here (the other exchanges: TestExchangeMPI); a bisection every
  // exchange, each with and without occlusion masks (variant bit 3).
  const bool tree = !d.IsGrid();
  for (int variant = 0; variant < (tree ? 64 : 8); ++variant)
  {
    for (paraviz::CompositeMode mode :
         { paraviz::CompositeMode::ParaViz, paraviz::CompositeMode::ZBuffer })
    {
      paraviz::CompositeLayout layout;
      const paraviz::CompositeExchange exchanges[4] = { paraviz::CompositeExchange::Tree,
                                                        paraviz::CompositeExchange::Direct,
                                                        paraviz::CompositeExchange::Swap,
                                                        paraviz::CompositeExchange::Auto };
      layout.Exchange = exchanges[(variant >> 4) & 3];
      layout.OcclusionMasks = (variant & 8) != 0;
      layout.SkipEmpty = (variant & 1) != 0;
      layout.Encoding = (variant & 4) ? paraviz::SpanEncoding::Span : paraviz::SpanEncoding::Runs;
      if (variant & 2)
      {
        Reverse(layout, size);
      }
      const int box = layout.BoxOfRank.empty() ? me : layout.BoxOfRank[me];
      bool empty = false;
      for (int e : emptyBoxes)
      {
        empty = empty || e == box;
      }
      paraviz::SubImage img;
      img.Resize(W, H, mode == paraviz::CompositeMode::ZBuffer);
      if (!empty)
      {
        Cast(cam, SpheresOf(d, box, spheresPerBox), img);
      }
      paraviz::FrameStats stats;
      std::string error;
      const bool ok =
        paraviz::Composite(mode, comm, d, layout, cam.GetViewpoint(), img, stats, &error);
      const std::string label = std::string(name) + " " + paraviz::CompositeModeName(mode) +
        " skipEmpty=" + std::to_string(layout.SkipEmpty) +
        " permuted=" + std::to_string((variant >> 1) & 1) +
        " encoding=" + paraviz::SpanEncodingName(layout.Encoding) +
        " exchange=" + paraviz::CompositeExchangeName(layout.Exchange) +
        " masks=" + std::to_string(layout.OcclusionMasks) + " (ran " +
        paraviz::CompositeExchangeName(static_cast<paraviz::CompositeExchange>(stats.Exchange)) +
        ")";
      Expect(ok, me, label + ": " + error);
      // Ship the result to rank 0 when the root is elsewhere, then compare there.
      if (layout.Root != 0)
      {
        if (me == layout.Root)
        {
          MPI_Send(img.Color.data(), W * H, MPI_UINT32_T, 0, 7, comm);
        }
        else if (me == 0)
        {
          img.Color.resize(W * H);
          MPI_Recv(img.Color.data(), W * H, MPI_UINT32_T, layout.Root, 7, comm, MPI_STATUS_IGNORE);
        }
      }
      int diff = 0;
      if (me == 0)
      {
        for (int p = 0; p < W * H; ++p)
        {
          diff += img.Color[p] != reference.Color[p] ? 1 : 0;
        }
      }
      MPI_Bcast(&diff, 1, MPI_INT, 0, comm);
      Expect(diff == 0, me,
             label + ": " + std::to_string(diff) + " pixels differ from the serial render");
      // Every box but box 0 sends exactly once, plus one final message when box 0's rank is not
      // the root (checked with every rank taking part; idle ones stay out otherwise).
      unsigned long long sent = stats.MessagesSent, total = 0;
      MPI_Allreduce(&sent, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
      const int box0Rank = layout.BoxOfRank.empty() ? 0 : size - 1;
      unsigned long long bytes = stats.BytesSent, bytesTotal = 0;
      MPI_Allreduce(&bytes, &bytesTotal, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
      // The byte comparisons below are between modes of the same exchange: the tree's, plain.
      const bool plainTree =
        layout.Exchange == paraviz::CompositeExchange::Tree && !layout.OcclusionMasks;
      bytesSent[mode == paraviz::CompositeMode::ZBuffer][static_cast<int>(layout.Encoding)] +=
        plainTree ? bytesTotal : 0;
      unsigned long long merged = stats.PixelsMerged, mergedTotal = 0;
      MPI_Allreduce(&merged, &mergedTotal, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
      pixelsMerged[mode == paraviz::CompositeMode::ZBuffer][static_cast<int>(layout.Encoding)] +=
        plainTree ? mergedTotal : 0;
      const bool ranTree = stats.Exchange == static_cast<int>(paraviz::CompositeExchange::Tree);
      int ranTreeEverywhere = ranTree ? 1 : 0;
      MPI_Allreduce(MPI_IN_PLACE, &ranTreeEverywhere, 1, MPI_INT, MPI_MIN, comm);
      // A bisection never runs the swap (no grid lines to fold along): its tree serves it.
      Expect(!tree || stats.Exchange != static_cast<int>(paraviz::CompositeExchange::Swap), me,
             label + ": a bisection ran the swap");
      if (!layout.SkipEmpty && size > 1 && ranTreeEverywhere && !layout.OcclusionMasks)
      {
        Expect(total ==
                 static_cast<unsigned long long>(size - 1 + (layout.Root != box0Rank ? 1 : 0)),
               me, label + ": " + std::to_string(total) + " messages");
      }
    }
  }
  // Colour only sends less than colour + depth; runs never send more than the plain span
  // (whenever pixels travel at all: with only the root's box non-empty just headers do).
  const bool pixelsTravel = pixelsMerged[0][0] > 0 && pixelsMerged[0][1] > 0 &&
    pixelsMerged[1][0] > 0 && pixelsMerged[1][1] > 0;
  if (size > 1 && pixelsTravel)
  {
    for (int enc = 0; enc < 2; ++enc)
    {
      Expect(bytesSent[0][enc] < bytesSent[1][enc], me,
             std::string(name) + ": ParaViz does not send fewer bytes than ZBuffer");
    }
    for (int m = 0; m < 2; ++m)
    {
      Expect(bytesSent[m][1] <= bytesSent[m][0], me,
             std::string(name) + ": runs send more bytes than spans");
    }
  }
}

/**
 * The scene translucent (SubImage::Blend, raycast::CastBlended): every exchange (tree, direct,
 * swap, Auto; masks off and on; idle ranks left out or kept; the reversed map) must give the
 * serial front-to-back cast up to rounding, at most MaxBlendError levels in a channel (each
 * "over" rounds once, by at most half a level).
 */
void RunBlendCase(MPI_Comm comm, const paraviz::Decomposition& d, const paraviz::Camera& cam,
                  const char* name, const std::vector<int>& emptyBoxes)
{
  const int MaxBlendError = 3;
  const int me = coretest::RankOf(comm), size = coretest::SizeOf(comm);
  const int W = 72, H = 54;
  auto isEmpty = [&](int b) { return coretest::Lists(emptyBoxes, b); };
  std::vector<Sphere> all;
  for (int b = 0; b < size; ++b)
  {
    const auto s = raycast::Translucent(SpheresOf(d, b, 30));
    all.insert(all.end(), isEmpty(b) ? s.end() : s.begin(), s.end());
  }
  paraviz::SubImage reference;
  reference.Resize(W, H, false);
  if (me == 0)
  {
    raycast::CastBlended(cam, all, reference);
  }
  for (int variant = 0; variant < 32; ++variant)
  {
    const paraviz::CompositeExchange exchanges[4] = { paraviz::CompositeExchange::Tree,
                                                      paraviz::CompositeExchange::Direct,
                                                      paraviz::CompositeExchange::Swap,
                                                      paraviz::CompositeExchange::Auto };
    paraviz::CompositeLayout layout;
    layout.Exchange = exchanges[variant >> 3];
    layout.OcclusionMasks = (variant & 4) != 0;
    layout.SkipEmpty = (variant & 1) != 0;
    if (variant & 2)
    {
      Reverse(layout, size);
    }
    const int box = layout.BoxOfRank.empty() ? me : layout.BoxOfRank[me];
    paraviz::SubImage img;
    img.Resize(W, H, false);
    img.Blend = true;
    if (!isEmpty(box))
    {
      raycast::CastBlended(cam, raycast::Translucent(SpheresOf(d, box, 30)), img);
    }
    paraviz::FrameStats stats;
    std::string error;
    const bool ok = paraviz::Composite(paraviz::CompositeMode::ParaViz, comm, d, layout,
                                       cam.GetViewpoint(), img, stats, &error);
    const std::string label = std::string(name) +
      " blend exchange=" + paraviz::CompositeExchangeName(layout.Exchange) +
      " masks=" + std::to_string(layout.OcclusionMasks) +
      " skipEmpty=" + std::to_string(layout.SkipEmpty) +
      " permuted=" + std::to_string(variant >> 1 & 1);
    Expect(ok, me, label + ": " + error);
    if (layout.Root != 0)
    {
      if (me == layout.Root)
      {
        MPI_Send(img.Color.data(), W * H, MPI_UINT32_T, 0, 7, comm);
      }
      else if (me == 0)
      {
        MPI_Recv(img.Color.data(), W * H, MPI_UINT32_T, layout.Root, 7, comm, MPI_STATUS_IGNORE);
      }
    }
    int worst = 0;
    for (int p = 0; me == 0 && p < W * H; ++p)
    {
      for (int c = 0; c < 4; ++c)
      {
        const int x = (img.Color[p] >> (8 * c)) & 0xff, y = (reference.Color[p] >> (8 * c)) & 0xff;
        worst = std::max(worst, std::abs(x - y));
      }
    }
    MPI_Bcast(&worst, 1, MPI_INT, 0, comm);
    Expect(worst <= MaxBlendError, me,
           label + ": a channel differs by " + std::to_string(worst) +
             " levels from the serial cast");
  }
}

/// `eye` moved onto the first interior cut plane: the grid's x = cuts[0][1], a bisection's root
/// split (unchanged when there is none).
std::array<double, 3> OnFirstCut(const paraviz::Decomposition& d, std::array<double, 3> eye)
{
  if (d.IsGrid())
  {
    eye[0] = d.GetCuts(0)[d.GetDims()[0] > 1 ? 1 : 0];
  }
  else if (!d.IsGrid() && d.GetBisection()[0].Axis >= 0)
  {
    eye[d.GetBisection()[0].Axis] = d.GetBisection()[0].Split;
  }
  return eye;
}

/**
 * ReduceFrameStats: counts are summed over the ranks (atoms, spheres drawn, culled ranks), the
 * largest values taken (the slowest render, the busiest rank's atoms), on the root; the record
 * it writes carries them under their keys.
 */
void CheckReducedStatistics(MPI_Comm comm)
{
  const int me = coretest::RankOf(comm), size = coretest::SizeOf(comm);
  paraviz::FrameStats local;
  local.RenderSeconds = 0.5 + me;
  local.Atoms = 100 + me;
  local.SpheresDrawn = 10 * (me + 1);
  local.Culled = me % 2;
  const paraviz::GlobalFrameStats g = paraviz::ReduceFrameStats(comm, local, 0);
  if (me != 0)
  {
    return;
  }
  const std::uint64_t spheres = 10ull * size * (size + 1) / 2;
  const std::uint64_t atoms = 100ull * size + std::uint64_t(size) * (size - 1) / 2;
  Expect(g.SpheresDrawnTotal == spheres && g.AtomsTotal == atoms &&
           g.AtomsMax == std::uint64_t(99 + size) && g.CulledRanks == size / 2 &&
           g.RenderSecondsMax == size - 0.5,
         me, "ReduceFrameStats: spheres_drawn, atoms, atoms_max, culled or render_s reduced wrong");
  paraviz::FrameRecord record;
  g.WriteDetails(record);
  Expect(record.Get(paraviz::Statistic::SpheresDrawn) == std::to_string(spheres), me,
         "the reduced record's spheres_drawn is not the total over the ranks");
}

} // namespace

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  const int me = coretest::RankOf(MPI_COMM_WORLD), size = coretest::SizeOf(MPI_COMM_WORLD);
  const std::array<int, 3> dims = coretest::GridOfArgs(argc, argv, size);
  const bool bisection = argc == 2 && std::string(argv[1]) == "bisection";
  CheckReducedStatistics(MPI_COMM_WORLD);
  const double O = 1e7; // the whole scene sits 1e7 from the origin in some cases
  // A grid twice (at the origin and offset); a bisection: three random trees, one offset.
  const int layouts = bisection ? 3 : 2;
  for (int which = 0; which < layouts; ++which)
  {
    const double offset = which == 1 ? O : 0.0;
    paraviz::Decomposition d;
    // Non-uniform cuts: widths vary by box.
    const std::array<std::vector<double>, 3> cuts =
      coretest::UnevenCuts(dims, offset - 2.0, 4.0, 0.7, 0.6, 7);
    if (bisection)
    {
      std::mt19937 rng(100 + which);
      d = coretest::RandomBisection(
        size,
        { offset - 2.0, offset + 2.0, offset - 1.5, offset + 2.5, offset - 2.0, offset + 1.0 },
        rng);
    }
    if ((!bisection && !d.SetCuts(cuts)) || d.GetNumberOfBoxes() != size)
    {
      return coretest::RefuseGrid(dims);
    }
    const auto b = d.GetBounds();
    const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
    struct View
    {
      const char* Name;
      std::array<double, 3> Eye;
      bool Parallel;
    };
    const View views[] = {
      { "outside", { c[0] + 3.1, c[1] + 2.3, c[2] + 5.2 }, false },
      { "outside-below", { c[0] - 4.0, c[1] - 6.0, c[2] - 1.5 }, false },
      { "inside", { c[0] + 0.31, c[1] - 0.27, c[2] + 0.45 }, false },
      // Exactly on an interior cut plane when there is one (x = cuts[0][1]; a bisection: on the
      // root's split plane, looking across it).
      { "on-cut", OnFirstCut(d, { c[0], c[1] + 0.2, c[2] + 6.0 }), false },
      { "far", { c[0] + 2e6, c[1] + 1.5e6, c[2] + 3e6 }, false },
      { "parallel", { c[0] + 3.0, c[1] - 4.0, c[2] + 5.0 }, true },
    };
    for (const View& v : views)
    {
      paraviz::Camera cam;
      cam.Position = v.Eye;
      cam.FocalPoint = { c[0], c[1], c[2] };
      cam.ViewUp = { 0, 1, 0 };
      const double dist =
        std::sqrt((v.Eye[0] - c[0]) * (v.Eye[0] - c[0]) + (v.Eye[1] - c[1]) * (v.Eye[1] - c[1]) +
                  (v.Eye[2] - c[2]) * (v.Eye[2] - c[2]));
      cam.ViewAngle = std::string(v.Name) == "far"
        ? 2.0 * std::atan(3.0 / dist) * 180.0 / M_PI
        : (std::string(v.Name) == "inside" ? 100.0 : 45.0);
      cam.Parallel = v.Parallel;
      cam.ParallelScale = 3.0;
      cam.ResetClippingRange(b);
      const std::string name = std::string(v.Name) + (offset != 0 ? "+offset" : "");
      RunCase(MPI_COMM_WORLD, d, cam, name.c_str(), 30, {});
      RunBlendCase(MPI_COMM_WORLD, d, cam, name.c_str(), {});
    }
    // Empty ranks: every other box empty, and a frame where the camera looks away (all empty).
    std::vector<int> empties;
    for (int bx = 1; bx < size; bx += 2)
    {
      empties.push_back(bx);
    }
    paraviz::Camera cam;
    cam.Position = { c[0] + 3.1, c[1] + 2.3, c[2] + 5.2 };
    cam.FocalPoint = { c[0], c[1], c[2] };
    cam.ResetClippingRange(b);
    RunCase(MPI_COMM_WORLD, d, cam, offset != 0 ? "empty-ranks+offset" : "empty-ranks", 30,
            empties);
    // Random idle patterns with eyes inside and outside: idle boxes change which boxes meet in
    // the reduced exchange, and group ranks must still order every merge front to back.
    for (int seed = 0; seed < 6; ++seed)
    {
      const std::vector<int> idle = coretest::RandomIdleBoxes(seed, size);
      paraviz::Camera c2;
      c2.Position = seed % 2 ? std::array<double, 3>{ c[0] + 0.31, c[1] - 0.27, c[2] + 0.45 }
                             : std::array<double, 3>{ b[0] + 0.2, b[2] + 0.3, b[5] + 4.0 };
      c2.FocalPoint = { c[0] + 1.0, c[1] + 0.9, c[2] - 0.7 };
      c2.ViewAngle = seed % 2 ? 110.0 : 50.0;
      c2.ResetClippingRange(b);
      RunCase(MPI_COMM_WORLD, d, c2, ("random-idle-" + std::to_string(seed)).c_str(), 30, idle);
      RunBlendCase(MPI_COMM_WORLD, d, c2, ("random-idle-" + std::to_string(seed)).c_str(), idle);
    }
    // The case where group ranks taken from the active members only would go wrong: the eye is
    // in box (0,0,0), the boxes of its row are idle except the last, and the line of sight runs
    // through that last box (row 0) and then into row 1, whose box 0 is active and near.
    if (!bisection && dims[0] >= 2 && dims[1] >= 2)
    {
      std::vector<int> idle;
      for (int i = 0; i + 1 < dims[0]; ++i)
      {
        idle.push_back(d.BoxIndex({ i, 0, 0 }));
      }
      const auto b0 = d.GetBoxBounds(0);
      paraviz::Camera c3;
      c3.Position = { 0.5 * (b0[0] + b0[1]), b0[2] + 0.1 * (b0[3] - b0[2]), 0.5 * (b0[4] + b0[5]) };
      c3.FocalPoint = { b[1], b[2] + 0.75 * (b[3] - b[2]) * 2.0 / dims[1], c3.Position[2] };
      c3.ViewUp = { 0, 0, 1 };
      c3.ViewAngle = 90.0;
      c3.ResetClippingRange(b);
      RunCase(MPI_COMM_WORLD, d, c3, "idle-row-of-the-eye", 40, idle);
    }
    cam.FocalPoint = { cam.Position[0] + 3.1, cam.Position[1] + 2.3, cam.Position[2] + 5.2 };
    cam.ClippingRange = { 0.1, 100 };
    RunCase(MPI_COMM_WORLD, d, cam, offset != 0 ? "looking-away+offset" : "looking-away", 6, {});
  }

  // A mismatched grid is refused with a message on every rank, before any communication.
  {
    paraviz::Decomposition wrong;
    wrong.SetUniform({ size + 1, 1, 1 }, { 0, 1, 0, 1, 0, 1 });
    paraviz::SubImage img;
    img.Resize(8, 8, false);
    paraviz::FrameStats stats;
    std::string error;
    const bool ok = paraviz::Composite(paraviz::CompositeMode::ParaViz, MPI_COMM_WORLD, wrong, {},
                                       paraviz::Viewpoint(), img, stats, &error);
    Expect(!ok && error.find("ranks") != std::string::npos, me,
           "mismatched grid accepted: " + error);
    paraviz::Decomposition right;
    right.SetUniform(paraviz::FactorGrid(size), { 0, 1, 0, 1, 0, 1 });
    const bool ok2 = paraviz::Composite(paraviz::CompositeMode::ZBuffer, MPI_COMM_WORLD, right, {},
                                        paraviz::Viewpoint(), img, stats, &error);
    Expect(!ok2 && error.find("depth") != std::string::npos, me, "ZBuffer without depth accepted");
  }

  return coretest::FinishMPITest(dims, bisection ? "bisection trees" : "");
}
