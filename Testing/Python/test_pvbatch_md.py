"""pvbatch test of the ParaViz Render View on a LAMMPS dump, as a molecular-dynamics user opens it.

Run:  mpirun -np N pvbatch --disable-xdisplay-test test_pvbatch_md.py [--out DIR]
(with PARAVIZ_PLUGIN_DIR set and an X display; see Testing/Python/CMakeLists.txt; registered
with a prime rank count, 5, so the grid is 5x1x1).

Writes a LAMMPS text dump with a triclinic box (`ITEM: BOX BOUNDS xy xz yz`), scaled coordinates
in an unusual column order (`type id zs xs ys vx`) and two timesteps; the atoms fill only the
lower 45% of the x range, so the upper ranks are empty. Opens it with the ParaViz LAMMPS reader
(parallel read), shows Point Gaussian spheres, and compares the ParaViz, ZBuffer and IceT images
with a serial render of the same atoms (their Cartesian coordinates computed here from the
scaled ones, all on rank 0, in a second ParaViz Render View) for four cameras: outside, inside
the domain, parallel projection, far away; then the second timestep and a window resize.
The spheres are small against the atom spacing (radius 0.15, spacing about 1.5), so spheres that
cross a cut are rare and the images must agree up to rasterization ties (THRESHOLD below).
Also checks the point count, the statistics (compositor, 5 ranks, image size after the resize,
partition=metadata, messages > 0, a full rank order, empty ranks idle) and that the
inside camera's order starts with the viewer's box.
"""
import builtins
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402

T.setup_paths()
import numpy as np  # noqa: E402
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402
import paraviz.md as md  # noqa: E402

# Fraction of pixels that may differ by more than 24/255: rasterization ties between equally
# deep splat fragments (measured 0 at 5 ranks for these cameras). IceT: flat splat depth ties,
# as in test_pvbatch_parity.py.
THRESHOLD = 0.005
THRESHOLD_ICET = 0.02
ATOMS = 1500
RADIUS = 0.15
TILT = (3.0, -2.0, 1.5)  # xy xz yz
CELL = (0.0, 30.0, 0.0, 20.0, 0.0, 25.0)  # xlo xhi ylo yhi zlo zhi

args, N = T.test_setup()
failures = []


def write_dump(path, cart_path):
    """Writes the dump (rank 0 only) and the Cartesian coordinates of both steps (.npy)."""
    xy, xz, yz = TILT
    xlo, xhi, ylo, yhi, zlo, zhi = CELL
    rng = np.random.default_rng(7)
    steps = []
    with open(path, "w") as f:
        for step in (0, 100):
            s = rng.random((ATOMS, 3))
            s[:, 0] *= 0.45  # upper ranks stay empty
            f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n" % (step, ATOMS))
            f.write("ITEM: BOX BOUNDS xy xz yz pp pp pp\n")
            f.write("%g %g %g\n" % (xlo + builtins.min(0, xy, xz, xy + xz),
                                      xhi + builtins.max(0, xy, xz, xy + xz), xy))
            f.write("%g %g %g\n" % (ylo + builtins.min(0, yz), yhi + builtins.max(0, yz), xz))
            f.write("%g %g %g\n" % (zlo, zhi, yz))
            f.write("ITEM: ATOMS type id zs xs ys vx\n")
            for i in range(ATOMS):
                f.write("%d %d %.7f %.7f %.7f %.3f\n" % (1 + i % 2, i + 1, s[i, 2], s[i, 0], s[i, 1],
                                                        rng.normal()))
            # Read back what was written (7 decimals) so the reference uses the same numbers.
            s = np.round(s, 7)
            lx, ly, lz = xhi - xlo, yhi - ylo, zhi - zlo
            x = xlo + s[:, 0] * lx + s[:, 1] * xy + s[:, 2] * xz
            y = ylo + s[:, 1] * ly + s[:, 2] * yz
            z = zlo + s[:, 2] * lz
            steps.append(np.stack([x, y, z, 1 + np.arange(ATOMS) % 2], axis=1))
    np.save(cart_path, np.stack(steps))


def show(src, view):
    rep = simple.Show(src, view)
    rep.SetRepresentationType("Point Gaussian")
    rep.ShaderPreset = "Sphere"
    rep.GaussianRadius = RADIUS
    return T.color_by_type(rep, view)


tmp = tempfile.mkdtemp(prefix="paraviz_md_")
dump = os.path.join(tmp, "triclinic.dump")
cart = os.path.join(tmp, "cartesian.npy")
write_dump(dump, cart)  # pvbatch runs the script on rank 0 only

atoms = simple.ParaVizLAMMPSReader(FileName=dump)
atoms.UpdatePipeline(0.0)
npts, nghosts = md.count_atoms(atoms)  # each atom once, and its ghost copies
print("points:", npts, "(owned),", nghosts, "ghosts, times:", list(atoms.TimestepValues))
if npts != ATOMS:
    failures.append("reader delivered %d points, expected %d" % (npts, ATOMS))
if list(atoms.TimestepValues) != [0.0, 100.0]:
    failures.append("time steps %s, expected [0, 100]" % list(atoms.TimestepValues))

