"""Balanced decompositions against the uniform grid, same pvbatch run (scripts/bench-balance.sh).

Run: mpirun -np N pvbatch --disable-xdisplay-test scripts/bench_balance.py --out DIR
     [--atoms 400000] [--frames 12] [--size 1024x768]

A nanoparticle in vacuum: ATOMS atoms uniformly in a ball of radius R (number density 0.08, about
that of a metal in atoms per cubic Angstrom, radius 1.3 A each) whose centre sits at a quarter of
a cubic cell four particle diameters wide, plus a second particle an eighth as large at three
quarters: most of the cell is empty. Written once as a LAMMPS dump, then read three times by the
ParaViz LAMMPS reader with Balance Uniform, Slabs and Bisection, each shown as ParaViz Spheres in
its own ParaViz Render View (the others hidden) and rendered over the same orbit of FRAMES
frames (a full turn), with the spheres' occlusion culling on (Auto, the default here) and, for
Uniform and Bisection, off (every sphere shaded). Per layout: the frame statistics of every frame (render_s of the slowest
rank, render_mean_s, capture_s: reading the image back, where llvmpipe finishes drawing,
atoms_max, atoms, composite_s, view_render_s: the root's whole render call, the frame time)
into DIR/frames.csv, and the medians into DIR/table.md with the ratios against Uniform. The
reads are timed too (read_s: the reader's update, parsing and cutting included).
"""
import builtins
import math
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

a, N, W, H = T.pvbatch_bench_args(atoms=400000, frames=12, size="1024x768")

DENSITY = 0.08
R = (3 * a.atoms / (4 * math.pi * DENSITY)) ** (1.0 / 3.0)
L = 8 * R
dump = os.path.join(a.out, "nanoparticle.dump")
rng = np.random.default_rng(7)
parts = []
for centre, n in (((0.25 * L,) * 3, a.atoms), ((0.75 * L,) * 3, a.atoms // 8)):
    r = R * (n / a.atoms) ** (1.0 / 3.0)
    d = rng.normal(size=(n, 3))
    d *= (r * rng.random((n, 1)) ** (1.0 / 3.0)) / np.linalg.norm(d, axis=1)[:, None]
    parts.append(np.array(centre) + d)
x = np.concatenate(parts)
with open(dump, "w") as f:
    f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\n" % len(x))
    f.write("ITEM: BOX BOUNDS pp pp pp\n0 %g\n0 %g\n0 %g\n" % (L, L, L))
    f.write("ITEM: ATOMS id type x y z\n")
    np.savetxt(f, np.column_stack([np.arange(1, len(x) + 1), np.ones(len(x)), x]),
               fmt="%d %d %.4f %.4f %.4f")
del x, parts

rows, medians = [], {}
keys = ("render_s", "render_mean_s", "capture_s", "atoms_max", "atoms", "composite_s",
        "view_render_s")
for balance, culling in (("Uniform", 2), ("Slabs", 2), ("Bisection", 2), ("Uniform", 0),
                         ("Bisection", 0)):
    reader = simple.ParaVizLAMMPSReader(FileName=dump, TypeRadii="1:1.3", Balance=balance)
    t = time.time()
    reader.UpdatePipeline()
    read_s = time.time() - t
    view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    view.ViewSize = [W, H]
    view.OrientationAxesVisibility = 0
    view.RemoteRenderThreshold = 0
    rep = simple.Show(reader, view)
    rep.SetRepresentationType("ParaViz Spheres")
    rep.SphereOcclusionCulling = culling
    simple.Render(view)  # first frame: shaders, buffers
    got = {k: [] for k in keys}
    for i in range(a.frames):
        phi = 2 * math.pi * i / a.frames
        view.CameraFocalPoint = [0.5 * L] * 3
        view.CameraPosition = [0.5 * L + 1.1 * L * math.cos(phi), 0.5 * L + 0.5 * L,
                               0.5 * L + 1.1 * L * math.sin(phi)]
        view.CameraViewUp = [0, 1, 0]
        view.CameraViewAngle = 30
        simple.Render(view)
        s = paraviz.GetFrameStatistics(view)
        rows.append([balance, culling, i] + [s.get(k) for k in keys])
        for k in keys:
            got[k].append(float(s.get(k, 0)))
    label = (balance, culling)
    medians[label] = {k: statistics.median(v) for k, v in got.items()}
    medians[label]["read_s"] = read_s
    medians[label]["layout"] = paraviz.GetFrameStatistics(view).get("layout")
    if culling:
        simple.SaveScreenshot(os.path.join(a.out, "frame-%s.png" % balance.lower()), view,
                              ImageResolution=[W, H])
    simple.Delete(rep)
    simple.Delete(view)
    simple.Delete(reader)

with open(os.path.join(a.out, "frames.csv"), "w") as f:
    f.write("balance,culling,frame," + ",".join(keys) + "\n")
    for r in rows:
        f.write(",".join(str(v) for v in r) + "\n")
lines = ["| Balance | occlusion culling | layout | atoms_max / mean | render_s (slowest rank) | "
         "render_mean_s | capture_s (slowest) | composite_s | view_render_s (frame) | "
         "vs Uniform | read_s |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
for (b, culling), m in medians.items():
    u = medians[("Uniform", culling)]
    imb = m["atoms_max"] * N / builtins.max(m["atoms"], 1)
    lines.append("| %s | %s | %s | %.2f | %.4f | %.4f | %.4f | %.4f | %.4f | %.2fx | %.2f |" % (
        b, "Auto" if culling else "Off", m["layout"], imb, m["render_s"], m["render_mean_s"],
        m["capture_s"], m["composite_s"], m["view_render_s"],
        m["view_render_s"] / u["view_render_s"], m["read_s"]))
table = "\n".join(lines) + "\n"
with open(os.path.join(a.out, "table.md"), "w") as f:
    f.write("%d ranks, %d atoms (%.0f A particle in a %.0f A cell), %dx%d, median of %d "
            "orbit frames\n\n" % (N, a.atoms + a.atoms // 8, 2 * R, L, W, H, a.frames) + table)
print(table)
