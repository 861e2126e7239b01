#include "vtkParaVizImageCompositor.h"

#include "vtkParaVizImageCompositorInternals.h"

#include "vtkParaVizCoreAdapters.h"
#include "vtkParaVizMPIUtilities.h"

#include "Compositor.h"
#include "FrameStats.h"
#include "IdleWait.h"
#include "Layout.h"
#include "SubImage.h"

#include <vtkCamera.h>
#include <vtkCuller.h>
#include <vtkCullerCollection.h>
#include <vtkFXAAOptions.h>
#include <vtkLogger.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFXAAFilter.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLState.h>
#include <vtkPVLogger.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <algorithm>

#include <string>
#include <vector>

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
  vtkVLogF(verbosity, "PARAVIZ_MESSAGES_SENT: %llu",
           static_cast<unsigned long long>(stats.MessagesSent));
  vtkVLogF(verbosity, "PARAVIZ_PIXELS_MERGED: %llu",
           static_cast<unsigned long long>(stats.PixelsMerged));
  vtkVLogF(verbosity, "PARAVIZ_VISIBILITY_RANK: %d", stats.VisibilityRank);
  vtkVLogF(verbosity, "PARAVIZ_CAPTURE_TIME: %f", stats.CaptureSeconds);
  vtkVLogF(verbosity, "PARAVIZ_PIXELS_READ: %llu",
           static_cast<unsigned long long>(stats.PixelsRead));
  vtkVLogF(verbosity, "PARAVIZ_EXCHANGE: %s",
           paraviz::CompositeExchangeName(static_cast<paraviz::CompositeExchange>(stats.Exchange)));
  vtkVLogF(verbosity, "PARAVIZ_MASK_BYTES: %llu",
           static_cast<unsigned long long>(stats.MaskBytesSent));
}

/// The renderer's viewport in window pixels: x0, y0, width, height (vtkRawImage::Capture's).
void ViewportPixels(vtkRenderer* renderer, int pixels[4])
{
  double viewport[4];
  renderer->GetViewport(viewport);
  const int* size = renderer->GetVTKWindow()->GetActualSize();
  pixels[0] = static_cast<int>(size[0] * viewport[0]);
  pixels[1] = static_cast<int>(size[1] * viewport[1]);
  pixels[2] = static_cast<int>(size[0] * viewport[2]) - pixels[0];
  pixels[3] = static_cast<int>(size[1] * viewport[3]) - pixels[1];
}
} // namespace

/// Drops every prop of a frame whose drawn rectangle (paraviz::DrawnRectangle: the projected
/// bounds of the visible props) is empty, i.e. a rank with nothing in the view frustum draws
/// nothing. The renderer's own vtkFrustumCoverageCuller tests bounding spheres, which keeps a
/// box just outside a narrow frustum. Installed by the compositor on its renderer; culls only
/// while the compositor reads back drawn rectangles (the frame's readback would read nothing).
class vtkParaVizFrustumCuller : public vtkCuller
{
public:
  static vtkParaVizFrustumCuller* New();
  vtkTypeMacro(vtkParaVizFrustumCuller, vtkCuller);
  vtkParaVizImageCompositor* Compositor = nullptr; ///< not reference counted (owns this)

  double Cull(vtkRenderer* renderer, vtkProp** props, int& count, int& initialized) override
  {
    double total = 0;
    for (int i = 0; i < count; ++i)
    {
      total += initialized ? props[i]->GetRenderTimeMultiplier() : 1.0;
    }
    if (count > 0 && this->Compositor && this->Compositor->CullsFrame(renderer))
    {
      count = 0;
      total = 0;
    }
    return total;
  }

protected:
  vtkParaVizFrustumCuller() = default;
  ~vtkParaVizFrustumCuller() override = default;

private:
  vtkParaVizFrustumCuller(const vtkParaVizFrustumCuller&) = delete;
  void operator=(const vtkParaVizFrustumCuller&) = delete;
};
vtkStandardNewMacro(vtkParaVizFrustumCuller);