refs = []
for step in (0, 1):
    refs.append(T.serial_atoms_source(cart, step))

view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
T.style_view(view, (240, 200))
show(atoms, view)
ref_view = paraviz.CreateParaVizRenderView(Compositor="IceT")
T.style_view(ref_view, (240, 200))
ref_rep = show(refs[0], ref_view)

b = (CELL[0] - 2.0, CELL[0] + 0.45 * 33.0, CELL[2], CELL[3] + 1.5, CELL[4], CELL[5])
c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
L = 30.0
cameras = [
    ("outside", [c[0] + 2 * L, c[1] + 1.5 * L, c[2] + 2.2 * L], c, [0, 1, 0], 0),
    ("inside", [2.0, 8.0, 9.0], [14.0, 16.0, 22.0], [0, 0, 1], 0),
    ("parallel", [c[0] - 2 * L, c[1] + 2 * L, c[2] + 1.2 * L], c, [0, 0, 1], 1),
    ("far", [c[0] + 12 * L, c[1] + 9 * L, c[2] + 13 * L], c, [0, 1, 0], 0),
]


def set_camera(v, cam):
    T.set_camera(v, cam, angle=30, parallel_scale=0.6 * L)


def check(label, img, ref, threshold):
    frac, fg = T.compare(img, ref)
    print("%-22s differing %.5f (limit %.3f), foreground %d" % (label, frac, threshold, fg))
    if args.out:
        T.save_png(img, os.path.join(args.out, "md_%s.png" % label.replace(" ", "_")))
        T.save_png(ref, os.path.join(args.out, "md_%s_reference.png" % label.replace(" ", "_")))
    if frac > threshold:
        failures.append("%s: %.4f of the pixels differ (limit %.3f)" % (label, frac, threshold))
    if fg < 5:
        failures.append("%s: the reference image is empty" % label)


def check_stats(label, mode, width, height, viewer_box=None):
    if N == 1:
        return
    s = paraviz.GetFrameStatistics(view)
    print("%-22s %s" % (label, paraviz.GetFrameStatisticsString(view)))
    if s.get("compositor") != mode:
        failures.append("%s: compositor %s, expected %s" % (label, s.get("compositor"), mode))
    if mode == "IceT":
        return
    want = {"ranks": N, "width": width, "height": height, "partition": "metadata"}
    for k, v in want.items():
        if s.get(k) != v:
            failures.append("%s: %s=%s, expected %s" % (label, k, s.get(k), v))
    if sorted(s.get("order", [])) != list(range(N)):
        failures.append("%s: order %s is not a permutation of the ranks" % (label, s.get("order")))
    elif viewer_box is not None and s["order"][0] != viewer_box:
        failures.append("%s: order %s does not start with the viewer's box %d"
                        % (label, s["order"], viewer_box))
    # Only the ranks with atoms send sub-images: at most (active - 1) point-to-point messages
    # plus one activity allgather per rank; the direct exchange (Auto's choice for ParaViz from 4
    # ranks) adds the masks of its coverage scan among the active ranks only.
    active = 3 if N >= 3 else N
    scan = 0  # (this module's `sum` is VTK's parallel one)
    for d in (1, 2, 4, 8, 16):
        scan += active - d if d < active else 0
    bound = N + active - 1 + (scan if s.get("exchange") == "direct" else 0)
    if not (0 < s.get("messages", 0) <= bound):
        failures.append("%s: messages=%s, expected 1..%d (empty ranks idle, %s)"
                        % (label, s.get("messages"), bound, s.get("exchange")))


for cam in cameras:
    set_camera(ref_view, cam)
    ref = T.capture(ref_view)
    for mode in paraviz.COMPOSITORS:
        view.Compositor = mode
        set_camera(view, cam)
        img = T.capture(view)
        check("%s %s" % (mode, cam[0]), img, ref, THRESHOLD_ICET if mode == "IceT" else THRESHOLD)
        # Viewer inside box 0 (x = 2 < 33/5 - 2 of the 5x1x1 grid) for the inside camera.
        check_stats("%s %s" % (mode, cam[0]), mode, 240, 200,
                    0 if cam[0] == "inside" and N == 5 else None)

# Second timestep, then a resize between renders.
view.Compositor = "ParaViz"
set_camera(view, cameras[0])
set_camera(ref_view, cameras[0])
simple.Hide(refs[0], ref_view)
show(refs[1], ref_view)
view.ViewTime = 100.0
ref_view.ViewTime = 100.0
check("ParaViz timestep 100", T.capture(view), T.capture(ref_view), THRESHOLD)
check_stats("ParaViz timestep 100", "ParaViz", 240, 200)
# (The timestep captures above rendered both views at 240x200. No simple.Render here: its first
# call on a view resets the camera.)
view.ViewSize = [300, 170]
ref_view.ViewSize = [300, 170]
img = T.capture(view)
check("ParaViz resized", img, T.capture(ref_view), THRESHOLD)
check_stats("ParaViz resized", "ParaViz", 300, 170)
if img.shape[:2] != (170, 300):
    failures.append("resized image is %s, expected 170x300" % (img.shape[:2],))

if failures:
    for f in failures:
        print("FAILURE:", f)
    sys.exit(1)
print("md test passed")
