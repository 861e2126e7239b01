"""Balanced and kept decompositions, exact: a nanoparticle in vacuum, partitioned by Bisection
(a k-d tree with equal atoms per rank), by Slabs (a grid with equal atoms per slab) and, after
ParaView's own Redistribute DataSet (its k-d tree), kept where it is (Balance Keep: the layout
recognised from the ranks' bounds, only ghost atoms travel).

Run:  mpirun -np N pvbatch --disable-xdisplay-test test_pvbatch_balance.py [--out DIR]

Data: a LAMMPS dump of a ball of 900 random atoms (radius 3.2, radii by type 0.35 to 0.65, so
spheres straddle every split) off-centre in a 20 x 16 x 12 cell that is mostly vacuum, plus a
small cluster in one corner. For each layout the ParaViz Render View (ParaViz compositor,
box-clipped ParaViz Spheres) must equal the one-rank render of the same atoms (the stock Render
View, every atom on rank 0) but for depth ties (exact_testing.py's test, here up to 0.1% of the
foreground: MAX_TIE_FRACTION says why) for eight cameras: outside, the eye in vacuum inside the domain, the eye
exactly on the layout's first split plane (twice), along x, y and z, and parallel projection.
A pixel where the Uniform layout, rendered by the same N ranks with its cuts elsewhere, shows
exactly the same value as the layout under test is left out of the tie and error counts (at
most MAX_PATH_FRACTION, 0.1%, of the foreground, reported as render_path_px): such a difference
from the reference comes from the render path (the reference is drawn through ParaView's IceT
pass with its own projection, the ParaViz views through the plain camera: the same depth ties at
the same pixels for every layout; seen also: one pixel at the rim of a sphere in front of a
three-sphere junction, which the tie test does not classify), not from how the boxes are cut; a
compositing error at a split, which Uniform does not have, still counts.
The ParaViz LAMMPS reader's own Balance = Bisection (no partition filter) is checked the same
way. Also checked: compositor=ParaViz and partition=metadata in every frame (the IceT fallback never
triggers), layout= names the layout (bisection / the grid; Redistribute DataSet's tree may be
a grid), atoms= counts every atom once,
Bisection's busiest rank holds at most 1% more than the mean (atoms_max against atoms / ranks;
Uniform's imbalance is printed beside it), and Keep moves no owned atom (ExchangeSkipped).
"""
import builtins
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402
import exact_testing as E  # noqa: E402

T.setup_paths()
import numpy as np  # noqa: E402
from exact_testing import differing, radii, set_camera, show, with_radius  # noqa: E402,E501

args, N, _ = E.start()
from paraview import servermanager  # noqa: E402
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402

# Odd: the middle pixel column of a camera whose eye and focal point lie on a split plane looks
# exactly along the plane (without the per-pixel rule for faces seen edge-on, PixelSide.h, the
# Keep layout's first split showed 32 wrong pixels there).
SIZE = (241, 201)
CELL = (0.0, 20.0, 0.0, 16.0, 0.0, 12.0)
BALL = ((5.5, 6.5, 4.5), 3.2, 900)
CLUSTER = ((16.5, 13.0, 9.5), 1.2, 60)
RADIUS = "0.2 + 0.15 * type"
MAX_IMBALANCE = 1.01
# Depth ties (exact_testing.is_tie) may be 0.1% of the foreground here, twice
# test_pvbatch_exact.py's 0.05%: the eyes on the first split look into the dense ball, which then
# fills two thirds of the image with sphere crossings (seen: up to 17 ties in 31,417 px, 0.054%,
# for Slabs at 6 ranks; they are depth ties of crossing spheres, never a wrong sphere over an area).
MAX_TIE_FRACTION = 0.001
MAX_PATH_FRACTION = 0.001
VACUUM_EYE = (13.0, 3.0, 10.0)  # inside the domain, far from every atom


def write_dump(path, npy):
    """The dump and the same numbers as .npy for the reference (parsed back from the text)."""
    rng = np.random.default_rng(23)
    rows = []
    for centre, r, n in (BALL, CLUSTER):
        d = rng.normal(size=(n, 3))
        d *= (r * rng.random((n, 1)) ** (1.0 / 3.0)) / np.linalg.norm(d, axis=1)[:, None]
        rows.append(np.array(centre) + d)
    x = np.concatenate(rows)
    types = 1 + rng.integers(0, 3, len(x))
    return E.write_dump(path, npy, x, types, CELL)


def first_split(partitioned):
    """(axis, position) of the first split of rank 0's decomposition metadata: the root split of
    a bisection, the first interior x (else y, z) cut of a grid; None for one box."""
    fd = partitioned.GetClientSideObject().GetOutputDataObject(0).GetFieldData()
    tree = fd.GetArray("ParaVizBisection")
    if tree is not None:
        axis = int(tree.GetValue(6))
        return (axis, tree.GetValue(7)) if axis >= 0 else None
    for a, name in enumerate(("ParaVizCutsX", "ParaVizCutsY", "ParaVizCutsZ")):
        cuts = fd.GetArray(name)
        if cuts.GetNumberOfTuples() > 2:
            return a, cuts.GetValue(1)
    return None


