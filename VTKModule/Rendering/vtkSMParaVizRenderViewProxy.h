/**
 * @class   vtkSMParaVizRenderViewProxy
 * @brief   Server-manager proxy of the ParaViz Render View: publishes each frame's record.
 *
 * The view's proxy class (the `ParaVizRenderViewProxy` element of Plugin/ParaVizViews.xml). After
 * every render (PostRender, on the process that holds the proxies: the client, the pvbatch root)
 * it takes the record of the frame from the process that composited it (FrameRecordOfLastRender())
 * and
 * - on a client connected to a server, hands it to the client-side view, whose
 *   LastFrameStatistics then reports it (vtkParaVizRenderView::SetRemoteFrameRecord);
 * - sets the FrameStatistics property (the read-only text of the view's Properties panel) to its
 *   pairs one a line (paraviz::FrameRecord::Lines), without marking the proxy modified: the next
 *   property push (Python's camera change) would otherwise mark the view dirty, and the next
 *   render would first run a view Update on every rank (the representations' update pass and
 *   its collectives), every frame.
 * The view class itself does no server-manager work.
 */
#ifndef vtkSMParaVizRenderViewProxy_h
#define vtkSMParaVizRenderViewProxy_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkSMRenderViewProxy.h"

class PARAVIZRENDERING_EXPORT vtkSMParaVizRenderViewProxy : public vtkSMRenderViewProxy
{
public:
  static vtkSMParaVizRenderViewProxy* New();
  vtkTypeMacro(vtkSMParaVizRenderViewProxy, vtkSMRenderViewProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkSMParaVizRenderViewProxy();
  ~vtkSMParaVizRenderViewProxy() override;

  /// Publishes the frame's record (see the class comment), then what the superclass does.
  void PostRender(bool interactive) override;

private:
  vtkSMParaVizRenderViewProxy(const vtkSMParaVizRenderViewProxy&) = delete;
  void operator=(const vtkSMParaVizRenderViewProxy&) = delete;
};

#endif
