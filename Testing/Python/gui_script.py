# Run inside the ParaView GUI (paraview --script=gui_script.py --exit): loads the plugin,
# creates a ParaViz Render View in the layout, selects the compositor, renders and saves an
# image. Results go to $PARAVIZ_GUI_OUT (a directory): result.txt and view.png.
import os
import sys

out = os.environ["PARAVIZ_GUI_OUT"]
lines = []
try:
    sys.path.insert(0, os.environ["PARAVIZ_PLUGIN_DIR"])
    sys.path.insert(0, os.path.dirname(os.path.abspath(os.environ["PARAVIZ_TESTING_DIR"] + "/x")))
    from paraview import simple
    import paraviz
    paraviz.LoadParaViz()
    import paraviz_testing as T
    view = paraviz.CreateParaVizRenderView()
    layout = simple.GetLayout() or simple.CreateLayout("ParaViz")
    simple.AssignViewToLayout(view=view, layout=layout)
    lines.append("default_compositor=%s" % str(view.Compositor).strip("'"))
    view.Compositor = "ZBuffer"
    lines.append("selected_compositor=%s" % str(view.Compositor).strip("'"))
    T.style_view(view, (300, 240))
    T.show_spheres(T.make_source("all_on_root", 4), view, nboxes=4)
    simple.Render(view)
    T.set_camera(view, T.CAMERAS[0])
    simple.Render(view)
    simple.SaveScreenshot(os.path.join(out, "view.png"), view, ImageResolution=[300, 240])
    lines.append("xml_name=%s" % view.GetXMLName())
    lines.append("stats=%s" % paraviz.GetFrameStatisticsString(view))
    lines.append("status=OK")
except Exception as e:  # noqa: BLE001 - reported to the runner
    import traceback
    lines.append("status=ERROR %s" % e)
    lines.append(traceback.format_exc().replace("\n", " | "))
with open(os.path.join(out, "result.txt"), "w") as f:
    f.write("\n".join(lines) + "\n")
