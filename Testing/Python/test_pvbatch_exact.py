"""Exact parity of "ParaViz Spheres" in the ParaViz Render View on data nobody tuned.

Run:  mpirun -np N pvbatch --disable-xdisplay-test test_pvbatch_exact.py [--out DIR]
 or:  pvpython test_pvbatch_exact.py --server-np N --mpiexec MPIRUN [--mpiflags "..."]
      --pvserver PVSERVER           (client-server: starts `mpirun -np N pvserver` itself)

Writes a LAMMPS dump of random atoms in a non-cubic cell (radii by type, 0.35 to 0.65, so
spheres straddle every cut face of every grid; a few atoms lie exactly on the cuts x = 4, 6, 8,
y = 5, z = 4), reads it with the ParaViz LAMMPS reader, gives every atom a radius with a
Calculator, partitions it (ParaViz Partition: ghost atoms within the largest radius) and shows
it with ParaViz Spheres in the ParaViz Render View (ParaViz compositor; box clip). The
reference is the same representation in the stock Render View with every atom on rank 0 (the
same numbers, parsed from the same text): a one-rank render. Cameras: outside, the eye inside
box 0, the eye on the first x cut plane (twice), looking along x, y (through the x = 6 plane)
and z, parallel projection along y and oblique; then ZBuffer and IceT modes (depth compositing of
the same clipped spheres; IceT limits each rank's image to its props' bounds) outside and along z,
and Point Gaussian splats at the edges of the ranks' data in IceT mode against ParaViz mode
(IceT's image bounds must hold whole splats: vtkParaVizPointGaussianMapper).

Tolerance: a pixel may differ (any channel, any amount) only where it is a depth tie: the pixel
touches the intersection curve of the two spheres its ray hits first, computed here in double
from the atoms and the camera: either their two first hits lie within TIE_PIXELS (2) pixel
footprints of each other, or each of the two is the nearest hit at some ray within CURVE_PIXELS
(1) pixel of the pixel centre (where both are hit near their rims the depths change by more than
a footprint per pixel, and the curve still runs through the pixel); and such pixels may be at
most MAX_TIE_FRACTION (0.05%) of the foreground. Why: the reference goes through ParaView's IceT
pass (floating viewport, its own projection matrix) and the ParaViz view through the plain
camera, so the two renders do not rasterize with bit-identical matrices; where two spheres
cross, the sphere that wins the depth test at a pixel next to the crossing can flip (seen: 5
pixels along one crossing at 8 ranks, an eye inside a box, larger radii: two spheres hit near
their rims, so 3 of the 5 lie more than 2 footprints apart in depth). Every other pixel must be
equal: a wrong sphere over an area, a hole or a seam is not a tie.
Also checked: remote rendering happened, compositor=ParaViz with the metadata partition,
ghost_atoms equals the ghosts the partition made (all ranks), spheres_drawn lies between 1 and the
atoms plus their ghosts (occlusion culling may leave some out), ghost_exchange_s stays the same
in every frame (camera moves never re-execute the pipeline; in pvbatch also the partition's
output MTime), and a radius change re-executes the partition (new ghosts) and stays exact.
"""
import builtins
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402
import exact_testing as E  # noqa: E402
from exact_testing import MAX_TIE_FRACTION, differing, radii, set_camera, show, with_radius  # noqa: E402,E501

T.setup_paths()
import numpy as np  # noqa: E402

args = E.parse_args()

SIZE = (240, 200)
CELL = (0.0, 12.0, 0.0, 10.0, 0.0, 8.0)
ATOMS = 700
RADIUS = "0.2 + 0.15 * type"  # 0.35, 0.5, 0.65 for types 1, 2, 3
LARGER_RADIUS = "0.25 + 0.2 * type"
ON_CUTS = [(4.0, 2.5, 1.5), (6.0, 7.5, 6.5), (8.0, 5.0, 4.0), (6.0, 5.0, 2.0), (2.0, 5.0, 4.0),
           (10.0, 3.0, 4.0), (6.0, 5.0, 4.0)]


