// paraviz-bench's default mode: the same sub-images composited by ParaViz, the global Z-buffer
// tree and IceT.
//
// Every rank renders the atoms of its own box with the OSMesa sphere renderer (exact mode, the
// default: plus ghosts of the neighbours' atoms within the largest radius, clipped to its owned
// region; --approximate: its own atoms only, the paper's mode; see RankAtoms in BenchScene.h);
// then, after a barrier, each compositor in turn composites those very sub-images, so integration
// time is measured alone. ZBuffer and IceT composite the same sub-images as ParaViz (ghosts +
// clip keep depth compositing exact); the serial reference is all atoms, no clip. Over K frames the
// camera orbits the domain; times are medians over the frames. Rank 0 also renders all atoms
// serially and every composited image is compared with it.
#include "BenchModes.h"
#include "BenchScene.h"
#include "IceTCompositor.h"
#include "ImageError.h"

#include "Compositor.h"
#include "FrameStats.h"
#include "ImageIO.h"
#include "SphereRenderer.h"
#include "VisibilityRank.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace paraviz
{
namespace bench
{

namespace
{

/// What rank 0 keeps of one compositor over the timed frames.
struct Series
{
  Kind Which;
  ExchangeConfig Config; // ParaViz's exchange and masks (others: the tree, no masks)
  std::string Name;      // ConfigName(Which, Config)
  std::vector<double> Render, Integration, SentMax, SentTotal, RecvMax, Messages, Pixels;
  std::vector<double> ErrFraction, ErrMax, Psnr, IceTTime;
  std::vector<double> DiffPixels, Frame, GhostMean, GhostMax, GhostSeconds;
  // The exchange that ran (0 tree, 1 swap; NaN for IceT), mask traffic, pixels sent, what the
  // root received (all of it, and of the final gather), the final image's non-empty pixels.
  std::vector<double> Swap, MaskBytes, MaskMessages, PixelsSent, RootRecv, FinalRecv, PixelsFinal;
};

/// Ghost atoms of one frame over the ranks (rank 0's copy of the reductions).
struct GhostStats
{
  double Mean = 0;
  double Max = 0;
  double SecondsMax = 0;
};

GhostStats ReduceGhostStats(const MPIProgram& mpi, const RankAtoms& atoms)
{
  const double mine[2] = { static_cast<double>(atoms.Ghosts), atoms.GhostSeconds };
  double sum = 0, most[2] = { 0, 0 };
  MPI_Reduce(&mine[0], &sum, 1, MPI_DOUBLE, MPI_SUM, 0, mpi.Comm);
  MPI_Reduce(mine, most, 2, MPI_DOUBLE, MPI_MAX, 0, mpi.Comm);
  GhostStats g;
  g.Mean = sum / mpi.Size;
  g.Max = most[0];
  g.SecondsMax = most[1];
  return g;
}

/// The exchange's name ("tree", "swap", "direct") when every frame ran that one, "mixed"
/// otherwise, "NA" for IceT.
std::string ExchangeRan(const std::vector<double>& ran)
{
  if (ran.empty() || std::isnan(ran.front()))
  {
    return "NA";
  }
  const bool same =
    std::count(ran.begin(), ran.end(), ran.front()) == static_cast<std::ptrdiff_t>(ran.size());
  return same ? CompositeExchangeName(static_cast<CompositeExchange>(static_cast<int>(ran.front())))
              : "mixed";
}

/// Atoms of this rank's box, and how many of them reach out of it (the cause of ParaViz's error).
struct AtomCounts
{
  unsigned long long Total = 0;      // all boxes
  unsigned long long Straddling = 0; // all boxes
  unsigned long long MaxPerRank = 0;
  double PerRank = 0;
};

AtomCounts CountAtoms(const MPIProgram& mpi, const Setup& setup, const Atoms& mine)
{
  const std::array<double, 6> bb = setup.Decomp.GetBoxBounds(mpi.Rank);
  unsigned long long straddling = 0;
  for (std::size_t i = 0; i < mine.Size(); ++i)
  {
    const double r = mine.Radii[i];
    for (int a = 0; a < 3; ++a)
    {
      const double x = mine.Positions[3 * i + a];
      if (x - r < bb[2 * a] || x + r > bb[2 * a + 1])
      {
        ++straddling;
        break;
      }
    }
  }
  unsigned long long localCount[2] = { static_cast<unsigned long long>(mine.Size()), straddling };
  unsigned long long totals[2] = { 0, 0 };
  AtomCounts c;
  MPI_Allreduce(localCount, totals, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, mpi.Comm);
  MPI_Allreduce(&localCount[0], &c.MaxPerRank, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, mpi.Comm);
  c.Total = totals[0];
  c.Straddling = totals[1];
  c.PerRank = static_cast<double>(totals[0]) / mpi.Size;
  return c;
}

/// IceT's composite order: ranks front to back by visibility rank (ties by box index);
/// reversed (deliberately wrong) for --reverse-order.
std::vector<int> IceTOrder(const Setup& setup, int size, const Viewpoint& vp, bool reverse)
{
  std::vector<int> order(size);
  std::vector<int> vis(size);
  for (int r = 0; r < size; ++r)
  {
    order[r] = r;
    vis[r] = VisibilityRank(setup.Decomp, r, vp);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return vis[a] < vis[b]; });
  if (reverse)
  {
    std::reverse(order.begin(), order.end());
  }
  return order;
}

/// One run of the default mode. Initialize() and Run() are collective; the reports are rank 0's.
class Experiment : ModeRun
{
public:
  using ModeRun::ModeRun;

  /// Geometry, renderer, IceT, the frame CSV. Returns 0, or the exit code to stop with.
  int Initialize();
  /// Warm-up and timed frames. False when a render or a composite failed (on every rank).
  bool Run();
  /// Rank 0: the table on stdout, the CSV file, --check. Returns 0 or 1.
  int Report();

private:
  bool RenderFrame(const Camera& cam, double& renderSeconds);
  bool CompositeFrame(int f, int rep, const Viewpoint& vp, const std::vector<int>& order,
                      double renderSeconds);
  void Record(Series& s, int f, int rep, const FrameStats& rootStats, const GlobalFrameStats& g,
              double icetTime, const SubImage& final);
  void PrintTable() const;
  bool WriteCsv() const;
  std::vector<std::string> CheckProblems() const;
  void CheckCompositor(const Series& s, std::vector<std::string>& problems) const;
  const char* ModeName() const { return this->Opt.Approximate ? "approximate" : "exact"; }

  Setup TheSetup;
  RankAtoms Mine;
  Atoms All;
  AtomCounts Counts;
  GhostStats Ghosts; // of the frame being composited (rank 0)
  SphereRenderer Renderer;
  bool NeedIceT = false;
  IceTCompositor IceT;
  std::vector<Series> AllSeries;
  std::ofstream FrameCsv;
  SubImage Sub, Work, Reference, Result;
  int IceTByteMismatches = 0; // composites where counted bytes != ICET_BYTES_SENT (rank 0)
  double WorstCoverage = 1.0;
};

int Experiment::Initialize()
{
  const int rank = this->Mpi.Rank;
  std::string error;
  if (!BuildSetup(MakeSetupOptions(this->Mpi, this->Opt), this->TheSetup, &error))
  {
    if (rank == 0)
    {
      std::cerr << "paraviz-bench: " << error << "\n";
    }
    return 2;
  }
  const int W = this->Opt.Width, H = this->Opt.Height;
  LoadRankAtoms(this->TheSetup, rank, !this->Opt.Approximate, this->Mine);
  SelectRenderAtomsTimed(this->Mpi, this->TheSetup, this->Opt.RenderInTurn, this->Mine);
  this->Ghosts = ReduceGhostStats(this->Mpi, this->Mine);
  this->Counts = CountAtoms(this->Mpi, this->TheSetup, this->Mine.Own);

  const bool okInit =
    this->Renderer.Initialize(W, H) && ApplyRankClip(this->TheSetup, this->Mine, this->Renderer);
  if (!this->Mpi.AllTrue(okInit))
  {
    std::cerr << "paraviz-bench: rank " << rank << ": renderer: " << this->Renderer.GetError()
              << "\n";
    return 1;
  }
  if (rank == 0 && this->Opt.Reference)
  {
    this->All = this->TheSetup.TheScene.GetAllAtoms();
  }
  this->NeedIceT = std::any_of(this->Opt.Compositors.begin(), this->Opt.Compositors.end(), IsIceT);
  if (this->NeedIceT && !this->IceT.Initialize(this->Mpi.Comm, W, H, &error))
  {
    if (rank == 0)
    {
      std::cerr << "paraviz-bench: " << error << "\n";
    }
    return 1;
  }
  if (rank == 0)
  {
    const AtomCounts& c = this->Counts;
    std::cerr << "[bench] P=" << this->Mpi.Size << " grid=" << this->TheSetup.GridString()
              << " atoms=" << c.Total << " (" << c.PerRank << " per rank, max " << c.MaxPerRank
              << ") image=" << W << "x" << H << " frames=" << this->Opt.Frames << " (+"
              << this->Opt.Warmup << " warm-up)\n";
    std::cerr << "[bench] scene "
              << (this->Opt.Straddle ? "straddle: box faces on lattice planes"
                                     : "in-box: box faces between lattice planes")
              << ", straddling=" << c.Straddling << " spheres cross box faces\n";
    std::cerr << "[bench] mode "
              << (this->Opt.Approximate ? "approximate (own atoms, no clip)"
                                        : "exact (own atoms + ghosts, clip to the owned region)")
              << ", ghost atoms per rank " << this->Ghosts.Mean << " (max " << this->Ghosts.Max
              << ")\n";
    std::cerr << "[bench] renderer: " << this->Renderer.GetGLInfo() << "\n";
    if (this->NeedIceT)
    {
      std::cerr << "[bench] IceT strategy " << this->IceT.GetStrategyName()
                << ", single-image strategy " << this->IceT.GetSingleImageStrategyName() << "\n";
    }
  }
  for (Kind k : this->Opt.Compositors)
  {
    for (const ExchangeConfig& c : ExchangeConfigs(this->Opt, k))
    {
      Series s;
      s.Which = k;
      s.Config = c;
      s.Name = ConfigName(k, c);
      this->AllSeries.push_back(s);
    }
  }
  if (rank == 0 && !this->Opt.FrameCsv.empty())
  {
    this->FrameCsv.open(this->Opt.FrameCsv);
    this->FrameCsv << "compositor,P,grid,frame,repeat,render_s,integration_s,bytes_sent_max,"
                      "bytes_sent_total,bytes_recv_max,messages,pixels_merged,err_fraction,"
                      "err_max,psnr,icet_composite_s,mode,diff_pixels,ghost_atoms_mean,"
                      "ghost_atoms_max,ghost_s,exchange,masks,mask_bytes_total,mask_messages,"
                      "pixels_sent_total,bytes_recv_root,final_bytes_recv,pixels_final\n";
  }
  return 0;
}

/// Collective: this rank's sub-image into Sub (fastest of --render-repeat renders, in turn with
/// the other ranks for --render-in-turn), rank 0's serial reference into Reference.
bool Experiment::RenderFrame(const Camera& cam, double& renderSeconds)
{
  const MPI_Comm comm = this->Mpi.Comm;
  int renderOk = 1;
  renderSeconds = 0;
  auto renderTimed = [&](double& seconds)
  {
    seconds = HUGE_VAL;
    for (int k = 0; k < this->Opt.RenderRepeat; ++k)
    {
      const double t0 = MPI_Wtime();
      if (!this->Renderer.Render(cam, this->Mine.Render, this->Sub, true))
      {
        return 0;
      }
      seconds = std::min(seconds, MPI_Wtime() - t0);
    }
    return 1;
  };
  // The ghosts were selected once (Initialize): the frames are one time step seen from K
  // cameras, and ghosts change with the time step, not with the camera (as in the data path).
  RenderInTurn(this->Mpi, this->Opt.RenderInTurn, [&]() { renderOk = renderTimed(renderSeconds); });
  if (this->Mpi.Rank == 0 && this->Opt.Reference)
  {
    this->Renderer.RemoveClipRegion(); // the reference: all atoms, no clip
    renderOk = renderOk && this->Renderer.Render(cam, this->All, this->Reference, false) &&
      ApplyRankClip(this->TheSetup, this->Mine, this->Renderer);
    this->WorstCoverage = std::min(this->WorstCoverage, Coverage(this->Reference));
  }
  SleepyBarrier(comm); // the others sleep while rank 0 renders the reference
  return AllRendered(this->Mpi, renderOk != 0, this->Renderer.GetError());
}

bool Experiment::Run()
{
  const int W = this->Opt.Width, H = this->Opt.Height;
  for (int f = -this->Opt.Warmup; f < this->Opt.Frames; ++f)
  {
    const Camera cam =
      FrameCamera(this->TheSetup, std::max(f, 0), this->Opt.Frames, W, H, this->Opt.Hfov);
    const Viewpoint vp = cam.GetViewpoint();
    double renderSeconds = 0;
    if (!this->RenderFrame(cam, renderSeconds))
    {
      return false;
    }
    const std::vector<int> order =
      IceTOrder(this->TheSetup, this->Mpi.Size, vp, this->Opt.ReverseOrder);
    // The same sub-images composited with every compositor, in turns.
    for (int rep = 0; rep < this->Opt.Repeat; ++rep)
    {
      if (!this->CompositeFrame(f, rep, vp, order, renderSeconds))
      {
        return false;
      }
    }
  }
  return true;
}

/// Collective: Sub composited once by every compositor; rank 0 records the timed frames.
bool Experiment::CompositeFrame(int f, int rep, const Viewpoint& vp, const std::vector<int>& order,
                                double renderSeconds)
{
  const MPI_Comm comm = this->Mpi.Comm;
  for (Series& s : this->AllSeries)
  {
    FrameStats st;
    st.RenderSeconds = renderSeconds;
    bool ok = true;
    std::string error;
    const SubImage* final = nullptr;
    if (!IsIceT(s.Which))
    {
      this->Work = this->Sub; // untimed copy: the compositor overwrites its input
      CompositeLayout layout;
      layout.Encoding = this->Opt.Encoding;
      layout.Exchange = s.Config.Exchange;
      layout.OcclusionMasks = s.Config.Masks;
      MPI_Barrier(comm);
      ok = Composite(s.Which == Kind::ParaViz ? CompositeMode::ParaViz : CompositeMode::ZBuffer,
                     comm, this->TheSetup.Decomp, layout, vp, this->Work, st, &error);
      final = &this->Work;
    }
    else
    {
      MPI_Barrier(comm);
      ok = this->IceT.Composite(s.Which == Kind::IceTDepth ? IceTCompositor::Mode::Depth
                                                           : IceTCompositor::Mode::Ordered,
                                this->Sub, order, &this->Result, st, &error);
      final = &this->Result;
    }
    if (!this->Mpi.AllTrue(ok))
    {
      if (!ok)
      {
        std::cerr << "paraviz-bench: rank " << this->Mpi.Rank << ": " << s.Name
                  << " failed: " << error << "\n";
      }
      return false;
    }
    const GlobalFrameStats g = ReduceFrameStats(comm, st, 0);
    double icetTime = 0;
    if (IsIceT(s.Which))
    {
      const double mineT = this->IceT.GetIceTCompositeTime();
      MPI_Reduce(&mineT, &icetTime, 1, MPI_DOUBLE, MPI_MAX, 0, comm);
      // Cross-check of the counting communicator: IceT's own ICET_BYTES_SENT must agree.
      const int differs =
        static_cast<double>(st.BytesSent) != this->IceT.GetIceTBytesSent() ? 1 : 0;
      int anyDiffers = 0;
      MPI_Reduce(&differs, &anyDiffers, 1, MPI_INT, MPI_MAX, 0, comm);
      if (anyDiffers)
      {
        ++this->IceTByteMismatches;
      }
    }
    if (this->Mpi.Rank == 0 && f >= 0)
    {
      this->Record(s, f, rep, st, g, icetTime, *final);
    }
  }
  return true;
}

/// Rank 0, timed frames: one composite's numbers into s, the frame line, the frame CSV row,
/// the images of the last frame.
void Experiment::Record(Series& s, int f, int rep, const FrameStats& rootStats,
                        const GlobalFrameStats& g, double icetTime, const SubImage& final)
{
  const Options& opt = this->Opt;
  const bool isIceT = IsIceT(s.Which);
  ImageError e;
  if (opt.Reference)
  {
    e = MeasureImageError(final, this->Reference);
    if (!e.Valid)
    {
      std::cerr << "paraviz-bench: " << s.Name << " produced an image of the wrong size\n";
      e.Fraction = 1;
      e.MaxChannel = 255;
      e.PSNR = 0;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.Render.push_back(g.RenderSecondsMax);
  s.Integration.push_back(g.CompositeSecondsMax);
  s.SentMax.push_back(static_cast<double>(g.BytesSentMax));
  s.SentTotal.push_back(static_cast<double>(g.BytesSentTotal));
  s.RecvMax.push_back(static_cast<double>(g.BytesReceivedMax));
  s.Messages.push_back(static_cast<double>(g.MessagesTotal));
  s.Pixels.push_back(isIceT ? nan : static_cast<double>(g.PixelsMergedTotal));
  s.ErrFraction.push_back(opt.Reference ? e.Fraction : nan);
  s.ErrMax.push_back(opt.Reference ? e.MaxChannel : nan);
  s.Psnr.push_back(opt.Reference ? e.PSNR : nan);
  s.IceTTime.push_back(isIceT ? icetTime : nan);
  s.DiffPixels.push_back(opt.Reference ? static_cast<double>(e.DifferingPixels) : nan);
  s.Frame.push_back(g.RenderSecondsMax + g.CompositeSecondsMax);
  s.GhostMean.push_back(this->Ghosts.Mean);
  s.GhostMax.push_back(this->Ghosts.Max);
  s.GhostSeconds.push_back(this->Ghosts.SecondsMax);
  s.Swap.push_back(isIceT ? nan : static_cast<double>(g.Exchange));
  s.MaskBytes.push_back(isIceT ? nan : static_cast<double>(g.MaskBytesSentTotal));
  s.MaskMessages.push_back(isIceT ? nan : static_cast<double>(g.MaskMessagesTotal));
  s.PixelsSent.push_back(isIceT ? nan : static_cast<double>(g.PixelsSentTotal));
  s.RootRecv.push_back(static_cast<double>(rootStats.BytesReceived));
  s.FinalRecv.push_back(isIceT ? nan : static_cast<double>(g.FinalBytesReceivedMax));
  s.PixelsFinal.push_back(std::round(Coverage(final) * final.NumberOfPixels()));
  std::cerr << "[bench] frame " << f + 1 << "/" << opt.Frames << "." << rep << " " << std::setw(12)
            << s.Name << " integration " << std::setprecision(4) << g.CompositeSecondsMax
            << " s, sent max " << g.BytesSentMax << " B, err "
            << (opt.Reference ? FormatNumber(e.Fraction) : "NA") << "\n";
  if (this->FrameCsv.is_open())
  {
    this->FrameCsv << s.Name << "," << this->Mpi.Size << "," << this->TheSetup.GridString() << ","
                   << f << "," << rep << "," << FormatNumber(g.RenderSecondsMax) << ","
                   << FormatNumber(g.CompositeSecondsMax) << "," << g.BytesSentMax << ","
                   << g.BytesSentTotal << "," << g.BytesReceivedMax << "," << g.MessagesTotal << ","
                   << (isIceT ? "NA" : std::to_string(g.PixelsMergedTotal)) << ","
                   << FormatNumber(s.ErrFraction.back()) << "," << FormatNumber(s.ErrMax.back())
                   << "," << FormatNumber(s.Psnr.back()) << "," << FormatNumber(s.IceTTime.back())
                   << "," << this->ModeName() << "," << Count(s.DiffPixels.back()) << ","
                   << FormatNumber(this->Ghosts.Mean) << "," << Count(this->Ghosts.Max) << ","
                   << FormatNumber(this->Ghosts.SecondsMax) << "," << ExchangeRan(s.Swap) << ","
                   << (s.Config.Masks ? "on" : "off") << "," << Count(s.MaskBytes.back()) << ","
                   << Count(s.MaskMessages.back()) << "," << Count(s.PixelsSent.back()) << ","
                   << Count(s.RootRecv.back()) << "," << Count(s.FinalRecv.back()) << ","
                   << Count(s.PixelsFinal.back()) << "\n";
  }
  if (!opt.ImagePrefix.empty() && f == opt.Frames - 1 && rep == 0)
  {
    std::string why;
    if (!WriteImage(opt.ImagePrefix + "-" + s.Name + ".png", final, { { 255, 255, 255 } }, &why))
    {
      std::cerr << "paraviz-bench: " << why << "\n";
    }
    if (opt.Reference && &s == &this->AllSeries.front() &&
        !WriteImage(opt.ImagePrefix + "-reference.png", this->Reference, { { 255, 255, 255 } },
                    &why))
    {
      std::cerr << "paraviz-bench: " << why << "\n";
    }
  }
}

/// Rank 0: the summary table on stdout (medians, spreads, ratios against ZBuffer).
void Experiment::PrintTable() const
{
  double zbIntegration = std::numeric_limits<double>::quiet_NaN();
  double zbBytes = zbIntegration;
  for (const Series& s : this->AllSeries)
  {
    if (s.Which == Kind::ZBuffer)
    {
      zbIntegration = Median(s.Integration);
      zbBytes = Median(s.SentMax);
      break;
    }
  }
  std::cout << "paraviz-bench: P=" << this->Mpi.Size << " grid=" << this->TheSetup.GridString()
            << " atoms/rank=" << this->Counts.PerRank << " image=" << this->Opt.Width << "x"
            << this->Opt.Height << " frames=" << this->Opt.Frames
            << (this->Opt.Straddle ? " (straddling spheres)" : "") << " " << this->ModeName()
            << " mode, ghost atoms/rank " << Median(this->AllSeries.front().GhostMean) << " (max "
            << Count(Median(this->AllSeries.front().GhostMax)) << ", selected in "
            << FormatNumber(Median(this->AllSeries.front().GhostSeconds), 3) << " s)\n";
  std::cout << std::left << std::setw(19) << "compositor" << std::right << std::setw(10)
            << "render_s" << std::setw(11) << "integr_s" << std::setw(22) << "[min - max]"
            << std::setw(8) << "vs ZB" << std::setw(12) << "sent_max" << std::setw(8) << "vs ZB"
            << std::setw(13) << "sent_total" << std::setw(12) << "recv_max" << std::setw(7)
            << "msgs" << std::setw(11) << "pixels" << std::setw(10) << "err_frac" << std::setw(8)
            << "errmax" << std::setw(8) << "psnr" << std::setw(7) << "exch" << std::setw(12)
            << "root_recv" << std::setw(10) << "px_final"
            << "\n";
  for (const Series& s : this->AllSeries)
  {
    const double integ = Median(s.Integration);
    const double sent = Median(s.SentMax);
    std::ostringstream spread;
    spread << std::setprecision(3) << "[" << Worst(s.Integration, false) << " - "
           << Worst(s.Integration, true) << "]";
    std::cout << std::left << std::setw(19) << s.Name << std::right << std::setprecision(4)
              << std::setw(10) << Median(s.Render) << std::setw(11) << integ << std::setw(22)
              << spread.str() << std::setw(8) << std::setprecision(3) << integ / zbIntegration
              << std::setw(12) << Count(sent) << std::setw(8) << sent / zbBytes << std::setw(13)
              << Count(Median(s.SentTotal)) << std::setw(12) << Count(Median(s.RecvMax))
              << std::setw(7) << Count(Median(s.Messages)) << std::setw(11)
              << Count(Median(s.Pixels)) << std::setw(10)
              << FormatNumber(Worst(s.ErrFraction, true), 3) << std::setw(8)
              << FormatNumber(Worst(s.ErrMax, true), 3) << std::setw(8)
              << FormatNumber(Worst(s.Psnr, false), 4) << std::setw(7) << ExchangeRan(s.Swap)
              << std::setw(12) << Count(Median(s.RootRecv)) << std::setw(10)
              << Count(Median(s.PixelsFinal)) << "\n";
  }
  std::cout << "(times: medians over frames, max over ranks; bytes/messages/pixels: medians; "
               "errors: worst frame; IceT pixels merged: not exposed by IceT)\n";
}

/// Rank 0: --csv, one row per compositor (header unless --no-csv-header). False if unwritable.
bool Experiment::WriteCsv() const
{
  const Options& opt = this->Opt;
  std::ofstream csv(opt.Csv, opt.CsvHeader ? std::ios::out : std::ios::app);
  if (!csv)
  {
    std::cerr << "paraviz-bench: cannot write " << opt.Csv << "\n";
  }
  if (opt.CsvHeader)
  {
    csv << "compositor,P,grid,atoms_per_rank,width,height,render_s,integration_s,"
           "bytes_sent_max,bytes_sent_total,bytes_recv_max,messages,pixels_merged,"
           "err_fraction,err_max,psnr,mode,diff_pixels_max,frame_s,ghost_atoms_mean,"
           "ghost_atoms_max,ghost_s,exchange,masks,mask_bytes_total,mask_messages,"
           "pixels_sent_total,bytes_recv_root,final_bytes_recv,pixels_final\n";
  }
  for (const Series& s : this->AllSeries)
  {
    csv << s.Name << "," << this->Mpi.Size << "," << this->TheSetup.GridString() << ","
        << FormatNumber(this->Counts.PerRank, 8) << "," << opt.Width << "," << opt.Height << ","
        << FormatNumber(Median(s.Render)) << "," << FormatNumber(Median(s.Integration)) << ","
        << Count(Median(s.SentMax)) << "," << Count(Median(s.SentTotal)) << ","
        << Count(Median(s.RecvMax)) << "," << Count(Median(s.Messages)) << ","
        << Count(Median(s.Pixels)) << "," << FormatNumber(Worst(s.ErrFraction, true)) << ","
        << FormatNumber(Worst(s.ErrMax, true)) << "," << FormatNumber(Worst(s.Psnr, false)) << ","
        << this->ModeName() << "," << Count(Worst(s.DiffPixels, true)) << ","
        << FormatNumber(Median(s.Frame)) << "," << FormatNumber(Median(s.GhostMean)) << ","
        << Count(Median(s.GhostMax)) << "," << FormatNumber(Median(s.GhostSeconds)) << ","
        << ExchangeRan(s.Swap) << "," << (s.Config.Masks ? "on" : "off") << ","
        << Count(Median(s.MaskBytes)) << "," << Count(Median(s.MaskMessages)) << ","
        << Count(Median(s.PixelsSent)) << "," << Count(Median(s.RootRecv)) << ","
        << Count(Median(s.FinalRecv)) << "," << Count(Median(s.PixelsFinal)) << "\n";
  }
  return static_cast<bool>(csv);
}

/// Rank 0, --check: every way the run fails to show what it must (empty: passed).
std::vector<std::string> Experiment::CheckProblems() const
{
  const Options& opt = this->Opt;
  std::vector<std::string> problems;
  if (!opt.Reference)
  {
    problems.push_back("--check needs the reference render (drop --no-reference)");
  }
  // A reference that is almost empty would make every comparison pass vacuously.
  if (this->WorstCoverage < 0.02)
  {
    problems.push_back("the reference image covers only " +
                       FormatNumber(100 * this->WorstCoverage, 3) + "% of the pixels");
  }
  if (!opt.Straddle && this->Counts.Straddling != 0)
  {
    problems.push_back(std::to_string(this->Counts.Straddling) +
                       " spheres cross box faces in the in-box scene");
  }
  if (this->IceTByteMismatches > 0)
  {
    problems.push_back("the bytes counted on IceT's communicator differ from IceT's "
                       "ICET_BYTES_SENT in " +
                       std::to_string(this->IceTByteMismatches) + " composites");
  }
  if (opt.Straddle && this->Counts.Straddling == 0)
  {
    problems.push_back("no sphere crosses a box face in the straddling scene");
  }
  if (opt.Straddle && !opt.Approximate && !(Worst(this->AllSeries.front().GhostMax, true) > 0))
  {
    problems.push_back("exact mode found no ghost atoms in the straddling scene");
  }
  for (const Series& s : this->AllSeries)
  {
    this->CheckCompositor(s, problems);
    // A row that asked for the tree or the swap must have run it in every frame.
    const CompositeExchange asked = s.Config.Exchange;
    if (s.Which == Kind::ParaViz && asked != CompositeExchange::Auto &&
        ExchangeRan(s.Swap) != CompositeExchangeName(asked))
    {
      problems.push_back(s.Name + " ran the " + ExchangeRan(s.Swap) + " exchange");
    }
  }
  return problems;
}

/// Rank 0, --check: what compositor s owes. Exact mode (ghosts + clip): every compositor, any
/// scene, 0 differing pixels in every frame. --approximate: exact where exactness is owed, every
/// compositor for in-box spheres (visibility order is exact there) and the depth compositors
/// always (per-pixel nearest fragment, like the serial depth test); with straddling spheres the
/// ordering compositors must show the box-face error (some pixels, proof that the scene tests
/// what exact mode fixes) and may only be wrong there: 5% of all pixels is far above what the
/// quick scene's face crossings can cover and far below what a lost or misordered sub-image would
/// cost.
void Experiment::CheckCompositor(const Series& s, std::vector<std::string>& problems) const
{
  const Options& opt = this->Opt;
  const double ef = Worst(s.ErrFraction, true);
  const double pixels = Worst(s.DiffPixels, true);
  const std::size_t frames = s.DiffPixels.size();
  const std::size_t badFrames = static_cast<std::size_t>(
    std::count_if(s.DiffPixels.begin(), s.DiffPixels.end(), [](double p) { return !(p == 0); }));
  const bool depth = s.Which == Kind::ZBuffer || s.Which == Kind::IceTDepth;
  const bool owed = !opt.Approximate || depth || !opt.Straddle;
  const std::string& name = s.Name;
  if (owed && !(ef == 0))
  {
    problems.push_back(name + " differs from the serial render in " + Count(pixels) + " pixels (" +
                       FormatNumber(100 * ef, 3) + "%) in its worst frame, " +
                       std::to_string(badFrames) + " of " + std::to_string(frames) +
                       " composites differ (" + this->ModeName() + " mode)");
  }
  if (!owed && !(ef > 0))
  {
    problems.push_back(name + " shows no box-face error in the approximate straddling scene");
  }
  if (!owed && !(ef <= 0.05))
  {
    problems.push_back(name + " differs in " + FormatNumber(100 * ef, 3) +
                       "% of the pixels (more than box-face " + "crossings explain)");
  }
}

int Experiment::Report()
{
  this->PrintTable();
  int code = 0;
  if (!this->Opt.Csv.empty() && !this->WriteCsv())
  {
    code = 1;
  }
  if (this->Opt.Check)
  {
    const std::string passed = std::string(this->ModeName()) + " mode, " +
      std::to_string(this->AllSeries.size()) + " compositors, " + std::to_string(this->Opt.Frames) +
      " frames, reference coverage >= " + FormatNumber(100 * this->WorstCoverage, 3) + "%";
    if (ReportCheck(this->CheckProblems(), passed) != 0)
    {
      code = 1;
    }
  }
  return code;
}

} // namespace

int RunExperiment(const MPIProgram& mpi, const Options& opt)
{
  // IceT's context and MPI communicators are released with the run object, before MPI_Finalize.
  return RunModeObject<Experiment>(mpi, opt);
}

} // namespace bench
} // namespace paraviz
