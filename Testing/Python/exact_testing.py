"""Exact image parity of box-clipped ParaViz Spheres against a one-rank render, shared by the
pvbatch tests that claim it (test_pvbatch_exact.py, test_pvbatch_balance.py).

Tolerance: a pixel may differ (any channel, any amount) only where it is a depth tie: the pixel
touches the intersection curve of the two spheres its ray hits first, computed here in double
from the atoms and the camera: either their two first hits lie within TIE_PIXELS (2) pixel
footprints of each other, or each of the two is the nearest hit at some ray within CURVE_PIXELS
(1) pixel of the pixel centre; and such pixels may be at most MAX_TIE_FRACTION (0.05%) of the
foreground. test_pvbatch_exact.py says why (the two renders do not rasterize with bit-identical
matrices). Every other pixel must be equal: a wrong sphere over an area, a hole or a seam is not
a tie.
"""
import builtins
import os

import numpy as np

import paraviz_testing as T

TIE_PIXELS = 2.0
CURVE_PIXELS = 1.0
MAX_TIE_FRACTION = 0.0005


def start_server(args):
    """Starts `MPIEXEC MPIFLAGS -np args.server_np pvserver` on a free port and connects to it;
    returns the process (stop it with stop_server)."""
    import shlex
    import socket
    import subprocess
    import tempfile
    import time
    with socket.socket() as s:
        s.bind(("localhost", 0))
        port = s.getsockname()[1]
    cmd = [args.mpiexec] + shlex.split(args.mpiflags) + [
        "-np", str(args.server_np), "-x", "PARAVIZ_PLUGIN_DIR", "-x", "DISPLAY", "-x",
        "LP_NUM_THREADS", args.pvserver, "--disable-xdisplay-test", "--server-port=%d" % port]
    log = tempfile.NamedTemporaryFile("w+", suffix=".log", delete=False)
    # pvpython is an MPI singleton itself: keep its MPI variables away from mpirun.
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_", "HYDRA_", "PMI_"))}
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
    deadline = time.time() + 60
    while "Accepting connection" not in open(log.name).read():
        if proc.poll() is not None or time.time() > deadline:
            raise RuntimeError("pvserver did not start: " + open(log.name).read()[-2000:])
        time.sleep(0.1)
    from paraview import simple
    simple.Connect("localhost", port)
    return proc


def stop_server(server):
    """Disconnects from and stops what start_server started (nothing for None)."""
    if server:
        import time
        from paraview import simple
        simple.Disconnect()
        time.sleep(0.5)
        server.terminate()
        server.wait(timeout=30)


def parse_args():
    """The pvbatch tests' options: --out (a directory for the images), and for client-server
    runs under pvpython --server-np N (start `mpirun -np N pvserver` and connect), --mpiexec,
    --mpiflags, --pvserver."""
    import argparse
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", default=None, help="directory for the images")
    parser.add_argument("--server-np", type=int, default=0,
                        help="client-server with N server ranks")
    parser.add_argument("--mpiexec", default="mpirun")
    parser.add_argument("--mpiflags", default="--oversubscribe")
    parser.add_argument("--pvserver", default="pvserver")
    return parser.parse_args()


def start():
    """The pvbatch tests' preamble: parses the options (parse_args), starts and connects to a
    pvserver when --server-np asks for one, loads the ParaViz plugin (on the server too) and
    returns (args, N, server): N the number of ranks (data partitions), server the pvserver
    process or None."""
    args = parse_args()
    server = start_server(args) if args.server_np else None
    from paraview import servermanager
    import paraviz
    paraviz.LoadParaViz()
    return args, servermanager.ActiveConnection.GetNumberOfDataPartitions(), server


def with_radius(source, expression):
    from paraview import simple
    calc = simple.Calculator(Input=source)
    calc.AttributeType = "Point Data"
    calc.ResultArrayName = "radius"
    calc.Function = expression
    return calc


def show(source, view):
    from paraview import simple
    rep = simple.Show(source, view)
    rep.SetRepresentationType("ParaViz Spheres")
    rep.SphereRadiusArray = "radius"
    return T.color_by_type(rep, view)


def set_camera(view, cam):
    T.set_camera(view, cam, angle=50, parallel_scale=7.0)


def radii(atoms, expression):
    """The radius of every atom (columns type x y z) by the Calculator's expression."""
    return eval(expression, {"type": atoms[:, 0]})  # the expressions above, plain arithmetic


