"""pvbatch test: a system far from the origin renders as at the origin.

Run:  python3 paraviz_test_driver.py -- [mpirun -np N] pvbatch --disable-xdisplay-test
      test_pvbatch_far.py [--view paraviz|stock] [--representation R] [--out DIR]
      (with PARAVIZ_PLUGIN_DIR set)

Writes the same random glass (ATOMS atoms in a 30 A cube, two types) as three LAMMPS dumps: at
the origin and shifted by 1e6 A and 1e9 A (positions with 6 decimals, exact in double precision
up to 1e9). Each is read with the ParaViz LAMMPS reader (double-precision points) and shown with
`paraviz.md.show_atoms` (R: "ParaViz Spheres" by default, or "Point Gaussian") in a ParaViz
Render View (--view paraviz, default) or ParaView's own Render View (--view stock), with the
camera shifted by the same amount, for two cameras (CAMERAS; with --far-camera a third: the first
seen from 1e4 system sizes away through a view angle that frames the same). The images are
compared with the one at the origin: at most MAX_MOVED of the pixels may differ by more than
24/255 (MAX_MOVED_FAR_CAMERA for the far camera, the documented limit there). In the
ParaViz view on several ranks it also checks that the view composited with ParaViz and that the
visibility order of the ranks is the same as at the origin. With Point Gaussian, at the first
camera it also checks the opacity array (OpacityByArray on `type` through a transfer function:
the image against the origin's, same threshold) and hardware selection (SelectSurfacePoints in a
rectangle around the image centre: the same atoms, by id, as at the origin, at least
MIN_SELECTED; in the stock view only, as selection in the ParaViz view finds no atoms even at
the origin). --report-only prints the numbers and never fails (measurements).
"""
import argparse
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

ATOMS = 20000
SIDE = 30.0
SHIFTS = (0.0, 1e6, 1e9)
MAX_MOVED = [0.0005, 0.0005]  # 0.05% of the pixels, per camera
# The far camera's limit: its view-space depth is a float about 3e5 A from the eye, so it is
# rounded to 3e5 x 2^-24 = 0.018 A, which moves the contact lines of touching spheres by about a
# tenth of a pixel (measured 0.43% ParaViz Spheres, 0.52% Point Gaussian at 1e6 A; 5.9% and 11.3%
# while the local origin followed the camera distance instead of the view's extent).
MAX_MOVED_FAR_CAMERA = 0.01
# (position, focal point) relative to the shift: near, then 3x as far (the cube a third as
# large), whose camera distance gives ParaViz Spheres another local origin at 1e6 and 1e9.
CAMERAS = [((72.0, 55.0, 64.0), (15.0, 15.0, 15.0), 30.0),
           ((186.0, 135.0, 162.0), (15.0, 15.0, 15.0), 30.0)]
MIN_FOREGROUND = [5000, 1500]  # sphere pixels the origin's image must have, per camera
# --far-camera: also the first camera's view from 1e4 system sizes away (3e5 A) with a view angle
# as narrow as frames the same (issue 20 item 10: a far camera with a telephoto lens).
FAR_DISTANCE = 3.0e5
SELECT_RECTANGLE = [150, 100, 250, 200]  # pixels of the 400x300 image, around its centre
MIN_SELECTED = 50

parser = argparse.ArgumentParser()
parser.add_argument("--view", choices=("paraviz", "stock"), default="paraviz")
parser.add_argument("--representation", default="ParaViz Spheres")
parser.add_argument("--report-only", action="store_true")
parser.add_argument("--far-camera", action="store_true",
                    help="add the first camera seen from FAR_DISTANCE with a narrow view angle")
parser.add_argument("--out", default=None, help="directory for the images")
args = parser.parse_args()
if args.far_camera:
    import math
    (px, py, pz), focal, angle = CAMERAS[0]
    d = [px - focal[0], py - focal[1], pz - focal[2]]
    near = math.sqrt(sum(x * x for x in d))
    far = [f + x * FAR_DISTANCE / near for f, x in zip(focal, d)]
    narrow = 2 * math.degrees(math.atan(math.tan(math.radians(angle / 2)) * near / FAR_DISTANCE))
    CAMERAS.append((tuple(far), focal, narrow))
    MIN_FOREGROUND.append(MIN_FOREGROUND[0])
    MAX_MOVED.append(MAX_MOVED_FAR_CAMERA)
failures = []
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()


def write_dump(path, pos, types, shift):
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\n" % len(pos))
        f.write("ITEM: BOX BOUNDS pp pp pp\n")
        for _ in range(3):
            f.write("%.6f %.6f\n" % (shift, shift + SIDE))
        f.write("ITEM: ATOMS id type x y z\n")
        for i, (p, t) in enumerate(zip(pos, types)):
            f.write("%d %d %.6f %.6f %.6f\n" % (i + 1, t, p[0] + shift, p[1] + shift, p[2] + shift))


def make_view():
    if args.view == "stock":
        return simple.CreateView("RenderView")
    return paraviz.CreateParaVizRenderView(Compositor="ParaViz")


def render(path, shift):
    """The images of the CAMERAS (one view, so the second frame moves the mapper's local
    origin) and the frame statistics of each."""
    atoms = md.open_atoms(path)
    view = make_view()
    T.style_view(view, (400, 300))
    display, _ = md.show_atoms(atoms, view, color_by="type", radii={1: 0.6, 2: 0.9},
                               representation=args.representation)
    shots = []
    for position, focal, angle in CAMERAS:
        view.CameraPosition = [shift + x for x in position]
        view.CameraFocalPoint = [shift + x for x in focal]
        view.CameraViewUp = [0.0, 1.0, 0.0]
        view.CameraViewAngle = angle
        img = T.capture(view)
        shots.append((img, paraviz.GetFrameStatistics(view) if args.view == "paraviz" else {}))
    extras = {}
    if args.representation == "Point Gaussian":
        extras = point_gaussian_extras(atoms, display, view, shift)
    simple.Delete(view)
    return shots, extras


