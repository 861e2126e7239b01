"""pvbatch test: what a failed step and a bad radius show, at any rank count (issue 20, items 4, 5).

Run:  python3 paraviz_test_driver.py -- [mpirun -np N] pvbatch --disable-xdisplay-test
      test_pvbatch_inputs.py      (with PARAVIZ_PLUGIN_DIR set)

Writes a 3-step LAMMPS dump of a random glass (ATOMS atoms, id type x y z); the middle step has
a malformed atom line (BAD_LINE), and shows it with ParaViz Spheres in a ParaViz Render View:

1. A step that fails to read is drawn empty (only background pixels) and the view's statistics
   carry its error (input_error names the file and BAD_LINE); the steps after it read and draw
   again, and going back to the first step gives its first image (0 pixels differ). Before the
   fix the failed step showed the step before it, byte for byte.
2. One radius of -0.5 (and, separately, one infinite radius) on an atom in the middle of the
   system: nothing is drawn on any rank, as on one rank (before the fix only the box holding the
   atom went blank at 4 and 8 ranks); the error names the count over all ranks, once.
3. One huge radius (1e4, 1e8) around the eye: the image of the other atoms, exactly (see below).
Prints "inputs test passed on N rank(s)".
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402

T.setup_paths()
import numpy as np  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402
import paraviz.md as md  # noqa: E402

ATOMS = 4000
SIDE = 20.0
STEPS = (0, 100, 200)
BAD_ATOM = 1500  # the malformed line of step 100 is this atom's (0-based) line
BAD_LINE = 9 + ATOMS + 9 + BAD_ATOM + 1  # its line number in the file
CAMERA = ((48.0, 38.0, 44.0), (10.0, 10.0, 10.0))
MIN_FOREGROUND = 3000
failures = []
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what, flush=True)


def write_dump(path, rng):
    with open(path, "w") as f:
        for step in STEPS:
            pos = rng.random((ATOMS, 3)) * SIDE
            f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n" % (step, ATOMS))
            f.write("ITEM: BOX BOUNDS pp pp pp\n" + ("0.0 %.1f\n" % SIDE) * 3)
            f.write("ITEM: ATOMS id type x y z\n")
            for i, p in enumerate(pos):
                if step == 100 and i == BAD_ATOM:
                    f.write("%d 1 %.6f\n" % (i + 1, p[0]))  # two values short
                else:
                    f.write("%d %d %.6f %.6f %.6f\n" % (i + 1, 1 + i % 2, p[0], p[1], p[2]))


def make_view():
    view = paraviz.CreateParaVizRenderView()
    T.style_view(view, (400, 300))
    view.CameraPosition = list(CAMERA[0])
    view.CameraFocalPoint = list(CAMERA[1])
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30
    return view


def foreground(img):
    return T.compare(img, img)[1]


tmp = tempfile.mkdtemp(prefix="paraviz_inputs_")
path = os.path.join(tmp, "glass.dump")
if servermanager.vtkProcessModule.GetProcessModule().GetPartitionId() == 0:
    write_dump(path, np.random.default_rng(5))
paraviz.LoadParaViz()
print("inputs: %d rank(s)" % ranks, flush=True)

# 1. A failed step is drawn empty and named in the statistics.
atoms = md.open_atoms(path)
view = make_view()
md.show_atoms(atoms, view, color_by="type", radii={1: 0.6, 2: 0.9})
shots = {}
for time in (0, 100, 200, 0):
    view.ViewTime = time
    img = T.capture(view)
    stats = paraviz.GetFrameStatistics(view)
    error = stats.get("input_error", "")
    fg = foreground(img)
    print("step %d: foreground_px=%d input_error=%r" % (time, fg, error), flush=True)
    if time == 100:
        check(fg == 0, "the failed step 100 drew %d pixels (the step before's atoms?)" % fg)
        check("glass.dump:%d: expected 5 values" % BAD_LINE in error,
              "input_error %r does not name line %d" % (error, BAD_LINE))
    else:
        check(fg >= MIN_FOREGROUND, "step %d: only %d foreground pixels" % (time, fg))
        check(error == "", "step %d: input_error %r after a good read" % (time, error))
        if time in shots:
            moved = T.compare(img, shots[time], tol=0)[0]
            check(moved == 0, "step %d again: %.4f%% of the pixels differ" % (time, 100 * moved))
        shots[time] = img
simple.Delete(view)

# 2. One bad radius: the same (empty) image at every rank count.
for bad in (-0.5, "inf"):
    view = make_view()
    view.ViewTime = 0
    radius = simple.Calculator(Input=atoms, ResultArrayName="radius",
                               Function="(id==%d)*(%s) + (id!=%d)*0.7" % (BAD_ATOM, bad, BAD_ATOM))
    if bad == "inf":
        radius.Function = "(id!=%d)*0.7 + (id==%d)*1e300*1e300" % (BAD_ATOM, BAD_ATOM)
    display = simple.Show(radius, view)
    display.SetRepresentationType("ParaViz Spheres")
    display.SphereRadiusArray = "radius"
    fg = foreground(T.capture(view))
    print("radius %s on atom %d: foreground_px=%d" % (bad, BAD_ATOM, fg), flush=True)
    check(fg == 0, "one radius %s: %d pixels drawn on %d rank(s) (1 rank draws none)"
          % (bad, fg, ranks))
    # The same view draws again once the radius is good.
    radius.Function = "0.7"
    fg = foreground(T.capture(view))
    check(fg >= MIN_FOREGROUND, "radius fixed after %s: only %d foreground pixels" % (bad, fg))
    simple.Delete(display)
    simple.Delete(radius)
    simple.Delete(view)

# 3. One huge radius (1e4, 1e8) on an atom in the middle. A sphere that holds the eye draws
#    nothing (no first hit in front of it), so from a camera inside it the image must be that of
#    the same atoms with a radius too small to reach a pixel centre (1e-9) on that atom: 0 pixels
#    differ, for a camera outside the glass and one inside it, after a render from far away
#    (Reset Camera, which frames the huge sphere), and again once the radius is ordinary. Before
#    the fix the near plane (far / 1000) lay past every atom at 1e8 (115 foreground pixels left)
#    and cut into the glass at 1e4, and stayed there after the radius was made ordinary.
INSIDE = ((11.0, 12.0, 13.0), (2.0, 4.0, 3.0))


def radius_view(function):
    view = make_view()
    view.ViewTime = 0
    radius = simple.Calculator(Input=atoms, ResultArrayName="radius", Function=function)
    display = simple.Show(radius, view)
    display.SetRepresentationType("ParaViz Spheres")
    display.SphereRadiusArray = "radius"
    simple.ColorBy(display, None)  # solid: a colour map by radius would follow its range
    return view, radius, display


def shoot(view, camera):
    view.CameraPosition = list(camera[0])
    view.CameraFocalPoint = list(camera[1])
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30
    return T.capture(view)


def huge(size):
    return "(id==%d)*%g + (id!=%d)*0.7" % (BAD_ATOM, size, BAD_ATOM)


view, radius, display = radius_view(huge(1e-9))
reference = [shoot(view, cam) for cam in (CAMERA, INSIDE)]
radius.Function = "0.7"
ordinary = shoot(view, CAMERA)
simple.Delete(display)
simple.Delete(radius)
simple.Delete(view)
for size in (1e4, 1e8):
    view, radius, display = radius_view(huge(size))
    simple.ResetCamera(view)
    T.capture(view)  # from far away: the huge sphere fills the frame
    for cam, ref, name in zip((CAMERA, INSIDE), reference, ("outside", "inside")):
        img = shoot(view, cam)
        moved, fg = T.compare(img, ref, tol=24)
        print("radius %g, camera %s: foreground_px=%d, %.4f%% of the pixels differ" % (
            size, name, fg, 100 * moved), flush=True)
        check(fg >= MIN_FOREGROUND and moved == 0,
              "radius %g, camera %s: %d foreground pixels, %.4f%% differ from the image "
              "without the huge sphere" % (size, name, fg, 100 * moved))
    radius.Function = "0.7"
    moved = T.compare(shoot(view, CAMERA), ordinary, tol=24)[0]
    check(moved == 0, "radius %g made ordinary: %.4f%% of the pixels differ" % (size, 100 * moved))
    simple.Delete(display)
    simple.Delete(radius)
    simple.Delete(view)

if failures:
    print("inputs test FAILED on %d rank(s): %d failure(s)" % (ranks, len(failures)))
    sys.exit(1)
print("inputs test passed on %d rank(s)" % ranks)