server = E.start_server(args) if args.server_np else None
from paraview import servermanager  # noqa: E402
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402

paraviz.LoadParaViz()
N = servermanager.ActiveConnection.GetNumberOfDataPartitions()
DIMS = paraviz.FactorGrid(N)
BOX0 = [(CELL[2 * a + 1] - CELL[2 * a]) / DIMS[a] for a in range(3)]  # box 0's extent
XCUT = CELL[0] + BOX0[0] if DIMS[0] > 1 else 6.0
CENTER = [0.5 * (CELL[2 * a] + CELL[2 * a + 1]) for a in range(3)]
# (name, position, focal point, view up, parallel projection)
CAMERAS = [
    ("outside", (26.0, 19.0, 22.0), CENTER, (0, 1, 0), 0),
    ("inside box 0", (0.5 * BOX0[0], 0.5 * BOX0[1], 0.5 * BOX0[2]), CENTER, (0, 0, 1), 0),
    ("on the x cut", (XCUT, 1.0, 4.0), (XCUT, 9.0, 2.0), (1, 0, 0), 0),
    ("on the x cut, oblique", (XCUT, 0.5, 7.5), (XCUT + 3.0, 9.0, 3.0), (0, 0, 1), 0),
    ("along x", (34.0, 5.2, 4.1), (6.0, 5.2, 4.1), (0, 0, 1), 0),
    ("along y", (6.0, 34.0, 4.05), (6.0, 5.0, 4.05), (0, 0, 1), 0),
    ("along z", (6.05, 5.1, 34.0), (6.05, 5.1, 4.0), (0, 1, 0), 0),
    ("parallel along y", (6.0, -20.0, 4.0), (6.0, 5.0, 4.0), (0, 0, 1), 1),
    ("parallel oblique", (-10.0, 20.0, 15.0), CENTER, (0, 0, 1), 1),
]


def write_dump(path, npy):
    """The dump (written here, on the process that runs the script) and the same numbers as
    .npy for the reference (parsed back from the text, so both sides hold the same doubles)."""
    rng = np.random.default_rng(11)
    lo = np.array(CELL[0::2])
    hi = np.array(CELL[1::2])
    x = np.concatenate([lo + (hi - lo) * rng.random((ATOMS, 3)), np.array(ON_CUTS)])
    types = np.concatenate([1 + rng.integers(0, 3, ATOMS), 1 + np.arange(len(ON_CUTS)) % 3])
    # No sphere may hold a camera's eye (the eye would see the inside of a sphere).
    eyes = np.array([c[1] for c in CAMERAS if not c[4]])
    gap = np.linalg.norm(x[:, None, :] - eyes[None, :, :], axis=2).min(axis=1)
    keep = gap > 0.25 + 0.2 * types + 0.3
    x, types = x[keep], types[keep]
    return E.write_dump(path, npy, x, types, CELL)


def ghosts_made(source):
    """Ghost atoms in `source`'s output over all ranks, and the owned ones."""
    data = servermanager.Fetch(source)
    flags = data.GetPointData().GetArray("vtkGhostType")
    n = data.GetNumberOfPoints()
    ghosts = builtins.sum(1 for i in range(n) if flags.GetValue(i)) if flags else 0
    return ghosts, n - ghosts


def output_mtime(proxy):
    """The MTime of rank 0's output of `proxy` (pvbatch only; None in client-server)."""
    if server:
        return None
    return proxy.GetClientSideObject().GetOutputDataObject(0).GetMTime()


