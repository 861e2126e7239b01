"""A triclinic cell cut in its fractional coordinates (a parallelepiped grid), exact.

Run:  mpirun -np N pvbatch --disable-xdisplay-test test_pvbatch_triclinic.py [--out DIR]

Data: a LAMMPS dump of 900 random atoms in a triclinic box tilted by xy = 6, xz = 3, yz = -2.5
(edges 12, 10, 8: A and B 31 degrees apart from orthogonal, C 26 degrees off the z axis), radii
by type 0.35 to 0.65, so spheres straddle every tilted face. The ParaViz LAMMPS reader cuts the
cell into FactorGrid(N) parallelepipeds (decomposition metadata with ParaVizCell) with ghost
atoms across the tilted faces; box-clipped ParaViz Spheres in the ParaViz Render View must equal
the one-rank render of the same atoms (the stock Render View, every atom on rank 0) but for
depth ties (exact_testing.py, at most 0.05% of the foreground) and render-path pixels (where
the same ranks drawing the same atoms cut along the axes, over the bounding box, show exactly
the same value: at most 0.1%, as in test_pvbatch_balance.py; seen: one pixel at the rim of a
sphere beside a crossing), for nine cameras: outside, the
eye inside the cell, looking along each edge vector (every face containing it edge-on), the eye
exactly on the first tilted cut plane looking along it (odd image size: a pixel column lies in
the plane), a far eye, and parallel projections along B and oblique. Also checked: the
statistics say compositor=ParaViz, partition=metadata and layout=<grid>-cell in every frame, the
atoms are counted once, and the parallelepipeds (equal volumes) hold equal atom counts up to
noise (busiest at most 1.15 of the mean; the same grid over the cell's axis-aligned bounding
box is printed beside it: 1.62 at 3 ranks, 1.76 at 7).
"""
import builtins
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402

T.setup_paths()
import numpy as np  # noqa: E402
import exact_testing as E  # noqa: E402

args, N, _ = E.start()
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402

SIZE = (241, 201)
LX, LY, LZ, XY, XZ, YZ = 12.0, 10.0, 8.0, 6.0, 3.0, -2.5
EDGES = np.array([[LX, 0, 0], [XY, LY, 0], [XZ, YZ, LZ]])  # rows A, B, C
RADIUS = "0.2 + 0.15 * type"
MAX_PATH_FRACTION = 0.001


def write_dump(path, npy):
    """The triclinic dump (bounds as LAMMPS writes them) and its atoms as .npy (parsed back)."""
    rng = np.random.default_rng(4)
    x = rng.random((900, 3)) @ EDGES
    types = 1 + rng.integers(0, 3, len(x))
    lines = ["%d %d %.5f %.5f %.5f" % (i + 1, t, p[0], p[1], p[2])
             for i, (t, p) in enumerate(zip(types, x))]
    xlo, xhi = builtins.min(0, XY, XZ, XY + XZ), LX + builtins.max(0, XY, XZ, XY + XZ)
    ylo, yhi = builtins.min(0, YZ), LY + builtins.max(0, YZ)
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\n" % len(lines))
        f.write("ITEM: BOX BOUNDS xy xz yz pp pp pp\n%g %g %g\n%g %g %g\n%g %g %g\n"
                % (xlo, xhi, XY, ylo, yhi, XZ, 0.0, LZ, YZ))
        f.write("ITEM: ATOMS id type x y z\n" + "\n".join(lines) + "\n")
    parsed = np.array([[float(v) for v in ln.split()[1:]] for ln in lines])
    np.save(npy, parsed[:, [1, 2, 3, 0]])  # x, y, z, type
    return len(lines)


def at(f):
    """The Cartesian point at fractional coordinates f."""
    return tuple(float(v) for v in np.array(f) @ EDGES)


def first_cut():
    """(axis, fraction) of the first interior cut of FactorGrid(N) over [0, 1]^3."""
    dims = paraviz.FactorGrid(N)
    for a in range(3):
        if dims[a] > 1:
            return a, 1.0 / dims[a]
    return None


def cameras():
    centre = at((0.5, 0.5, 0.5))
    cams = [
        ("outside", (40.0, 30.0, 35.0), centre, (0, 0, 1), 0),
        ("inside", at((0.3, 0.4, 0.5)), at((0.7, 0.6, 0.4)), (0, 0, 1), 0),
        ("along A", tuple(np.array(centre) - 3.0 * EDGES[0]), centre, (0, 0, 1), 0),
        ("along B", tuple(np.array(centre) - 3.0 * EDGES[1]), centre, (0, 0, 1), 0),
        ("along C", tuple(np.array(centre) + 3.0 * EDGES[2]), centre, (0, 1, 0), 0),
        ("far", tuple(np.array(centre) + 4000.0 * np.array([1.0, 0.7, 0.9])), centre, (0, 0, 1), 0),
        ("parallel along B", tuple(np.array(centre) - 3.0 * EDGES[1]), centre, (0, 0, 1), 1),
        ("parallel oblique", (-20.0, 25.0, 30.0), centre, (0, 0, 1), 1),
    ]
    cut = first_cut()
    if cut is not None:
        a, s = cut
        # The eye on the cut plane f_a = s, looking along the plane (both points in it).
        f_eye, f_fp = [0.4, 0.35, 0.45], [0.6, 0.65, 0.55]
        f_eye[a] = f_fp[a] = s
        f_eye[(a + 1) % 3] = -0.8
        cams.append(("on the first cut", at(f_eye), at(f_fp), (0, 0, 1) if a != 2 else (0, 1, 0),
                     0))
    return cams