namespace
{
/// Clears every pixel of `image` outside `keep` (all of them when keep is empty).
void ClearOutside(paraviz::SubImage& image, const paraviz::PixelRectangle& keep)
{
  uint32_t* color = image.Color.data();
  const int w = image.Width;
  if (keep.IsEmpty())
  {
    std::fill(color, color + image.NumberOfPixels(), 0u);
    return;
  }
  std::fill(color, color + static_cast<size_t>(keep.Y0) * w, 0u);
  for (int y = keep.Y0; y < keep.Y1; ++y)
  {
    uint32_t* row = color + static_cast<size_t>(y) * w;
    std::fill(row, row + keep.X0, 0u);
    std::fill(row + keep.X1, row + w, 0u);
  }
  std::fill(color + static_cast<size_t>(keep.Y1) * w, color + image.NumberOfPixels(), 0u);
}

/// This rank's record: frame, compositor, rank, then FrameStats::Write.
paraviz::FrameRecord LocalStatistics(int frame, paraviz::CompositeMode mode, int rank,
                                     const paraviz::FrameStats& stats)
{
  paraviz::FrameRecord line;
  line.Add(paraviz::Statistic::Frame, frame)
    .Add(paraviz::Statistic::Compositor, paraviz::CompositeModeName(mode))
    .Add(paraviz::Statistic::Rank, rank);
  stats.Write(line);
  stats.WriteDetails(line);
  return line;
}

/// The root's record: frame, compositor, ranks, image size, partition, then
/// GlobalFrameStats::Write, then the ranks front to back.
paraviz::FrameRecord GlobalStatistics(int frame, paraviz::CompositeMode mode,
                                      const paraviz::SubImage& image,
                                      const paraviz::layout::Partition& partition,
                                      const paraviz::GlobalFrameStats& global,
                                      const paraviz::Viewpoint& viewpoint)
{
  paraviz::FrameRecord line;
  line.Add(paraviz::Statistic::Frame, frame)
    .Add(paraviz::Statistic::Compositor, paraviz::CompositeModeName(mode))
    .Add(paraviz::Statistic::Ranks, global.Ranks)
    .Add(paraviz::Statistic::Width, image.Width)
    .Add(paraviz::Statistic::Height, image.Height)
    .Add(paraviz::Statistic::Partition, paraviz::layout::SourceName(partition.From))
    .Add(paraviz::Statistic::Layout, paraviz::layout::LayoutName(partition))
    .Add(paraviz::Statistic::Blend, image.Blend ? 1 : 0);
  global.Write(line);
  global.WriteDetails(line);
  line.Add(paraviz::Statistic::Order, paraviz::layout::FrontToBack(partition, viewpoint));
  return line;
}
} // namespace

vtkStandardNewMacro(vtkParaVizImageCompositor);

