#include "vtkParaVizSynchronizedRenderers.h"

#include "vtkParaVizLayout.h"
#include "vtkParaVizMPIUtilities.h"

#include "Compositor.h"
#include "FrameStats.h"
#include "SubImage.h"

#include <vtkCamera.h>
#include <vtkLogger.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderer.h>
#include <vtkPVLogger.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <sstream>
#include <vector>

class vtkParaVizSynchronizedRenderers::vtkInternals
{
public:
  paraviz::layout::Result Layout;
  bool HasLayout = false;
  MPI_Comm Comm = MPI_COMM_NULL;
  vtkMultiProcessController* CommOf = nullptr;
  std::string GlobalStats;
  std::string LocalStats;
  bool ErrorReported = false;
  std::vector<float> Depth;

  ~vtkInternals() { this->FreeComm(); }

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

vtkStandardNewMacro(vtkParaVizSynchronizedRenderers);

//------------------------------------------------------------------------------
vtkParaVizSynchronizedRenderers::vtkParaVizSynchronizedRenderers()
  : Internals(new vtkInternals())
{
}

//------------------------------------------------------------------------------
vtkParaVizSynchronizedRenderers::~vtkParaVizSynchronizedRenderers()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkParaVizSynchronizedRenderers::SetLayout(const paraviz::layout::Result& layout)
{
  this->Internals->Layout = layout;
  this->Internals->HasLayout = layout.Valid;
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkParaVizSynchronizedRenderers::HasLayout() const
{
  return this->Internals->HasLayout;
}

//------------------------------------------------------------------------------
const char* vtkParaVizSynchronizedRenderers::GetLastFrameStatistics()
{
  return this->Internals->GlobalStats.c_str();
}

//------------------------------------------------------------------------------
const char* vtkParaVizSynchronizedRenderers::GetLastLocalFrameStatistics()
{
  return this->Internals->LocalStats.c_str();
}

//------------------------------------------------------------------------------
void vtkParaVizSynchronizedRenderers::HandleStartRender()
{
  this->Superclass::HandleStartRender();
  this->RenderStart = MPI_Wtime();
}

//------------------------------------------------------------------------------
void vtkParaVizSynchronizedRenderers::MasterEndRender()
{
  this->CompositeFrame();
}

//------------------------------------------------------------------------------
void vtkParaVizSynchronizedRenderers::SlaveEndRender()
{
  this->CompositeFrame();
}

//------------------------------------------------------------------------------
void vtkParaVizSynchronizedRenderers::CompositeFrame()
{
  const double renderSeconds = MPI_Wtime() - this->RenderStart;
  // Color only (glReadPixels of RGBA through the base class); the depth buffer is read only in
  // ZBuffer mode.
  vtkRawImage& image = this->CaptureRenderedImage();
  const int width = image.GetWidth();
  const int height = image.GetHeight();
  float* depth = nullptr;
  if (this->Mode == ZBUFFER && this->Renderer)
  {
    // Same pixel rectangle as vtkRawImage::Capture.
    double viewport[4];
    this->Renderer->GetViewport(viewport);
    const int* size = this->Renderer->GetVTKWindow()->GetActualSize();
    const int x0 = static_cast<int>(size[0] * viewport[0]);
    const int y0 = static_cast<int>(size[1] * viewport[1]);
    this->Internals->Depth.resize(static_cast<size_t>(width) * height);
    this->Renderer->GetRenderWindow()->GetZbufferData(
      x0, y0, x0 + width - 1, y0 + height - 1, this->Internals->Depth.data());
    depth = this->Internals->Depth.data();
  }
  auto* data = static_cast<unsigned char*>(image.GetRawPtr()->GetVoidPointer(0));
  if (this->CompositeBuffers(data, depth, width, height, renderSeconds))
  {
    image.MarkValid();
  }
}

//------------------------------------------------------------------------------
bool vtkParaVizSynchronizedRenderers::CompositeBuffers(
  unsigned char* color, const float* depth, int width, int height, double renderSeconds)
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
  if (!internals.HasLayout || static_cast<int>(internals.Layout.Layout.BoxOfRank.size()) != size)
  {
    // No partition known (e.g. the owner never set one): Z-buffer compositing needs none.
    internals.Layout = paraviz::layout::Trivial(size);
    internals.HasLayout = true;
  }
  const paraviz::CompositeMode mode =
    (this->Mode == ZBUFFER) ? paraviz::CompositeMode::ZBuffer : paraviz::CompositeMode::ParaViz;
  if (mode == paraviz::CompositeMode::ParaViz &&
    internals.Layout.From == paraviz::layout::Source::Trivial && size > 1)
  {
    if (!internals.ErrorReported)
    {
      vtkErrorMacro("ParaViz compositing without a spatial decomposition: the image may be "
                    "wrong. Use the ZBuffer or IceT compositor for this data.");
      internals.ErrorReported = true;
    }
  }

  paraviz::Viewpoint viewpoint;
  if (this->Renderer && this->Renderer->GetActiveCamera())
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    viewpoint.Parallel = camera->GetParallelProjection() != 0;
    double p[3], d[3];
    camera->GetPosition(p);
    camera->GetDirectionOfProjection(d);
    for (int a = 0; a < 3; ++a)
    {
      viewpoint.Position[a] = p[a];
      viewpoint.Direction[a] = d[a];
    }
  }

