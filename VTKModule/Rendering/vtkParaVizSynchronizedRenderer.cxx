#include "vtkParaVizSynchronizedRenderer.h"

#include "vtkParaVizImageCompositor.h"

#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderer.h>
#include <vtkPVServerInformation.h>
#include <vtkPVSession.h>
#include <vtkProcessModule.h>

vtkStandardNewMacro(vtkParaVizSynchronizedRenderer);

//------------------------------------------------------------------------------
vtkParaVizSynchronizedRenderer::vtkParaVizSynchronizedRenderer() = default;

//------------------------------------------------------------------------------
vtkParaVizSynchronizedRenderer::~vtkParaVizSynchronizedRenderer()
{
  // The base class destructor detaches and deletes ParallelSynchronizer (it holds one reference
  // to the active one); the smart pointers release theirs.
  this->SetRenderer(nullptr);
  if (this->ImageCompositor)
  {
    this->ImageCompositor->SetRenderer(nullptr);
  }
  if (this->DefaultSynchronizer)
  {
    this->DefaultSynchronizer->SetRenderer(nullptr);
  }
}

//------------------------------------------------------------------------------
void vtkParaVizSynchronizedRenderer::InitializeParaViz(vtkPVSession* session)
{
  // ParaView's own choice first (IceT when there are several ranks), untouched.
  this->DisableIceT = false;
  this->Initialize(session);
  this->DefaultSynchronizer = this->ParallelSynchronizer;

  vtkProcessModule* pm = vtkProcessModule::GetProcessModule();
  const auto type = vtkProcessModule::GetProcessType();
  if (type != vtkProcessModule::PROCESS_SERVER && type != vtkProcessModule::PROCESS_BATCH &&
      type != vtkProcessModule::PROCESS_RENDER_SERVER)
  {
    return; // the client and the data server do not composite
  }
  auto* info = session->GetServerInformation();
  if (info && (info->GetIsInTileDisplay() || info->GetIsInCave()))
  {
    return; // tile display and CAVE keep ParaView's synchronizers
  }

  auto* sync = vtkParaVizImageCompositor::New();
  this->ImageCompositor.TakeReference(sync);
  sync->SetParallelController(pm->GetGlobalController());
  sync->SetRootProcessId(0);
  sync->FixBackgroundOn(); // black, alpha 0: alpha 0 marks an empty pixel
  if (this->DefaultSynchronizer)
  {
    sync->SetWriteBackImages(this->DefaultSynchronizer->GetWriteBackImages());
    sync->SetAutomaticEventHandling(this->DefaultSynchronizer->GetAutomaticEventHandling());
    sync->SetParallelRendering(this->DefaultSynchronizer->GetParallelRendering());
  }
  else
  {
    // One rank: ParaView creates no parallel synchronizer; ours composites over one rank so
    // that the same code path (and statistics) serve every rank count.
    sync->SetWriteBackImages(type == vtkProcessModule::PROCESS_BATCH && pm->GetPartitionId() == 0);
    sync->SetAutomaticEventHandling(this->CSSynchronizer == nullptr);
  }
  sync->SetImageReductionFactor(this->ImageReductionFactor);
}

//------------------------------------------------------------------------------
vtkParaVizImageCompositor* vtkParaVizSynchronizedRenderer::GetImageCompositor()
{
  return this->ImageCompositor;
}

//------------------------------------------------------------------------------
vtkSynchronizedRenderers* vtkParaVizSynchronizedRenderer::GetDefaultSynchronizer()
{
  return this->DefaultSynchronizer;
}

//------------------------------------------------------------------------------
void vtkParaVizSynchronizedRenderer::SetUseParaViz(bool use)
{
  if (use && !this->ImageCompositor)
  {
    use = false; // nothing to composite on this process
  }
  vtkSynchronizedRenderers* target = use
    ? static_cast<vtkSynchronizedRenderers*>(this->ImageCompositor)
    : this->DefaultSynchronizer.GetPointer();
  this->UseParaViz = use;
  if (target == this->ParallelSynchronizer)
  {
    return;
  }
  vtkOpenGLRenderer* renderer = this->Renderer;
  if (this->ParallelSynchronizer)
  {
    this->ParallelSynchronizer->SetRenderer(nullptr);
    this->ParallelSynchronizer->UnRegister(this);
  }
  this->ParallelSynchronizer = target;
  if (target)
  {
    target->Register(this);
    target->SetImageReductionFactor(this->ImageReductionFactor);
    target->SetParallelRendering(this->Enabled);
    target->SetRenderer(renderer);
  }
  if (this->CSSynchronizer)
  {
    this->CSSynchronizer->SetCaptureDelegate(target);
  }
  // Re-install the render passes for the active synchronizer (IceT installs its own camera pass
  // in SetRenderer; ours uses the default ParaView passes) and the IceT-only settings.
  this->SetupPasses();
  this->SetDataReplicatedOnAllProcesses(this->DataReplicatedOnAllProcesses);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkParaVizSynchronizedRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseParaViz: " << this->UseParaViz << endl;
  os << indent << "ImageCompositor: " << this->ImageCompositor.GetPointer() << endl;
  os << indent << "DefaultSynchronizer: " << this->DefaultSynchronizer.GetPointer() << endl;
}
