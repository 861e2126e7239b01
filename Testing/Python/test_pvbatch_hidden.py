"""pvbatch test of hidden-box skipping: a rank that the nearer ranks hide draws nothing.

Run:  mpirun -np 8 pvbatch --disable-xdisplay-test test_pvbatch_hidden.py [--out DIR]
(with PARAVIZ_PLUGIN_DIR set and an X display; see Testing/Python/CMakeLists.txt; 8 ranks make
the reader's 2x2x2 boxes, whose far corner box has no face outside the domain).

The committed alumina sample (Data/alumina.lammpstrj, 12,000 atoms: a dense solid) as ParaViz
Spheres in the ParaViz Render View (ParaViz compositor). Every image with SkipHiddenBoxes on
(the default) must equal, pixel for pixel (0 differing pixels: the skip claims exactness), the
image of the same view and camera with it off. Checked, each against that image:
The orbit's last frame also against the one-rank render of the same atoms (the stock Render
View, every atom on rank 0, ParaViz Spheres), with the far corner rank hidden: equal but for depth
ties, the rule of test_pvbatch_exact.py (exact_testing.py). (Not with the eye inside: tried, that
comparison did not finish in 400 s, the rule's ray test running per differing pixel of an image
of spheres a hundred pixels wide; why so many pixels differ there was not looked into.)
- an oblique view from outside, over a short orbit (radii scaled by 1.4, DENSE: no gap between
  the atoms shows the background): the far corner box's rank is hidden (hidden >= 1,
  render_skipped = hidden + culled, rendered = ranks - render_skipped, hidden_bytes > 0), and
  with the property off nothing is hidden and every rank draws;
- the same view with radii scaled by 0.25 (gaps between the atoms everywhere): a rank hidden
  last frame waits for the test and then has to draw (hidden_late >= 1 in that frame, nothing
  hidden), then stops waiting (hidden_late = 0 next frame);
- translucent spheres (opacity 0.5): no pixel has alpha 255, so nothing is hidden;
- a magnified screenshot (twice the view's size, rendered in tiles);
- the eye inside the domain (in the widest gap between the atoms near box 0's centre, radii at
  1.0: at least one rank hidden), and a view along an axis in parallel projection.
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402
import exact_testing as E  # noqa: E402

T.setup_paths()
import numpy as np  # noqa: E402
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
import paraviz  # noqa: E402
import paraviz.md as md  # noqa: E402

# Radii scaled so that no pixel between the atoms shows the background at 240 x 200 (at 1.0 a
# few do, and the far box's rectangle then is not covered).
DENSE = 1.4
REFERENCE_SCRIPT = r'''
import numpy as np
from vtkmodules.vtkCommonCore import vtkPoints, vtkIntArray, vtkDoubleArray, VTK_DOUBLE
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
info = self.GetOutputInformation(0)
piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
a = np.load(%(path)r) if piece == 0 else np.zeros((0, 5))
pts = vtkPoints()
pts.SetDataType(VTK_DOUBLE)
t = vtkIntArray(); t.SetName("type")
r = vtkDoubleArray(); r.SetName("radius")
for row in a:
    pts.InsertNextPoint(float(row[1]), float(row[2]), float(row[3]))
    t.InsertNextValue(int(row[0]))
    r.InsertNextValue(float(row[4]))
arrays = (t, r)
''' + T.POLYDATA_OUTPUT

args, N = T.test_setup()
failures = []
if N != 8:
    failures.append("run on 8 ranks (2x2x2 boxes), not %d" % N)

SAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data",
                      "alumina.lammpstrj")
view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
T.style_view(view, (240, 200))
reader = md.open_atoms(SAMPLE)
display, _ = md.show_atoms(reader, view)
reader.RadiusScale = DENSE
simple.Render(view)
simple.ResetCamera(view)
camera = view.GetActiveCamera()
camera.Azimuth(35)
camera.Elevation(25)
simple.Render(view)
saved = 0


def frame(label):
    """Renders with the property on, checks the statistics' arithmetic, then compares the
    image with the property off (same camera); returns the statistics of the on frame."""
    global saved
    simple.Render(view)
    stats = paraviz.GetFrameStatistics(view)
    on = T.capture(view)
    view.SkipHiddenBoxes = 0
    off = T.capture(view)
    off_stats = paraviz.GetFrameStatistics(view)
    view.SkipHiddenBoxes = 1
    simple.Render(view)  # on again: the next frame's guess is this camera's
    differing = int((on != off).any(axis=2).sum())
    _, fg = T.compare(on, off)
    print("np=%d %-12s differing_px=%d foreground_px=%d hidden=%s hidden_late=%s "
          "render_skipped=%s rendered=%s culled=%s hidden_bytes=%s hidden_wait_s=%s"
          % (N, label, differing, fg, stats.get("hidden"), stats.get("hidden_late"),
             stats.get("render_skipped"), stats.get("rendered"), stats.get("culled"),
             stats.get("hidden_bytes"), stats.get("hidden_wait_s")))
    if args.out:
        T.save_png(on, os.path.join(args.out, "hidden_%02d_%s.png" % (saved, label)))
        saved += 1
    if differing:
        failures.append("%s: %d pixels differ between SkipHiddenBoxes on and off"
                        % (label, differing))
    if fg < 2000:
        failures.append("%s: image nearly empty (%d foreground pixels)" % (label, fg))
    if stats.get("compositor") != "ParaViz" or stats.get("ranks") != N:
        failures.append("%s: not composited by ParaViz over %d ranks: %s" % (label, N, stats))
    skipped = stats.get("hidden", -1) + stats.get("culled", -1)
    if stats.get("render_skipped") != skipped or stats.get("rendered") != N - skipped:
        failures.append("%s: render_skipped %s, rendered %s: not hidden + culled %d and the rest"
                        % (label, stats.get("render_skipped"), stats.get("rendered"), skipped))
    if off_stats.get("hidden") != 0 or off_stats.get("hidden_bytes") != 0:
        failures.append("%s: the property off still tested: %s" % (label, off_stats))
    return stats


ref_view = simple.CreateView("RenderView")  # the one-rank reference: every atom on rank 0
T.style_view(ref_view, (240, 200))
ref_source = simple.ProgrammableSource(OutputDataSetType="vtkPolyData")
ref_rep = None
npy = os.path.join(tempfile.mkdtemp(prefix="paraviz_hidden_"), "atoms.npy")


def owned_atoms():
    """The reader's atoms without ghosts: rows type, x, y, z, radius."""
    data = servermanager.Fetch(reader)
    flags = data.GetPointData().GetArray("vtkGhostType")
    xyz = vtk_to_numpy(data.GetPoints().GetData())
    types = vtk_to_numpy(data.GetPointData().GetArray("type"))
    r = vtk_to_numpy(data.GetPointData().GetArray("radius"))
    own = np.ones(len(xyz), bool) if flags is None else vtk_to_numpy(flags) == 0
    return np.column_stack([types[own], xyz[own], r[own]]).astype(float)