def selected_ids(extracted):
    """The sorted `id` values of the atoms a selection extracted (fetched to this process)."""
    data = servermanager.Fetch(extracted)
    ids = data.GetPointData().GetArray("id") if data is not None else None
    return sorted(int(ids.GetTuple1(i)) for i in range(ids.GetNumberOfTuples())) if ids else []


def point_gaussian_extras(atoms, display, view, shift):
    """At the first camera: the image with an opacity array, and the number of atoms that
    hardware selection finds in SELECT_RECTANGLE."""
    position, focal, angle = CAMERAS[0]
    view.CameraViewAngle = angle
    view.CameraPosition = [shift + x for x in position]
    view.CameraFocalPoint = [shift + x for x in focal]
    display.OpacityByArray = 1
    display.OpacityArray = ["POINTS", "type"]
    display.OpacityTransferFunction.Points = [1.0, 0.25, 0.5, 0.0, 2.0, 0.9, 0.5, 0.0]
    opacity = T.capture(view)
    display.OpacityByArray = 0
    simple.Render(view)
    simple.SelectSurfacePoints(Rectangle=SELECT_RECTANGLE, View=view)
    extracted = simple.ExtractSelection(Input=atoms)
    extracted.UpdatePipeline()
    selected = selected_ids(extracted)
    simple.Delete(extracted)
    simple.ClearSelection(atoms)
    return {"opacity": opacity, "selected": selected}


rng = np.random.default_rng(11)
pos = rng.random((ATOMS, 3)) * SIDE
types = 1 + (rng.random(ATOMS) < 0.4).astype(int)
tmp = tempfile.mkdtemp(prefix="paraviz_far_")
paraviz.LoadParaViz()
print("far: %d rank(s), %s view, %s" % (ranks, args.view, args.representation))
images = {}
measures = {}
# Point Gaussian: hardware selection in the first view of a pvbatch process finds more points
# than in every later one (measured: 470 atoms at the origin in the first view, 274 in a second
# view at the origin, same data and camera, with or without the local origin), so a first view
# at the origin is rendered and discarded: every shift is then compared in the same state.
warm_up = (0.0,) if args.representation == "Point Gaussian" else ()
for shift in warm_up + SHIFTS:
    path = os.path.join(tmp, "glass_%g.dump" % shift)
    write_dump(path, pos, types, shift)  # pvbatch runs the script on rank 0 only
    shots, extras = render(path, shift)
    os.remove(path)
    images[shift] = shots
    measures[shift] = extras
    for c, (img, stats) in enumerate(shots):
        if args.view == "paraviz" and ranks > 1 and stats.get("compositor") != "ParaViz":
            failures.append("shift %g camera %d: not composited by ParaViz: %s"
                            % (shift, c, stats))
        if args.out:
            os.makedirs(args.out, exist_ok=True)
            T.save_png(img, os.path.join(args.out, "far_%g_camera%d.png" % (shift, c)))
os.rmdir(tmp)

for c in range(len(CAMERAS)):
    ref, ref_stats = images[0.0][c]
    _, ref_fg = T.compare(ref, ref)
    for shift in SHIFTS[1:]:
        img, stats = images[shift][c]
        moved, _ = T.compare(img, ref)
        _, fg = T.compare(img, img)
        print("shift %g camera %d: %.4f%% of the pixels moved (%d sphere pixels, %d at the origin)"
              % (shift, c, 100 * moved, fg, ref_fg))
        if ref_fg < MIN_FOREGROUND[c] or moved > MAX_MOVED[c]:
            failures.append("shift %g camera %d: %.4f%% of the pixels moved (at most %.2f%%)"
                            % (shift, c, 100 * moved, 100 * MAX_MOVED[c]))
        if stats.get("order") != ref_stats.get("order"):
            failures.append("shift %g camera %d: rank order %s, at the origin %s"
                            % (shift, c, stats.get("order"), ref_stats.get("order")))

if args.representation == "Point Gaussian":
    ref = measures[0.0]
    _, ref_fg = T.compare(ref["opacity"], ref["opacity"])
    for shift in SHIFTS[1:]:
        m = measures[shift]
        moved, _ = T.compare(m["opacity"], ref["opacity"])
        print("shift %g opacity array: %.4f%% of the pixels moved (%d splat pixels at the "
              "origin); selection: %d atoms (%d at the origin, %d of them the same)"
              % (shift, 100 * moved, ref_fg, len(m["selected"]), len(ref["selected"]),
                 len(set(m["selected"]) & set(ref["selected"]))))
        if ref_fg < MIN_FOREGROUND[0] or moved > MAX_MOVED[0]:
            failures.append("shift %g opacity array: %.4f%% of the pixels moved"
                            % (shift, 100 * moved))
        # Hardware selection in the ParaViz view finds nothing, at the origin too (its
        # compositor does not carry the selection passes): checked in the stock view only.
        if args.view == "stock" and (len(ref["selected"]) < MIN_SELECTED
                                     or m["selected"] != ref["selected"]):
            failures.append("shift %g selection: %d atoms, at the origin %d (the same ones, "
                            "at least %d)" % (shift, len(m["selected"]), len(ref["selected"]),
                                              MIN_SELECTED))

if failures and not args.report_only:
    for f in failures:
        print("FAILURE:", f)
    sys.exit(1)
print("far from the origin test passed" if not failures else "far: measured (report only)")
