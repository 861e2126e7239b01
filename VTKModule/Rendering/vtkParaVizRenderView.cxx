#include "vtkParaVizRenderView.h"

#include "vtkParaVizCoreAdapters.h"
#include "vtkParaVizImageCompositor.h"
#include "vtkParaVizMPIUtilities.h"
#include "vtkParaVizMetadata.h"
#include "vtkParaVizSphereMapper.h"
#include "vtkParaVizSynchronizedRenderer.h"

#include "Compositor.h"
#include "FrameStats.h"
#include "Layout.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPVDataRepresentation.h>
#include <vtkPVLogger.h>
#include <vtkProcessModule.h>
#include <vtkPropCollection.h>
#include <vtkRenderViewBase.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <limits>
#include <sstream>
#include <vector>

// The Compositor property's values (Plugin/ParaVizViews.xml): the core's modes, then IceT.
static_assert(static_cast<int>(paraviz::CompositeMode::ParaViz) == 0 &&
                static_cast<int>(paraviz::CompositeMode::ZBuffer) == 1 &&
                vtkParaVizRenderView::ICET == paraviz::NumberOfCompositeModes,
              "the view's compositor values are the core's modes followed by IceT");

class vtkParaVizRenderView::vtkInternals
{
public:
  paraviz::layout::Partition Partition; ///< of the last Update (not valid before)
  /// Ghost copies summed over the ranks, the slowest ghost exchange (of the last Update): the
  /// IceT path reports them (the core's compositor reduces its own per frame).
  paraviz::GhostStatistics Ghosts;
  /// The record of the process that composited the last frame when that is not this one (a
  /// client connected to a server; set by vtkSMParaVizRenderViewProxy after every render).
  paraviz::FrameRecord Remote;
  bool HasRemote = false;
  /// The first error that a visible representation's input carries (a reader's failed step,
  /// vtkParaVizMetadata.h ReadErrorName), of the last Update; "" when none.
  std::string InputError;
};

vtkStandardNewMacro(vtkParaVizRenderView);

//------------------------------------------------------------------------------
vtkParaVizRenderView::vtkParaVizRenderView()
  : Exchange(static_cast<int>(paraviz::CompositeExchange::Auto))
  , Internals(new vtkInternals())
{
  // vtkPVRenderView's constructor made a stock vtkPVSynchronizedRenderer (not overridable: it
  // uses vtkStandardNewMacro). Replace it by ours before anything renders.
  vtkRenderer* renderer = this->RenderView->GetRenderer();
  this->SynchronizedRenderers->SetRenderer(nullptr);
  this->SynchronizedRenderers->Delete();
  this->ParaVizSynchronizedRenderer = vtkParaVizSynchronizedRenderer::New();
  this->ParaVizSynchronizedRenderer->InitializeParaViz(this->GetSession());
  this->SynchronizedRenderers = this->ParaVizSynchronizedRenderer;
  this->ParaVizSynchronizedRenderer->SetUseParaViz(true);
  this->SynchronizedRenderers->SetRenderer(renderer);
  // Exact translucency: peel until a pass finds no fragment (occlusion ratio 0).
  renderer->SetOcclusionRatio(0.0);
  this->SetMaximumNumberOfPeels(this->MaximumNumberOfPeels);
  this->ApplyCompositor();
  // After the synchronizers' own start-of-render handlers (priority 0), which bring the root's
  // camera and clipping range to every rank.
  renderer->AddObserver(vtkCommand::StartEvent, this, &vtkParaVizRenderView::ClipToVisibleSpheres,
                        -1.0f);
}

//------------------------------------------------------------------------------
vtkParaVizRenderView::~vtkParaVizRenderView()
{
  // this->SynchronizedRenderers (== ParaVizSynchronizedRenderer) is deleted by vtkPVRenderView.
  delete this->Internals;
}

