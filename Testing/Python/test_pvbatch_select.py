"""pvbatch test of hardware selection in the ParaViz Render View with several ranks.

Run:  mpirun -np N pvbatch --disable-xdisplay-test test_pvbatch_select.py

Partitioned spheres (paraviz_testing's boxes, one per rank, 80 atoms each), Point Gaussian and
ParaViz Spheres, the ParaViz Render View with Compositor ParaViz, ZBuffer and IceT:
SelectSurfacePoints over the whole view, ExtractSelection, the atoms extracted (by position).
Reference: a ray cast in numpy of every atom's sphere through every pixel center with the same
camera. pvbatch's selections hold the root's atoms only (ParaView's batch mode; the stock view
does the same), so the reference is rank 0's atoms that are a first hit among all ranks' atoms
(the other ranks' spheres must hide them correctly). At most 2 atoms (or 2%) may differ (a
sphere seen only in a sliver that rasterization and the cast decide differently). Before the fix
(the selection passes composited by the core's ZBuffer compositor in every mode) the IceT mode,
and the ParaViz mode falling back to it, extracted 0 atoms with 2 ranks.
"""
import builtins
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402

T.setup_paths()
from paraview import servermanager  # noqa: E402
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402
import numpy as np  # noqa: E402

paraviz.LoadParaViz()
N = servermanager.ActiveConnection.GetNumberOfDataPartitions()
SIZE = (300, 300)
failures = []


def selected_atoms(view, src):
    """The positions (rounded) of the atoms that a whole-view point selection extracts."""
    simple.Render(view)
    simple.SelectSurfacePoints(Rectangle=[0, 0, SIZE[0] - 1, SIZE[1] - 1], View=view)
    ext = simple.ExtractSelection(Input=src)
    ext.UpdatePipeline()
    data = servermanager.Fetch(ext)
    simple.Delete(ext)
    simple.ClearSelection(src)
    if data is None:
        return set()
    if data.IsA("vtkCompositeDataSet"):
        it = data.NewIterator()
        blocks = []
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            blocks.append(it.GetCurrentDataObject())
            it.GoToNextItem()
    else:
        blocks = [data]
    atoms = set()
    for b in blocks:
        for i in range(b.GetNumberOfPoints()):
            atoms.add(tuple(round(x, 5) for x in b.GetPoint(i)))
    return atoms


def setup(view, src, representation):
    T.style_view(view, SIZE)
    rep = T.show_spheres(src, view, "Point Gaussian", nboxes=N)
    if representation != "Point Gaussian":
        rep.SetRepresentationType(representation)
        rep.SphereRadiusArray = "None (constant radius)"
        rep.SphereRadius = T.RADIUS
    simple.Render(view)  # paraview.simple resets the camera on a view's first render
    view.CameraPosition = list(POSITION)
    view.CameraFocalPoint = list(FOCAL)
    view.CameraViewUp = list(UP)
    view.CameraViewAngle = ANGLE
    return rep


total = N * T.ATOMS_PER_BOX
POSITION, FOCAL, UP, ANGLE = (2.2, 1.7, 2.6), (0.5, 0.5, 0.5), (0, 1, 0), 30.0


def cast_visible_atoms():
    """The reference, independent of ParaView's selection: the atoms whose sphere is the first
    hit of the ray through some pixel center (the camera of setup(), view angle vertical),
    every box's atoms as paraviz_testing places them, radius RADIUS."""
    dims = paraviz.FactorGrid(N)
    boxes = []
    for b in range(N):  # as paraviz_testing.SOURCE_SCRIPT places them
        i, j, k = b % dims[0], (b // dims[0]) % dims[1], b // (dims[0] * dims[1])
        lo = np.array([i / dims[0], j / dims[1], k / dims[2]]) + T.RADIUS
        hi = np.array([(i + 1) / dims[0], (j + 1) / dims[1], (k + 1) / dims[2]]) - T.RADIUS
        boxes.append(lo + (hi - lo) * np.random.default_rng(1000 + b).random((T.ATOMS_PER_BOX, 3)))
    pts = np.concatenate(boxes)
    eye = np.array(POSITION, dtype=float)
    f = np.array(FOCAL, dtype=float) - eye
    f /= np.linalg.norm(f)
    r = np.cross(f, np.array(UP, dtype=float))
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    half = np.tan(np.radians(ANGLE) / 2)
    xs = ((np.arange(SIZE[0]) + 0.5) / SIZE[0] * 2 - 1) * half * SIZE[0] / SIZE[1]
    ys = ((np.arange(SIZE[1]) + 0.5) / SIZE[1] * 2 - 1) * half
    gx, gy = np.meshgrid(xs, ys)
    d = f[None, None, :] + gx[..., None] * r + gy[..., None] * u
    d /= np.linalg.norm(d, axis=2)[..., None]
    best = np.full(gx.shape, np.inf)
    first = np.full(gx.shape, -1)
    for k, c in enumerate(pts):
        w = c - eye
        b = d @ w
        disc = b * b - (w @ w - T.RADIUS ** 2)
        t = np.where(disc >= 0, b - np.sqrt(np.maximum(disc, 0)), np.inf)
        nearer = t < best
        best[nearer] = t[nearer]
        first[nearer] = k
    shown = {k for k in set(first.ravel()) if k >= 0}
    root = {tuple(round(x, 5) for x in pts[k]) for k in shown if k < T.ATOMS_PER_BOX}
    return root, len(shown)


# pvbatch's selections hold the root's atoms only (ParaView's batch mode; the stock view does the
# same), so the reference is the atoms of box 0 (rank 0) that are a first hit among all atoms.
ref, shown = cast_visible_atoms()
print("ray cast: %d of %d atoms are a first hit, %d of them rank 0's" % (shown, total, len(ref)))
if len(ref) < 0.5 * T.ATOMS_PER_BOX:
    failures.append("the reference has only %d of rank 0's %d atoms" % (len(ref), T.ATOMS_PER_BOX))
for representation in ("Point Gaussian", "ParaViz Spheres"):
    part = T.make_source("partitioned", N)
    for compositor in ("ParaViz", "ZBuffer", "IceT"):
        view = paraviz.CreateParaVizRenderView(Compositor=compositor)
        setup(view, part, representation)
        got = selected_atoms(view, part)
        differ = len(got ^ ref)
        print("%s: ParaViz view, %s: %d atoms selected, %d differ from the reference"
              % (representation, compositor, len(got), differ))
        if differ > builtins.max(2, 0.02 * len(ref)) or not got:
            failures.append("%s, %s: %d atoms selected, %d differ from the reference's %d"
                            % (representation, compositor, len(got), differ, len(ref)))
        # The chosen compositor is back after the selection.
        simple.Render(view)
        stats = paraviz.GetFrameStatistics(view)
        if stats.get("compositor") != compositor:
            failures.append("%s, %s: after the selection the view composites with %r"
                            % (representation, compositor, stats.get("compositor")))
        simple.Delete(view)

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
else:
    print("select test passed")
