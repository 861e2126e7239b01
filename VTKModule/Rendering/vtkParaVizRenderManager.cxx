#include "vtkParaVizRenderManager.h"

#include "vtkParaVizCoreAdapters.h"
#include "vtkParaVizImageCompositor.h"
#include "vtkParaVizMPIUtilities.h"

#include "Compositor.h"
#include "Layout.h"
#include "SubImage.h"

#include <vtkDataObject.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTimerLog.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkParaVizRenderManager);

//------------------------------------------------------------------------------
vtkParaVizRenderManager::vtkParaVizRenderManager()
{
  this->UseRGBA = 1;
  this->ImageCompositor = vtkParaVizImageCompositor::New();
  this->ImageCompositor->AutomaticEventHandlingOff(); // driven from PostRenderProcessing
  this->ImageCompositor->BarrierBeforeCompositingOn();
}

//------------------------------------------------------------------------------
vtkParaVizRenderManager::~vtkParaVizRenderManager()
{
  this->ImageCompositor->Delete();
}

//------------------------------------------------------------------------------
void vtkParaVizRenderManager::SetCompositeMode(paraviz::CompositeMode mode)
{
  if (mode != this->ImageCompositor->GetCompositeMode())
  {
    this->ImageCompositor->SetCompositeMode(mode);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
paraviz::CompositeMode vtkParaVizRenderManager::GetCompositeMode()
{
  return this->ImageCompositor->GetCompositeMode();
}

//------------------------------------------------------------------------------
int vtkParaVizRenderManager::ResolvePartition(const paraviz::layout::LocalPiece& piece)
{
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
  const paraviz::layout::Partition partition = paraviz::layout::Resolve(comm, piece);
  this->PartitionStatus = paraviz::layout::Status(partition);
  this->ImageCompositor->SetPartition(partition);
  return partition.Valid ? 1 : 0;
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
  return this->ResolvePartition(piece);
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
  return this->ResolvePartition(piece);
}

//------------------------------------------------------------------------------
const char* vtkParaVizRenderManager::GetLastFrameStatistics()
{
  return this->ImageCompositor->GetLastFrameStatistics();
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
  }
  this->ImageCompositor->SetParallelController(this->Controller);
  this->ImageCompositor->SetRootProcessId(this->RootProcessId);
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
  this->CompositeFrame();
  this->WriteFullImage();
  if (this->UseBackBuffer)
  {
    this->RenderWindow->SwapBuffersOn();
  }
  this->RenderWindow->Frame();
}

//------------------------------------------------------------------------------
bool vtkParaVizRenderManager::CompositeFrame()
{
  const double renderSeconds = MPI_Wtime() - this->RenderStart;
  // The reduced image's pixels (the whole image without image reduction), read straight into
  // the compositor's sub-image; the depth buffer only in ZBuffer mode.
  const int w = this->ReducedImageSize[0];
  const int h = this->ReducedImageSize[1];
  paraviz::SubImage& image = this->ImageCompositor->PrepareSubImage(w, h);
  if (w > 0 && h > 0)
  {
    this->RenderWindow->GetRGBACharPixelData(0, 0, w - 1, h - 1, this->ChooseBuffer(),
                                             this->ImageCompositor->GetSubImagePixels());
    if (this->ImageCompositor->GetSubImagePixels()->GetVoidPointer(0) != image.Color.data())
    {
      vtkErrorMacro("The frame was not read into the " << w << "x" << h << " sub-image.");
      return false;
    }
    if (image.HasDepth())
    {
      this->RenderWindow->GetZbufferData(0, 0, w - 1, h - 1, image.Depth.data());
    }
  }
  vtkRenderer* ren = this->RenderWindow->GetRenderers()->GetFirstRenderer();
  this->Timer->StartTimer();
  const bool ok = this->ImageCompositor->Composite(
    paraviz::ViewpointOf(ren ? ren->GetActiveCamera() : nullptr), renderSeconds, ren);
  this->Timer->StopTimer();
  this->ImageProcessingTime = this->Timer->GetElapsedTime();
  if (!ok || this->Controller->GetLocalProcessId() != this->RootProcessId)
  {
    return ok;
  }
  // The root: the final image where ReadReducedImage() would have read the frame (the full
  // image without image reduction, which the reduced one then shares), over the background
  // (premultiplied: empty pixels become the background, opaque ones stay, translucent ones
  // blend).
  uint32_t bg = 0xff000000u;
  for (int c = 0; c < 3; ++c)
  {
    bg |= static_cast<uint32_t>(this->SavedBackground[c] * 255 + 0.5) << (8 * c);
  }
  const bool reduced = this->ImageReductionFactor > 1;
  vtkUnsignedCharArray* target = reduced ? this->ReducedImage : this->FullImage;
  target->SetNumberOfComponents(4);
  target->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  unsigned char* out = target->GetPointer(0);
  for (size_t i = 0, n = image.Color.size(); i < n; ++i)
  {
    const uint32_t px = paraviz::OverPixel(image.Color[i], bg);
    std::memcpy(out + 4 * i, &px, 4);
  }
  if (!reduced)
  {
    this->FullImageUpToDate = 1;
    this->ReducedImage->SetNumberOfComponents(4);
    this->ReducedImage->SetArray(this->FullImage->GetPointer(0), this->FullImage->GetSize(), 1);
    this->ReducedImage->SetNumberOfTuples(this->FullImage->GetNumberOfTuples());
  }
  this->ReducedImageUpToDate = 1;
  return true;
}

//------------------------------------------------------------------------------
void vtkParaVizRenderManager::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CompositeMode: " << paraviz::CompositeModeName(this->GetCompositeMode()) << endl;
  os << indent << "PartitionStatus: " << this->PartitionStatus << endl;
}
