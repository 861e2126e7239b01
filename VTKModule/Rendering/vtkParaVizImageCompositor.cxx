#include "vtkParaVizImageCompositor.h"

#include "vtkParaVizCoreAdapters.h"
#include "vtkParaVizMPIUtilities.h"

#include "Compositor.h"
#include "FrameStats.h"
#include "Layout.h"
#include "SubImage.h"

#include <vtkCamera.h>
#include <vtkLogger.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderer.h>
#include <vtkPVLogger.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

#include <string>

class vtkParaVizImageCompositor::vtkInternals
{
public:
  paraviz::CompositeMode Mode = paraviz::CompositeMode::ParaViz;
  paraviz::layout::Partition Requested; ///< as the owner set it
  paraviz::layout::Partition InUse;     ///< ForCompositing(Requested, ranks)
  bool InUseStale = true;
  paraviz::CompositeLayout Layout; ///< InUse's BoxOfRank, the root
  paraviz::SubImage Image;
  /// Image.Color as the base class's vtkRawImage data (SetArray without ownership).
  vtkNew<vtkUnsignedCharArray> Pixels;
  MPI_Comm Comm = MPI_COMM_NULL;
  vtkMultiProcessController* CommOf = nullptr;
  std::string GlobalStats;
  std::string LocalStats;
  bool ErrorReported = false;

  ~vtkInternals()
  {
    this->Pixels->Initialize(); // forget Image.Color before it goes
    this->FreeComm();
  }

  void FreeComm()
  {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (this->Comm != MPI_COMM_NULL && !finalized)
    {
      MPI_Comm_free(&this->Comm);
    }
    this->Comm = MPI_COMM_NULL;
    this->CommOf = nullptr;
  }

  // A private duplicate of the controller's communicator, created on first use (collective:
  // every rank composites every frame, so the first frame creates it everywhere).
  MPI_Comm GetComm(vtkMultiProcessController* controller)
  {
    if (this->CommOf == controller && this->Comm != MPI_COMM_NULL)
    {
      return this->Comm;
    }
    this->FreeComm();
    MPI_Comm base = paraviz::mpiutil::ControllerComm(controller);
    if (base != MPI_COMM_NULL)
    {
      MPI_Comm_dup(base, &this->Comm);
      this->CommOf = controller;
    }
    return this->Comm;
  }
};

namespace
{
/// The PARAVIZ_* log lines of one frame on this rank, in the style of IceT's ICET_*_TIME.
void LogFrame(paraviz::CompositeMode mode, const paraviz::FrameStats& stats)
{
  const auto verbosity = PARAVIEW_LOG_RENDERING_VERBOSITY();
  vtkVLogF(verbosity, "PARAVIZ_MODE: %s", paraviz::CompositeModeName(mode));
  vtkVLogF(verbosity, "PARAVIZ_RENDER_TIME: %f", stats.RenderSeconds);
  vtkVLogF(verbosity, "PARAVIZ_WAIT_TIME: %f", stats.WaitSeconds);
  vtkVLogF(verbosity, "PARAVIZ_COMPOSITE_TIME: %f", stats.CompositeSeconds);
  vtkVLogF(verbosity, "PARAVIZ_EXCHANGE_TIME: %f", stats.ExchangeSeconds);
  vtkVLogF(verbosity, "PARAVIZ_MERGE_TIME: %f", stats.MergeSeconds);
  vtkVLogF(verbosity, "PARAVIZ_BYTES_SENT: %llu", static_cast<unsigned long long>(stats.BytesSent));
  vtkVLogF(verbosity, "PARAVIZ_BYTES_RECEIVED: %llu",
    static_cast<unsigned long long>(stats.BytesReceived));
  vtkVLogF(
    verbosity, "PARAVIZ_MESSAGES_SENT: %llu", static_cast<unsigned long long>(stats.MessagesSent));
  vtkVLogF(
    verbosity, "PARAVIZ_PIXELS_MERGED: %llu", static_cast<unsigned long long>(stats.PixelsMerged));
  vtkVLogF(verbosity, "PARAVIZ_VISIBILITY_RANK: %d", stats.VisibilityRank);
}

/// This rank's statistics line: frame, compositor, rank, then FrameStats::Write.
std::string LocalStatistics(
  int frame, paraviz::CompositeMode mode, int rank, const paraviz::FrameStats& stats)
{
  paraviz::StatisticsLine line;
  line.Add(paraviz::Statistic::Frame, frame)
    .Add(paraviz::Statistic::Compositor, paraviz::CompositeModeName(mode))
    .Add(paraviz::Statistic::Rank, rank);
  stats.Write(line);
  return line.str();
}

/// The root's statistics line: frame, compositor, ranks, image size, partition, then
/// GlobalFrameStats::Write, then the ranks front to back.
std::string GlobalStatistics(int frame, paraviz::CompositeMode mode, const paraviz::SubImage& image,
  const paraviz::layout::Partition& partition, const paraviz::GlobalFrameStats& global,
  const paraviz::Viewpoint& viewpoint)
{
  paraviz::StatisticsLine line;
  line.Add(paraviz::Statistic::Frame, frame)
    .Add(paraviz::Statistic::Compositor, paraviz::CompositeModeName(mode))
    .Add(paraviz::Statistic::Ranks, global.Ranks)
    .Add(paraviz::Statistic::Width, image.Width)
    .Add(paraviz::Statistic::Height, image.Height)
    .Add(paraviz::Statistic::Partition, paraviz::layout::SourceName(partition.From));
  global.Write(line);
  line.Add(paraviz::Statistic::Order, paraviz::layout::FrontToBack(partition, viewpoint));
  return line.str();
}
} // namespace

