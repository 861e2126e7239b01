"""No-migration test, run with `pvbatch --symmetric` so that every rank runs this script and
can look at its own objects.

Each rank generates only its box of atoms (Point Gaussian, which asks ParaView for ordered
compositing, i.e. a k-d tree redistribution). After rendering, the number of points the view
actually delivers to the rank's mapper (the delivery manager's producer for the representation,
which is the redistributed data when ParaView redistributes) must equal the number of points the
source produced on that rank, for the ParaViz and ZBuffer compositors and for IceT in this view.
Control: the stock Render View does redistribute on this build (its delivered counts differ on
some rank); if it did not, this probe would prove nothing, so the test fails then too.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402

T.setup_paths()
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402
from vtkmodules.vtkParallelCore import vtkMultiProcessController  # noqa: E402

controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
N = controller.GetNumberOfProcesses()

paraviz.LoadParaViz()
src = T.make_source("partitioned", N)
src.UpdatePipeline()
produced = src.GetClientSideObject().GetOutputDataObject(0).GetNumberOfPoints()


def delivered_points(view, rep):
    """Points delivered for rendering on this rank (after any redistribution)."""
    vrep = rep.GetClientSideObject()
    sub = vrep.GetActiveRepresentation() if hasattr(vrep, "GetActiveRepresentation") else vrep
    dm = view.GetClientSideObject().GetDeliveryManager()
    out = dm.GetProducer(sub, False, 0)
    data = out.GetProducer().GetOutputDataObject(out.GetIndex())
    return data.GetNumberOfPoints() if data is not None else 0


failures = []
changed_stock = 0
for name in ("stock",) + paraviz.COMPOSITORS:
    if name == "stock":
        view = simple.CreateView("RenderView")
    else:
        view = paraviz.CreateParaVizRenderView(Compositor=name)
    T.style_view(view)
    rep = T.show_spheres(src, view, nboxes=N)
    simple.Render(view)
    T.set_camera(view, T.CAMERAS[0])
    simple.Render(view)
    after_source = src.GetClientSideObject().GetOutputDataObject(0).GetNumberOfPoints()
    got = delivered_points(view, rep)
    print("rank=%d view=%s produced=%d delivered=%d source_after=%d"
          % (rank, name, produced, got, after_source))
    if name == "stock":
        changed_stock = 1 if got != produced else 0
        continue
    if got != produced or after_source != produced:
        failures.append("%s: rank %d renders %d points, produced %d" % (name, rank, got, produced))

# Was the stock view's redistribution visible on any rank?
from vtkmodules.vtkCommonCore import vtkIntArray  # noqa: E402
send = vtkIntArray()
send.InsertNextValue(changed_stock)
recv = vtkIntArray()
controller.AllReduce(send, recv, 2)  # MAX_OP
if recv.GetValue(0) == 0 and N > 1:
    failures.append("control: the stock Render View did not redistribute either; probe unproven")
if failures:
    print("FAILED on rank %d:\n  " % rank + "\n  ".join(failures))
    sys.exit(1)
print("OK rank=%d" % rank)
