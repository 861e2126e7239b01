# Run inside the ParaView GUI, connected to a server (paraview --url=cs://... --script=this
# --exit): the clicks of docs/gui.md as the proxies and properties they set, nothing else (no
# paraviz package). Results go to $PARAVIZ_GUI_OUT: result.txt (key=value lines) and gui.png.
import os
import sys

sys.path.insert(0, os.environ["PARAVIZ_TESTING_DIR"])
import gui_testing as G  # noqa: E402


def steps(note):
    from paraview import simple, servermanager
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
    view = G.convert_view(simple, old)
    note("view=%s" % view.GetXMLName())
    rep = G.style_and_save(simple, reader, view, os.path.join(os.environ["PARAVIZ_GUI_OUT"],
                                                              "gui.png"))
    note("representation=%s" % rep.Representation.GetData())
    note("radius_array=%s" % rep.SphereRadiusArray.GetData())
    note("color_array=%s" % rep.ColorArrayName[1])
    note("frame_statistics=%s" % " ".join(view.FrameStatistics.split("\n")))


G.run_in_gui(steps)
