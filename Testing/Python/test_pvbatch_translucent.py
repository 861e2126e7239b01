"""Translucent ParaViz Spheres composited in visibility order, against a one-rank render.

Run:  mpirun -np N pvbatch --disable-xdisplay-test test_pvbatch_translucent.py [--out DIR]
 or:  pvpython test_pvbatch_translucent.py --server-np N --mpiexec MPIRUN [--mpiflags "..."]
      --pvserver PVSERVER           (client-server: starts `mpirun -np N pvserver` itself)

Data: the LAMMPS dump of test_pvbatch_exact.py's kind (700 random atoms in a 12 x 10 x 8 cell,
radii by type 0.35 to 0.65, so spheres straddle every cut face), read by the ParaViz LAMMPS
reader, given radii by a Calculator and partitioned (ParaViz Partition: ghosts within the
largest radius), shown as box-clipped ParaViz Spheres in the ParaViz Render View. The reference
is a second ParaViz Render View showing the same atoms, every one of them on rank 0 (the same
numbers, parsed from the same text): one renderer peels and blends them all, the other ranks
add nothing (their images are empty), so it is a one-rank render. At one rank the ParaViz view
is also compared with the stock Render View (same peeling): ParaViz adds nothing there.

Scenes: Opacity 0.5 seen from outside, from inside box 0, with the eye on the first x cut
looking along it, along x (every x cut edge-on), along z, in parallel projection; Opacity 0.2
and 0.8; a per-atom opacity from the type array (the colour map's opacity mapping: 0.25, 0.55,
0.9); a translucent layer over an opaque core (a second representation of the same atoms,
opaque, radius 0.25); the IceT and ZBuffer compositors of the view (they cannot blend: the view
warns and the ParaViz compositor blends instead). Depth peeling runs until no layer is left
(ExactTranslucency, the view's default), so every rank's sub-image is exact for its box and the
blend of the sub-images in visibility order is the one-rank image up to rounding.

Tolerance (the issue's): at most MAX_FAR_FRACTION (0.01%) of the pixels may differ from the
reference by more than 24/255 in a channel. Why not 0: the sub-images are 8-bit premultiplied
colours blended once more per rank (a rounding of up to half a level each), and where two
fragments lie at the same depth (spheres crossing) their order may differ between two
rasterizations. FXAA is off in both views: its edge test flips on such 1-2 level differences
and then moves an isolated pixel by about 27 levels (seen: 5 such pixels of 48,000 at 7 ranks
with FXAA, none without). Printed: the largest difference and the pixels off by more than 4.
Also checked: the statistics say blend=1 and compositor=ParaViz in every translucent frame
(requested=IceT / ZBuffer where asked), blend=0 in an opaque frame, and the image is not empty.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402
import exact_testing as E  # noqa: E402

T.setup_paths()
import numpy as np  # noqa: E402

args, N, server = E.start()
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402

SIZE = (240, 200)
CELL = (0.0, 12.0, 0.0, 10.0, 0.0, 8.0)
RADIUS = "0.2 + 0.15 * type"
MAX_FAR_FRACTION = 0.0001
DIMS = paraviz.FactorGrid(N)
BOX0 = [(CELL[2 * a + 1] - CELL[2 * a]) / DIMS[a] for a in range(3)]
XCUT = CELL[0] + BOX0[0] if DIMS[0] > 1 else 6.0
CENTER = [0.5 * (CELL[2 * a] + CELL[2 * a + 1]) for a in range(3)]
CAMERAS = {
    "outside": ("outside", (26.0, 19.0, 22.0), CENTER, (0, 1, 0), 0),
    "inside box 0": ("inside box 0", (0.5 * BOX0[0], 0.5 * BOX0[1], 0.5 * BOX0[2]),
                     (0.5 * BOX0[0] + 4.0, 0.5 * BOX0[1] + 3.0, 0.5 * BOX0[2] + 1.0), (0, 0, 1), 0),
    "on the x cut": ("on the x cut", (XCUT, -6.0, 4.0), (XCUT, 9.0, 3.0), (0, 0, 1), 0),
    "along x": ("along x", (34.0, 5.2, 4.1), (6.0, 5.2, 4.1), (0, 0, 1), 0),
    "along z": ("along z", (6.05, 5.1, 34.0), (6.05, 5.1, 4.0), (0, 1, 0), 0),
    "parallel": ("parallel", (-10.0, 20.0, 15.0), CENTER, (0, 0, 1), 1),
}


def write_dump(path, npy):
    rng = np.random.default_rng(11)
    lo, hi = np.array(CELL[0::2]), np.array(CELL[1::2])
    x = lo + (hi - lo) * rng.random((700, 3))
    types = 1 + rng.integers(0, 3, len(x))
    # No sphere may hold a camera's eye.
    eyes = np.array([c[1] for c in CAMERAS.values() if not c[4]])
    gap = np.linalg.norm(x[:, None, :] - eyes[None, :, :], axis=2).min(axis=1)
    keep = gap > 0.25 + 0.2 * types + 0.3
    return E.write_dump(path, npy, x[keep], types[keep], CELL)


def per_atom_opacity(on):
    """The type colour map's opacity mapping (types 1, 2, 3: opacity 0.25, 0.55, 0.9)."""
    lut = simple.GetColorTransferFunction("type")
    pwf = simple.GetOpacityTransferFunction("type")
    pwf.Points = [1.0, 0.25, 0.5, 0.0, 2.0, 0.55, 0.5, 0.0, 3.0, 0.9, 0.5, 0.0]
    pwf.RescaleTransferFunction(1.0, 3.0)
    lut.EnableOpacityMapping = 1 if on else 0