def cameras(split):
    """The eight cameras, two of them with the eye exactly on `split`."""
    centre = (6.5, 7.0, 5.0)
    cams = [
        ("outside", (30.0, 24.0, 26.0), centre, (0, 1, 0), 0),
        ("eye in vacuum", VACUUM_EYE, BALL[0], (0, 0, 1), 0),
        ("along x", (40.0, 6.6, 4.6), (5.5, 6.6, 4.6), (0, 0, 1), 0),
        ("along y", (5.6, 40.0, 4.4), (5.6, 6.5, 4.4), (0, 0, 1), 0),
        ("along z", (5.4, 6.4, 40.0), (5.4, 6.4, 4.5), (0, 1, 0), 0),
        ("parallel oblique", (-10.0, 20.0, 15.0), centre, (0, 0, 1), 1),
    ]
    if split is not None:
        a, s = split
        eye, fp = [2.0, 1.0, 11.0], [5.5, 6.5, 4.5]
        eye[a] = s
        fp[a] = s  # looking along the plane
        up = (0, 0, 1) if a != 2 else (0, 1, 0)
        cams.append(("on the first split", tuple(eye), tuple(fp), up, 0))
        fp2 = list(BALL[0])
        cams.append(("on the first split, across", tuple(eye), tuple(fp2), up, 0))
    return cams


def check_layout(label, view, ref_view, uniform_view, partitioned, want_layout, atoms, total,
                 failures, imbalance=None):
    """Every camera: the ParaViz image equals the one-rank render but for depth ties and render
    path pixels, with the statistics of a recognised layout."""
    cams = cameras(first_split(partitioned))
    for cam in cams:
        for v in (view, ref_view, uniform_view):
            set_camera(v, cam)
        img = T.capture(view)
        ref = T.capture(ref_view)
        uni = T.capture(uniform_view)
        # Pixels that differ from the reference where the Uniform layout (its cuts elsewhere)
        # renders exactly the same value: the render path's, not the decomposition's.
        path = (img != ref).any(axis=2) & (img == uni).all(axis=2)
        bad, ties, fg = differing(view, img, ref, atoms[:, :4], atoms[:, 4], exempt=path)
        path = int(path.sum())
        stats = paraviz.GetFrameStatistics(view)
        name = "%s, %s" % (label, cam[0])
        ratio = stats.get("atoms_max", 0) * N / builtins.max(stats.get("atoms", 1), 1)
        print("np=%d %-40s differing_px=%d depth_ties=%d render_path_px=%d foreground_px=%d "
              "layout=%s atoms=%s atoms_max/mean=%.3f" % (N, name, bad, ties, path, fg,
                                                          stats.get("layout"), stats.get("atoms"),
                                                          ratio))
        if args.out:
            stem = os.path.join(args.out, "balance_np%d_%s" % (N, name.replace(" ", "_")))
            T.save_png(img, stem.replace(",", "") + ".png")
            T.save_png(ref, stem.replace(",", "") + "_reference.png")
        if bad != 0:
            failures.append("%s: %d pixels differ from the one-rank render (not depth ties)"
                            % (name, bad))
        if path > MAX_PATH_FRACTION * fg:
            failures.append("%s: %d render-path pixels of %d" % (name, path, fg))
        if ties > MAX_TIE_FRACTION * fg:
            failures.append("%s: %d depth-tie pixels of %d" % (name, ties, fg))
        if fg < 200:
            failures.append("%s: reference nearly empty (%d px)" % (name, fg))
        if N > 1:
            want = {"compositor": "ParaViz", "partition": "metadata", "atoms": total}
            if want_layout is not None:
                want["layout"] = want_layout
            elif not re.fullmatch(r"bisection|\d+x\d+x\d+", str(stats.get("layout"))):
                failures.append("%s: layout=%s, expected a grid or a bisection"
                                % (name, stats.get("layout")))
            for k, w in want.items():
                if stats.get(k) != w:
                    failures.append("%s: %s=%s, expected %s" % (name, k, stats.get(k), w))
            if imbalance is not None and ratio > imbalance:
                failures.append("%s: the busiest rank draws %.3f times the mean, more than %.2f"
                                % (name, ratio, imbalance))


