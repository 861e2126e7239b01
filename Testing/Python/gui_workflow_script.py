# Run inside the ParaView GUI, connected to a server (paraview --url=cs://... --script=this
# --exit): the clicks of docs/gui.md as the proxies and properties they set, nothing else (no
# paraviz package). Results go to $PARAVIZ_GUI_OUT: result.txt (key=value lines) and gui.png.
import os
import sys

out = os.environ["PARAVIZ_GUI_OUT"]
lines = []


def note(text):
    lines.append(text)
    with open(os.path.join(out, "progress.txt"), "a") as f:
        f.write(text + "\n")


try:
    sys.path.insert(0, os.environ["PARAVIZ_TESTING_DIR"])
    from paraview import simple, servermanager
    import gui_testing as G
    note("connected_remote=%s" % servermanager.ActiveConnection.IsRemote())
    # Edit > Settings > Render View > Remote Render Threshold: 0 (render on the server).
    simple.GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0
    G.load_plugin(simple, os.path.join(os.environ["PARAVIZ_PLUGIN_DIR"], "ParaViz.so"))
    note("step=plugin")
    # File > Open, TypeElements, Apply: shown in the initial Render View.
    reader = G.open_alumina(simple)
    old = simple.GetActiveView()
    simple.Show(reader, old)
    simple.Render(old)
    note("reader=%s" % reader.GetXMLName())
    # The view frame's "Convert To..." > ParaViz Render View: the old view goes, a new one takes
    # its cell of the layout, and the reader's eye icon shows it there.
    layout = simple.GetLayout(old)
    cell = layout.GetViewLocation(old)
    simple.Delete(old)
    view = simple.CreateView("ParaVizRenderView")
    layout.AssignView(cell, view)
    simple.SetActiveView(view)
    note("view=%s" % view.GetXMLName())
    rep = G.style_and_save(simple, reader, view, os.path.join(out, "gui.png"))
    note("representation=%s" % rep.Representation.GetData())
    note("radius_array=%s" % rep.SphereRadiusArray.GetData())
    note("color_array=%s" % rep.ColorArrayName[1])
    note("frame_statistics=%s" % " ".join(view.FrameStatistics.split("\n")))
    note("status=OK")
except Exception as e:  # noqa: BLE001 - reported to the runner
    import traceback
    note("status=ERROR %s" % e)
    note(traceback.format_exc().replace("\n", " | "))
with open(os.path.join(out, "result.txt"), "w") as f:
    f.write("\n".join(lines) + "\n")
