"""ParaView-level benchmark: the same partitioned MD-like scene in pvbatch, one view per run.

usage: mpirun -np N pvbatch --disable-xdisplay-test pv_bench.py --view VIEW [options]

VIEW: ParaViz, ZBuffer, IceT (the plugin's "ParaViz Render View" with that Compositor) or Stock
(ParaView's own Render View; Point Gaussian then makes ParaView redistribute the points with a
k-d tree before rendering, the data migration ParaViz avoids).

Scene: a Px x Py x Pz grid of unit boxes (the core's FactorGrid(N)), box b on rank b, each a
rock-salt-like simple-cubic lattice of n^3 sites (n = round(atoms_per_rank^(1/3))), jitter
+-0.05 spacing, radii 0.30 / 0.20 spacing alternating (the geometry of paraviz-bench's in-box
scene), generated on its own rank by a Programmable Source. Point Gaussian spheres (shader
preset "Sphere", radius from the "radius" array), or with --representation "ParaViz Spheres"
the plugin's ray-cast spheres (SphereRadiusArray "radius"). Camera as in paraviz-bench: 50 degree
horizontal view angle, 20 degrees elevation, orbiting 30 degrees over the frames.

Prints one CSV row (header with --header) on stdout of rank 0:
view,P,grid,atoms_per_rank,width,height,setup_s,first_image_s,frame_s,frame_s_min,frame_s_max,
composite_s,bytes_sent,messages,remote,compositor_used,render_s,capture_s,wait_s,span_s,
statistics_s,paste_s,view_frame_s,pixels_read,culled,sync_s,display_s,view_render_s,
pixels_pasted
frame_s: median wall time of a Render() on rank 0 over the frames. composite_s, bytes_sent,
messages and the breakdown render_s .. culled: the plugin's statistics (medians; see
docs/plugin.md); NA where the compositor is ParaView's IceT (its ICET_COMPOSITE_TIME comes from
the rendering log, see scripts/bench-paraview.sh). view_frame_s is the statistics' frame_s: the
root's time from the start of rendering to the end of the paste; sync_s (before it), display_s
(after it) and view_render_s (the view's whole render call on the root) complete it;
pixels_pasted: the pixels the root pasted and antialiased (the final image's non-empty
rectangle, PasteNonEmptyRectangleOnly; --whole-paste turns that off).
"""
import argparse
import builtins
import math
import os
import sys
import time

d = os.environ.get("PARAVIZ_PLUGIN_DIR")
if d and d not in sys.path:
    sys.path.insert(0, d)

# pvbatch puts paraview.simple's names (numpy_interface's max, min, ...) into this script's
# global namespace, even after it started: the builtins are called explicitly below.

from paraview import servermanager  # noqa: E402
from paraview import simple  # noqa: E402

SOURCE = r'''
import numpy as np
from vtkmodules.vtkCommonCore import vtkPoints, vtkFloatArray, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
DIMS = %(dims)r
N = %(n)d
info = self.GetOutputInformation(0)
piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
nboxes = DIMS[0] * DIMS[1] * DIMS[2]
out = self.GetOutput()
if piece < nboxes:
    i, j, k = piece %% DIMS[0], (piece // DIMS[0]) %% DIMS[1], piece // (DIMS[0] * DIMS[1])
    s = 1.0 / N
    g = np.arange(N)
    gi, gj, gk = np.meshgrid(g + N * i, g + N * j, g + N * k, indexing="ij")
    sites = np.stack([gi.ravel(), gj.ravel(), gk.ravel()], axis=1)
    rng = np.random.default_rng(1000 + piece)
    pos = (sites + 0.5) * s + rng.uniform(-0.05 * s, 0.05 * s, sites.shape)
    species = (sites.sum(axis=1) %% 2).astype(np.int32)
    radius = np.where(species == 0, 0.30 * s, 0.20 * s).astype(np.float32)
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(pos.astype(np.float64), deep=1))
    out.SetPoints(pts)
    n = len(pos)
    conn = np.empty(2 * n, dtype=np.int64)
    conn[0::2] = 1
    conn[1::2] = np.arange(n)
    verts = vtkCellArray()
    verts.SetCells(n, numpy_to_vtkIdTypeArray(conn, deep=1))
    out.SetVerts(verts)
    r = numpy_to_vtk(radius, deep=1)
    r.SetName("radius")
    out.GetPointData().AddArray(r)
    sp = numpy_to_vtk(species, deep=1)
    sp.SetName("species")
    out.GetPointData().AddArray(sp)
    b = numpy_to_vtk(np.full(n, piece, dtype=np.int32), deep=1)
    b.SetName("box")
    out.GetPointData().AddArray(b)
'''


#: The plugin's per-frame breakdown (statistics keys, docs/plugin.md), in the CSV's order.
BREAKDOWN = ("render_s", "capture_s", "wait_s", "span_s", "statistics_s", "paste_s", "frame_s",
             "pixels_read", "culled", "sync_s", "display_s", "view_render_s", "pixels_pasted")


def camera(dims, frame, frames, width, height, hfov=50.0, sweep=30.0, elevation=20.0):
    """paraviz-bench's FrameCamera (Benchmarks/BenchScene.cxx) in Python."""
    deg = math.pi / 180
    fp = [0.5 * dims[0], 0.5 * dims[1], 0.5 * dims[2]]
    half = math.tan(0.5 * hfov * deg)
    front = 1.25 * 0.5 * dims[0] / half
    dist = fp[1] + front
    t = frame / (frames - 1) if frames > 1 else 0.5
    az = (-90.0 + sweep * (t - 0.5)) * deg
    el = elevation * deg
    pos = [fp[0] + dist * math.cos(el) * math.cos(az), fp[1] + dist * math.cos(el) * math.sin(az),
           fp[2] + dist * math.sin(el)]
    view_angle = 2 * math.atan(half * height / width) / deg
    return pos, fp, [0, 0, 1], view_angle


