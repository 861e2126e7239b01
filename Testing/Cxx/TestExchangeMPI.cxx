// The swap exchange and occlusion-aware sending over MPI, independent of any GL: every rank
// ray-casts the spheres of its own box on the CPU (exact, deterministic), the sub-images are
// composited by tree + masks, swap, swap + masks (both encodings, both modes, idle ranks kept or
// left out, a permuted box->rank map with the root in the middle), and rank 0 compares each
// result with a ray-cast of all spheres at once: it must be pixel-identical. Exact counts: the
// swap's messages, the masks' messages, the bytes the root receives from the gather, and on a
// dense scene the pixels that travel. Translucent frames (RunBlendCase): every exchange blends
// in visibility order, up to rounding, against a serial front-to-back cast.
//
// Usage: paraviz_exchange_mpi_test Px Py Pz
#include "Compositor.h"
#include "CoreMPITestSupport.h"
#include "CpuRayCast.h"
#include "SwapSchedule.h"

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
using coretest::SumOver;

/// Distance along one axis from the viewer's slab to [lo, hi].
int AxisDistance(int viewer, int lo, int hi)
{
  return std::max(0, std::max(lo - viewer, viewer - hi));
}

/// Bytes of a mask message over a fully covered range of n pixels: the header, then the runs
/// (0, n) as varints (PackVarints: 7 bits per byte).
unsigned long long DenseMaskBytes(unsigned long long n)
{
  unsigned long long varint = 1;
  for (; n >= 128; n >>= 7)
  {
    ++varint;
  }
  return 32 + 1 + varint;
}

/// What the swap schedule implies for a frame: messages of pixels, masks, pieces.
struct SwapCounts
{
  unsigned long long PixelMessages = 0;  ///< steps' pixel messages plus the gather's
  unsigned long long MaskMessages = 0;   ///< one per pair whose receiving side is in front
  unsigned long long GatherSources = 0;  ///< holders other than the root
  unsigned long long FrontPixels = 0;    ///< pixels of the regions the front sides send
  unsigned long long DenseMaskBytes = 0; ///< of those masks when every image is dense
};

SwapCounts CountSwap(const paraviz::Decomposition& d, const std::array<int, 3>& viewer, int pixels,
                     int rootBox)
{
  SwapCounts c;
  for (int b = 0; b < d.GetNumberOfBoxes(); ++b)
  {
    const paraviz::SwapPlan plan = paraviz::SwapSchedule(d.GetDims(), b, pixels);
    for (const paraviz::SwapStep& s : plan.Steps)
    {
      const bool front = AxisDistance(viewer[s.Axis], s.Lo, s.Hi) <
        AxisDistance(viewer[s.Axis], s.PartnerLo, s.PartnerHi);
      c.PixelMessages += s.Type == paraviz::SwapStep::FoldReceive ? 0 : 1;
      c.MaskMessages += front && s.Type != paraviz::SwapStep::FoldSend ? 1 : 0;
      c.DenseMaskBytes += front && s.Type != paraviz::SwapStep::FoldSend
        ? DenseMaskBytes(static_cast<unsigned long long>(s.KeepEnd - s.KeepBegin))
        : 0;
      c.FrontPixels += front && s.Type != paraviz::SwapStep::FoldReceive
        ? static_cast<unsigned long long>(s.SendEnd - s.SendBegin)
        : 0;
    }
    c.GatherSources += plan.HoldsPiece && b != rootBox ? 1 : 0;
  }
  c.PixelMessages += c.GatherSources;
  return c;
}

/// The result on the root, shipped to rank 0 when the root is elsewhere.
void ShipToZero(MPI_Comm comm, int me, int root, paraviz::SubImage& img)
{
  if (root == 0)
  {
    return;
  }
  const int n = img.NumberOfPixels();
  if (me == root)
  {
    MPI_Send(img.Color.data(), n, MPI_UINT32_T, 0, 7, comm);
  }
  else if (me == 0)
  {
    MPI_Recv(img.Color.data(), n, MPI_UINT32_T, root, 7, comm, MPI_STATUS_IGNORE);
  }
}