def check(name, views, failures, expect_blend=True, requested=None):
    """Renders the ParaViz view and the reference with the same camera; appends failures."""
    view, ref_view = views
    img = T.capture(view)
    ref = T.capture(ref_view)
    d = np.abs(img.astype(int) - ref.astype(int)).max(axis=2)
    far = int((d > 24).sum())
    fg = T.compare(ref, ref)[1]
    stats = paraviz.GetFrameStatistics(view)
    print("np=%d %-34s px_over_24=%d px_over_4=%d max_diff=%d foreground_px=%d compositor=%s "
          "requested=%s blend=%s composite_s=%s render_s=%s"
          % (N, name, far, int((d > 4).sum()), int(d.max()), fg, stats.get("compositor"),
             stats.get("requested"), stats.get("blend"), stats.get("composite_s"),
             stats.get("render_s")))
    if args.out:
        stem = os.path.join(args.out, "translucent_np%d_%s" % (N, name.replace(" ", "_")))
        T.save_png(img, stem + ".png")
        T.save_png(ref, stem + "_reference.png")
    if far > MAX_FAR_FRACTION * d.size:
        failures.append("%s: %d pixels differ by more than 24/255 (at most %.2f%% of %d)"
                        % (name, far, 100 * MAX_FAR_FRACTION, d.size))
    if fg < 2000:
        failures.append("%s: reference nearly empty (%d px)" % (name, fg))
    if N > 1:
        want = {"compositor": "ParaViz", "blend": 1 if expect_blend else 0}
        if requested:
            want["requested"] = requested
        for k, w in want.items():
            if stats.get(k) != w:
                failures.append("%s: %s=%s, expected %s" % (name, k, stats.get(k), w))


