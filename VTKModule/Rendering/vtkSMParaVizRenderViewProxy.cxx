#include "vtkSMParaVizRenderViewProxy.h"

#include "vtkPVParaVizStatisticsInformation.h"
#include "vtkParaVizRenderView.h"

#include "FrameStats.h"

#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPVSession.h>
#include <vtkProcessModule.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMSession.h>

namespace
{
/**
 * The record of the frame `view` just rendered, taken from the process that composited it: this
 * one (a builtin session, the pvbatch root) or, on a client connected to a server, the
 * render-server root (one information request). A client-server frame that the client drew
 * alone (data below the Remote Render Threshold) composited nothing: the server holds an older
 * frame, so the record says so instead. `remote` tells which case it was.
 */
paraviz::FrameRecord ParaVizFrameRecordOf(vtkSMParaVizRenderViewProxy* proxy,
                                          vtkParaVizRenderView* view, bool interactive,
                                          bool& remote)
{
  vtkSMSession* session = proxy->GetSession();
  remote = vtkProcessModule::GetProcessType() == vtkProcessModule::PROCESS_CLIENT && session &&
    session->GetController(vtkPVSession::RENDER_SERVER_ROOT);
  if (!remote)
  {
    return view->GetLocalFrameRecord();
  }
  const bool distributed = interactive && view->GetUseLODForInteractiveRender()
    ? view->GetUseDistributedRenderingForLODRender()
    : view->GetUseDistributedRenderingForRender();
  if (!distributed)
  {
    paraviz::FrameRecord record;
    record.Add(paraviz::Statistic::Compositor, "none")
      .Add(paraviz::Statistic::Reason,
           "rendered on the client: the data is below the Remote Render Threshold (set it to 0 "
           "in Settings, Render View)");
    return record;
  }
  vtkNew<vtkPVParaVizStatisticsInformation> info;
  session->GatherInformation(vtkPVSession::RENDER_SERVER_ROOT, info, proxy->GetGlobalID());
  return info->GetRecord();
}
} // namespace

vtkStandardNewMacro(vtkSMParaVizRenderViewProxy);

//------------------------------------------------------------------------------
vtkSMParaVizRenderViewProxy::vtkSMParaVizRenderViewProxy() = default;

//------------------------------------------------------------------------------
vtkSMParaVizRenderViewProxy::~vtkSMParaVizRenderViewProxy() = default;

//------------------------------------------------------------------------------
void vtkSMParaVizRenderViewProxy::PostRender(bool interactive)
{
  auto* view = vtkParaVizRenderView::SafeDownCast(this->GetClientSideObject());
  vtkSMProperty* property = this->GetProperty("FrameStatistics");
  if (view)
  {
    bool remote = false;
    const paraviz::FrameRecord record = ParaVizFrameRecordOf(this, view, interactive, remote);
    if (remote)
    {
      view->SetRemoteFrameRecord(record);
    }
    if (property)
    {
      const int saved = this->DoNotModifyProperty;
      this->DoNotModifyProperty = 1;
      vtkSMPropertyHelper(property).Set(record.Lines().c_str());
      this->DoNotModifyProperty = saved;
    }
  }
  this->Superclass::PostRender(interactive);
}

//------------------------------------------------------------------------------
void vtkSMParaVizRenderViewProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