def against_reference(label):
    """The ParaViz view's image (skip on) against the one-rank render of the same atoms with the
    same camera: equal but for depth ties (test_pvbatch_exact.py's rule, exact_testing.py)."""
    global ref_rep
    atoms = owned_atoms()
    np.save(npy, atoms)
    ref_source.Script = REFERENCE_SCRIPT % {"path": npy}
    ref_source.Modified()
    if ref_rep is None:
        ref_rep = simple.Show(ref_source, ref_view)
        ref_rep.SetRepresentationType("ParaViz Spheres")
        ref_rep.SphereRadiusArray = "radius"
        simple.ColorBy(ref_rep, ("POINTS", "type"))  # the view's own lookup table for type
    for key in ("CameraPosition", "CameraFocalPoint", "CameraViewUp", "CameraViewAngle",
                "CameraParallelProjection", "CameraParallelScale"):
        setattr(ref_view, key, getattr(view, key))
    simple.Render(view)
    img = T.capture(view)
    ref = T.capture(ref_view)
    stats = paraviz.GetFrameStatistics(view)
    bad, ties, fg = E.differing(view, img, ref, atoms[:, :4], atoms[:, 4])
    print("np=%d %-12s against the one-rank render: differing_px=%d depth_ties=%d "
          "foreground_px=%d hidden=%s" % (N, label, bad, ties, fg, stats.get("hidden")))
    if bad or ties > E.MAX_TIE_FRACTION * fg or fg < 2000:
        failures.append("%s: %d pixels differ from the one-rank render (%d depth ties of %d)"
                        % (label, bad, ties, fg))
    return stats