def check_cameras(view, ref_view, ghosts, label, cameras, atoms, failures):
    """Every camera: ParaViz image == reference but for depth ties; statistics; returns the
    ghost_exchange_s seen. atoms: (type, x, y, z, radius) rows."""
    seen = set()
    for cam in cameras:
        set_camera(view, cam)
        set_camera(ref_view, cam)
        img = T.capture(view)
        ref = T.capture(ref_view)
        bad, ties, fg = differing(view, img, ref, atoms[:, :4], atoms[:, 4])
        stats = paraviz.GetFrameStatistics(view)
        name = label + cam[0] + ("" if str(view.Compositor).strip("'") == "ParaViz"
                                 else " (%s)" % str(view.Compositor).strip("'"))
        print("np=%d %-26s differing_px=%d depth_ties=%d foreground_px=%d ghost_atoms=%s "
              "ghost_exchange_s=%s" % (N, name, bad, ties, fg, stats.get("ghost_atoms"),
                                       stats.get("ghost_exchange_s")))
        if args.out:
            stem = os.path.join(args.out, "exact_np%d_%s" % (N, name.replace(" ", "_")))
            T.save_png(img, stem.replace(",", "") + ".png")
            T.save_png(ref, stem.replace(",", "") + "_reference.png")
        if ties > MAX_TIE_FRACTION * fg:
            failures.append("%s: %d depth-tie pixels, more than %.2f%% of %d" % (
                name, ties, 100 * MAX_TIE_FRACTION, fg))
        if bad != 0:
            failures.append("%s: %d pixels differ from the one-rank render (not depth ties)"
                            % (name, bad))
        if fg < 200:
            failures.append("%s: reference nearly empty (%d px)" % (name, fg))
        mode = str(view.Compositor).strip("'")
        if N > 1:
            # IceT mode has no core statistics, but the ghosts (reduced at the view's update).
            want = {"compositor": mode, "ghost_atoms": ghosts}
            if mode != "IceT":
                want["partition"] = "metadata"
                # ParaViz Spheres after occlusion culling: some, and no more than there are.
                drawn = stats.get("spheres_drawn", -1)
                if not 0 < drawn <= len(atoms) + ghosts:
                    failures.append("%s: spheres_drawn=%s, expected 1..%d (atoms and ghosts)"
                                    % (name, drawn, len(atoms) + ghosts))
            for k, w in want.items():
                if stats.get(k) != w:
                    failures.append("%s: %s=%s, expected %s" % (name, k, stats.get(k), w))
            seen.add(stats.get("ghost_exchange_s"))
    return seen


SPLAT_SCRIPT = r'''
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
info = self.GetOutputInformation(0)
piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
pts = vtkPoints()
if piece == 0:
    pts.InsertNextPoint(0.0, 0.0, 0.0)
    pts.InsertNextPoint(6.0, 0.0, 0.0)
self.GetOutput().SetPoints(pts)
'''


def check_point_gaussian_edges(failures):
    """Point Gaussian splats (radius 1) at the edges of the ranks' data, partitioned: IceT mode
    limits each rank's image to the projected bounds of its props, which must hold the whole
    splats (vtkParaVizPointGaussianMapper); the IceT image must equal the ParaViz one."""
    src = simple.ProgrammableSource(OutputDataSetType="vtkPolyData")
    src.Script = SPLAT_SCRIPT
    view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    T.style_view(view, SIZE)
    view.RemoteRenderThreshold = 0
    rep = simple.Show(simple.ParaVizPartition(Input=src), view)
    rep.SetRepresentationType("Point Gaussian")
    rep.ShaderPreset = "Sphere"
    rep.GaussianRadius = 1.0
    simple.Render(view)
    set_camera(view, ("splats", (3.0, 0.5, 14.0), (3.0, 0.0, 0.0), (0, 1, 0), 0))
    images = {}
    for mode in ("ParaViz", "IceT"):
        view.Compositor = mode
        images[mode] = T.capture(view)
    d = np.abs(images["ParaViz"].astype(int) - images["IceT"].astype(int)).max(axis=2)
    fg = T.compare(images["ParaViz"], images["ParaViz"])[1]
    print("np=%d Point Gaussian edges: IceT differs from ParaViz on %d px, foreground_px=%d"
          % (N, int((d > 0).sum()), fg))
    if int((d > 0).sum()) != 0 or fg < 1000:  # two splats of about 15 px radius
        failures.append("Point Gaussian edges: IceT image differs on %d px (foreground %d): "
                        "splats cut to the points' bounds" % (int((d > 0).sum()), fg))