/// Non-empty pixels and runs of non-empty pixels of an image.
std::pair<long long, long long> Content(const paraviz::SubImage& img)
{
  long long full = 0, runs = 0;
  for (int p = 0; p < img.NumberOfPixels(); ++p)
  {
    const bool on = !paraviz::IsEmptyPixel(img.Color[p]);
    full += on ? 1 : 0;
    runs += on && (p == 0 || paraviz::IsEmptyPixel(img.Color[p - 1])) ? 1 : 0;
  }
  return { full, runs };
}

/// Content of img with its rows in the swap's interlaced order (what the gather's runs see).
std::pair<long long, long long> InterlacedContent(const paraviz::SubImage& img, int pieces)
{
  const std::vector<int> rows = paraviz::InterlacedRows(img.Height, pieces);
  paraviz::SubImage moved = img;
  for (int r = 0; r < img.Height; ++r)
  {
    std::copy(img.Color.begin() + r * img.Width, img.Color.begin() + (r + 1) * img.Width,
              moved.Color.begin() + rows[r] * img.Width);
  }
  return Content(moved);
}

struct Config
{
  const char* Name;
  paraviz::CompositeExchange Exchange;
  bool Masks;
  paraviz::CompositeMode Mode;
};

const Config Configs[] = {
  { "tree", paraviz::CompositeExchange::Tree, false, paraviz::CompositeMode::ParaViz },
  { "tree+masks", paraviz::CompositeExchange::Tree, true, paraviz::CompositeMode::ParaViz },
  { "swap", paraviz::CompositeExchange::Swap, false, paraviz::CompositeMode::ParaViz },
  { "swap+masks", paraviz::CompositeExchange::Swap, true, paraviz::CompositeMode::ParaViz },
  { "swap-zbuffer", paraviz::CompositeExchange::Swap, true, paraviz::CompositeMode::ZBuffer },
  { "auto+masks", paraviz::CompositeExchange::Auto, true, paraviz::CompositeMode::ParaViz },
  { "direct", paraviz::CompositeExchange::Direct, true, paraviz::CompositeMode::ParaViz },
  { "direct-zbuffer", paraviz::CompositeExchange::Direct, false, paraviz::CompositeMode::ZBuffer },
};
const int NumberOfConfigs = static_cast<int>(sizeof(Configs) / sizeof(Configs[0]));

/// Masks the direct exchange's coverage scan sends over P ranks: position v sends in every
/// round d = 1, 2, 4, ... with v + d < P.
unsigned long long DirectScanMasks(int P)
{
  unsigned long long n = 0;
  for (int d = 1; d < P; d *= 2)
  {
    n += static_cast<unsigned long long>(P - d);
  }
  return n;
}

/// What one composite gave, summed over ranks (and the root's own numbers).
struct Outcome
{
  unsigned long long PixelsSent = 0, Messages = 0, MaskMessages = 0, MaskBytes = 0;
  unsigned long long BytesSent = 0, BytesReceived = 0, RootFinalBytes = 0;
  int Exchange = -1;
};

/// The spheres of every box but emptyBoxes (translucent: with raycast::Translucent's opacities).
std::vector<Sphere> AllSpheres(const paraviz::Decomposition& d, int spheresPerBox,
                               const std::vector<int>& emptyBoxes, bool translucent)
{
  std::vector<Sphere> all;
  for (int b = 0; b < d.GetNumberOfBoxes(); ++b)
  {
    if (std::find(emptyBoxes.begin(), emptyBoxes.end(), b) == emptyBoxes.end())
    {
      const auto s = translucent ? raycast::Translucent(SpheresOf(d, b, spheresPerBox))
                                 : SpheresOf(d, b, spheresPerBox);
      all.insert(all.end(), s.begin(), s.end());
    }
  }
  return all;
}

/**
 * Composites `local` (this rank's sub-image) with config/layout and checks the result against
 * reference on rank 0. Returns the counts.
 */
