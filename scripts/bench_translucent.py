"""Translucent frames against opaque ones, and against the stock Render View (scripts/bench-translucent.sh).

Run: mpirun -np N pvbatch --disable-xdisplay-test scripts/bench_translucent.py --out DIR
     [--atoms 30000] [--frames 6] [--size 800x600]

Data: ATOMS random atoms of three types (radii 0.35, 0.5, 0.65) at a number density of 0.6 in a
cube (a dense glass: spheres overlap, a ray meets dozens of surfaces), written once as a LAMMPS
dump and read by the ParaViz LAMMPS reader (partitioned one box per rank, ghosts). Cases, each
in its own view (the others' representations hidden), rendered over the same orbit of FRAMES
frames (a full turn):

  ParaViz opaque          ParaViz Spheres, opacity 1, ParaViz Render View
  ParaViz 0.5 exact       opacity 0.5, ExactTranslucency on (peels until no layer is left)
  ParaViz 0.5 4 peels     opacity 0.5, ExactTranslucency off (the stock view's 4 peels)
  stock 0.5 IceT          the same reader output and representation in the stock Render View
                          (IceT; it asks for ordered compositing and redistributes the points)
  ParaViz PG 0.5          Point Gaussian (Sphere shader), opacity 0.5, ParaViz Render View
  stock PG 0.5 IceT       the same in the stock Render View

Per case: the median over the frames of the root's whole render call (view_render_s of the
ParaViz statistics; wall time around Render() for the stock view), of render_s (the slowest
rank's rendering) and composite_s, the bytes sent per frame over all ranks, and the image error
of the first frame against a one-rank render of all atoms (a ParaViz Render View with every atom
on rank 0, exact peeling): pixels more than 24/255 off and the largest difference. Results:
DIR/table.md, DIR/frames.csv, one image per case.
"""
import builtins
import os
import statistics
import sys
import time

import numpy as np

from paraview import simple

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python"))
sys.path.insert(0, os.environ.get("PARAVIZ_PLUGIN_DIR", ""))
import paraviz  # noqa: E402
import paraviz_testing as T  # noqa: E402
import exact_testing as E  # noqa: E402

a, N, W, H = T.pvbatch_bench_args(atoms=30000, frames=6, size="800x600")

L = (a.atoms / 0.6) ** (1.0 / 3.0)
rng = np.random.default_rng(5)
x = rng.random((a.atoms, 3)) * L
types = 1 + rng.integers(0, 3, a.atoms)
dump, npy = os.path.join(a.out, "glass.dump"), os.path.join(a.out, "glass.npy")
E.write_dump(dump, npy, x, types, (0, L, 0, L, 0, L))
RADIUS = "0.2 + 0.15 * type"

reader = simple.ParaVizLAMMPSReader(FileName=dump)
atoms = E.with_radius(reader, RADIUS)
serial = E.with_radius(T.serial_atoms_source(npy), RADIUS)
CENTER = [0.5 * L] * 3


def bench_view(kind):
    v = paraviz.CreateParaVizRenderView(Compositor="ParaViz") if kind == "paraviz" \
        else simple.CreateView("RenderView")
    T.style_view(v, (W, H))
    v.UseFXAA = 0
    v.CameraFocalPoint = CENTER
    v.CameraViewUp = [0, 0, 1]
    v.CameraViewAngle = 30
    return v


def bench_show(src, view, representation, opacity):
    rep = E.show(src, view)
    if representation == "Point Gaussian":
        rep.SetRepresentationType("Point Gaussian")
        rep.ShaderPreset = "Sphere"
        rep.ScaleByArray = 1
        rep.SetScaleArray = ["POINTS", "radius"]
        rep.GaussianRadius = 1.0
        rep.UseScaleFunction = 0
    rep.Opacity = opacity
    return rep


def orbit_camera(view, frame):
    angle = 2 * np.pi * frame / a.frames
    d = 2.6 * L
    view.CameraPosition = [CENTER[0] + d * np.cos(angle), CENTER[1] + d * np.sin(angle),
                           CENTER[2] + 0.5 * d]
    view.CameraFocalPoint = CENTER


CASES = [
    ("ParaViz opaque", "paraviz", "ParaViz Spheres", 1.0, True),
    ("ParaViz 0.5 exact", "paraviz", "ParaViz Spheres", 0.5, True),
    ("ParaViz 0.5 4 peels", "paraviz", "ParaViz Spheres", 0.5, False),
    ("stock 0.5 IceT", "stock", "ParaViz Spheres", 0.5, None),
    ("ParaViz PG 0.5", "paraviz", "Point Gaussian", 0.5, True),
    ("stock PG 0.5 IceT", "stock", "Point Gaussian", 0.5, None),
]

# The one-rank reference per representation (every atom on rank 0, exact peeling).
references = {}
for representation in ("ParaViz Spheres", "Point Gaussian"):
    v = bench_view("paraviz")
    bench_show(serial, v, representation, 0.5)
    orbit_camera(v, 0)
    references[representation] = T.capture(v)
    simple.Delete(v)

rows, csv = [], ["case,frame,view_render_s,render_s,composite_s,bytes_sent,blend"]
for name, kind, representation, opacity, exact in CASES:
    v = bench_view(kind)
    if exact is not None:
        v.ExactTranslucency = 1 if exact else 0
    bench_show(atoms, v, representation, opacity)
    orbit_camera(v, 0)
    simple.Render(v)  # pipeline, shaders
    frames = []
    for f in range(a.frames):
        orbit_camera(v, f)
        t0 = time.time()
        simple.Render(v)
        wall = time.time() - t0
        s = paraviz.GetFrameStatistics(v) if kind == "paraviz" else {}
        frames.append((s.get("view_render_s", wall), s.get("render_s"), s.get("composite_s"),
                       s.get("bytes_sent"), s.get("blend")))
        csv.append("%s,%d,%s" % (name, f, ",".join(str(c) for c in frames[-1])))
    orbit_camera(v, 0)
    img = T.capture(v)
    T.save_png(img, os.path.join(a.out, name.replace(" ", "_") + ".png"))
    err = ""
    if opacity < 1:
        d = np.abs(img.astype(int) - references[representation].astype(int)).max(axis=2)
        err = "%d | %d" % (int((d > 24).sum()), int(d.max()))
    med = [statistics.median(c) if builtins.all(v_ is not None for v_ in c) else None
           for c in zip(*frames)]
    rows.append((name, med, err))
    simple.Delete(v)

base = rows[0][1][0]
lines = ["# Translucent frames: %d ranks, %d atoms, %dx%d, %d orbit frames" % (N, a.atoms, W, H,
                                                                            a.frames), "",
         "| case | frame s (median) | vs opaque | render_s | composite_s | bytes sent/frame | "
         "px > 24/255 vs one rank | max diff |",
         "|---|---|---|---|---|---|---|---|"]
fmt = lambda v_, f="%.3f": "-" if v_ is None else f % v_  # noqa: E731
for name, med, err in rows:
    lines.append("| %s | %s | %.2fx | %s | %s | %s | %s |" % (
        name, fmt(med[0]), med[0] / base, fmt(med[1]), fmt(med[2], "%.4f"),
        fmt(med[3], "%d"), err or "- | -"))
open(os.path.join(a.out, "table.md"), "w").write("\n".join(lines) + "\n")
open(os.path.join(a.out, "frames.csv"), "w").write("\n".join(csv) + "\n")
print("\n".join(lines))