SAME_ATOMS_SCRIPT = r'''
import numpy as np
from vtkmodules.vtkCommonCore import vtkPoints, vtkIntArray
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
def rows(ds, owned_only):
    if ds.GetNumberOfPoints() == 0:
        return np.zeros((0, 3))
    p = vtk_to_numpy(ds.GetPoints().GetData()).astype(float)
    g = ds.GetPointData().GetArray("vtkGhostType")
    if owned_only and g is not None:
        p = p[vtk_to_numpy(g) == 0]
    return p[np.lexsort(p.T[::-1])]
a = rows(self.GetInputDataObject(0, 0), False)
b = rows(self.GetInputDataObject(0, 1), True)
info = self.GetOutputInformation(0)
piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
pts = vtkPoints(); pts.InsertNextPoint(piece, 0, 0)
same = vtkIntArray(); same.SetName("same"); same.InsertNextValue(int(a.shape == b.shape and np.array_equal(a, b)))
out = self.GetOutput(); out.SetPoints(pts); out.GetPointData().AddArray(same)
'''


def moved_atoms(before, after):
    """The ranks whose owned atoms in `after` are not exactly the points of `before` there."""
    check = simple.ProgrammableFilter(Input=[before, after], OutputDataSetType="vtkPolyData")
    check.Script = SAME_ATOMS_SCRIPT
    data = servermanager.Fetch(check)
    flags = data.GetPointData().GetArray("same")
    ranks = [int(data.GetPoint(i)[0]) for i in range(data.GetNumberOfPoints())]
    if sorted(ranks) != list(range(N)):
        return ["answers from ranks %s" % sorted(ranks)]
    return [r for i, r in enumerate(ranks) if flags.GetValue(i) != 1]


def shown(source, view):
    rep = show(source, view)
    simple.Render(view)
    return rep


def main():
    failures = []
    tmp, dump, npy, total = T.dump_fixture("paraviz_balance_", write_dump)
    atoms = np.load(npy)[:, [3, 0, 1, 2]]
    atoms = np.column_stack([atoms, radii(atoms, RADIUS)])

    view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    ref_view = simple.CreateView("RenderView")
    for v in (view, ref_view):
        T.style_view(v, SIZE)
        v.RemoteRenderThreshold = 0
    ref = with_radius(T.serial_atoms_source(npy), RADIUS)
    shown(ref, ref_view)

    reader = simple.ParaVizLAMMPSReader(FileName=dump)
    calc = with_radius(reader, RADIUS)
    grid = "%dx%dx%d" % tuple(paraviz.FactorGrid(N))
    uniform_view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    T.style_view(uniform_view, SIZE)
    uniform_view.RemoteRenderThreshold = 0
    layouts = [("Uniform", grid, None), ("Bisection", "bisection" if N > 1 else grid,
                                         MAX_IMBALANCE),
               ("Slabs", grid, None)]
    uniform_ratio = None
    for balance, want, imbalance in layouts:
        part = simple.ParaVizPartition(Input=calc, Balance=balance)
        rep = shown(part, uniform_view if balance == "Uniform" else view)
        if balance == "Uniform":
            # The baseline's imbalance only: a nanoparticle leaves uniform boxes idle.
            set_camera(uniform_view, cameras(None)[0])
            simple.Render(uniform_view)
            s = paraviz.GetFrameStatistics(uniform_view)
            uniform_ratio = s.get("atoms_max", 0) * N / builtins.max(s.get("atoms", 1), 1)
            print("np=%d Uniform: atoms_max/mean=%.3f render_s=%s render_mean_s=%s"
                  % (N, uniform_ratio, s.get("render_s"), s.get("render_mean_s")))
            continue  # stays in uniform_view, the render-path check
        check_layout(balance, view, ref_view, uniform_view, part, want, atoms, total, failures,
                     imbalance)
        simple.Hide(part, view)
        del rep

    # The reader cuts by Bisection itself: no partition filter, the same exactness and balance.
    balanced_reader = simple.ParaVizLAMMPSReader(FileName=dump, Balance="Bisection")
    read = with_radius(balanced_reader, RADIUS)
    shown(read, view)
    check_layout("reader Bisection", view, ref_view, uniform_view, read,
                 "bisection" if N > 1 else grid, atoms, total, failures, MAX_IMBALANCE)
    simple.Hide(read, view)

    # ParaView's own k-d tree, kept: Redistribute DataSet from the serial source, then the
    # ParaViz Partition with Balance Keep (ghost atoms only).
    redistributed = simple.RedistributeDataSet(Input=ref)
    kept = simple.ParaVizPartition(Input=redistributed, Balance="Keep")
    shown(kept, view)
    # Its k-d tree may happen to be a grid (always at two ranks): either is recognised.
    check_layout("Redistribute DataSet + Keep", view, ref_view, uniform_view, kept, None, atoms,
                 total, failures)
    moved = moved_atoms(redistributed, kept)
    print("np=%d Keep: ranks whose owned atoms differ from Redistribute DataSet's: %s"
          % (N, moved))
    if moved:
        failures.append("Keep moved owned atoms on rank(s) %s" % moved)
    if N > 1 and uniform_ratio is not None and not uniform_ratio > 1.5:
        failures.append("the test system is not unbalanced under Uniform (%.2f)" % uniform_ratio)
    return failures


T.report(main(), "balance test passed on %d rank(s)" % N)
