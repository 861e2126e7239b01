#include "vtkParaVizRenderView.h"

#include "vtkPVParaVizStatisticsInformation.h"
#include "vtkParaVizLayout.h"
#include "vtkParaVizMPIUtilities.h"
#include "vtkParaVizSynchronizedRenderer.h"
#include "vtkParaVizSynchronizedRenderers.h"

#include <vtkDataObject.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPVDataRepresentation.h>
#include <vtkPVLogger.h>
#include <vtkPVSession.h>
#include <vtkProcessModule.h>
#include <vtkRenderViewBase.h>
#include <vtkRenderer.h>
#include <vtkSMProxy.h>
#include <vtkSMProxyIterator.h>
#include <vtkSMProxyManager.h>
#include <vtkSMSession.h>

#include <sstream>
#include <vector>

class vtkParaVizRenderView::vtkInternals
{
public:
  paraviz::layout::Result Layout;
  vtkTypeUInt32 ProxyID = 0;
};

vtkStandardNewMacro(vtkParaVizRenderView);

//------------------------------------------------------------------------------
vtkParaVizRenderView::vtkParaVizRenderView()
  : Internals(new vtkInternals())
{
  // vtkPVRenderView's constructor made a stock vtkPVSynchronizedRenderer (not overridable: it
  // uses vtkStandardNewMacro). Replace it by ours before anything renders.
  vtkRenderer* renderer = this->RenderView->GetRenderer();
  this->SynchronizedRenderers->SetRenderer(nullptr);
  this->SynchronizedRenderers->Delete();
  this->ParaVizRenderers = vtkParaVizSynchronizedRenderer::New();
  this->ParaVizRenderers->InitializeParaViz(this->GetSession());
  this->SynchronizedRenderers = this->ParaVizRenderers;
  this->ParaVizRenderers->SetUseParaViz(true);
  this->SynchronizedRenderers->SetRenderer(renderer);
  this->ApplyCompositor();
}