//------------------------------------------------------------------------------
const char* vtkParaVizRenderView::GetCompositorName(int compositor)
{
  if (compositor >= 0 && compositor < paraviz::NumberOfCompositeModes)
  {
    return paraviz::CompositeModeName(static_cast<paraviz::CompositeMode>(compositor));
  }
  return compositor == ICET ? "IceT" : "unknown";
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::SetCompositor(int compositor)
{
  if (compositor < 0 || compositor > ICET)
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
void vtkParaVizRenderView::SetRemoteRenderingThreshold(double)
{
  this->Superclass::SetRemoteRenderingThreshold(0.0);
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::SetExchange(int exchange)
{
  if (exchange < 0 || exchange >= paraviz::NumberOfCompositeExchanges)
  {
    std::ostringstream names;
    for (int e = 0; e < paraviz::NumberOfCompositeExchanges; ++e)
    {
      names << (e ? ", " : "") << e << " = "
            << paraviz::CompositeExchangeName(static_cast<paraviz::CompositeExchange>(e));
    }
    vtkErrorMacro("Invalid exchange " << exchange << " (" << names.str() << "); ignored.");
    return;
  }
  if (this->Exchange != exchange)
  {
    this->Exchange = exchange;
    this->ApplyCompositor();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::SetOcclusionMasks(bool masks)
{
  if (this->OcclusionMasks != masks)
  {
    this->OcclusionMasks = masks;
    this->ApplyCompositor();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::SetSkipHiddenBoxes(bool skip)
{
  if (this->SkipHiddenBoxes != skip)
  {
    this->SkipHiddenBoxes = skip;
    this->ApplyCompositor();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::SetExactTranslucency(bool exact)
{
  if (this->ExactTranslucency != exact)
  {
    this->ExactTranslucency = exact;
    this->SetMaximumNumberOfPeels(this->MaximumNumberOfPeels);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::SetMaximumNumberOfPeels(int peels)
{
  this->MaximumNumberOfPeels = peels;
  this->Superclass::SetMaximumNumberOfPeels(this->ExactTranslucency ? ExactPeels : peels);
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::SetPasteNonEmptyRectangleOnly(bool paste)
{
  if (this->PasteNonEmptyRectangleOnly != paste)
  {
    this->PasteNonEmptyRectangleOnly = paste;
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
  this->Internals->InputError.clear();
  for (vtkDataObject* data : this->GetVisibleInputs())
  {
    const std::string error = paraviz::metadata::ReadText(data, paraviz::metadata::ReadErrorName);
    if (!error.empty() && this->Internals->InputError.empty())
    {
      this->Internals->InputError = error;
    }
  }
  this->UpdatePartition();
  this->UpdateTranslucency();
  this->ApplyCompositor();
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::UpdateTranslucency()
{
  MPI_Comm comm =
    paraviz::mpiutil::ControllerComm(vtkProcessModule::GetProcessModule()->GetGlobalController());
  if (!this->ParaVizSynchronizedRenderer->GetImageCompositor() || comm == MPI_COMM_NULL)
  {
    return; // this process does not composite
  }
  int translucent = paraviz::DrawsTranslucentGeometry(this->GetRenderer()) ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &translucent, 1, MPI_INT, MPI_MAX, comm);
  this->TranslucentScene = translucent != 0;
}

//------------------------------------------------------------------------------
std::vector<vtkDataObject*> vtkParaVizRenderView::GetVisibleInputs()
{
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
  return data;
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::UpdatePartition()
{
  if (!this->ParaVizSynchronizedRenderer->GetImageCompositor())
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

  const std::vector<vtkDataObject*> data = this->GetVisibleInputs();
  // Collective: one MPI_Allgather of a few numbers per rank (plus the cuts when the data carries
  // decomposition metadata). Update() runs when the data changes, not per frame.
  this->Internals->Partition = paraviz::layout::Resolve(comm, paraviz::layout::Describe(data));
  const paraviz::GhostStatistics ghosts = paraviz::GhostStatisticsOf(data);
  MPI_Allreduce(&ghosts.Atoms, &this->Internals->Ghosts.Atoms, 1, MPI_UINT64_T, MPI_SUM, comm);
  MPI_Allreduce(&ghosts.ExchangeSeconds, &this->Internals->Ghosts.ExchangeSeconds, 1, MPI_DOUBLE,
                MPI_MAX, comm);
  this->PartitionKnown = true;
  this->PartitionStatus = paraviz::layout::Status(this->Internals->Partition);
  if (this->Internals->Partition.Valid)
  {
    this->WarnedFallback = false; // warn again if it becomes invalid later
  }
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "ParaViz partition: %s",
           this->PartitionStatus.c_str());
}

//------------------------------------------------------------------------------
int vtkParaVizRenderView::ChooseCompositor()
{
  const bool paraviz = this->Compositor == static_cast<int>(paraviz::CompositeMode::ParaViz);
  const bool composites = this->ParaVizSynchronizedRenderer->GetImageCompositor() != nullptr;
  if (composites && this->PartitionKnown && this->TranslucentScene)
  {
    if (!paraviz && !this->WarnedTranslucent && this->Internals->Partition.Valid &&
        vtkProcessModule::GetProcessModule()->GetPartitionId() == 0)
    {
      vtkWarningMacro("ParaViz Render View: the " << GetCompositorName(this->Compositor)
                                                  << " compositor cannot blend translucent "
                                                     "geometry (it composites by depth, and no "
                                                     "data moves between ranks); translucent "
                                                     "scenes are composited by the ParaViz "
                                                     "compositor, in visibility order.");
    }
    this->WarnedTranslucent = this->WarnedTranslucent || !paraviz;
    return static_cast<int>(paraviz::CompositeMode::ParaViz);
  }
  if (!paraviz || !composites || !this->PartitionKnown || this->Internals->Partition.Valid)
  {
    return this->Compositor;
  }
  if (!this->WarnedFallback)
  {
    this->WarnedFallback = true;
    if (vtkProcessModule::GetProcessModule()->GetPartitionId() == 0)
    {
      vtkWarningMacro(
        "ParaViz Render View: the visible data is not spatially partitioned "
        "one box per rank ("
        << this->Internals->Partition.Reason
        << "), so visibility-rank compositing cannot order it. Compositing with IceT instead; "
           "the image is correct. Partition the data with ParaViz's partition filter to use "
           "the ParaViz compositor.");
    }
  }
  return ICET;
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::ApplyCompositor()
{
  this->EffectiveCompositor = this->ChooseCompositor();
  vtkParaVizImageCompositor* compositor = this->ParaVizSynchronizedRenderer->GetImageCompositor();
  if (!compositor)
  {
    return; // client / data server: nothing to switch
  }
  // No data migration in any mode: the view never asks for ordered compositing, so ParaView
  // does not build a k-d tree nor redistribute the points (Point Gaussian asks for it; on this
  // ParaView 5.11 build that redistribution even loses data, see docs/plugin.md). IceT then
  // composites by depth, which is exact for the opaque spheres this view is made for.
  this->NeedsOrderedCompositing = false;
  compositor->SetPasteNonEmptyRectangleOnly(this->PasteNonEmptyRectangleOnly);
  if (this->EffectiveCompositor == ICET)
  {
    this->ParaVizSynchronizedRenderer->SetUseParaViz(false);
    return;
  }
  compositor->SetCompositeMode(static_cast<paraviz::CompositeMode>(this->EffectiveCompositor));
  compositor->SetExchange(this->Exchange);
  compositor->SetOcclusionMasks(this->OcclusionMasks);
  compositor->SetSkipHiddenBoxes(this->SkipHiddenBoxes);
  // Not valid (or not known yet): the compositor falls back to the trivial partition itself.
  compositor->SetPartition(this->Internals->Partition);
  this->ParaVizSynchronizedRenderer->SetUseParaViz(true);
}

//------------------------------------------------------------------------------
paraviz::FrameRecord vtkParaVizRenderView::GetLocalFrameRecord()
{
  paraviz::FrameRecord record;
  vtkParaVizImageCompositor* compositor = this->ParaVizSynchronizedRenderer->GetImageCompositor();
  if (!compositor)
  {
    record.Add(paraviz::Statistic::Compositor, "none");
  }
  else if (!this->ParaVizSynchronizedRenderer->GetUseParaViz())
  {
    const paraviz::layout::Partition& partition = this->Internals->Partition;
    record.Add(paraviz::Statistic::Compositor, GetCompositorName(ICET))
      .Add(paraviz::Statistic::Requested, GetCompositorName(this->Compositor))
      .Add(paraviz::Statistic::Partition, partition.Valid ? "valid" : "invalid")
      .Add(paraviz::Statistic::GhostAtoms, this->Internals->Ghosts.Atoms)
      .Add(paraviz::Statistic::GhostExchangeSeconds, this->Internals->Ghosts.ExchangeSeconds);
    if (!partition.Valid && !partition.Reason.empty())
    {
      record.Add(paraviz::Statistic::Reason, partition.Reason);
    }
  }
  else
  {
    record = compositor->GetLastFrameRecord();
    if (this->EffectiveCompositor != this->Compositor && !record.Empty() &&
        !record.Has(paraviz::Statistic::Requested))
    {
      record.Add(paraviz::Statistic::Requested, GetCompositorName(this->Compositor));
    }
  }
  if (!this->Internals->InputError.empty())
  {
    record.Add(paraviz::Statistic::InputError, this->Internals->InputError);
  }
  return record;
}

//------------------------------------------------------------------------------
const char* vtkParaVizRenderView::GetLocalFrameStatistics()
{
  this->Statistics = this->GetLocalFrameRecord().str();
  return this->Statistics.c_str();
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::SetRemoteFrameRecord(const paraviz::FrameRecord& record)
{
  this->Internals->Remote = record;
  this->Internals->HasRemote = true;
}

//------------------------------------------------------------------------------
const char* vtkParaVizRenderView::GetLastFrameStatistics()
{
  if (!this->Internals->HasRemote)
  {
    return this->GetLocalFrameStatistics();
  }
  this->Statistics = this->Internals->Remote.str();
  return this->Statistics.c_str();
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::FinishFrame(double start)
{
  if (vtkParaVizImageCompositor* compositor =
        this->ParaVizSynchronizedRenderer->GetImageCompositor())
  {
    compositor->FinishViewFrame(start, MPI_Wtime());
  }
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::ClipToVisibleSpheres()
{
  // Which processes draw this frame: all ranks of a distributed render (then collective), else
  // this one alone, with all the data (pvbatch's root, the GUI's builtin session, a client).
  const bool distributed = this->InteractiveRendering && this->GetUseLODForInteractiveRender()
    ? this->GetUseDistributedRenderingForLODRender()
    : this->GetUseDistributedRenderingForRender();
  MPI_Comm comm = distributed
    ? paraviz::mpiutil::ControllerComm(vtkProcessModule::GetProcessModule()->GetGlobalController())
    : MPI_COMM_NULL;
  vtkRenderer* renderer = this->GetRenderer();
  vtkCamera* camera = renderer->GetActiveCamera();
  // xmin, -xmax, ymin, -ymax, zmin, -zmax of what this rank draws now, reduced by MPI_MIN.
  const double inf = std::numeric_limits<double>::infinity();
  double seen[6] = { inf, inf, inf, inf, inf, inf };
  const bool perspective = !camera->GetParallelProjection();
  const double* eye = camera->GetPosition();
  vtkCollectionSimpleIterator it;
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal(it);
  for (vtkProp* prop = props->GetNextProp(it); prop; prop = props->GetNextProp(it))
  {
    if (!prop->GetVisibility() || !prop->GetUseBounds())
    {
      continue;
    }
    auto* actor = vtkActor::SafeDownCast(prop);
    auto* spheres = actor ? vtkParaVizSphereMapper::SafeDownCast(actor->GetMapper()) : nullptr;
    double bounds[6];
    if (spheres && perspective && actor->GetMatrix()->IsIdentity())
    {
      if (!spheres->GetBoundsSeenFrom(eye, bounds))
      {
        continue;
      }
    }
    else if (const double* b = prop->GetBounds())
    {
      std::copy(b, b + 6, bounds);
    }
    else
    {
      continue;
    }
    if (!vtkMath::AreBoundsInitialized(bounds))
    {
      continue;
    }
    for (int a = 0; a < 6; ++a)
    {
      seen[a] = std::min(seen[a], a % 2 ? -bounds[a] : bounds[a]);
    }
  }
  if (comm != MPI_COMM_NULL)
  {
    MPI_Allreduce(MPI_IN_PLACE, seen, 6, MPI_DOUBLE, MPI_MIN, comm);
  }
  if (!(seen[0] <= -seen[1] && seen[2] <= -seen[3] && seen[4] <= -seen[5]))
  {
    return; // nothing drawn anywhere
  }
  // The range of what is drawn now replaces the view's when the view's would cut it (its near
  // plane beyond ours or its far plane before ours); otherwise the view's range stands.
  double view[2];
  camera->GetClippingRange(view);
  const double bounds[6] = { seen[0], -seen[1], seen[2], -seen[3], seen[4], -seen[5] };
  renderer->ResetCameraClippingRange(bounds);
  const double* drawn = camera->GetClippingRange();
  if (drawn[0] >= view[0] && drawn[1] <= view[1])
  {
    camera->SetClippingRange(view);
  }
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::Render(bool interactive, bool skip_rendering)
{
  this->InteractiveRendering = interactive;
  vtkParaVizImageCompositor* compositor = this->ParaVizSynchronizedRenderer->GetImageCompositor();
  const bool selecting = this->GetMakingSelection() && compositor;
  if (selecting != this->SelectionCompositing)
  {
    this->SelectionCompositing = selecting;
    if (selecting)
    {
      compositor->SetCompositeMode(paraviz::CompositeMode::ZBuffer);
      this->ParaVizSynchronizedRenderer->SetUseParaViz(true);
    }
    else
    {
      this->ApplyCompositor();
    }
  }
  this->Superclass::Render(interactive, skip_rendering);
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::StillRender()
{
  const double start = MPI_Wtime();
  this->Superclass::StillRender();
  this->FinishFrame(start);
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::InteractiveRender()
{
  const double start = MPI_Wtime();
  this->Superclass::InteractiveRender();
  this->FinishFrame(start);
}

//------------------------------------------------------------------------------
void vtkParaVizRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Compositor: " << this->Compositor << endl;
  os << indent << "EffectiveCompositor: " << this->EffectiveCompositor << endl;
  os << indent << "Exchange: " << this->Exchange << endl;
  os << indent << "OcclusionMasks: " << this->OcclusionMasks << endl;
  os << indent << "SkipHiddenBoxes: " << this->SkipHiddenBoxes << endl;
  os << indent << "PasteNonEmptyRectangleOnly: " << this->PasteNonEmptyRectangleOnly << endl;
  os << indent << "ExactTranslucency: " << this->ExactTranslucency << endl;
  os << indent << "MaximumNumberOfPeels: " << this->MaximumNumberOfPeels << endl;
  os << indent << "PartitionStatus: " << this->PartitionStatus << endl;
}
