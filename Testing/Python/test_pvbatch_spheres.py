"""pvbatch test of the "ParaViz Spheres" representation (ray-cast sphere impostors).

Run:  mpirun -np N pvbatch --disable-xdisplay-test test_pvbatch_spheres.py [--out DIR]

1. Two intersecting spheres (categorical colours, parallel camera), all on rank 0, stock Render
   View: along a pixel row the colour changes where the analytic spheres' front surfaces cross,
   the silhouette is the analytic one (no pixel off by more than one pixel's band). Point
   Gaussian's flat "Sphere" splats are run through the same check and must fail it (the check
   can fail). Then an opaque plane between the sphere centres and their tops: the plane hides
   the spheres' rims and not their caps (depth is written; flat splats are hidden entirely).
2. N > 1: the two spheres on different ranks, ParaViz Render View, ZBuffer and IceT: the same
   row check (depth composited per pixel).
3. N > 1: partitioned spheres that do not straddle box faces (paraviz_testing's data), ParaViz
   Render View in ParaViz, ZBuffer and IceT modes against the stock Render View with every atom
   on rank 0, four cameras: 0 pixels may differ by more than 24/255 per channel (the tolerance
   absorbs only shading rounding; any wrong sphere or hole differs by far more).
4. N > 1: spheres that straddle the box faces, each rank holding its own atoms plus ghost copies
   (vtkGhostType = DUPLICATEPOINT) of the neighbours' atoms that reach into its box, with ParaViz
   decomposition metadata: the ParaViz view clips to the rank's owned region; ParaViz, ZBuffer
   and IceT against the stock view of the atoms without ghosts on rank 0: 0 differing pixels.
5. Radii that are zero, negative, NaN or infinite: refused with an error naming the array and the count
   (checked by the driver's --expect), nothing drawn.
6. paraviz.md.show_atoms: ParaViz Spheres by default, Point Gaussian on request.
7. ResetCamera frames the sphere centres (the points' bounds): also for points without vertex
   cells (vtkGeometryRepresentation's bounds of the cells are empty there); with a vertex per
   point, the camera of the Points representation.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402

T.setup_paths()
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402

REPRESENTATION = "ParaViz Spheres"
SIZE = (200, 200)
TOLERANCE = 24

args, N = T.test_setup()
failures = []

# Two spheres of radius 0.5: A (value 0, red) at (-0.3, 0, 0), B (value 1, green) at
# (0.3, 0, 0.2). `split`: A on rank 0, B on rank 1; otherwise both on rank 0.
PAIR_SCRIPT = r'''
from vtkmodules.vtkCommonCore import vtkPoints, vtkIntArray, vtkFloatArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
info = self.GetOutputInformation(0)
piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
SPLIT = %(split)r
atoms = [(0, (-0.3, 0.0, 0.0)), (1, (0.3, 0.0, 0.2))]
mine = [a for a in atoms if (a[0] == piece if SPLIT else piece == 0)]
pts = vtkPoints()
which = vtkIntArray(); which.SetName("which")
radius = vtkFloatArray(); radius.SetName("radius")
for w, p in mine:
    pts.InsertNextPoint(*p)
    which.InsertNextValue(w)
    radius.InsertNextValue(0.5)
out = self.GetOutput()
out.SetPoints(pts)
out.GetPointData().AddArray(which)
out.GetPointData().AddArray(radius)
'''


def pair_source(split):
    src = simple.ProgrammableSource(OutputDataSetType="vtkPolyData")
    src.Script = PAIR_SCRIPT % {"split": split}
    return src


def show_pair(src, view, representation=REPRESENTATION):
    rep = simple.Show(src, view)
    rep.SetRepresentationType(representation)
    if representation == "Point Gaussian":
        rep.ShaderPreset = "Sphere"
        rep.GaussianRadius = 0.5
    simple.ColorBy(rep, ("POINTS", "which"))
    lut = simple.GetColorTransferFunction("which")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = ["0", "0", "1", "1"]
    lut.IndexedColors = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
    rep.SetScalarBarVisibility(view, False)
    rep.Ambient = 0.4
    rep.Diffuse = 0.6
    return rep


def pair_camera(view):
    view.CameraPosition = [0, 0, 5]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 1.0


def classify(pixel):
    """'A' (red), 'B' (green) or '-' (background)."""
    r, g, b = (int(c) for c in pixel)
    if r > 60 and r > 2 * g:
        return "A"
    if g > 60 and g > 2 * r:
        return "B"
    return "-"


def analytic(x, y):
    """What the true spheres show at (x, y) seen from +z, and whether (x, y) lies within one
    pixel (0.01) of a silhouette or of the intersection curve (either answer accepted)."""
    def front(cx, cz, xx):
        d = 0.25 - (xx - cx) ** 2 - y * y
        return cz + math.sqrt(d) if d >= 0 else None

    def at(xx):
        za, zb = front(-0.3, 0.0, xx), front(0.3, 0.2, xx)
        if za is None and zb is None:
            return "-"
        if zb is None or (za is not None and za > zb):
            return "A"
        return "B"

    here = at(x)
    ambiguous = at(x - 0.012) != here or at(x + 0.012) != here
    return here, ambiguous


def row_mismatches(img):
    """Pixels of the middle row whose sphere differs from the analytic one (outside the
    one-pixel bands); img rows are top to bottom."""
    h, w, _ = img.shape
    j = h // 2
    y = -((j + 0.5) - h / 2.0) / (h / 2.0)
    bad = []
    for i in range(w):
        x = ((i + 0.5) - w / 2.0) / (h / 2.0)
        expected, ambiguous = analytic(x, y)
        got = classify(img[j, i])
        if not ambiguous and got != expected:
            bad.append((i, expected, got))
    return bad


def check_pair(view, label, expect_fail=False):
    img = T.capture(view)
    if args.out:
        T.save_png(img, os.path.join(args.out, "np%d_pair_%s.png" % (N, label.replace("/", "_"))))
    bad = row_mismatches(img)
    row = "".join(classify(p) for p in img[img.shape[0] // 2])
    print("np=%d pair %-22s row mismatches=%d %s\n  row: %s" % (N, label, len(bad), bad[:6], row))
    if expect_fail and not bad:
        failures.append("pair/%s: flat splats passed the intersection check" % label)
    if not expect_fail and bad:
        failures.append("pair/%s: %d pixels off the analytic intersection" % (label, len(bad)))
    return img


# 1. One rank's view of the pair: stock Render View (all on rank 0).
pair = pair_source(split=False)
# Point Gaussian is the control that must fail the checks. Run it at one and two ranks only: in
# the stock view it asks for ordered compositing, and with more ranks than points (2 spheres, all
# on rank 0) stock ParaView 5.11's k-d tree redistribution (vtkDIYKdTreeUtilities::GenerateCuts)
# aborts every rank ("-2147483648 0.0 0.0"). The tests at np1 and np2 run the control.
for representation in (REPRESENTATION, "Point Gaussian") if N <= 2 else (REPRESENTATION,):
    v = simple.CreateView("RenderView")
    T.style_view(v, SIZE)
    show_pair(pair, v, representation)
    simple.Render(v)
    pair_camera(v)
    check_pair(v, "stock/" + representation.replace(" ", ""),
               expect_fail=representation == "Point Gaussian")
    # An opaque plane at z = 0.35: above both centres, below both tops. True spheres show their
    # caps through it (B's up to 0.477 from its axis, A's up to 0.357); flat splats at their
    # centres' depths are hidden.
    plane = simple.Plane(Origin=[-1, -1, 0.35], Point1=[1, -1, 0.35], Point2=[-1, 1, 0.35])
    prep = simple.Show(plane, v)
    simple.ColorBy(prep, ("POINTS", None))
    prep.DiffuseColor = [0.0, 0.0, 1.0]
    prep.AmbientColor = [0.0, 0.0, 1.0]
    img = T.capture(v)
    if args.out:
        T.save_png(img, os.path.join(args.out, "np%d_plane_%s.png" % (N, representation.replace(" ", ""))))
    h, w, _ = img.shape

    def px(x, y):
        return classify(img[int(h / 2 - y * h / 2), int(w / 2 + x * h / 2)])

    seen = {"B cap": px(0.3, 0.0), "B rim": px(0.3, 0.49), "A cap": px(-0.6, 0.0),
            "A rim": px(-0.3, -0.45)}
    expected = {"B cap": "B", "B rim": "-", "A cap": "A", "A rim": "-"}
    print("np=%d plane %s: %s" % (N, representation, seen))
    if representation == REPRESENTATION and seen != expected:
        failures.append("plane: %s (expected %s): depth not written?" % (seen, expected))
    if representation == "Point Gaussian" and seen == expected:
        failures.append("plane: flat splats passed the depth check")
    simple.Hide(plane, v)

# 2. The pair split over ranks 0 and 1, composited by depth.
if N > 1:
    for name in ("ZBuffer", "IceT"):
        v = paraviz.CreateParaVizRenderView(Compositor=name)
        T.style_view(v, SIZE)
        show_pair(pair_source(split=True), v)
        simple.Render(v)
        pair_camera(v)
        check_pair(v, "split/" + name)
        stats = paraviz.GetFrameStatistics(v)
        if stats.get("compositor") != name:
            failures.append("pair split/%s: composited by %s" % (name, stats))


def compare_views(ref_view, view, label, cameras):
    for cam in cameras:
        T.set_camera(ref_view, cam)
        T.set_camera(view, cam)
        ref = T.capture(ref_view)
        img = T.capture(view)
        frac, fg = T.compare(img, ref, TOLERANCE)
        count = int(round(frac * img.shape[0] * img.shape[1]))
        remote = view.GetClientSideObject().GetRemoteRenderingAvailable()
        print("np=%d %-24s camera=%-8s differing_px=%d foreground_px=%d remote=%d stats=%s"
              % (N, label, cam[0], count, fg, remote, paraviz.GetFrameStatisticsString(view)))
        if args.out:
            T.save_png(ref, os.path.join(args.out, "np%d_%s_%s_ref.png"
                                         % (N, label.replace("/", "_"), cam[0])))
            T.save_png(img, os.path.join(args.out, "np%d_%s_%s.png"
                                         % (N, label.replace("/", "_"), cam[0])))
        if count != 0 or fg < 300 or not remote:
            failures.append("%s/%s: %d differing pixels, %d foreground, remote %d"
                            % (label, cam[0], count, fg, remote))


def stock_reference(src):
    v = simple.CreateView("RenderView")
    T.style_view(v)
    rep = T.show_spheres(src, v, "Point Gaussian", nboxes=N)
    rep.SetRepresentationType(REPRESENTATION)
    simple.Render(v)
    return v


def paraviz_views(src):
    """ParaViz Render Views of src in every mode, drawn by the sphere representation."""
    views = {}
    for name in paraviz.COMPOSITORS:
        v = paraviz.CreateParaVizRenderView(Compositor=name)
        T.style_view(v)
        rep = T.show_spheres(src, v, "Point Gaussian", nboxes=N)
        rep.SetRepresentationType(REPRESENTATION)
        simple.Render(v)
        views[name] = v
        active = rep.GetClientSideObject().GetActiveRepresentation()
        if active.GetClassName() != "vtkParaVizSphereRepresentation":
            failures.append("%s: drawn by %s" % (name, active.GetClassName()))
    return views


def check_compositors(views, label, cameras, partition):
    for name, v in views.items():
        compare_views(ref_view, v, "%s/%s" % (label, name), cameras)
        stats = paraviz.GetFrameStatistics(v)
        if name != "IceT" and (stats.get("compositor") != name or stats.get("messages", 0) <= 0):
            failures.append("%s/%s: stats %s" % (label, name, stats))
        if name == "ParaViz" and stats.get("partition") != partition:
            failures.append("%s/%s: partition %s" % (label, name, stats.get("partition")))


# 3. Partitioned spheres inside their boxes (radius array "radius").
if N > 1:
    ref_view = stock_reference(T.make_source("all_on_root", N))
    check_compositors(paraviz_views(T.make_source("partitioned", N)), "inside", T.CAMERAS,
                      "bounds")

# 4. Straddling spheres with ghosts and decomposition metadata.
GHOST_SCRIPT = r'''
import numpy as np
from vtkmodules.vtkCommonCore import vtkPoints, vtkIntArray, vtkFloatArray, vtkDoubleArray, vtkUnsignedCharArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
info = self.GetOutputInformation(0)
piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
NBOXES = %(nboxes)d
MODE = "%(mode)s"
DIMS = %(dims)r
rng = np.random.default_rng(7)
n = 400
x = rng.random((n, 3))
r = 0.03 + 0.05 * rng.random(n)
rmax = float(r.max())
cuts = [np.arange(d + 1) / float(d) for d in DIMS]
slab = np.stack([np.clip(np.searchsorted(cuts[a], x[:, a], side="right") - 1, 0, DIMS[a] - 1)
                 for a in range(3)], axis=1)
owner = slab[:, 0] + DIMS[0] * (slab[:, 1] + DIMS[1] * slab[:, 2])
if MODE == "all_on_root":
    keep = np.arange(n) if piece == 0 else np.arange(0)
    ghost = np.zeros(len(keep), dtype=np.uint8)
else:
    i, j, k = piece %% DIMS[0], (piece // DIMS[0]) %% DIMS[1], piece // (DIMS[0] * DIMS[1])
    lo = np.array([cuts[0][i], cuts[1][j], cuts[2][k]])
    hi = np.array([cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1]])
    gap = np.sqrt((np.maximum(np.maximum(lo - x, x - hi), 0.0) ** 2).sum(axis=1))
    own = owner == piece
    near = (~own) & (gap < r + 1e-6)
    keep = np.concatenate([np.nonzero(own)[0], np.nonzero(near)[0]])
    ghost = np.concatenate([np.zeros(own.sum(), dtype=np.uint8), np.ones(near.sum(), dtype=np.uint8)])
pts = vtkPoints()
box = vtkIntArray(); box.SetName("box")
radius = vtkFloatArray(); radius.SetName("radius")
gh = vtkUnsignedCharArray(); gh.SetName("vtkGhostType")
for m, idx in enumerate(keep):
    pts.InsertNextPoint(*[float(c) for c in x[idx]])
    box.InsertNextValue(int(owner[idx]))
    radius.InsertNextValue(float(r[idx]))
    gh.InsertNextValue(int(ghost[m]))
out = self.GetOutput()
out.SetPoints(pts)
out.GetPointData().AddArray(box)
out.GetPointData().AddArray(radius)
if MODE != "all_on_root":
    out.GetPointData().AddArray(gh)
    fd = out.GetFieldData()
    grid = vtkIntArray(); grid.SetName("ParaVizGridDimensions")
    for d in DIMS:
        grid.InsertNextValue(d)
    fd.AddArray(grid)
    b = vtkIntArray(); b.SetName("ParaVizBox"); b.InsertNextValue(piece); fd.AddArray(b)
    for a, name in enumerate(("ParaVizCutsX", "ParaVizCutsY", "ParaVizCutsZ")):
        c = vtkDoubleArray(); c.SetName(name)
        for v in cuts[a]:
            c.InsertNextValue(float(v))
        fd.AddArray(c)
    g = vtkDoubleArray(); g.SetName("ParaVizGhostWidth"); g.InsertNextValue(rmax); fd.AddArray(g)
'''


def ghost_source(mode):
    src = simple.ProgrammableSource(OutputDataSetType="vtkPolyData")
    src.Script = GHOST_SCRIPT % {"nboxes": N, "mode": mode, "dims": paraviz.FactorGrid(N)}
    return src


if N > 1:
    ref_view = stock_reference(ghost_source("all_on_root"))
    check_compositors(paraviz_views(ghost_source("ghosts")), "straddling+ghosts", T.CAMERAS,
                      "metadata")

# Spheres on rank 0 only: %(spheres)s, a list of ((x, y, z), radius) (nan and inf allowed);
# one vertex cell a point when %(verts)r.
ROOT_SPHERES_SCRIPT = r'''
from vtkmodules.vtkCommonCore import vtkPoints, vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
nan, inf = float("nan"), float("inf")
info = self.GetOutputInformation(0)
piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
pts = vtkPoints()
radius = vtkFloatArray(); radius.SetName("radius")
if piece == 0:
    for p, rr in %(spheres)s:
        pts.InsertNextPoint(*p)
        radius.InsertNextValue(rr)
out = self.GetOutput()
out.SetPoints(pts)
out.GetPointData().AddArray(radius)
if %(verts)r:
    verts = vtkCellArray()
    for i in range(pts.GetNumberOfPoints()):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(i)
    out.SetVerts(verts)
'''


def root_spheres(spheres, verts=False):
    src = simple.ProgrammableSource(OutputDataSetType="vtkPolyData")
    src.Script = ROOT_SPHERES_SCRIPT % {"spheres": repr(spheres), "verts": verts}
    return src


# 5. Bad radii: 4 of 10 are zero, negative, NaN, infinite (on rank 0).
bad = root_spheres([((0.1 * i, 0.0, 0.0), rr) for i, rr in enumerate(
    [0.1, 0.0, 0.1, -0.2, 0.1, float("nan"), 0.1, float("inf"), 0.1, 0.1])])
v = simple.CreateView("RenderView")
T.style_view(v)
rep = simple.Show(bad, v)
rep.SetRepresentationType(REPRESENTATION)
simple.Render(v)
img = T.capture(v)
_, fg = T.compare(img, img)
print("np=%d bad radii: foreground_px=%d (nothing may be drawn)" % (N, fg))
if fg != 0:
    failures.append("bad radii: %d pixels drawn" % fg)

# 6. paraviz.md.show_atoms: ParaViz Spheres by default, Point Gaussian on request.
import paraviz.md as md  # noqa: E402
for asked, expected in ((None, REPRESENTATION), ("Point Gaussian", "Point Gaussian")):
    v = paraviz.CreateParaVizRenderView()
    T.style_view(v)
    kwargs = {} if asked is None else {"representation": asked}
    display, _ = md.show_atoms(T.make_source("partitioned", N), v, color_by="box", scale=0.03,
                               **kwargs)
    simple.Render(v)
    T.set_camera(v, T.CAMERAS[0])
    _, fg = T.compare(T.capture(v), T.capture(v))
    print("np=%d show_atoms(%s): %s, foreground_px=%d" % (N, kwargs, display.Representation, fg))
    if display.Representation != expected or fg < 300:
        failures.append("show_atoms(%s): %s, %d foreground" % (kwargs, display.Representation, fg))
try:
    md.show_atoms(T.make_source("partitioned", N), v, representation="Spheres")
    failures.append("show_atoms accepted representation='Spheres'")
except ValueError as e:
    print("show_atoms refused a bad representation:", e)

# 7. The bounds the view resets the camera to are the sphere centres' (the mappers draw every
# point): points without vertex cells too, where vtkGeometryRepresentation's bounds of the cells
# are empty; with a vertex per point, the same camera as the Points representation's.
CENTRES = [((10.0, 20.0, 30.0), 0.5), ((14.0, 21.0, 30.5), 0.5), ((11.0, 23.0, 29.0), 0.5)]
EXPECTED_FOCUS = (12.0, 21.5, 29.75)  # the centre of the points' bounds
cameras = {}
for verts, representation in ((False, REPRESENTATION), (True, REPRESENTATION), (True, "Points")):
    src = root_spheres(CENTRES, verts)
    v = simple.CreateView("RenderView")
    T.style_view(v)
    rep = simple.Show(src, v)
    rep.SetRepresentationType(representation)
    simple.ResetCamera(v)
    simple.Render(v)
    cameras[(verts, representation)] = (tuple(v.CameraFocalPoint), tuple(v.CameraPosition))
    _, fg = T.compare(T.capture(v), T.capture(v))
    focus = v.CameraFocalPoint
    print("np=%d reset camera, %s, vertex cells %s: focal point %s, foreground_px=%d"
          % (N, representation, verts, list(focus), fg))
    off = [abs(a - b) for a, b in zip(focus, EXPECTED_FOCUS)]
    # Spheres of radius 0.5 fill thousands of pixels; Points draws a few pixels a point.
    if off[0] > 1e-9 or off[1] > 1e-9 or off[2] > 1e-9 or fg < (1000 if representation == REPRESENTATION else 3):
        failures.append("reset camera (%s, vertex cells %s): focal point %s, %d foreground"
                        % (representation, verts, list(focus), fg))
if cameras[(True, REPRESENTATION)] != cameras[(True, "Points")]:
    failures.append("reset camera: ParaViz Spheres %s, Points %s"
                    % (cameras[(True, REPRESENTATION)], cameras[(True, "Points")]))

# 8. What the representation hands to ParaView (vtkParaVizSpherePoints): the points without cells
# (ParaView's bounds are then the points' cached bounds), and vtkProcessId, one value per rank
# over all ranks as ParaView's own geometry filter made it (colour by vtkProcessId), as a ParaViz
# range array (vtkParaVizRangeArrays.h: ParaView's data information ranges it in one pass).
v = paraviz.CreateParaVizRenderView()
T.style_view(v)
display, _ = md.show_atoms(T.make_source("partitioned", N), v, color_by="box", scale=0.03)
simple.Render(v)
info = display.GetRepresentedDataInformation()
pid = info.GetPointDataInformation().GetArrayInformation("vtkProcessId")
pid_range = pid.GetComponentRange(0) if pid else None
rendered = display.GetClientSideObject().GetRenderedDataObject(0)
leaves = [rendered] if rendered.IsA("vtkDataSet") else [
    rendered.GetBlock(i) for i in range(rendered.GetNumberOfBlocks())]
leaves = [b for b in leaves if b is not None and b.GetNumberOfPoints() > 0]
cells = 0  # (not sum(): shadowed, see below)
for b in leaves:
    cells += b.GetNumberOfCells()
arrays = [b.GetPointData().GetArray("vtkProcessId") for b in leaves]
print("np=%d represented data: %d cells on the root, vtkProcessId %s (the root's range %s), "
      "range %s" % (N, cells, [a.GetClassName() if a else None for a in arrays],
                    [a.GetRange(0) if a else None for a in arrays], pid_range))
if cells != 0:
    failures.append("represented data: %d cells on the root (expected none)" % cells)
if N > 1:
    if pid_range is None or list(pid_range) != [0.0, float(N - 1)]:
        failures.append("vtkProcessId range %s, expected [0, %d]" % (pid_range, N - 1))
    # (not any(): a star import above shadows the builtins sum and any)
    bad = [a for a in arrays if a is None or "vtkParaVizRangeArray" not in a.GetClassName() or
           tuple(a.GetRange(0)) != (0.0, 0.0)]
    if not arrays or bad:
        failures.append("the root's vtkProcessId: %s" % [a.GetClassName() if a else None
                                                          for a in arrays])
elif pid is not None:
    failures.append("vtkProcessId on one rank (ParaView adds none there)")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("spheres test passed")