def main():
    # Everything is local here: the reference's ProgrammableSource script runs in pvbatch's
    # __main__ namespace and would overwrite module globals.
    failures = []
    tmp, dump, npy, total = T.dump_fixture("paraviz_exact_", write_dump)

    reader = simple.ParaVizLAMMPSReader(FileName=dump)
    calc = with_radius(reader, RADIUS)
    partitioned = simple.ParaVizPartition(Input=calc)
    view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    ref_src = T.serial_atoms_source(npy)
    ref_calc = with_radius(ref_src, RADIUS)
    ref_view = simple.CreateView("RenderView")
    for v, src in ((view, partitioned), (ref_view, ref_calc)):
        T.style_view(v, SIZE)
        v.RemoteRenderThreshold = 0  # client-server: render on the server
        show(src, v)
        simple.Render(v)

    ghosts, owned = ghosts_made(partitioned)
    print("np=%d grid %s: %d atoms, %d owned, %d ghosts" % (N, DIMS, total, owned, ghosts))
    if owned != total:
        failures.append("%d owned atoms, expected %d" % (owned, total))
    if N > 1 and ghosts == 0:
        failures.append("no ghost atoms")
    if N > 1 and not view.GetClientSideObject().GetRemoteRenderingAvailable():
        failures.append("no remote rendering: nothing was composited")

    mtimes = (output_mtime(reader), output_mtime(partitioned))
    atoms = np.load(npy)[:, [3, 0, 1, 2]]  # (type, x, y, z) rows, as the tie check takes them
    atoms = np.column_stack([atoms, radii(atoms, RADIUS)])
    seen = check_cameras(view, ref_view, ghosts, "", CAMERAS, atoms, failures)
    if N > 1 and (len(seen) != 1 or not builtins.all(s is not None and s > 0 for s in seen)):
        failures.append("ghost_exchange_s changed between camera moves (re-executed?): %s" % seen)
    if (output_mtime(reader), output_mtime(partitioned)) != mtimes:
        failures.append("the reader or the partition re-executed on a camera move")

    # Larger radii: the pipeline re-executes, ghosts are recomputed, still exact.
    calc.Function = LARGER_RADIUS
    ref_calc.Function = LARGER_RADIUS
    before = ghosts
    ghosts, owned = ghosts_made(partitioned)
    print("np=%d larger radii: %d owned, %d ghosts (were %d)" % (N, owned, ghosts, before))
    if N > 1 and not ghosts > before:
        failures.append("larger radii: %d ghosts, expected more than %d" % (ghosts, before))
    atoms[:, 4] = radii(atoms, LARGER_RADIUS)
    seen2 = check_cameras(view, ref_view, ghosts, "larger radii, ", CAMERAS[:2], atoms, failures)
    if N > 1 and seen2 & seen:
        failures.append("larger radii: the ghost exchange time did not change (no re-execution)")

    # Last (they switch compositors and add a view): depth compositing of the same clipped
    # spheres (ZBuffer, IceT: IceT limits each rank's image to the projected bounds of its
    # props, which hold whole spheres) for the cameras that see spheres protruding from the
    # domain's faces; then Point Gaussian splats at the edges of the ranks' data.
    for mode in ("ZBuffer", "IceT"):
        view.Compositor = mode
        check_cameras(view, ref_view, ghosts, "larger radii, ", [CAMERAS[0], CAMERAS[6]], atoms,
                      failures)
    if N > 1:
        check_point_gaussian_edges(failures)
    return failures


failures = main()
E.stop_server(server)
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("exact test passed on %d rank(s)" % N)