Outcome CompositeAndCompare(MPI_Comm comm, const paraviz::Decomposition& d,
                            const paraviz::Viewpoint& viewpoint, const Config& config,
                            const paraviz::CompositeLayout& layout, paraviz::SubImage img,
                            const paraviz::SubImage& reference, const std::string& label)
{
  int me = 0;
  MPI_Comm_rank(comm, &me);
  paraviz::FrameStats stats;
  std::string error;
  const bool ok = paraviz::Composite(config.Mode, comm, d, layout, viewpoint, img, stats, &error);
  Expect(ok, me, label + ": " + error);
  Outcome o;
  o.PixelsSent = SumOver(comm, stats.PixelsSent);
  o.Messages = SumOver(comm, stats.MessagesSent);
  o.MaskMessages = SumOver(comm, stats.MaskMessagesSent);
  o.MaskBytes = SumOver(comm, stats.MaskBytesSent);
  o.BytesSent = SumOver(comm, stats.BytesSent);
  o.BytesReceived = SumOver(comm, stats.BytesReceived);
  o.RootFinalBytes = SumOver(comm, me == layout.Root ? stats.FinalBytesReceived : 0);
  o.Exchange = stats.Exchange;
  Expect(o.BytesSent == o.BytesReceived, me, label + ": bytes sent and received differ");
  Expect(config.Masks || o.MaskMessages == 0, me, label + ": masks sent with masks off");
  ShipToZero(comm, me, layout.Root, img);
  int diff = 0;
  if (me == 0)
  {
    for (int p = 0; p < img.NumberOfPixels(); ++p)
    {
      diff += img.Color[p] != reference.Color[p] ? 1 : 0;
    }
  }
  MPI_Bcast(&diff, 1, MPI_INT, 0, comm);
  Expect(diff == 0, me,
         label + ": " + std::to_string(diff) + " pixels differ from the serial render");
  return o;
}

/**
 * One ray-cast scene: every config over 8 variants (encoding, permuted map with the root in the
 * middle, SkipEmpty), each pixel-identical to the serial cast, with the exact counts the
 * schedule implies and masks never sending more pixels than the same exchange without them.
 */
