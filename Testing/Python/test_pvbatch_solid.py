"""pvbatch test: `paraviz.md.show_atoms(color_by=None)` on a dump with only `x y z` columns.

Run:  mpirun -np N pvbatch --disable-xdisplay-test test_pvbatch_solid.py
(with PARAVIZ_PLUGIN_DIR set and an X display; see Testing/Python/CMakeLists.txt).

A LAMMPS dump whose atoms have no column but `x y z` (no id, no type) is opened with
`md.open_atoms` and shown with `md.show_atoms(color_by=None)`: before the fix this raised
"invalid association string 'NONE'" in ParaView 5.11's ColorBy. Checks: no exception, the
display colors by no array, the image shows the spheres in the one solid color (white, shaded:
every sphere pixel is grey), and the view composited them with ParaViz. Then colors the same
display by an array and back to solid (color_atoms), and checks that coloring by a column the
dump lacks names the columns it has.
"""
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

ATOMS = 400
failures = []


def write_xyz_only_dump(path):
    """400 atoms on a jittered grid in a 20 A cube, columns x y z only."""
    rng = np.random.default_rng(3)
    g = np.stack(np.meshgrid(*[np.arange(8)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)[:ATOMS]
    pos = 1.25 + 2.5 * g + rng.uniform(-0.3, 0.3, g.shape)
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\n" % ATOMS)
        f.write("ITEM: BOX BOUNDS pp pp pp\n0 20\n0 20\n0 20\nITEM: ATOMS x y z\n")
        for p in pos:
            f.write("%.4f %.4f %.4f\n" % tuple(p))


def grey_sphere_pixels(img):
    """(pixels that are not background, of them the pixels that are not grey)."""
    bg = np.array([38, 38, 51])
    fg = np.abs(img.astype(int) - bg).max(axis=2) > 8
    spread = img.astype(int).max(axis=2) - img.astype(int).min(axis=2)
    return int(fg.sum()), int((fg & (spread > 6)).sum())


paraviz.LoadParaViz()
tmp = tempfile.mkdtemp(prefix="paraviz_solid_")
dump = os.path.join(tmp, "xyz_only.dump")
write_xyz_only_dump(dump)  # pvbatch runs the script on rank 0 only

atoms = md.open_atoms(dump)
view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
T.style_view(view)
view.CameraPosition = [45, 38, 52]
view.CameraFocalPoint = [10, 10, 10]
view.CameraViewUp = [0, 1, 0]
try:
    # Point Gaussian, as when this test was written: its flat shading keeps a white sphere grey,
    # which the pixel check below relies on. (ParaViz Spheres are lit by ParaView's warm/cool
    # light kit and, measured here, also leave one off-grey pixel per sphere: a separate defect.)
    display, last = md.show_atoms(atoms, view, color_by=None, radii=None,
                                  representation="Point Gaussian")
except Exception as e:  # the bug: RuntimeError: invalid association string 'NONE'
    display, last = None, None
    failures.append("show_atoms(color_by=None) raised %s: %s" % (type(e).__name__, e))

if display is not None:
    if display.ColorArrayName[1]:
        failures.append("solid color expected, display colors by %r" % display.ColorArrayName[1])
    img = T.capture(view)
    fg, colored = grey_sphere_pixels(img)
    print("solid: %d sphere pixels, %d not grey" % (fg, colored))
    if fg < 2000:
        failures.append("only %d sphere pixels in the solid-color image" % fg)
    if colored > 0.01 * fg:
        failures.append("%d of %d sphere pixels are not the solid (grey-shaded) color"
                        % (colored, fg))
    stats = paraviz.GetFrameStatistics(view)
    if stats.get("compositor") != "ParaViz":
        failures.append("not composited by ParaViz: %s" % stats)

    # Colored by an array, then solid again.
    md.color_atoms(display, last, "radius", categorical=False)
    if display.ColorArrayName[1] != "radius":
        failures.append("color_atoms('radius') left ColorArrayName %r" % display.ColorArrayName[1])
    md.color_atoms(display, last, None)
    if display.ColorArrayName[1]:
        failures.append("color_atoms(None) after an array left %r" % display.ColorArrayName[1])
    fg, colored = grey_sphere_pixels(T.capture(view))
    if fg < 2000 or colored > 0.01 * fg:
        failures.append("back to solid: %d sphere pixels, %d not grey" % (fg, colored))

    # A column the dump does not have: a clear error naming what it has.
    try:
        md.color_atoms(display, last, "type")
        failures.append("color_by='type' on an x y z-only dump did not raise")
    except ValueError as e:
        if "no point array 'type'" not in str(e) or "radius" not in str(e):
            failures.append("unclear error for a missing column: %s" % e)

if failures:
    for f in failures:
        print("FAILURE:", f)
    sys.exit(1)
print("solid color test passed")