def main():
    failures = []
    tmp, dump, npy, total = T.dump_fixture("paraviz_triclinic_", write_dump)
    atoms = np.load(npy)[:, [3, 0, 1, 2]]
    atoms = np.column_stack([atoms, E.radii(atoms, RADIUS)])
    view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    ref_view = simple.CreateView("RenderView")
    for v in (view, ref_view):
        T.style_view(v, SIZE)
        v.RemoteRenderThreshold = 0
    E.show(E.with_radius(T.serial_atoms_source(npy), RADIUS), ref_view)
    simple.Render(ref_view)
    reader = simple.ParaVizLAMMPSReader(FileName=dump)
    radius = E.with_radius(reader, RADIUS)
    E.show(radius, view)
    simple.Render(view)
    # The same atoms cut along the axes (the grid over the bounding box), drawn by the same
    # ranks through the same path: where it shows exactly the parallelepipeds' pixel, a
    # difference from the reference is the render path's (MAX_PATH_FRACTION).
    box_view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    T.style_view(box_view, SIZE)
    box_view.RemoteRenderThreshold = 0
    xyz = np.load(npy)[:, :3]
    bounds = [float(v) for a in range(3) for v in (xyz[:, a].min() - 1, xyz[:, a].max() + 1)]
    E.show(simple.ParaVizPartition(Input=radius, DomainBounds=bounds), box_view)
    simple.Render(box_view)
    grid = "%dx%dx%d" % tuple(paraviz.FactorGrid(N))
    for cam in cameras():
        for v in (view, ref_view, box_view):
            E.set_camera(v, cam)
            if cam[0] == "far":
                v.CameraViewAngle = 0.3
        img = T.capture(view)
        ref = T.capture(ref_view)
        box = T.capture(box_view)
        path = (img != ref).any(axis=2) & (img == box).all(axis=2)
        bad, ties, fg = E.differing(view, img, ref, atoms[:, :4], atoms[:, 4], exempt=path)
        path = int(path.sum())
        s = paraviz.GetFrameStatistics(view)
        ratio = s.get("atoms_max", 0) * N / builtins.max(s.get("atoms", 1), 1)
        print("np=%d %-20s differing_px=%d depth_ties=%d render_path_px=%d foreground_px=%d "
              "layout=%s atoms_max/mean=%.3f" % (N, cam[0], bad, ties, path, fg, s.get("layout"),
                                                 ratio))
        if args.out:
            T.save_png(img, os.path.join(args.out, "triclinic_np%d_%s.png"
                                         % (N, cam[0].replace(" ", "_"))))
        if bad != 0:
            failures.append("%s: %d pixels differ from the one-rank render (not depth ties)"
                            % (cam[0], bad))
        if path > MAX_PATH_FRACTION * fg:
            failures.append("%s: %d render-path pixels of %d" % (cam[0], path, fg))
        if ties > E.MAX_TIE_FRACTION * fg:
            failures.append("%s: %d depth-tie pixels of %d" % (cam[0], ties, fg))
        if fg < 200:
            failures.append("%s: reference nearly empty (%d px)" % (cam[0], fg))
        if N > 1:
            want = {"compositor": "ParaViz", "partition": "metadata", "layout": grid + "-cell"}
            if s.get("atoms") != total:
                failures.append("%s: atoms=%s, expected %d" % (cam[0], s.get("atoms"), total))
            for k, w in want.items():
                if s.get(k) != w:
                    failures.append("%s: %s=%s, expected %s" % (cam[0], k, s.get(k), w))
    # The same grid over the cell's axis-aligned bounding box, for the balance it gives.
    x = atoms[:, 1:4]
    lo, hi = x.min(axis=0), x.max(axis=0)
    dims = paraviz.FactorGrid(N)
    cells = np.minimum(((x - lo) / (hi - lo + 1e-12) * dims).astype(int), np.array(dims) - 1)
    counts = np.bincount(cells[:, 0] + dims[0] * (cells[:, 1] + dims[1] * cells[:, 2]),
                         minlength=N)
    aabb = counts.max() * N / len(x)
    print("np=%d the same grid over the bounding box: atoms_max/mean=%.3f" % (N, aabb))
    # Equal volumes: equal atom counts but for the noise of 900 random atoms.
    if N > 1 and not ratio <= 1.15:
        failures.append("the parallelepipeds hold uneven atom counts (busiest %.3f of the mean; "
                        "the bounding box's grid: %.3f)" % (ratio, aabb))
    return failures


T.report(main(), "triclinic test passed on %d rank(s)" % N)