void RunCase(MPI_Comm comm, const paraviz::Decomposition& d, const paraviz::Camera& cam,
             const std::string& name, int spheresPerBox, const std::vector<int>& emptyBoxes)
{
  const int me = coretest::RankOf(comm), size = coretest::SizeOf(comm);
  const int W = 72, H = 54;
  auto isEmptyBox = [&](int b) { return coretest::Lists(emptyBoxes, b); };
  const std::vector<Sphere> all = AllSpheres(d, spheresPerBox, emptyBoxes, false);
  paraviz::SubImage reference;
  reference.Resize(W, H, false);
  if (me == 0)
  {
    Cast(cam, all, reference);
  }
  const auto content = Content(reference);
  const auto interlacedContent = InterlacedContent(reference, paraviz::SwapPieceCount(d.GetDims()));
  // This rank's sub-image for the identity map and for the reversed one, with depth.
  paraviz::SubImage images[2];
  for (int perm = 0; perm < 2; ++perm)
  {
    const int box = perm ? size - 1 - me : me;
    images[perm].Resize(W, H, true);
    if (!isEmptyBox(box))
    {
      Cast(cam, SpheresOf(d, box, spheresPerBox), images[perm]);
    }
  }
  paraviz::SubImage probe = images[0];
  probe.ComputeSpan();
  const int active = static_cast<int>(SumOver(comm, probe.IsEmpty() ? 0 : 1));
  // Whether the root (rank 0 for the identity map, size / 2 for the reversed one) has pixels.
  bool rootActive[2];
  for (int perm = 0; perm < 2; ++perm)
  {
    paraviz::SubImage p = images[perm];
    p.ComputeSpan();
    const int root = perm ? size / 2 : 0;
    rootActive[perm] = SumOver(comm, me == root && !p.IsEmpty() ? 1 : 0) > 0;
  }
  const auto viewer = paraviz::ViewerCell(d, cam.GetViewpoint());
  // The direct exchange's mask bytes per variant: with SkipEmpty (variants 4-7) its masks are
  // cut to the rectangles of the ranks that can use them, so never larger than without (0-3).
  unsigned long long directMaskBytes[8] = {};
  int directConfig = 0;
  for (int c = 0; c < NumberOfConfigs; ++c)
  {
    const bool direct = Configs[c].Exchange == paraviz::CompositeExchange::Direct &&
      Configs[c].Mode == paraviz::CompositeMode::ParaViz;
    directConfig = direct ? c : directConfig;
  }
  for (int variant = 0; variant < 8; ++variant)
  {
    Outcome out[NumberOfConfigs];
    for (int c = 0; c < NumberOfConfigs; ++c)
    {
      const Config& config = Configs[c];
      paraviz::CompositeLayout layout;
      layout.Encoding = (variant & 1) ? paraviz::SpanEncoding::Span : paraviz::SpanEncoding::Runs;
      layout.SkipEmpty = (variant & 4) != 0;
      layout.Exchange = config.Exchange;
      layout.OcclusionMasks = config.Masks;
      layout.Interlace = (variant & 4) == 0;
      const int perm = (variant >> 1) & 1;
      if (perm)
      {
        for (int r = 0; r < size; ++r)
        {
          layout.BoxOfRank.push_back(size - 1 - r);
        }
        layout.Root = size / 2;
      }
      const int rootBox = perm ? size - 1 - layout.Root : layout.Root;
      paraviz::SubImage img = images[perm];
      if (config.Mode == paraviz::CompositeMode::ParaViz)
      {
        img.Depth.clear();
      }
      const std::string label = name + " " + config.Name + " " +
        paraviz::SpanEncodingName(layout.Encoding) + " permuted=" + std::to_string(perm) +
        " skipEmpty=" + std::to_string(layout.SkipEmpty) +
        " interlace=" + std::to_string(layout.Interlace);
      out[c] =
        CompositeAndCompare(comm, d, cam.GetViewpoint(), config, layout, img, reference, label);
      auto expected = config.Exchange == paraviz::CompositeExchange::Auto
        ? paraviz::ChooseExchange(config.Mode, size, layout.SkipEmpty && size > 1 ? active : size,
                                  W * H)
        : config.Exchange;
      if (expected == paraviz::CompositeExchange::Direct &&
          config.Mode == paraviz::CompositeMode::ZBuffer)
      {
        expected = paraviz::CompositeExchange::Swap;
      }
      Expect(out[c].Exchange == static_cast<int>(expected), me, label + ": another exchange ran");
      const bool masks = config.Masks && config.Mode == paraviz::CompositeMode::ParaViz;
      if (expected == paraviz::CompositeExchange::Swap)
      {
        const SwapCounts counts = CountSwap(d, viewer, W * H, rootBox);
        const unsigned long long maskMessages = masks ? counts.MaskMessages : 0;
        Expect(out[c].MaskMessages == maskMessages, me,
               label + ": " + std::to_string(out[c].MaskMessages) + " masks");
        Expect(out[c].Messages == counts.PixelMessages + maskMessages, me,
               label + ": " + std::to_string(out[c].Messages) + " messages");
        // The gather delivers about one image: its pixels, a header per piece, and with runs
        // 8 bytes per run (a piece boundary splits at most one run per piece).
        const unsigned long long perPixel = config.Mode == paraviz::CompositeMode::ZBuffer ? 8 : 4;
        const auto& seen = layout.Interlace && size > 1 ? interlacedContent : content;
        const unsigned long long bound = layout.Encoding == paraviz::SpanEncoding::Runs
          ? perPixel * content.first + 32 * counts.GatherSources +
            8 * (seen.second + counts.GatherSources)
          : perPixel * W * H + 32 * counts.GatherSources;
        if (me == 0)
        {
          Expect(out[c].RootFinalBytes <= bound, me,
                 label + ": the root received " + std::to_string(out[c].RootFinalBytes) +
                   " bytes from the gather, more than " + std::to_string(bound));
        }
      }
      else if (expected == paraviz::CompositeExchange::Direct)
      {
        // Each final pixel travels at most once (the reference is on rank 0); one pixel message
        // per rank but the root, and the scan's masks.
        Expect(me != 0 || out[c].PixelsSent <= static_cast<unsigned long long>(content.first), me,
               label + ": " + std::to_string(out[c].PixelsSent) + " pixels sent for " +
                 std::to_string(content.first) + " in the final image");
        // With SkipEmpty the active flags are gathered first (one message per rank) and only
        // the active ranks scan and send (the root receives, active or not).
        const bool skip = layout.SkipEmpty && size > 1;
        const unsigned long long flags = skip ? static_cast<unsigned long long>(size) : 0;
        const int takingPart = skip ? active : size;
        const int senders = takingPart - (!skip || rootActive[perm] ? 1 : 0);
        Expect(out[c].MaskMessages == DirectScanMasks(takingPart), me,
               label + ": " + std::to_string(out[c].MaskMessages) + " masks");
        Expect(out[c].Messages ==
                 DirectScanMasks(takingPart) + static_cast<unsigned long long>(senders) + flags,
               me, label + ": " + std::to_string(out[c].Messages) + " messages");
      }
      else if (masks)
      {
        const int takingPart = layout.SkipEmpty && size > 1 ? active : size;
        // At most one mask per tree step (only where the receiver is in front).
        Expect(out[c].MaskMessages <= static_cast<unsigned long long>(std::max(takingPart - 1, 0)),
               me, label + ": " + std::to_string(out[c].MaskMessages) + " masks in the tree");
      }
    }
    Expect(out[1].PixelsSent <= out[0].PixelsSent, me, name + ": tree+masks sends more pixels");
    Expect(out[3].PixelsSent <= out[2].PixelsSent, me, name + ": swap+masks sends more pixels");
    directMaskBytes[variant] = out[directConfig].MaskBytes;
  }
  for (int variant = 0; variant < 4; ++variant)
  {
    Expect(directMaskBytes[variant | 4] <= directMaskBytes[variant], me,
           name + ": the direct exchange's masks cut to the rectangles weigh " +
             std::to_string(directMaskBytes[variant | 4]) + " bytes, more than the " +
             std::to_string(directMaskBytes[variant]) + " of the whole masks");
  }
}