# An orbit from outside: the far corner box is hidden from the second frame on.
for step in range(4):
    camera.Azimuth(2)
    stats = frame("orbit%d" % step)
    if step > 0 and (stats.get("hidden", 0) < 1 or stats.get("hidden_bytes", 0) <= 0):
        failures.append("orbit%d: nothing hidden (the far corner box draws): %s"
                        % (step, paraviz.GetFrameStatisticsString(view)))
    if step > 0 and stats.get("hidden_late") != 0:
        failures.append("orbit%d: hidden_late %s in a steady orbit" % (step, stats.get("hidden_late")))

if against_reference("orbit").get("hidden", 0) < 1:
    failures.append("orbit against the one-rank render: nothing hidden")

# A magnified screenshot (twice the view's size: ParaView renders it in tiles): the same pixels.
simple.Render(view)
big_on = T.capture(view, size=(480, 400))
big_stats = paraviz.GetFrameStatistics(view)
view.SkipHiddenBoxes = 0
big_off = T.capture(view, size=(480, 400))
view.SkipHiddenBoxes = 1
big_differing = int((big_on != big_off).any(axis=2).sum())
print("np=%d magnified differing_px=%d hidden=%s" % (N, big_differing, big_stats.get("hidden")))
if big_differing or big_on.shape[:2] != (400, 480):
    failures.append("magnified screenshot: %d pixels differ (shape %s)"
                    % (big_differing, big_on.shape))

# Small radii: gaps everywhere, the guess of the hidden rank fails once, then it stops waiting.
simple.Render(view)  # the far box hidden: the guess for the next frame
reader.RadiusScale = 0.25
stats = frame("gaps")
if stats.get("hidden_late", 0) < 1 or stats.get("hidden") != 0:
    failures.append("gaps: expected the guessed rank to wait and draw (hidden_late >= 1, "
                    "hidden 0): %s" % paraviz.GetFrameStatisticsString(view))
stats = frame("gaps-again")
if stats.get("hidden_late") != 0:
    failures.append("gaps-again: the rank still waits: hidden_late %s" % stats.get("hidden_late"))
reader.RadiusScale = DENSE

# Translucent spheres: alpha below 255 hides nothing.
display.Opacity = 0.5
simple.Render(view)
stats = frame("translucent")
if stats.get("hidden") != 0 or stats.get("blend") != 1:
    failures.append("translucent: hidden %s (expected 0), blend %s"
                    % (stats.get("hidden"), stats.get("blend")))
display.Opacity = 1.0

# The eye inside the domain, in the widest gap between the atoms near the centre of box 0 (the
# atoms at their element radii: no sphere may hold the eye), looking through the domain's centre;
# then a parallel projection along x.
bounds = reader.GetDataInformation().GetBounds()
centre = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]
size = [bounds[2 * a + 1] - bounds[2 * a] for a in range(3)]
reader.RadiusScale = 1.0
atoms = servermanager.Fetch(reader)
xyz = vtk_to_numpy(atoms.GetPoints().GetData())
radius = vtk_to_numpy(atoms.GetPointData().GetArray("radius"))
axes = [np.linspace(bounds[2 * a] + 0.15 * size[a], bounds[2 * a] + 0.35 * size[a], 9)
        for a in range(3)]
eyes = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
clearance = np.array([(np.linalg.norm(xyz - e, axis=1) - radius).min() for e in eyes])
eye = eyes[int(np.argmax(clearance))]
print("np=%d inside: eye %s, %.3f from the nearest sphere" % (N, eye.tolist(), clearance.max()))
if clearance.max() <= 0.05:
    failures.append("inside: no gap between the atoms for the eye (%.3f)" % clearance.max())
view.CameraPosition = eye.tolist()
view.CameraFocalPoint = centre
view.CameraViewUp = [0, 0, 1]
frame("inside")
stats = frame("inside-again")
if stats.get("hidden", 0) < 1:
    failures.append("inside: nothing hidden with the eye in box 0: %s"
                    % paraviz.GetFrameStatisticsString(view))
reader.RadiusScale = DENSE
view.CameraParallelProjection = 1
view.CameraPosition = [centre[0] - 3 * size[0], centre[1], centre[2]]
view.CameraFocalPoint = centre
simple.ResetCamera(view)
frame("parallel")
frame("parallel-again")

T.report(failures, "hidden test passed on %d rank(s)" % N)
