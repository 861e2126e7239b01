// ParaViz: what vtkParaVizImageCompositor's two source files share (private to the module):
// its internal state and the scissored FXAA filter of the paste
// (vtkParaVizImageCompositor.cxx: capture, compositing, statistics;
// vtkParaVizImageCompositorPaste.cxx: the root's paste of the final image).
#ifndef vtkParaVizImageCompositorInternals_h
#define vtkParaVizImageCompositorInternals_h

#include "vtkParaVizCoreAdapters.h" // paraviz::PixelRectangle
#include "vtkParaVizImageCompositor.h"
#include "vtkParaVizMPIUtilities.h"

#include "Compositor.h"
#include "FrameStats.h"
#include "HiddenBoxes.h"
#include "Layout.h"
#include "SubImage.h"

#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkOpenGLFXAAFilter.h>
#include <vtkSmartPointer.h>
#include <vtkTimeStamp.h>
#include <vtkUnsignedCharArray.h>

#include <mpi.h>

#include <string>
#include <vector>

class vtkOpenGLRenderer;
class vtkParaVizFrustumCuller;

/// vtkOpenGLFXAAFilter::Execute once for several scissor boxes: the viewport is copied once
/// (the same texture and texture coordinates for every box), then the filter's quad is drawn
/// under each box. Without the filter's GPU timer queries (only its benchmark output uses them).
class vtkParaVizFXAAFilter : public vtkOpenGLFXAAFilter
{
public:
  static vtkParaVizFXAAFilter* New();
  vtkTypeMacro(vtkParaVizFXAAFilter, vtkOpenGLFXAAFilter);

  /// `scissor(i)` sets the i-th box, i < boxes.
  template <typename Scissor>
  void ExecuteInBoxes(vtkOpenGLRenderer* renderer, size_t boxes, Scissor scissor)
  {
    this->Renderer = renderer;
    this->Prepare();
    this->LoadInput();
    for (size_t i = 0; i < boxes; ++i)
    {
      scissor(i);
      this->ApplyFilter();
    }
    this->Finalize();
    this->Renderer = nullptr;
  }

protected:
  vtkParaVizFXAAFilter() = default;
  ~vtkParaVizFXAAFilter() override = default;

private:
  vtkParaVizFXAAFilter(const vtkParaVizFXAAFilter&) = delete;
  void operator=(const vtkParaVizFXAAFilter&) = delete;
};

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
  /// What ReadRectangle reads into: the rectangle's rows in Image.Color (not owned) when they
  /// are whole rows, otherwise its own buffer (kept between frames).
  vtkNew<vtkUnsignedCharArray> RectanglePixels;
  MPI_Comm Comm = MPI_COMM_NULL;
  vtkMultiProcessController* CommOf = nullptr;
  /// The last frame's record: the reduced numbers on the root (each stage of the frame sets
  /// its own keys), this rank's own numbers; and their text, written when asked for.
  paraviz::FrameRecord Global;
  paraviz::FrameRecord Local;
  std::string GlobalText;
  std::string LocalText;
  bool ErrorReported = false;
  /// The translucent-frame warnings (ZBuffer mode; no visibility order), each given once.
  bool WarnedBlendInZBuffer = false;
  bool WarnedBlendUnordered = false;
  /// CaptureFrame's numbers for the next Composite (CaptureSeconds, PixelsRead, Culled,
  /// Rendered).
  paraviz::FrameStats Capture;
  /// When the last Composite returned (MPI_Wtime; 0 when it failed).
  double CompositeEnd = 0;
  /// Takes the props of a frame with nothing in view off the draw list (SetRenderer installs it).
  vtkSmartPointer<vtkParaVizFrustumCuller> Culler;
  /// When the root's paste ended (MPI_Wtime; 0 before the first frame).
  double PasteEnd = 0;
  /// A frame was composited since the last FinishViewFrame (the same on every rank).
  bool ViewFramePending = false;
  /// Pixels the root's last paste drew (-1: no paste this frame).
  long long PixelsPasted = -1;
  /// The renderer's FXAA setting at the start of the frame (the base class turns it off while
  /// rendering and keeps its own copy private), and the filter of the scissored paste.
  bool UseFXAA = false;
  vtkSmartPointer<vtkParaVizFXAAFilter> FXAAFilter;
  std::vector<paraviz::PixelRectangle> Bands; ///< the paste's FXAA boxes (kept between frames)
  /// Taken when the frame's rendering started (the sphere mappers that drew after it count).
  vtkTimeStamp RenderStamp;
  /// The hidden-box test of the frame (SetSkipHiddenBoxes): begun in HandleStartRender, ended
  /// after the composite.
  paraviz::HiddenBoxTest Hidden;
  /// The guess: the test hid this rank last frame, so this frame it waits for the test before
  /// drawing.
  bool HiddenGuess = false;
  /// This frame the test hid this rank before it drew: it draws and reads back nothing.
  bool HiddenSkip = false;
  /// Seconds this frame waited for the test before drawing (left out of render_s).
  double HiddenWaitBeforeDrawing = 0;

  /// InUse, resolved from Requested for `ranks` ranks when stale.
  void EnsureInUse(int ranks)
  {
    if (this->InUseStale || static_cast<int>(this->InUse.BoxOfRank.size()) != ranks)
    {
      // The compositing fallback, decided in one place: the owner's partition when it fits,
      // otherwise the trivial one (right for ZBuffer, unordered for ParaViz).
      this->InUse = paraviz::layout::ForCompositing(this->Requested, ranks);
      this->Layout.BoxOfRank = this->InUse.BoxOfRank;
      this->InUseStale = false;
    }
  }

  ~vtkInternals()
  {
    this->Pixels->Initialize(); // forget Image.Color before it goes
    this->RectanglePixels->Initialize();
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

#endif