/**
 * A dense scene: every box's sub-image covers every pixel (its own color), seen by a parallel
 * projection along (s, s, s): the box at the viewer's corner wins everywhere. Exact counts:
 * with masks the tree's front receivers get nothing (every pixel travels at most once, in the
 * hand-off), the swap's back halves never travel, and each mask of a dense image is one run.
 */
void RunDenseCase(MPI_Comm comm, const paraviz::Decomposition& d, double s)
{
  const int me = coretest::RankOf(comm), size = coretest::SizeOf(comm);
  const int W = 64, H = 48, N = W * H;
  auto colorOf = [](int box)
  { return 0xff000000u | ((static_cast<uint32_t>(box) * 2654435761u) & 0xfefefeu) | 0x010101u; };
  paraviz::Viewpoint viewpoint;
  viewpoint.Parallel = true;
  viewpoint.Direction = { s, s, s };
  const auto viewer = paraviz::ViewerCell(d, viewpoint);
  const int frontBox = s > 0 ? 0 : size - 1;
  paraviz::SubImage reference, local;
  reference.Resize(W, H, false);
  local.Resize(W, H, false);
  std::fill(reference.Color.begin(), reference.Color.end(), colorOf(frontBox));
  std::fill(local.Color.begin(), local.Color.end(), colorOf(me));
  const std::string name = std::string("dense s=") + (s > 0 ? "+1" : "-1");
  for (int root : { 0, size - 1 })
  {
    for (int c : { 0, 1, 2, 3, 6 })
    {
      const Config& config = Configs[c];
      paraviz::CompositeLayout layout;
      layout.SkipEmpty = false;
      layout.Root = root;
      layout.Exchange = config.Exchange;
      layout.OcclusionMasks = config.Masks;
      const std::string label = name + " root=" + std::to_string(root) + " " + config.Name;
      const Outcome o =
        CompositeAndCompare(comm, d, viewpoint, config, layout, local, reference, label);
      if (c == 1)
      {
        // Every receiver of the tree is nearer than its sender when s > 0.
        Expect(o.PixelsSent == (s > 0 ? (root != 0 ? N : 0) : o.PixelsSent), me,
               label + ": " + std::to_string(o.PixelsSent) + " pixels sent");
        // s > 0: one dense mask (header + one run, as varints) per step; s < 0: no receiver is
        // in front.
        Expect(o.MaskMessages == static_cast<unsigned long long>(s > 0 ? size - 1 : 0), me,
               label + ": " + std::to_string(o.MaskMessages) + " masks");
        Expect(o.MaskBytes == DenseMaskBytes(N) * o.MaskMessages, me,
               label + ": " + std::to_string(o.MaskBytes) + " mask bytes");
      }
      if (c == 3)
      {
        const SwapCounts counts = CountSwap(d, viewer, N, root);
        const paraviz::SwapPlan rootPlan = paraviz::SwapSchedule(d.GetDims(), root, N);
        const unsigned long long gathered =
          N - (rootPlan.HoldsPiece ? rootPlan.PieceEnd - rootPlan.PieceBegin : 0);
        Expect(o.PixelsSent == counts.FrontPixels + gathered, me,
               label + ": " + std::to_string(o.PixelsSent) + " pixels sent, expected " +
                 std::to_string(counts.FrontPixels + gathered));
        Expect(o.MaskBytes == counts.DenseMaskBytes, me,
               label + ": " + std::to_string(o.MaskBytes) + " mask bytes, expected " +
                 std::to_string(counts.DenseMaskBytes));
        // Each dense piece is one run: 32 + 8 bytes of framing and 4 per pixel.
        Expect(o.RootFinalBytes == 4 * gathered + 40 * counts.GatherSources, me,
               label + ": the root received " + std::to_string(o.RootFinalBytes) +
                 " from the gather");
      }
      if (c == 6)
      {
        // The front box shows every pixel: only it sends pixels (none when it is the root), as
        // one run; every other message is a header; every mask is one dense run.
        const unsigned long long shown = root == frontBox ? 0 : N;
        Expect(o.PixelsSent == shown, me,
               label + ": " + std::to_string(o.PixelsSent) + " pixels sent, expected " +
                 std::to_string(shown));
        Expect(o.RootFinalBytes == 4 * shown + 32 * (size - 1) + (shown ? 8 : 0), me,
               label + ": the root received " + std::to_string(o.RootFinalBytes));
        Expect(o.MaskBytes == DenseMaskBytes(N) * DirectScanMasks(size), me,
               label + ": " + std::to_string(o.MaskBytes) + " mask bytes");
      }
    }
  }
}

} // namespace

