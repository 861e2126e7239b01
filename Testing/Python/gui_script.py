# Run inside the ParaView GUI (paraview --script=gui_script.py --exit): loads the plugin,
# creates a ParaViz Render View in the layout, selects the compositor, renders and saves an
# image. Results go to $PARAVIZ_GUI_OUT (a directory): result.txt and view.png.
import os
import sys

out = os.environ["PARAVIZ_GUI_OUT"]
sys.path.insert(0, os.environ["PARAVIZ_PLUGIN_DIR"])
sys.path.insert(0, os.path.dirname(os.path.abspath(os.environ["PARAVIZ_TESTING_DIR"] + "/x")))
import gui_testing  # noqa: E402


def steps(note):
    from paraview import simple
    import paraviz
    note("step=import")
    paraviz.LoadParaViz()
    note("step=loaded")
    import paraviz_testing as T
    # Replace the GUI's initial Render View by a ParaViz Render View in the same layout cell.
    old = simple.GetActiveView()
    layout = simple.GetLayout(old) if old else None
    note("step=layout %s" % (layout is not None))
    cell = layout.GetViewLocation(old) if layout else -1
    if old:
        simple.Delete(old)
    note("step=deleted cell=%d" % cell)
    view = paraviz.CreateParaVizRenderView()
    note("step=created")
    if layout:
        layout.AssignView(cell, view)
    note("step=assigned")
    note("default_compositor=%s" % str(view.Compositor).strip("'"))
    view.Compositor = "ZBuffer"
    note("selected_compositor=%s" % str(view.Compositor).strip("'"))
    T.style_view(view, (300, 240))
    T.show_spheres(T.make_source("all_on_root", 4), view, nboxes=4)
    note("step=shown")
    simple.Render(view)
    note("step=rendered")
    T.set_camera(view, T.CAMERAS[0])
    simple.Render(view)
    simple.SaveScreenshot(os.path.join(out, "view.png"), view, ImageResolution=[300, 240])
    note("xml_name=%s" % view.GetXMLName())
    note("stats=%s" % paraviz.GetFrameStatisticsString(view))


gui_testing.run_in_gui(steps)