def main():
    failures = []
    import tempfile
    tmp = tempfile.mkdtemp(prefix="paraviz_translucent_")
    dump, npy = os.path.join(tmp, "atoms.dump"), os.path.join(tmp, "atoms.npy")
    total = write_dump(dump, npy)
    reader = simple.ParaVizLAMMPSReader(FileName=dump)
    partitioned = simple.ParaVizPartition(Input=E.with_radius(reader, RADIUS))
    ref_src = E.with_radius(T.serial_atoms_source(npy), RADIUS)
    view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    ref_view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    reps = []
    for v, src in ((view, partitioned), (ref_view, ref_src)):
        T.style_view(v, SIZE)
        v.UseFXAA = 0  # see the tolerance above
        reps.append(E.show(src, v))
    views = (view, ref_view)
    print("np=%d grid %s: %d atoms" % (N, DIMS, total))

    def set_all(cam, **props):
        for v in views:
            E.set_camera(v, cam)
        for r in reps:
            for k, value in props.items():
                setattr(r, k, value)

    set_all(CAMERAS["outside"], Opacity=1.0)
    check("opaque, outside", views, failures, expect_blend=False)
    for cam in CAMERAS.values():
        set_all(cam, Opacity=0.5)
        check("opacity 0.5, " + cam[0], views, failures)
    for opacity in (0.2, 0.8):
        set_all(CAMERAS["outside"], Opacity=opacity)
        check("opacity %.1f, outside" % opacity, views, failures)
    # Per-atom opacity from an array: the colour map's opacity mapping, actor opacity 1.
    set_all(CAMERAS["along z"], Opacity=1.0)
    per_atom_opacity(True)
    check("per-atom opacity, along z", views, failures)
    set_all(CAMERAS["inside box 0"])
    check("per-atom opacity, inside box 0", views, failures)
    per_atom_opacity(False)
    # A translucent layer over an opaque core: the same atoms again through a Calculator (a
    # second representation; it keeps the partition's metadata and ghosts), opaque, radius 0.25.
    cores = []
    for v, src in ((view, partitioned), (ref_view, ref_src)):
        core = E.show(E.with_radius(src, "0.25 + 0 * type"), v)
        core.Opacity = 1.0
        cores.append(core)
    for r in reps:
        r.Opacity = 0.4
    for v in views:
        E.set_camera(v, CAMERAS["outside"])
    check("opacity 0.4 over an opaque core", views, failures)
    for v in views:
        E.set_camera(v, CAMERAS["on the x cut"])
    check("opacity 0.4 over a core, on the cut", views, failures)
    for core in cores:
        core.Visibility = 0
    # The view's other compositors cannot blend: the ParaViz compositor does it for them.
    for mode in ("IceT", "ZBuffer"):
        view.Compositor = mode
        set_all(CAMERAS["along x"], Opacity=0.5)
        check("opacity 0.5, along x (%s)" % mode, views, failures,
              requested=mode if N > 1 else None)
    return failures


def check_stock_view(failures):
    """One rank: the ParaViz view's translucent image equals the stock Render View's."""
    import tempfile
    tmp = tempfile.mkdtemp(prefix="paraviz_translucent_stock_")
    dump, npy = os.path.join(tmp, "atoms.dump"), os.path.join(tmp, "atoms.npy")
    write_dump(dump, npy)
    src = E.with_radius(simple.ParaVizLAMMPSReader(FileName=dump), RADIUS)
    view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    stock = simple.CreateView("RenderView")
    stock.MaximumNumberOfPeels = 1 << 16  # the ParaViz view's exact translucency
    for v in (view, stock):
        T.style_view(v, SIZE)
        E.show(src, v).Opacity = 0.5
        E.set_camera(v, CAMERAS["outside"])
    a, b = T.capture(view), T.capture(stock)
    d = np.abs(a.astype(int) - b.astype(int)).max(axis=2)
    print("np=1 ParaViz view against the stock Render View: %d px differ, max %d"
          % (int((d > 0).sum()), int(d.max())))
    if int((d > 24).sum()) > MAX_FAR_FRACTION * d.size:
        failures.append("one rank: the ParaViz view differs from the stock view on %d px"
                        % int((d > 24).sum()))


failures = main()
if N == 1:
    check_stock_view(failures)
E.stop_server(server)
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("translucent test passed on %d rank(s)" % N)