def median(v):
    v = sorted(x for x in v if x is not None and not math.isnan(x))
    if not v:
        return float("nan")
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--view", required=True, choices=["ParaViz", "ZBuffer", "IceT", "Stock"])
    ap.add_argument("--atoms-per-rank", type=int, default=64000)
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--size", type=int, nargs=2, default=[1024, 768])
    ap.add_argument("--header", action="store_true")
    ap.add_argument("--image", default=None, help="PNG of the last frame")
    ap.add_argument("--exchange", default="Tree", choices=["Tree", "Swap", "Auto"])
    ap.add_argument("--masks", action="store_true", help="OcclusionMasks on")
    ap.add_argument("--sphere-culling", default="auto", choices=["off", "on", "auto"],
                    help="ParaViz Spheres' SphereOcclusionCulling (default auto)")
    ap.add_argument("--whole-paste", action="store_true",
                    help="PasteNonEmptyRectangleOnly off: paste and FXAA the whole view")
    ap.add_argument("--representation", default="Point Gaussian",
                    choices=["Point Gaussian", "ParaViz Spheres"])
    a = ap.parse_args()

    P = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    import paraviz  # the package's top level needs no plugin
    dims = paraviz.FactorGrid(P)
    n = builtins.max(1, int(round(a.atoms_per_rank ** (1.0 / 3.0))))
    plugin = a.view != "Stock"
    if plugin:
        paraviz.LoadParaViz()

    t0 = time.time()
    src = simple.ProgrammableSource(OutputDataSetType="vtkPolyData")
    src.Script = SOURCE % {"dims": dims, "n": n}
    src.UpdatePipeline()
    setup_s = time.time() - t0

    if plugin:
        view = paraviz.CreateParaVizRenderView(Compositor=a.view, Exchange=a.exchange,
                                               OcclusionMasks=int(a.masks))
        if a.whole_paste:
            view.PasteNonEmptyRectangleOnly = 0
    else:
        view = simple.CreateView("RenderView")
    view.ViewSize = list(a.size)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    rep = simple.Show(src, view)
    rep.SetRepresentationType("Point Gaussian")
    rep.ShaderPreset = "Sphere"
    rep.ScaleByArray = 1
    rep.SetScaleArray = ["POINTS", "radius"]
    rep.GaussianRadius = 1.0
    try:
        rep.ScaleTransferFunction.RescaleTransferFunction(0.0, 1.0)
        rep.ScaleTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]
    except AttributeError:
        pass
    if a.representation != "Point Gaussian":  # the plugin's ray-cast spheres, same radii
        rep.SetRepresentationType(a.representation)
        rep.SphereRadiusArray = "radius"
        rep.SphereOcclusionCulling = {"off": 0, "on": 1, "auto": 2}[a.sphere_culling]
    simple.ColorBy(rep, ("POINTS", "box"))
    lut = simple.GetColorTransferFunction("box")
    lut.ApplyPreset("Jet", True)
    lut.RescaleTransferFunction(0.0, float(builtins.max(P - 1, 1)))
    rep.SetScalarBarVisibility(view, False)

    pos, fp, up, angle = camera(dims, 0, a.frames, a.size[0], a.size[1])
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = pos, fp, up
    view.CameraViewAngle = angle
    t0 = time.time()
    simple.Render(view)
    first_s = time.time() - t0
    # paraview.simple resets the camera on a view's first render: set it again.
    sys.stderr.write("PVBENCH-FRAMES-BEGIN\n")
    sys.stderr.flush()
    walls, comps, bytes_, msgs = [], [], [], []
    parts = {k: [] for k in BREAKDOWN}
    used = "IceT" if not plugin else None
    for f in range(a.frames):
        pos, fp, up, angle = camera(dims, f, a.frames, a.size[0], a.size[1])
        view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = pos, fp, up
        view.CameraViewAngle = angle
        t0 = time.time()
        simple.Render(view)
        walls.append(time.time() - t0)
        if plugin:
            st = paraviz.GetFrameStatistics(view)
            used = st.get("compositor", "?")
            comps.append(st.get("composite_s", float("nan")))
            bytes_.append(st.get("bytes_sent", float("nan")))
            msgs.append(st.get("messages", float("nan")))
            for k in BREAKDOWN:
                parts[k].append(st.get(k, float("nan")))
    sys.stderr.write("PVBENCH-FRAMES-END\n")
    sys.stderr.flush()
    remote = int(view.GetClientSideObject().GetRemoteRenderingAvailable())
    if a.image:
        simple.SaveScreenshot(a.image, view, ImageResolution=list(a.size))

    def f(x):
        return "NA" if x is None or (isinstance(x, float) and math.isnan(x)) else "%.6g" % x

    if a.header:
        print("view,P,grid,atoms_per_rank,width,height,setup_s,first_image_s,frame_s,frame_s_min,"
              "frame_s_max,composite_s,bytes_sent,messages,remote,compositor_used," +
              ",".join("view_frame_s" if k == "frame_s" else k for k in BREAKDOWN))
    print(",".join([a.view, str(P), "%dx%dx%d" % tuple(dims), str(n ** 3), str(a.size[0]),
                    str(a.size[1]), f(setup_s), f(first_s), f(median(walls)), f(builtins.min(walls)),
                    f(builtins.max(walls)), f(median(comps) if comps else None),
                    f(median(bytes_) if bytes_ else None), f(median(msgs) if msgs else None),
                    str(remote), str(used)] +
                   [f(median(parts[k]) if parts[k] else None) for k in BREAKDOWN]))
    sys.stdout.flush()


main()
