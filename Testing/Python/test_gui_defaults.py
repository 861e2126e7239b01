"""What a GUI user gets without choosing anything: the proxies the paraview client uses, driven
through paraview.simple with no calls beyond OpenDataFile, CreateView and Show.

usage: mpirun -np 3 pvbatch test_gui_defaults.py                      (pvbatch)
       pvpython test_gui_defaults.py --server 3 --mpiexec M [--mpiflags F] [--pvserver P]
                                                                     (client-server)
Checks:
- the alumina LAMMPS dump (reader property TypeElements "1:Al 2:O"; the reader then gives every
  atom a radius), shown in a ParaViz Render View: Representation
  'ParaViz Spheres', SphereRadiusArray 'radius', ColorArrayName ('POINTS', 'type'); in the stock
  Render View the same reader keeps ParaView's default (Surface): the hint is for the ParaViz view.
- data whose active scalars are not radii (a Calculator's 'type' on a sphere's points):
  SphereRadiusArray 'None (constant radius)', never the active scalars.
- the view's panel: Compositor and FrameStatistics are in the ParaViz property group with
  default panel visibility; FrameStatistics is a multi-line text (not information-only, which
  the panel would skip).
- client-server, with the stock Remote Render Threshold (20 MB): the ParaViz view keeps it at 0
  and renders on the server, so with no Settings click:
- after a render, FrameStatistics holds the frame's statistics one key=value per line, equal to
  LastFrameStatistics (compositor ParaViz, 3 ranks, messages > 0), and it follows the next render.
"""
import argparse
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import gui_testing as G  # noqa: E402
import paraviz_testing as T  # noqa: E402

T.setup_paths()

p = argparse.ArgumentParser()
p.add_argument("--server", type=int, default=0, help="start pvserver -np N and connect to it")
p.add_argument("--mpiexec", default="mpirun")
p.add_argument("--mpiflags", default="--oversubscribe")
p.add_argument("--pvserver", default="pvserver")
args = p.parse_args()

failures = []


def check(what, got, want):
    if hasattr(got, "GetData"):  # a paraview.servermanager property
        got = got.GetData()
    ok = got == want
    print("%-44s %-32r %s" % (what, got, "ok" if ok else "FAILED, want %r" % (want,)))
    if not ok:
        failures.append("%s: %r, want %r" % (what, got, want))


def check_panel(view):
    """Compositor and FrameStatistics: in the ParaViz group, shown by default, multi-line."""
    proxy = view.SMProxy
    groups = {}
    for i in range(proxy.GetNumberOfPropertyGroups()):
        group = proxy.GetPropertyGroup(i)
        for j in range(group.GetNumberOfProperties()):
            groups[proxy.GetPropertyName(group.GetProperty(j))] = group.GetXMLLabel()
    for name in ("Compositor", "FrameStatistics"):
        prop = proxy.GetProperty(name)
        check("%s group" % name, groups.get(name), "ParaViz")
        check("%s panel_visibility" % name, prop.GetPanelVisibility(), "default")
        check("%s information_only" % name, bool(prop.GetInformationOnly()), False)
    hints = proxy.GetProperty("FrameStatistics").GetHints()
    widget = hints.FindNestedElementByName("Widget") if hints else None
    check("FrameStatistics widget", widget.GetAttribute("type") if widget else None, "multi_line")


def check_statistics(view, paraviz, ranks, client_server):
    """FrameStatistics after a render: LastFrameStatistics one pair per line. Client-server with
    the stock Remote Render Threshold (20 MB, far above this small data set): the ParaViz view
    still renders on the server and composites (it keeps the threshold at 0)."""
    from paraview import simple
    if client_server:
        check("stock Remote Render Threshold kept at 0 by the view",
              view.GetClientSideObject().GetRemoteRenderingThreshold(), 0.0)
    simple.Render(view)
    text = view.FrameStatistics
    line = paraviz.GetFrameStatisticsString(view)
    print("FrameStatistics after a render:\n  " + text.replace("\n", "\n  "))
    check("FrameStatistics lines == LastFrameStatistics", text.split("\n"), line.split(" "))
    stats = paraviz.ParseStatistics(" ".join(text.split("\n")))
    check("FrameStatistics compositor", stats.get("compositor"), "ParaViz")
    check("FrameStatistics ranks", stats.get("ranks"), ranks)
    check("FrameStatistics messages > 0", stats.get("messages", 0) > 0, ranks > 1)
    simple.Render(view)
    again = paraviz.ParseStatistics(" ".join(view.FrameStatistics.split("\n")))
    check("FrameStatistics follows the next render",
          again.get("frame", 0) > stats.get("frame", 0), True)


def run(ranks, client_server):
    from paraview import simple
    import paraviz
    paraviz.LoadParaViz()
    reader = simple.OpenDataFile(G.ALUMINA)
    check("OpenDataFile reader", reader.GetXMLName(), "ParaVizLAMMPSReader")
    reader.TypeElements = G.ALUMINA_TYPES

    view = simple.CreateView("ParaVizRenderView")
    rep = simple.Show(reader, view)
    check("Representation", rep.Representation, "ParaViz Spheres")
    check("SphereRadiusArray", rep.SphereRadiusArray, "radius")
    check("ColorArrayName", list(rep.ColorArrayName.GetData()), ["POINTS", "type"])
    check_panel(view)
    check_statistics(view, paraviz, ranks, client_server)

    stock = simple.CreateView("RenderView")
    check("Representation in the stock Render View",
          simple.Show(reader, stock).Representation, "Surface")

    calc = simple.Calculator(Input=simple.Sphere(), ResultArrayName="type", Function="coordsX")
    other = simple.Show(calc, view)
    check("SphereRadiusArray without a radius array", other.SphereRadiusArray,
          "None (constant radius)")


if args.server:
    from paraview import simple
    with G.PVServer(args.server, args.mpiexec, args.mpiflags, args.pvserver) as server:
        simple.Connect("localhost", server.port)
        run(args.server, True)
        simple.Disconnect()
    if failures:
        print("---- pvserver output ----\n" + server.log_text)
else:
    from paraview import servermanager
    run(servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions(), False)

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("gui defaults test passed")