//------------------------------------------------------------------------------
vtkParaVizImageCompositor::vtkParaVizImageCompositor()
  : Exchange(static_cast<int>(paraviz::CompositeExchange::Auto))
  , Internals(new vtkInternals())
{
  this->Internals->Pixels->SetNumberOfComponents(4);
  this->Internals->RectanglePixels->SetNumberOfComponents(4);
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::SetExchange(int exchange)
{
  const int clamped = std::max(0, std::min(exchange, paraviz::NumberOfCompositeExchanges - 1));
  if (this->Exchange != clamped)
  {
    this->Exchange = clamped;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkParaVizImageCompositor::~vtkParaVizImageCompositor()
{
  this->SetRenderer(nullptr); // takes the culler off the renderer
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
const paraviz::FrameRecord& vtkParaVizImageCompositor::GetLastFrameRecord() const
{
  return this->Internals->Global;
}

//------------------------------------------------------------------------------
const char* vtkParaVizImageCompositor::GetLastFrameStatistics()
{
  this->Internals->GlobalText = this->Internals->Global.str();
  return this->Internals->GlobalText.c_str();
}

//------------------------------------------------------------------------------
const char* vtkParaVizImageCompositor::GetLastLocalFrameStatistics()
{
  this->Internals->LocalText = this->Internals->Local.str();
  return this->Internals->LocalText.c_str();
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
void vtkParaVizImageCompositor::SetRenderer(vtkRenderer* renderer)
{
  vtkInternals& internals = *this->Internals;
  if (this->Renderer && internals.Culler)
  {
    this->Renderer->GetCullers()->RemoveItem(internals.Culler);
  }
  this->Superclass::SetRenderer(renderer);
  if (this->Renderer)
  {
    if (!internals.Culler)
    {
      internals.Culler.TakeReference(vtkParaVizFrustumCuller::New());
      internals.Culler->Compositor = this;
    }
    this->Renderer->GetCullers()->AddItem(internals.Culler);
  }
}

//------------------------------------------------------------------------------
bool vtkParaVizImageCompositor::ReadsDrawnRectangle()
{
  return this->ReadDrawnRectangleOnly && this->Renderer &&
    this->Internals->Mode != paraviz::CompositeMode::ZBuffer && !this->Renderer->GetSelector() &&
    vtkOpenGLRenderWindow::SafeDownCast(this->Renderer->GetRenderWindow());
}

//------------------------------------------------------------------------------
bool vtkParaVizImageCompositor::CullsFrame(vtkRenderer* renderer)
{
  if (renderer != this->Renderer || !this->GetParallelRendering() || !this->ReadsDrawnRectangle())
  {
    return false;
  }
  vtkInternals& internals = *this->Internals;
  if (internals.Hidden.InFrame())
  {
    if (internals.Hidden.Rectangle().IsEmpty())
    {
      return true; // nothing in view (the same rectangle as below)
    }
    if (internals.HiddenGuess && internals.Hidden.IsCandidate())
    {
      // Hidden last frame: wait (asleep) for the nearer ranks' pixels of this frame. The wait
      // is hidden_wait_s, not render_s.
      const double t0 = MPI_Wtime();
      internals.HiddenSkip = internals.Hidden.Test();
      internals.HiddenWaitBeforeDrawing = MPI_Wtime() - t0;
      return internals.HiddenSkip;
    }
    return false;
  }
  int viewport[4];
  ViewportPixels(renderer, viewport);
  return paraviz::DrawnRectangle(renderer, viewport[2], viewport[3]).IsEmpty();
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::HandleStartRender()
{
  vtkInternals& internals = *this->Internals;
  internals.UseFXAA = this->Renderer && this->Renderer->GetUseFXAA();
  this->Superclass::HandleStartRender(); // the satellites get the root's camera here
  this->RenderStart = MPI_Wtime();
  internals.RenderStamp.Modified();
  internals.HiddenSkip = false;
  internals.HiddenWaitBeforeDrawing = 0;
  internals.Hidden.End();
  // The hidden-box test, under the conditions of compositing (the base class's, the same on
  // every rank) and of reading back drawn rectangles (CullsFrame's).
  if (!this->SkipHiddenBoxes || !this->Renderer || !this->ParallelRendering ||
      !this->ParallelController || !this->ReadsDrawnRectangle())
  {
    internals.HiddenGuess = false;
    return;
  }
  MPI_Comm comm = internals.GetComm(this->ParallelController);
  int size = 1;
  if (comm != MPI_COMM_NULL)
  {
    MPI_Comm_size(comm, &size);
  }
  if (size < 2)
  {
    return;
  }
  internals.EnsureInUse(size);
  if (!paraviz::layout::OrdersByVisibility(internals.InUse))
  {
    internals.HiddenGuess = false;
    return;
  }
  int viewport[4];
  ViewportPixels(this->Renderer, viewport);
  const paraviz::PixelRectangle mine =
    paraviz::DrawnRectangle(this->Renderer, viewport[2], viewport[3]);
  const paraviz::Viewpoint viewpoint = paraviz::ViewpointOf(this->Renderer->GetActiveCamera());
  if (!internals.Hidden.Begin(comm, mine, paraviz::layout::FrontToBack(internals.InUse, viewpoint)))
  {
    internals.HiddenGuess = false; // no rank can be hidden this frame
  }
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::HandleEndRender()
{
  this->Internals->CompositeEnd = 0;
  this->Internals->PixelsPasted = -1;
  this->Superclass::HandleEndRender(); // composites, then pastes the image back on the root
  vtkInternals& internals = *this->Internals;
  if (internals.CompositeEnd > 0 &&
      this->ParallelController->GetLocalProcessId() == this->RootProcessId)
  {
    const double end = MPI_Wtime();
    internals.PasteEnd = end;
    internals.Global.Add(paraviz::Statistic::PasteSeconds, end - internals.CompositeEnd)
      .Add(paraviz::Statistic::FrameSeconds, end - this->RenderStart);
    if (internals.PixelsPasted >= 0)
    {
      internals.Global.Add(paraviz::Statistic::PixelsPasted, internals.PixelsPasted);
    }
  }
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::FinishViewFrame(double viewStart, double renderEnd)
{
  vtkInternals& internals = *this->Internals;
  if (!internals.ViewFramePending)
  {
    return; // nothing composited since the last call, on any rank
  }
  internals.ViewFramePending = false;
  // Every rank composited, so every rank has the communicator and comes here once per frame.
  // The other ranks wait asleep while the root pastes and displays the image (they would
  // otherwise spin in ParaView's next MPI receive on the cores the root needs); the root does
  // not wait.
  MPI_Comm comm = internals.GetComm(this->ParallelController);
  if (comm != MPI_COMM_NULL)
  {
    paraviz::SleepyRelease(comm, this->RootProcessId);
  }
  if (this->ParallelController->GetLocalProcessId() == this->RootProcessId &&
      internals.PasteEnd > 0)
  {
    internals.Global.Add(paraviz::Statistic::SyncSeconds, this->RenderStart - viewStart)
      .Add(paraviz::Statistic::DisplaySeconds, renderEnd - internals.PasteEnd)
      .Add(paraviz::Statistic::ViewRenderSeconds, MPI_Wtime() - viewStart);
  }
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
  const double t0 = MPI_Wtime();
  // The pixel rectangle of vtkRawImage::Capture: the renderer's viewport in the window.
  int viewport[4];
  ViewportPixels(this->Renderer, viewport);
  const int x0 = viewport[0];
  const int y0 = viewport[1];
  const int x1 = x0 + viewport[2] - 1;
  const int y1 = y0 + viewport[3] - 1;
  paraviz::SubImage& image = this->PrepareSubImage(viewport[2], viewport[3]);
  paraviz::FrameStats& capture = this->Internals->Capture;
  capture.Reset();
  // Props the frame drew after the renderer's culling (vtkFrustumCoverageCuller drops those
  // outside the view frustum before any draw call).
  capture.Rendered = this->Renderer->GetNumberOfPropsRendered() > 0 ? 1 : 0;

  if (this->ReadsDrawnRectangle())
  {
    this->CaptureDrawnRectangle(x0, y0);
    capture.CaptureSeconds = MPI_Wtime() - t0;
    return true;
  }
  // The whole viewport: the base class's glReadPixels of RGBA, straight into the sub-image.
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
  capture.PixelsRead = static_cast<std::uint64_t>(image.NumberOfPixels());
  capture.CaptureSeconds = MPI_Wtime() - t0;
  return true;
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::ReadRectangle(const paraviz::PixelRectangle& r, int x0, int y0)
{
  paraviz::SubImage& image = this->Internals->Image;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(this->Renderer->GetRenderWindow());
  const int front = 0; // the frame being rendered (not yet shown)
  const int right = this->Renderer->GetActiveCamera()->GetLeftEye() == 0 ? 1 : 0;
  uint32_t* first = image.Color.data() + static_cast<size_t>(r.Y0) * image.Width + r.X0;
  const int w = r.X1 - r.X0;
  vtkUnsignedCharArray* target = this->Internals->RectanglePixels;
  if (w == image.Width)
  {
    // Whole rows: read straight into their place in the sub-image (not owned, no copy).
    target->SetArray(reinterpret_cast<unsigned char*>(first), r.NumberOfPixels() * 4, 1);
  }
  window->GetRGBACharPixelData(x0 + r.X0, y0 + r.Y0, x0 + r.X1 - 1, y0 + r.Y1 - 1, front, target,
                               right);
  const auto* read = reinterpret_cast<const uint32_t*>(target->GetPointer(0));
  if (read != first)
  {
    // Part of each row: the rectangle's rows into their place (the rectangle's pixels only).
    for (int y = 0; y < r.Y1 - r.Y0; ++y)
    {
      std::copy(read + static_cast<size_t>(y) * w, read + static_cast<size_t>(y + 1) * w,
                first + static_cast<size_t>(y) * image.Width);
    }
  }
  if (w == image.Width)
  {
    target->Initialize(); // forget the sub-image's pixels
  }
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::CaptureDrawnRectangle(int x0, int y0)
{
  paraviz::SubImage& image = this->Internals->Image;
  const bool hidden = this->Internals->HiddenSkip; // drew nothing: nothing to read
  const paraviz::PixelRectangle r = hidden
    ? paraviz::PixelRectangle()
    : paraviz::DrawnRectangle(this->Renderer, image.Width, image.Height);
  ClearOutside(image, r);
  if (!r.IsEmpty())
  {
    this->ReadRectangle(r, x0, y0);
  }
  this->Internals->Capture.PixelsRead = static_cast<std::uint64_t>(r.NumberOfPixels());
  this->Internals->Capture.Culled = r.IsEmpty() && !hidden ? 1 : 0;
  this->Internals->Capture.Hidden = hidden ? 1 : 0;
  // What the base class and the client-server synchronizer read on the root.
  this->Image.Initialize(image.Width, image.Height, this->Internals->Pixels);
  this->Image.MarkValid();
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::CompositeFrame()
{
  vtkInternals& internals = *this->Internals;
  const double renderSeconds = MPI_Wtime() - this->RenderStart - internals.HiddenWaitBeforeDrawing;
  if (!this->CaptureFrame())
  {
    internals.Hidden.End(); // the other ranks' test still gets its messages
    return;
  }
  if (internals.Hidden.InFrame())
  {
    // This frame's pixels to the candidates behind; then a candidate that did not wait before
    // drawing takes its test now, as next frame's guess.
    if (internals.HiddenSkip)
    {
      internals.Hidden.SendNothing();
    }
    else
    {
      internals.Hidden.SendCoverage(internals.Image.Color.data(), internals.Image.Width);
    }
    const bool waited = internals.HiddenGuess && internals.Hidden.IsCandidate();
    const bool hidden = internals.Hidden.Test();
    internals.Capture.HiddenLate = waited && !hidden ? 1 : 0;
    internals.Capture.HiddenWaitSeconds = internals.Hidden.WaitSeconds();
    internals.Capture.HiddenBytes = internals.Hidden.BytesSent();
    internals.HiddenGuess = hidden;
  }
  const bool ok =
    this->Composite(paraviz::ViewpointOf(this->Renderer->GetActiveCamera()), renderSeconds);
  internals.Hidden.End();
  if (ok && this->ParallelController->GetLocalProcessId() != this->RootProcessId)
  {
    // Off the root the sub-image holds a partial composite: a write-back recaptures the
    // rank's own rendering instead.
    this->Image.MarkInValid();
  }
}

//------------------------------------------------------------------------------
bool vtkParaVizImageCompositor::Composite(const paraviz::Viewpoint& viewpoint, double renderSeconds,
                                          vtkRenderer* scene)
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
  internals.EnsureInUse(size);

  // One record for the frame: the capture's fields (CaptureFrame's, none otherwise), the render
  // time and the data's ghost statistics here, then the core's own fields in Composite.
  paraviz::FrameStats stats = internals.Capture;
  internals.Capture.Reset();
  stats.RenderSeconds = renderSeconds;
  const paraviz::GhostStatistics ghosts = paraviz::GhostStatisticsOf(this->Renderer);
  stats.GhostAtoms = ghosts.Atoms;
  stats.GhostExchangeSeconds = ghosts.ExchangeSeconds;
  stats.Atoms = ghosts.Points > ghosts.Atoms ? ghosts.Points - ghosts.Atoms : 0;
  stats.SpheresDrawn = paraviz::SpheresDrawnSince(this->Renderer, internals.RenderStamp);
  if (this->BarrierBeforeCompositing)
  {
    const double t0 = MPI_Wtime();
    // Who is done sleeps (the others may share its core); the root, whose rendering is
    // usually the slowest, passes as soon as the last message is there.
    paraviz::SleepyRootBarrier(comm, this->RootProcessId);
    stats.WaitSeconds = MPI_Wtime() - t0;
  }
  internals.Layout.Root = this->RootProcessId;
  internals.Layout.Exchange = static_cast<paraviz::CompositeExchange>(this->Exchange);
  internals.Layout.OcclusionMasks = this->OcclusionMasks;
  const paraviz::CompositeMode mode = this->ChooseFrameMode(scene ? scene : this->Renderer);
  std::string error;
  if (!paraviz::Composite(mode, comm, internals.InUse.Boxes, internals.Layout, viewpoint,
                          internals.Image, stats, &error))
  {
    if (!internals.ErrorReported)
    {
      vtkErrorMacro("ParaViz compositing failed: " << error);
      internals.ErrorReported = true;
    }
    return false;
  }
  const double statisticsStart = MPI_Wtime();
  const paraviz::GlobalFrameStats global =
    paraviz::ReduceFrameStats(comm, stats, internals.Layout.Root);
  ++this->FrameCount;

  LogFrame(mode, stats);
  internals.Local = LocalStatistics(this->FrameCount, mode, rank, stats);
  if (rank == internals.Layout.Root)
  {
    internals.Global =
      GlobalStatistics(this->FrameCount, mode, internals.Image, internals.InUse, global, viewpoint);
    if (mode != internals.Mode)
    {
      internals.Global.Add(paraviz::Statistic::Requested,
                           paraviz::CompositeModeName(internals.Mode));
    }
    internals.Global.Add(paraviz::Statistic::StatisticsSeconds, MPI_Wtime() - statisticsStart);
    vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_FRAME: %s",
             internals.Global.str().c_str());
  }
  internals.CompositeEnd = MPI_Wtime();
  internals.ViewFramePending = true;
  return true;
}

//------------------------------------------------------------------------------
paraviz::CompositeMode vtkParaVizImageCompositor::ChooseFrameMode(vtkRenderer* scene)
{
  vtkInternals& internals = *this->Internals;
  MPI_Comm comm = internals.GetComm(this->ParallelController);
  int translucent = paraviz::DrawsTranslucentGeometry(scene) ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &translucent, 1, MPI_INT, MPI_MAX, comm);
  const bool ordered = paraviz::layout::OrdersByVisibility(internals.InUse);
  internals.Image.Blend = translucent != 0;
  const bool root = this->ParallelController->GetLocalProcessId() == this->RootProcessId;
  if (!ordered && translucent && !internals.WarnedBlendUnordered)
  {
    internals.WarnedBlendUnordered = true;
    if (root)
    {
      vtkWarningMacro("Translucent geometry on data without a spatial decomposition: no "
                      "compositor can order the ranks' layers without moving the data, so they "
                      "are blended in rank order (colours are approximate where the ranks' "
                      "images overlap). Partition the data (ParaViz Partition) to blend it "
                      "exactly.");
    }
  }
  else if (!ordered && !translucent && internals.Mode == paraviz::CompositeMode::ParaViz &&
           !internals.ErrorReported)
  {
    vtkErrorMacro("ParaViz compositing without a spatial decomposition: the image may be "
                  "wrong. Use the ZBuffer or IceT compositor for this data.");
    internals.ErrorReported = true;
  }
  if (internals.Image.Blend && internals.Mode == paraviz::CompositeMode::ZBuffer)
  {
    if (!internals.WarnedBlendInZBuffer && root)
    {
      vtkWarningMacro("The ZBuffer compositor cannot blend translucent geometry (one depth per "
                      "pixel does not order the layers behind it): translucent frames are "
                      "composited by the ParaViz compositor, in visibility order.");
    }
    internals.WarnedBlendInZBuffer = true;
    return paraviz::CompositeMode::ParaViz;
  }
  return internals.Mode;
}

//------------------------------------------------------------------------------
void vtkParaVizImageCompositor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CompositeMode: " << paraviz::CompositeModeName(this->Internals->Mode) << endl;
  os << indent << "BarrierBeforeCompositing: " << this->BarrierBeforeCompositing << endl;
  os << indent << "Exchange: " << this->Exchange << endl;
  os << indent << "OcclusionMasks: " << this->OcclusionMasks << endl;
  os << indent << "ReadDrawnRectangleOnly: " << this->ReadDrawnRectangleOnly << endl;
  os << indent << "SkipHiddenBoxes: " << this->SkipHiddenBoxes << endl;
  os << indent << "PasteNonEmptyRectangleOnly: " << this->PasteNonEmptyRectangleOnly << endl;
  os << indent << "FrameCount: " << this->FrameCount << endl;
  os << indent << "LastFrameStatistics: " << this->Internals->Global.str() << endl;
}