def pixel_ray(view, px, py):
    """Origin and unit direction of the ray through the centre of pixel (px, py) (rows from the
    bottom, as T.capture returns them) of the view's camera."""
    from vtkmodules.vtkCommonMath import vtkMatrix4x4
    w, h = view.ViewSize
    cam = view.GetActiveCamera()
    inv = vtkMatrix4x4()
    vtkMatrix4x4.Invert(cam.GetCompositeProjectionTransformMatrix(w / h, -1, 1), inv)
    nx, ny = 2 * (px + 0.5) / w - 1, 2 * (py + 0.5) / h - 1
    ends = [np.array(inv.MultiplyPoint((nx, ny, z, 1.0))) for z in (-1.0, 1.0)]
    p0, p1 = [e[:3] / e[3] for e in ends]
    return p0, (p1 - p0) / np.linalg.norm(p1 - p0)


def first_hits(view, atoms, r, px, py):
    """Atom indices and distances of the pixel ray's first hits in front of the eye, nearest
    first; (px, py) may be fractional (pixel centres at integers)."""
    o, d = pixel_ray(view, px, py)
    oc = atoms[:, 1:] - o
    b = oc @ d
    disc = b * b - ((oc * oc).sum(axis=1) - r * r)
    idx = np.nonzero(disc > 0)[0]
    t = b[idx] - np.sqrt(disc[idx])
    keep = t > 0
    idx, t = idx[keep], t[keep]
    order = np.argsort(t)
    return idx[order], t[order]


def is_tie(view, atoms, r, px, py):
    """Whether the pixel touches the intersection curve of the two spheres its ray hits first:
    their first hits lie within TIE_PIXELS pixel footprints (the pixel's width at that distance)
    of each other, or, where the two surfaces meet at a steep angle to the screen (both hit near
    their rims, where depth changes fast from pixel to pixel), each of the two is the nearest hit
    somewhere within CURVE_PIXELS of the pixel centre (a 5 x 5 grid of rays)."""
    idx, t = first_hits(view, atoms, r, px, py)
    if len(t) < 2:
        return False
    h = view.ViewSize[1]
    if view.CameraParallelProjection:
        footprint = 2.0 * view.CameraParallelScale / h
    else:
        footprint = 2.0 * t[0] * np.tan(np.radians(0.5 * view.CameraViewAngle)) / h
    if t[1] - t[0] <= TIE_PIXELS * footprint:
        return True
    pair = (idx[0], idx[1])
    nearest = set()
    for dx in np.linspace(-CURVE_PIXELS, CURVE_PIXELS, 5):
        for dy in np.linspace(-CURVE_PIXELS, CURVE_PIXELS, 5):
            near, _ = first_hits(view, atoms, r, px + dx, py + dy)
            if len(near) >= 2 and set(near[:2]) == set(pair):
                nearest.add(near[0])
    return len(nearest) == 2


def differing(view, img, ref, atoms, r, exempt=None):
    """Pixels that differ in any channel by any amount and are not depth ties, the ties, and the
    reference's foreground. exempt: a boolean (h, w) mask of pixels left out of both counts."""
    if img.shape != ref.shape:
        return img.size, 0, 0
    d = np.abs(img.astype(int) - ref.astype(int)).max(axis=2)
    if exempt is not None:
        d[exempt] = 0
    ys, xs = np.nonzero(d)
    ties = builtins.sum(1 for y, x in zip(ys, xs) if is_tie(view, atoms, r, x, y))
    return len(ys) - ties, ties, T.compare(ref, ref)[1]


def write_dump(path, npy, x, types, cell):
    """Writes atoms x (rows x, y, z) of `types` as a one-step LAMMPS dump of `cell` (xlo, xhi,
    ylo, yhi, zlo, zhi) with 5 decimals, and the same numbers parsed back from the text as .npy
    (rows x, y, z, type) for a reference, so both sides hold the same doubles. Returns the atom
    count."""
    lines = ["%d %d %.5f %.5f %.5f" % (i + 1, t, p[0], p[1], p[2])
             for i, (t, p) in enumerate(zip(types, x))]
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\n" % len(lines))
        f.write("ITEM: BOX BOUNDS pp pp pp\n%g %g\n%g %g\n%g %g\n" % tuple(cell))
        f.write("ITEM: ATOMS id type x y z\n" + "\n".join(lines) + "\n")
    parsed = np.array([[float(v) for v in ln.split()[1:]] for ln in lines])
    np.save(npy, parsed[:, [1, 2, 3, 0]])  # x, y, z, type
    return len(lines)
