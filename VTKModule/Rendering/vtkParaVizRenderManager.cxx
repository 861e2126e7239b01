#include "vtkParaVizRenderManager.h"

#include "vtkParaVizLayout.h"
#include "vtkParaVizMPIUtilities.h"
#include "vtkParaVizSynchronizedRenderers.h"

#include <vtkCamera.h>
#include <vtkDataObject.h>
#include <vtkFloatArray.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTimerLog.h>
#include <vtkUnsignedCharArray.h>

#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkParaVizRenderManager);

//------------------------------------------------------------------------------
vtkParaVizRenderManager::vtkParaVizRenderManager()
{
  this->UseRGBA = 1;
  this->Compositor = vtkParaVizSynchronizedRenderers::New();
  this->Compositor->AutomaticEventHandlingOff(); // driven from PostRenderProcessing
  this->Compositor->BarrierBeforeCompositingOn();
  this->DepthData = vtkFloatArray::New();
}

//------------------------------------------------------------------------------
vtkParaVizRenderManager::~vtkParaVizRenderManager()
{
  this->Compositor->SetRenderer(nullptr);
  this->Compositor->Delete();
  this->DepthData->Delete();
}

//------------------------------------------------------------------------------
int vtkParaVizRenderManager::ApplyPiece(const void* p)
{
  const auto& piece = *static_cast<const paraviz::layout::LocalPiece*>(p);
  if (!this->Controller)
  {
    vtkErrorMacro("SetController() first.");
    return 0;
  }
  MPI_Comm comm = paraviz::mpiutil::ControllerComm(this->Controller);
  if (comm == MPI_COMM_NULL)
  {
    vtkErrorMacro("vtkParaVizRenderManager needs a vtkMPIController.");
    return 0;
  }
  const paraviz::layout::Result r = paraviz::layout::Resolve(comm, piece);
  if (r.Valid)
  {
    std::ostringstream s;
    s << paraviz::layout::SourceName(r.From) << " " << r.Boxes.GetDims()[0] << "x"
      << r.Boxes.GetDims()[1] << "x" << r.Boxes.GetDims()[2];
    this->PartitionStatus = s.str();
    this->Compositor->SetLayout(r);
    return 1;
  }
  this->PartitionStatus = "invalid: " + r.Reason;
  int size = 1;
  MPI_Comm_size(comm, &size);
  this->Compositor->SetLayout(paraviz::layout::Trivial(size));
  return 0;
}

//------------------------------------------------------------------------------
int vtkParaVizRenderManager::SetDecompositionFromData(vtkDataObject* data)
{
  std::vector<vtkDataObject*> list;
  if (data)
  {
    list.push_back(data);
  }
  const paraviz::layout::LocalPiece piece = paraviz::layout::Describe(list);
  return this->ApplyPiece(&piece);
}

//------------------------------------------------------------------------------
int vtkParaVizRenderManager::SetDecompositionFromLocalBounds(const double bounds[6])
{
  paraviz::layout::LocalPiece piece;
  piece.HasData = bounds[0] <= bounds[1] && bounds[2] <= bounds[3] && bounds[4] <= bounds[5];
  for (int i = 0; i < 6; ++i)
  {
    piece.Bounds[i] = bounds[i];
  }
  return this->ApplyPiece(&piece);
}

//------------------------------------------------------------------------------
const char* vtkParaVizRenderManager::GetLastFrameStatistics()
{
  return this->Compositor->GetLastFrameStatistics();
}

//------------------------------------------------------------------------------
void vtkParaVizRenderManager::PreRenderProcessing()
{
  // Swap buffers after compositing, not before.
  if (this->UseBackBuffer)
  {
    this->RenderWindow->SwapBuffersOff();
  }
  this->SavedMultiSamples = this->RenderWindow->GetMultiSamples();
  this->RenderWindow->SetMultiSamples(0);
  // Render on black with alpha 0: alpha 0 marks an empty pixel for the compositor.
  if (vtkRenderer* ren = this->RenderWindow->GetRenderers()->GetFirstRenderer())
  {
    if (!this->BackgroundSaved)
    {
      ren->GetBackground(this->SavedBackground);
      this->SavedBackgroundAlpha = ren->GetBackgroundAlpha();
      this->BackgroundSaved = true;
    }
    ren->SetBackground(0, 0, 0);
    ren->SetBackgroundAlpha(0);
    if (this->Compositor->GetRenderer() != ren)
    {
      this->Compositor->SetRenderer(ren); // for the camera (visibility rank)
    }
  }
  this->Compositor->SetParallelController(this->Controller);
  this->Compositor->SetRootProcessId(this->RootProcessId);
  this->Compositor->SetMode(this->Mode);
  this->RenderStart = MPI_Wtime();
}

//------------------------------------------------------------------------------
void vtkParaVizRenderManager::PostRenderProcessing()
{
  this->RenderWindow->SetMultiSamples(this->SavedMultiSamples);
  vtkRenderer* ren = this->RenderWindow->GetRenderers()->GetFirstRenderer();
  if (ren && this->BackgroundSaved)
  {
    ren->SetBackground(this->SavedBackground);
    ren->SetBackgroundAlpha(this->SavedBackgroundAlpha);
  }
  this->BackgroundSaved = false;
  if (!this->UseCompositing || this->CheckForAbortComposite())
  {
    return;
  }
  const double renderSeconds = MPI_Wtime() - this->RenderStart;
  this->ReadReducedImage();
  const int w = this->ReducedImageSize[0];
  const int h = this->ReducedImageSize[1];
  const float* depth = nullptr;
  if (this->Mode == ZBUFFER)
  {
    this->RenderWindow->GetZbufferData(0, 0, w - 1, h - 1, this->DepthData);
    depth = this->DepthData->GetPointer(0);
  }
  this->Timer->StartTimer();
  auto* color = this->ReducedImage->GetPointer(0);
  const bool ok = this->Compositor->CompositeBuffers(color, depth, w, h, renderSeconds);
  this->Timer->StopTimer();
  this->ImageProcessingTime = this->Timer->GetElapsedTime();
  if (ok && this->Controller->GetLocalProcessId() == this->RootProcessId)
  {
    // Empty pixels get the background back.
    const unsigned char bg[3] = { static_cast<unsigned char>(this->SavedBackground[0] * 255 + 0.5),
      static_cast<unsigned char>(this->SavedBackground[1] * 255 + 0.5),
      static_cast<unsigned char>(this->SavedBackground[2] * 255 + 0.5) };
    const vtkIdType n = static_cast<vtkIdType>(w) * h;
    for (vtkIdType i = 0; i < n; ++i)
    {
      unsigned char* p = color + 4 * i;
      if (p[3] == 0)
      {
        p[0] = bg[0];
        p[1] = bg[1];
        p[2] = bg[2];
        p[3] = 255;
      }
    }
  }
  this->WriteFullImage();
  if (this->UseBackBuffer)
  {
    this->RenderWindow->SwapBuffersOn();
  }
  this->RenderWindow->Frame();
}

//------------------------------------------------------------------------------
void vtkParaVizRenderManager::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == ZBUFFER ? "ZBuffer" : "ParaViz") << endl;
  os << indent << "PartitionStatus: " << this->PartitionStatus << endl;
}