//------------------------------------------------------------------------------
vtkParaVizRenderView::~vtkParaVizRenderView()
{
  // this->SynchronizedRenderers (== ParaVizRenderers) is deleted by vtkPVRenderView.
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::SetCompositor(int compositor)
{
  if (compositor < PARAVIZ || compositor > ICET)
  {
    vtkErrorMacro("Invalid compositor " << compositor
                                        << " (0 = ParaViz, 1 = ZBuffer, 2 = IceT); ignored.");
    return;
  }
  if (this->Compositor != compositor)
  {
    this->Compositor = compositor;
    this->ApplyCompositor();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkParaVizRenderView::GetEffectiveCompositor()
{
  return this->EffectiveCompositor;
}

//------------------------------------------------------------------------------
const char* vtkParaVizRenderView::GetPartitionStatus()
{
  return this->PartitionStatus.c_str();
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::Update()
{
  this->Superclass::Update();
  // What the representations asked for (Point Gaussian asks for ordered compositing, i.e. a
  // k-d tree redistribution of the points). ApplyCompositor() turns it off.
  this->RequestedOrderedCompositing = this->NeedsOrderedCompositing;
  this->UpdatePartition();
  this->ApplyCompositor();
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::UpdatePartition()
{
  if (!this->ParaVizRenderers->GetParaVizSynchronizer())
  {
    return; // this process does not composite
  }
  vtkMultiProcessController* controller =
    vtkProcessModule::GetProcessModule()->GetGlobalController();
  MPI_Comm comm = paraviz::mpiutil::ControllerComm(controller);
  if (comm == MPI_COMM_NULL)
  {
    this->PartitionKnown = false;
    this->PartitionStatus = "invalid: no MPI communicator";
    return;
  }

  // The data of every visible representation, as this rank holds it.
  std::vector<vtkDataObject*> data;
  for (int i = 0, n = this->GetNumberOfRepresentations(); i < n; ++i)
  {
    auto* repr = vtkPVDataRepresentation::SafeDownCast(this->GetRepresentation(i));
    if (!repr || !repr->GetVisibility() || repr->GetNumberOfInputPorts() < 1 ||
      repr->GetNumberOfInputConnections(0) < 1)
    {
      continue;
    }
    data.push_back(repr->GetInputDataObject(0, 0));
  }
  // Collective: one MPI_Allgather of a few numbers per rank (plus the cuts when the data carries
  // decomposition metadata). Update() runs when the data changes, not per frame.
  this->Internals->Layout = paraviz::layout::Resolve(comm, paraviz::layout::Describe(data));
  const paraviz::layout::Result& r = this->Internals->Layout;
  this->PartitionKnown = true;
  this->PartitionValid = r.Valid;
  if (r.Valid)
  {
    std::ostringstream s;
    s << paraviz::layout::SourceName(r.From) << " " << r.Boxes.GetDims()[0] << "x"
      << r.Boxes.GetDims()[1] << "x" << r.Boxes.GetDims()[2];
    this->PartitionStatus = s.str();
    this->FallbackReason.clear();
    this->WarnedFallback = false; // warn again if it becomes invalid later
  }
  else
  {
    this->PartitionStatus = "invalid: " + r.Reason;
    this->FallbackReason = r.Reason;
  }
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "ParaViz partition: %s",
    this->PartitionStatus.c_str());
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::ApplyCompositor()
{
  vtkParaVizSynchronizedRenderers* sync = this->ParaVizRenderers->GetParaVizSynchronizer();
  int effective = this->Compositor;
  if (sync && effective == PARAVIZ && this->PartitionKnown && !this->PartitionValid)
  {
    effective = ICET;
    if (!this->WarnedFallback)
    {
      this->WarnedFallback = true;
      if (vtkProcessModule::GetProcessModule()->GetPartitionId() == 0)
      {
        vtkWarningMacro("ParaViz Render View: the visible data is not spatially partitioned "
                        "one box per rank ("
          << this->FallbackReason
          << "), so visibility-rank compositing cannot order it. Compositing with IceT instead; "
             "the image is correct. Partition the data with ParaViz's partition filter to use "
             "the ParaViz compositor.");
      }
    }
  }
  this->EffectiveCompositor = effective;
  if (!sync)
  {
    return; // client / data server: nothing to switch
  }
  // No data migration in any mode: the view never asks for ordered compositing, so ParaView
  // does not build a k-d tree nor redistribute the points (Point Gaussian asks for it; on this
  // ParaView 5.11 build that redistribution even loses data, see docs/plugin.md). IceT then
  // composites by depth, which is exact for the opaque spheres this view is made for.
  this->NeedsOrderedCompositing = false;
  if (effective == ICET)
  {
    this->ParaVizRenderers->SetUseParaViz(false);
    return;
  }
  sync->SetMode(effective == ZBUFFER ? vtkParaVizSynchronizedRenderers::ZBUFFER
                                     : vtkParaVizSynchronizedRenderers::PARAVIZ);
  vtkMultiProcessController* controller =
    vtkProcessModule::GetProcessModule()->GetGlobalController();
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  if (this->PartitionKnown && this->PartitionValid)
  {
    sync->SetLayout(this->Internals->Layout);
  }
  else
  {
    sync->SetLayout(paraviz::layout::Trivial(ranks));
  }
  this->ParaVizRenderers->SetUseParaViz(true);
}

//------------------------------------------------------------------------------
const char* vtkParaVizRenderView::GetLocalFrameStatistics()
{
  vtkParaVizSynchronizedRenderers* sync = this->ParaVizRenderers->GetParaVizSynchronizer();
  std::ostringstream s;
  if (!sync)
  {
    s << "compositor=none";
  }
  else if (!this->ParaVizRenderers->GetUseParaViz())
  {
    s << "compositor=IceT requested="
      << (this->Compositor == PARAVIZ ? "ParaViz"
                                      : (this->Compositor == ZBUFFER ? "ZBuffer" : "IceT"))
      << " partition=" << (this->PartitionValid ? "valid" : "invalid");
    if (!this->FallbackReason.empty())
    {
      s << " reason=" << this->FallbackReason;
    }
  }
  else
  {
    s << sync->GetLastFrameStatistics();
  }
  this->Statistics = s.str();
  return this->Statistics.c_str();
}

//------------------------------------------------------------------------------
const char* vtkParaVizRenderView::GetLastFrameStatistics()
{
  vtkPVSession* session = this->GetSession();
  if (vtkProcessModule::GetProcessType() == vtkProcessModule::PROCESS_CLIENT && session &&
    session->GetController(vtkPVSession::RENDER_SERVER_ROOT))
  {
    // Client-server: the numbers are on the render-server root.
    auto* smSession = vtkSMSession::SafeDownCast(session);
    if (smSession && this->Internals->ProxyID == 0)
    {
      vtkNew<vtkSMProxyIterator> iter;
      iter->SetSessionProxyManager(smSession->GetSessionProxyManager());
      iter->SetModeToOneGroup();
      for (iter->Begin("views"); !iter->IsAtEnd(); iter->Next())
      {
        vtkSMProxy* proxy = iter->GetProxy();
        if (proxy && proxy->GetClientSideObject() == this)
        {
          this->Internals->ProxyID = proxy->GetGlobalID();
          break;
        }
      }
    }
    if (smSession && this->Internals->ProxyID != 0)
    {
      vtkNew<vtkPVParaVizStatisticsInformation> info;
      smSession->GatherInformation(
        vtkPVSession::RENDER_SERVER_ROOT, info, this->Internals->ProxyID);
      this->Statistics = info->GetStatistics();
      return this->Statistics.c_str();
    }
    this->Statistics = "compositor=unknown (view proxy not found)";
    return this->Statistics.c_str();
  }
  return this->GetLocalFrameStatistics();
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Compositor: " << this->Compositor << endl;
  os << indent << "EffectiveCompositor: " << this->EffectiveCompositor << endl;
  os << indent << "PartitionStatus: " << this->PartitionStatus << endl;
}