vtkStandardNewMacro(vtkParaVizImageCompositor);

//------------------------------------------------------------------------------
vtkParaVizImageCompositor::vtkParaVizImageCompositor()
  : Internals(new vtkInternals())
{
  this->Internals->Pixels->SetNumberOfComponents(4);
}

//------------------------------------------------------------------------------
vtkParaVizImageCompositor::~vtkParaVizImageCompositor()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::SetCompositeMode(paraviz::CompositeMode mode)
{
  if (this->Internals->Mode != mode)
  {
    this->Internals->Mode = mode;
    this->Internals->InUseStale = true; // ParaViz mode may not order the partition in use
    this->Modified();
  }
}

//------------------------------------------------------------------------------
paraviz::CompositeMode vtkParaVizImageCompositor::GetCompositeMode() const
{
  return this->Internals->Mode;
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::SetPartition(const paraviz::layout::Partition& partition)
{
  this->Internals->Requested = partition;
  this->Internals->InUseStale = true;
  this->Modified();
}

//------------------------------------------------------------------------------
const char* vtkParaVizImageCompositor::GetLastFrameStatistics()
{
  return this->Internals->GlobalStats.c_str();
}

//------------------------------------------------------------------------------
const char* vtkParaVizImageCompositor::GetLastLocalFrameStatistics()
{
  return this->Internals->LocalStats.c_str();
}

//------------------------------------------------------------------------------
paraviz::SubImage& vtkParaVizImageCompositor::PrepareSubImage(int width, int height)
{
  paraviz::SubImage& image = this->Internals->Image;
  const bool withDepth = this->Internals->Mode == paraviz::CompositeMode::ZBuffer;
  if (image.Width != width || image.Height != height || image.HasDepth() != withDepth)
  {
    image.Resize(width, height, withDepth);
    // The base class captures into Pixels: point it at the new pixels (not owned).
    this->Internals->Pixels->SetArray(reinterpret_cast<unsigned char*>(image.Color.data()),
      static_cast<vtkIdType>(image.Color.size()) * 4, /*save=*/1);
  }
  return image;
}

//------------------------------------------------------------------------------
vtkUnsignedCharArray* vtkParaVizImageCompositor::GetSubImagePixels()
{
  return this->Internals->Pixels;
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::HandleStartRender()
{
  this->Superclass::HandleStartRender();
  this->RenderStart = MPI_Wtime();
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::MasterEndRender()
{
  this->CompositeFrame();
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::SlaveEndRender()
{
  this->CompositeFrame();
}

//------------------------------------------------------------------------------
bool vtkParaVizImageCompositor::CaptureFrame()
{
  // The pixel rectangle of vtkRawImage::Capture: the renderer's viewport in the window.
  double viewport[4];
  this->Renderer->GetViewport(viewport);
  const int* size = this->Renderer->GetVTKWindow()->GetActualSize();
  const int x0 = static_cast<int>(size[0] * viewport[0]);
  const int y0 = static_cast<int>(size[1] * viewport[1]);
  const int x1 = static_cast<int>(size[0] * viewport[2]) - 1;
  const int y1 = static_cast<int>(size[1] * viewport[3]) - 1;
  paraviz::SubImage& image = this->PrepareSubImage(x1 - x0 + 1, y1 - y0 + 1);

  // Color only (the base class's glReadPixels of RGBA, straight into the sub-image).
  this->Image.Initialize(image.Width, image.Height, this->Internals->Pixels);
  this->Image.MarkInValid();
  vtkRawImage& captured = this->CaptureRenderedImage();
  if (captured.GetRawPtr() != this->Internals->Pixels.GetPointer() ||
    captured.GetWidth() != image.Width || captured.GetHeight() != image.Height)
  {
    vtkErrorMacro("The captured image is not the " << image.Width << "x" << image.Height
                                                   << " sub-image; nothing composited.");
    return false;
  }
  if (image.HasDepth())
  {
    // ZBuffer mode only: the depth buffer of the same pixel rectangle.
    this->Renderer->GetRenderWindow()->GetZbufferData(x0, y0, x1, y1, image.Depth.data());
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::CompositeFrame()
{
  const double renderSeconds = MPI_Wtime() - this->RenderStart;
  if (!this->CaptureFrame())
  {
    return;
  }
  const bool ok =
    this->Composite(paraviz::ViewpointOf(this->Renderer->GetActiveCamera()), renderSeconds);
  if (ok && this->ParallelController->GetLocalProcessId() != this->RootProcessId)
  {
    // Off the root the sub-image holds a partial composite: a write-back recaptures the
    // rank's own rendering instead.
    this->Image.MarkInValid();
  }
}

//------------------------------------------------------------------------------
bool vtkParaVizImageCompositor::Composite(
  const paraviz::Viewpoint& viewpoint, double renderSeconds)
{
  vtkInternals& internals = *this->Internals;
  MPI_Comm comm = internals.GetComm(this->ParallelController);
  if (comm == MPI_COMM_NULL)
  {
    if (!internals.ErrorReported)
    {
      vtkErrorMacro("ParaViz compositing needs an MPI controller; nothing composited.");
      internals.ErrorReported = true;
    }
    return false;
  }
  int size = 1, rank = 0;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  if (internals.InUseStale || static_cast<int>(internals.InUse.BoxOfRank.size()) != size)
  {
    // The compositing fallback, decided in one place: the owner's partition when it fits,
    // otherwise the trivial one (right for ZBuffer, unordered for ParaViz).
    internals.InUse = paraviz::layout::ForCompositing(internals.Requested, size);
    internals.Layout.BoxOfRank = internals.InUse.BoxOfRank;
    internals.InUseStale = false;
    if (internals.Mode == paraviz::CompositeMode::ParaViz &&
      !paraviz::layout::OrdersByVisibility(internals.InUse) && !internals.ErrorReported)
    {
      vtkErrorMacro("ParaViz compositing without a spatial decomposition: the image may be "
                    "wrong. Use the ZBuffer or IceT compositor for this data.");
      internals.ErrorReported = true;
    }
  }

  paraviz::FrameStats stats;
  stats.RenderSeconds = renderSeconds;
  if (this->BarrierBeforeCompositing)
  {
    const double t0 = MPI_Wtime();
    MPI_Barrier(comm);
    stats.WaitSeconds = MPI_Wtime() - t0;
  }
  internals.Layout.Root = this->RootProcessId;
  std::string error;
  if (!paraviz::Composite(internals.Mode, comm, internals.InUse.Boxes, internals.Layout,
        viewpoint, internals.Image, stats, &error))
  {
    if (!internals.ErrorReported)
    {
      vtkErrorMacro("ParaViz compositing failed: " << error);
      internals.ErrorReported = true;
    }
    return false;
  }
  const paraviz::GlobalFrameStats global =
    paraviz::ReduceFrameStats(comm, stats, internals.Layout.Root);
  ++this->FrameCount;

  LogFrame(internals.Mode, stats);
  internals.LocalStats = LocalStatistics(this->FrameCount, internals.Mode, rank, stats);
  if (rank == internals.Layout.Root)
  {
    internals.GlobalStats = GlobalStatistics(
      this->FrameCount, internals.Mode, internals.Image, internals.InUse, global, viewpoint);
    vtkVLogF(
      PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_FRAME: %s", internals.GlobalStats.c_str());
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CompositeMode: " << paraviz::CompositeModeName(this->Internals->Mode) << endl;
  os << indent << "BarrierBeforeCompositing: " << this->BarrierBeforeCompositing << endl;
  os << indent << "FrameCount: " << this->FrameCount << endl;
  os << indent << "LastFrameStatistics: " << this->Internals->GlobalStats << endl;
}