/**
 * Translucent frames (SubImage::Blend): every rank casts its box's translucent spheres front to
 * back (CastBlended), and every exchange of ParaViz mode (tree, swap, direct, with and without
 * masks, both encodings, the permuted map with the root in the middle, idle ranks left out or
 * kept) must give the serial cast of all spheres up to rounding: each "over" rounds once (at
 * most half a level), and a pixel meets at most a few dozen of them here on either side, so no
 * channel may differ by more than MaxBlendError levels. Masks and the direct exchange may
 * leave out only pixels behind alpha 255 (and no image may change for it), so they must send no
 * more pixels than the same exchange without masks (the direct one: than the tree). Also: the
 * Z-buffer compositor refuses blended images.
 */
void RunBlendCase(MPI_Comm comm, const paraviz::Decomposition& d, const paraviz::Camera& cam,
                  const std::string& name, const std::vector<int>& emptyBoxes)
{
  const int MaxBlendError = 3;
  const int me = coretest::RankOf(comm), size = coretest::SizeOf(comm);
  const int W = 72, H = 54;
  auto isEmptyBox = [&](int b) { return coretest::Lists(emptyBoxes, b); };
  const std::vector<Sphere> all = AllSpheres(d, 30, emptyBoxes, true);
  paraviz::SubImage reference;
  reference.Resize(W, H, false);
  if (me == 0)
  {
    raycast::CastBlended(cam, all, reference);
  }
  long long translucentPixels = 0;
  for (uint32_t p : reference.Color)
  {
    translucentPixels += (p >> 24) != 0 && (p >> 24) != 255 ? 1 : 0;
  }
  paraviz::SubImage images[2];
  for (int perm = 0; perm < 2; ++perm)
  {
    const int box = perm ? size - 1 - me : me;
    images[perm].Resize(W, H, false);
    images[perm].Blend = true;
    if (!isEmptyBox(box))
    {
      raycast::CastBlended(cam, raycast::Translucent(SpheresOf(d, box, 30)), images[perm]);
    }
  }
  struct BlendConfig
  {
    const char* Name;
    paraviz::CompositeExchange Exchange;
    bool Masks;
  };
  const BlendConfig configs[] = {
    { "tree", paraviz::CompositeExchange::Tree, false },
    { "tree+masks", paraviz::CompositeExchange::Tree, true },
    { "swap", paraviz::CompositeExchange::Swap, false },
    { "swap+masks", paraviz::CompositeExchange::Swap, true },
    { "direct", paraviz::CompositeExchange::Direct, true },
  };
  for (int variant = 0; variant < 8; ++variant)
  {
    // Pixels sent without masks: by the tree (what the direct exchange must not exceed) and by
    // each exchange (what its masked run must not exceed).
    unsigned long long treePixels = 0, unmaskedPixels = 0;
    for (const BlendConfig& config : configs)
    {
      paraviz::CompositeLayout layout;
      layout.Encoding = (variant & 1) ? paraviz::SpanEncoding::Span : paraviz::SpanEncoding::Runs;
      layout.SkipEmpty = (variant & 4) != 0;
      layout.Exchange = config.Exchange;
      layout.OcclusionMasks = config.Masks;
      const int perm = (variant >> 1) & 1;
      if (perm)
      {
        for (int r = 0; r < size; ++r)
        {
          layout.BoxOfRank.push_back(size - 1 - r);
        }
        layout.Root = size / 2;
      }
      paraviz::SubImage img = images[perm];
      const std::string label = name + " blend " + config.Name + " " +
        paraviz::SpanEncodingName(layout.Encoding) + " permuted=" + std::to_string(perm) +
        " skipEmpty=" + std::to_string(layout.SkipEmpty);
      paraviz::FrameStats stats;
      std::string error;
      const bool ok = paraviz::Composite(paraviz::CompositeMode::ParaViz, comm, d, layout,
                                         cam.GetViewpoint(), img, stats, &error);
      Expect(ok, me, label + ": " + error);
      const unsigned long long pixels = SumOver(comm, stats.PixelsSent);
      treePixels =
        config.Exchange == paraviz::CompositeExchange::Tree && !config.Masks ? pixels : treePixels;
      const unsigned long long bound =
        config.Exchange == paraviz::CompositeExchange::Direct ? treePixels : unmaskedPixels;
      Expect(!config.Masks || pixels <= bound, me,
             label + ": " + std::to_string(pixels) + " pixels sent, more than the " +
               std::to_string(bound) + " without masks");
      unmaskedPixels = pixels;
      ShipToZero(comm, me, layout.Root, img);
      int worst = 0;
      long long off = 0;
      if (me == 0)
      {
        for (int p = 0; p < img.NumberOfPixels(); ++p)
        {
          int e = 0;
          for (int c = 0; c < 4; ++c)
          {
            const int a = (img.Color[p] >> (8 * c)) & 0xff,
                      b = (reference.Color[p] >> (8 * c)) & 0xff;
            e = std::max(e, std::abs(a - b));
          }
          worst = std::max(worst, e);
          off += e > 0 ? 1 : 0;
        }
      }
      MPI_Bcast(&worst, 1, MPI_INT, 0, comm);
      Expect(worst <= MaxBlendError, me,
             label + ": a channel differs by " + std::to_string(worst) +
               " levels from the serial "
               "cast (" +
               std::to_string(off) + " pixels off)");
      if (me == 0 && variant == 0)
      {
        std::printf("%s: %lld translucent pixels, %llu pixels sent, worst %d levels, %lld pixels "
                    "off by rounding\n",
                    label.c_str(), translucentPixels, pixels, worst, off);
      }
    }
  }
  paraviz::SubImage z = images[0];
  z.Resize(W, H, true);
  z.Blend = true;
  paraviz::FrameStats stats;
  std::string error;
  const bool refused = !paraviz::Composite(paraviz::CompositeMode::ZBuffer, comm, d, {},
                                           cam.GetViewpoint(), z, stats, &error);
  Expect(refused && error.find("translucent") != std::string::npos, me,
         name + ": the Z-buffer compositor took blended sub-images");
}

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  const int me = coretest::RankOf(MPI_COMM_WORLD), size = coretest::SizeOf(MPI_COMM_WORLD);
  const std::array<int, 3> dims = coretest::GridOfArgs(argc, argv, size);
  // Non-uniform cuts: widths vary by box.
  paraviz::Decomposition d;
  if (!d.SetCuts(coretest::UnevenCuts(dims, -2.0, 4.0, 0.6, 0.8, 5)) ||
      d.GetNumberOfBoxes() != size)
  {
    return coretest::RefuseGrid(dims);
  }
  const auto b = d.GetBounds();
  const std::array<double, 3> c{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  auto camera =
    [&](std::array<double, 3> eye, std::array<double, 3> focal, double angle, bool parallel)
  {
    paraviz::Camera cam;
    cam.Position = eye;
    cam.FocalPoint = focal;
    cam.ViewAngle = angle;
    cam.Parallel = parallel;
    cam.ParallelScale = 3.0;
    cam.ResetClippingRange(b);
    return cam;
  };
  RunCase(MPI_COMM_WORLD, d, camera({ c[0] + 3.1, c[1] + 2.3, c[2] + 5.2 }, c, 45, false),
          "outside", 30, {});
  RunCase(MPI_COMM_WORLD, d, camera({ c[0] + 0.31, c[1] - 0.27, c[2] + 0.45 }, c, 100, false),
          "inside", 30, {});
  RunCase(MPI_COMM_WORLD, d,
          camera({ d.GetCuts(0)[dims[0] > 1 ? 1 : 0], c[1] + 0.2, c[2] + 6.0 }, c, 45, false),
          "on-cut", 30, {});
  RunCase(MPI_COMM_WORLD, d, camera({ c[0] + 3.0, c[1] - 4.0, c[2] + 5.0 }, c, 45, true),
          "parallel", 30, {});
  // Idle ranks: every other box empty, random patterns, the row of the eye idle but its end.
  std::vector<int> everyOther;
  for (int bx = 1; bx < size; bx += 2)
  {
    everyOther.push_back(bx);
  }
  RunCase(MPI_COMM_WORLD, d, camera({ c[0] + 3.1, c[1] + 2.3, c[2] + 5.2 }, c, 45, false),
          "empty-ranks", 30, everyOther);
  for (int seed = 0; seed < 2; ++seed)
  {
    const std::vector<int> idle = coretest::RandomIdleBoxes(seed, size);
    const std::array<double, 3> eye = seed % 2
      ? std::array<double, 3>{ c[0] + 0.31, c[1] - 0.27, c[2] + 0.45 }
      : std::array<double, 3>{ b[0] + 0.2, b[2] + 0.3, b[5] + 4.0 };
    RunCase(MPI_COMM_WORLD, d,
            camera(eye, { c[0] + 1.0, c[1] + 0.9, c[2] - 0.7 }, seed % 2 ? 110 : 50, false),
            "random-idle-" + std::to_string(seed), 30, idle);
  }
  // The eye in an idle slab between two active ones: the tree's receiver and sender are as far
  // from it (tied ranks), and both sides must agree that no mask travels.
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] < 3)
    {
      continue;
    }
    std::vector<int> idle;
    for (int bx = 0; bx < size; ++bx)
    {
      if (d.BoxCoords(bx)[a] == 1)
      {
        idle.push_back(bx);
      }
    }
    std::array<int, 3> ijk{ 0, 0, 0 };
    ijk[a] = 1;
    const auto bb = d.GetBoxBounds(d.BoxIndex(ijk));
    const std::array<double, 3> eye{ 0.5 * (bb[0] + bb[1]), 0.5 * (bb[2] + bb[3]),
                                     0.5 * (bb[4] + bb[5]) };
    RunCase(MPI_COMM_WORLD, d,
            camera(eye, { eye[0] + 0.3, eye[1] + 0.2, eye[2] - 1.0 }, 120, false),
            "eye-in-idle-slab-" + std::to_string(a), 30, idle);
  }
  paraviz::Camera away = camera({ c[0] + 3.1, c[1] + 2.3, c[2] + 5.2 }, c, 45, false);
  away.FocalPoint = { away.Position[0] + 3.1, away.Position[1] + 2.3, away.Position[2] + 5.2 };
  away.ClippingRange = { 0.1, 100 };
  RunCase(MPI_COMM_WORLD, d, away, "looking-away", 6, {});
  RunDenseCase(MPI_COMM_WORLD, d, 1.0);
  RunDenseCase(MPI_COMM_WORLD, d, -1.0);
  RunBlendCase(MPI_COMM_WORLD, d, camera({ c[0] + 3.1, c[1] + 2.3, c[2] + 5.2 }, c, 45, false),
               "outside", {});
  RunBlendCase(MPI_COMM_WORLD, d, camera({ c[0] + 0.31, c[1] - 0.27, c[2] + 0.45 }, c, 100, false),
               "inside", {});
  RunBlendCase(MPI_COMM_WORLD, d, camera({ c[0] + 3.0, c[1] - 4.0, c[2] + 5.0 }, c, 45, true),
               "parallel", everyOther);

  return coretest::FinishMPITest(dims);
}