  paraviz::SubImage sub;
  sub.Resize(width, height, mode == paraviz::CompositeMode::ZBuffer);
  const size_t pixels = static_cast<size_t>(width) * height;
  if (pixels > 0)
  {
    std::memcpy(sub.Color.data(), color, pixels * 4);
    if (mode == paraviz::CompositeMode::ZBuffer)
    {
      if (!depth)
      {
        vtkErrorMacro("ZBuffer compositing needs the depth buffer.");
        return false;
      }
      std::memcpy(sub.Depth.data(), depth, pixels * sizeof(float));
    }
  }
  sub.ComputeSpan();

  double waitSeconds = 0;
  if (this->BarrierBeforeCompositing)
  {
    const double t0 = MPI_Wtime();
    MPI_Barrier(comm);
    waitSeconds = MPI_Wtime() - t0;
  }

  paraviz::CompositeLayout layout = internals.Layout.Layout;
  layout.Root = this->RootProcessId;
  paraviz::FrameStats stats;
  stats.RenderSeconds = renderSeconds;
  std::string error;
  const bool ok = paraviz::Composite(
    mode, comm, internals.Layout.Boxes, layout, viewpoint, sub, stats, &error);
  if (!ok)
  {
    if (!internals.ErrorReported)
    {
      vtkErrorMacro("ParaViz compositing failed: " << error);
      internals.ErrorReported = true;
    }
    return false;
  }
  if (rank == layout.Root && pixels > 0)
  {
    std::memcpy(color, sub.Color.data(), pixels * 4);
  }
  const paraviz::GlobalFrameStats global = paraviz::ReduceFrameStats(comm, stats, layout.Root);
  ++this->FrameCount;

  const char* modeName = paraviz::CompositeModeName(mode);
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_MODE: %s", modeName);
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_RENDER_TIME: %f", stats.RenderSeconds);
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_WAIT_TIME: %f", waitSeconds);
  vtkVLogF(
    PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_COMPOSITE_TIME: %f", stats.CompositeSeconds);
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_EXCHANGE_TIME: %f", stats.ExchangeSeconds);
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_MERGE_TIME: %f", stats.MergeSeconds);
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_BYTES_SENT: %llu",
    static_cast<unsigned long long>(stats.BytesSent));
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_BYTES_RECEIVED: %llu",
    static_cast<unsigned long long>(stats.BytesReceived));
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_MESSAGES_SENT: %llu",
    static_cast<unsigned long long>(stats.MessagesSent));
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_PIXELS_MERGED: %llu",
    static_cast<unsigned long long>(stats.PixelsMerged));
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_VISIBILITY_RANK: %d", stats.VisibilityRank);

  std::ostringstream local;
  local << "frame=" << this->FrameCount << " compositor=" << modeName << " rank=" << rank
        << " render_s=" << stats.RenderSeconds << " wait_s=" << waitSeconds
        << " composite_s=" << stats.CompositeSeconds << " exchange_s=" << stats.ExchangeSeconds
        << " merge_s=" << stats.MergeSeconds << " bytes_sent=" << stats.BytesSent
        << " bytes_received=" << stats.BytesReceived << " messages=" << stats.MessagesSent
        << " pixels_merged=" << stats.PixelsMerged << " visibility_rank=" << stats.VisibilityRank;
  internals.LocalStats = local.str();
  if (rank == layout.Root)
  {
    std::ostringstream s;
    s << "frame=" << this->FrameCount << " compositor=" << modeName << " ranks=" << size
      << " width=" << width << " height=" << height
      << " partition=" << paraviz::layout::SourceName(internals.Layout.From)
      << " render_s=" << global.RenderSecondsMax << " composite_s=" << global.CompositeSecondsMax
      << " exchange_s=" << global.ExchangeSecondsMax << " merge_s=" << global.MergeSecondsMax
      << " bytes_sent=" << global.BytesSentTotal << " bytes_received=" << global.BytesReceivedTotal
      << " messages=" << global.MessagesTotal << " pixels_merged=" << global.PixelsMergedTotal
      << " order=";
    const auto order = paraviz::layout::FrontToBack(internals.Layout, viewpoint);
    for (size_t i = 0; i < order.size(); ++i)
    {
      s << (i ? "," : "") << order[i];
    }
    internals.GlobalStats = s.str();
    vtkVLogF(
      PARAVIEW_LOG_RENDERING_VERBOSITY(), "PARAVIZ_FRAME: %s", internals.GlobalStats.c_str());
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkParaVizSynchronizedRenderers::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == ZBUFFER ? "ZBuffer" : "ParaViz") << endl;
  os << indent << "BarrierBeforeCompositing: " << this->BarrierBeforeCompositing << endl;
  os << indent << "FrameCount: " << this->FrameCount << endl;
  os << indent << "LastFrameStatistics: " << this->Internals->GlobalStats << endl;
}
