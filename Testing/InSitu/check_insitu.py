"""pvbatch, one rank: checks an in situ run of paraviz-lammps against LAMMPS's own atoms.

usage: pvbatch check_insitu.py --dump DUMP --images DIR --ids DIR --ranks N --ntypes T
                               --radius 1:0.5,2:0.35 --size WxH --camera AZ,EL,ZOOM

For every step of DUMP (LAMMPS `dump custom id type x y z`, full precision, written by the same
run at the same steps as the outputs):
- the in situ image DIR/atoms_STEP.png equals a serial render of the dumped atoms: the same
  ParaViz view, spheres, colours and camera (paraviz.insitu.setup/place_camera) on one rank, no
  decomposition. Threshold: no pixel may differ by more than 24/255 in any channel (the images
  of one GL implementation on one machine; the only differences allowed are rounding);
- the owned atom ids the ranks handed Catalyst (DIR/ids-STEP-RANK.txt) are exactly the dumped
  ids: none lost, none twice;
- frames.csv lists every output step once and (N > 1) says the ParaViz compositor composited N
  ranks from the decomposition metadata, with ghost atoms (--fallback: IceT composited, the
  partition invalid, for sub-domains that are no grid).
Prints "insitu check: PASSED" or "insitu check: FAILED" and what failed.
"""
import argparse
import glob
import os
import sys

import numpy
from paraview.simple import Render, TrivialProducer
from paraview.vtk.util.numpy_support import numpy_to_vtk
from paraview.vtk.vtkCommonCore import vtkIdTypeArray, vtkPoints
from paraview.vtk.vtkCommonDataModel import vtkCellArray, vtkPolyData

import paraviz
import paraviz.insitu as insitu

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from paraviz_testing import read_png  # noqa: E402

failures = []


def fail(msg):
    print("insitu check: " + msg)
    failures.append(msg)


def read_dump(path):
    """{step: (box[6], ids, types, xyz)} of a LAMMPS custom dump (id type x y z)."""
    frames = {}
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            bounds = [[float(v) for v in lines[i + 5 + k].split()] for k in range(3)]
            box = [v for b in bounds for v in b[:2]]
            if len(bounds[0]) == 3:
                # A triclinic box: the dump gives the bounding box and the tilts; the camera
                # uses boxlo/boxhi (LAMMPS's lammps_extract_box), as the driver does.
                xy, xz, yz = bounds[0][2], bounds[1][2], bounds[2][2]
                box[0] -= min(0.0, xy, xz, xy + xz)
                box[1] -= max(0.0, xy, xz, xy + xz)
                box[2] -= min(0.0, yz)
                box[3] -= max(0.0, yz)
            cols = lines[i + 8].split()[2:]
            rows = numpy.array([l.split() for l in lines[i + 9:i + 9 + n]], dtype=float)
            c = {name: k for k, name in enumerate(cols)}
            frames[step] = (box, rows[:, c["id"]].astype(numpy.int64),
                            rows[:, c["type"]].astype(numpy.int32),
                            rows[:, [c["x"], c["y"], c["z"]]].copy())
            i += 9 + n
        else:
            i += 1
    return frames


def polydata(ids, types, xyz, radius):
    pd = vtkPolyData()
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(xyz, deep=1))
    pd.SetPoints(pts)
    for name, values in (("id", ids.astype(numpy.int32)), ("type", types),
                         ("radius", numpy.array([radius[t] for t in types], numpy.float32))):
        a = numpy_to_vtk(values, deep=1)
        a.SetName(name)
        pd.GetPointData().AddArray(a)
    cells = vtkCellArray()
    conn = vtkIdTypeArray()
    conn.SetNumberOfValues(len(ids))
    for k in range(len(ids)):
        conn.SetValue(k, k)
    offsets = numpy_to_vtk(numpy.arange(len(ids) + 1, dtype=numpy.int64), deep=1,
                           array_type=conn.GetDataType())
    cells.SetData(offsets, conn)
    pd.SetVerts(cells)
    return pd


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--dump", required=True)
    p.add_argument("--images", required=True)
    p.add_argument("--ids", required=True)
    p.add_argument("--ranks", type=int, required=True)
    p.add_argument("--ntypes", type=int, required=True)
    p.add_argument("--radius", required=True)
    p.add_argument("--size", default="480x360")
    p.add_argument("--camera", default="30,20,1")
    p.add_argument("--layout", help="the layout every frame must show (frames.csv)")
    p.add_argument("--fallback", action="store_true",
                   help="the sub-domains are no grid: expect IceT and no ghosts")
    a = p.parse_args()
    paraviz.LoadParaViz()
    radius = {int(t): float(r) for t, r in (x.split(":") for x in a.radius.split(","))}
    size = [int(v) for v in a.size.split("x")]
    camera = [float(v) for v in a.camera.split(",")]
    frames = read_dump(a.dump)
    if not frames:
        fail("no steps in %s" % a.dump)
    source = TrivialProducer()
    view = None
    outside_total = 0
    for step in sorted(frames):
        box, ids, types, xyz = frames[step]
        outside = int(numpy.sum(numpy.any((xyz < numpy.array(box[0::2])) |
                                          (xyz >= numpy.array(box[1::2])), axis=1)))
        outside_total += outside
        source.GetClientSideObject().SetOutput(polydata(ids, types, xyz, radius))
        source.MarkModified(source)
        if view is None:
            view, _ = insitu.setup(source, size, "ParaViz", "type", a.ntypes)
            insitu.place_camera(view, box, *camera)
        Render(view)
        ref = os.path.join(a.images, "reference_%06d.png" % step)
        insitu.write_last_image(view, ref)
        mine = os.path.join(a.images, "atoms_%06d.png" % step)
        if not os.path.exists(mine):
            fail("step %d: no in situ image %s" % (step, mine))
            continue
        x, y = read_png(mine).astype(int), read_png(ref).astype(int)
        if x.shape != y.shape:
            fail("step %d: image sizes differ: %s vs %s" % (step, x.shape, y.shape))
            continue
        bad = int(numpy.sum(numpy.abs(x - y).max(axis=2) > 24))
        lit = int(numpy.sum(numpy.abs(y - y[0, 0]).max(axis=2) > 0))
        print("insitu check: step %d: %d atoms (%d outside the periodic box), %d of %d pixels "
              "differ by more than 24/255 (%d show atoms)"
              % (step, len(ids), outside, bad, x.shape[0] * x.shape[1], lit))
        if bad:
            fail("step %d: %d pixels differ from the serial render" % (step, bad))
        if lit < 100:
            fail("step %d: the reference shows almost no atoms (%d pixels)" % (step, lit))
        files = glob.glob(os.path.join(a.ids, "ids-%d-*.txt" % step))
        if len(files) != a.ranks:
            fail("step %d: %d ranks wrote their ids, expected %d" % (step, len(files), a.ranks))
        got = numpy.concatenate([numpy.atleast_1d(numpy.loadtxt(f, dtype=numpy.int64))
                                 for f in files if os.path.getsize(f) > 0] or
                                [numpy.zeros(0, numpy.int64)])
        if len(got) != len(ids) or len(numpy.unique(got)) != len(got) or \
                not numpy.array_equal(numpy.sort(got), numpy.sort(ids)):
            fail("step %d: ranks handed Catalyst %d ids (%d distinct), LAMMPS has %d atoms"
                 % (step, len(got), len(numpy.unique(got)), len(ids)))
    if outside_total == 0:
        fail("no atom was ever outside the periodic box: the test lost its drift case")
    stats = os.path.join(a.images, "frames.csv")
    rows = [l.strip().split(",") for l in open(stats)] if os.path.exists(stats) else []
    if len(rows) < 2:
        fail("no frame statistics in %s" % stats)
    else:
        head = rows[0]
        for row in rows[1:]:
            r = dict(zip(head, row))
            if a.ranks == 1:
                continue  # nothing to composite: the view keeps no compositing statistics
            if a.fallback:
                if r["compositor"] != "IceT" or r["partition"] != "invalid":
                    fail("step %s: compositor %s, partition %s: expected the IceT fallback"
                         % (r["step"], r["compositor"], r["partition"]))
                continue
            if r["compositor"] != "ParaViz" or r["partition"] != "metadata" or \
                    int(r["ranks"]) != a.ranks:
                fail("step %s: compositor %s, partition %s, ranks %s: expected ParaViz from the "
                     "metadata on %d ranks" % (r["step"], r["compositor"], r["partition"],
                                              r["ranks"], a.ranks))
            if a.layout and r.get("layout") != a.layout:
                fail("step %s: layout %s, expected %s" % (r["step"], r.get("layout"), a.layout))
            if a.ranks > 1 and int(r["ghost_atoms"]) <= 0:
                fail("step %s: no ghost atoms on %d ranks" % (r["step"], a.ranks))
        steps = [int(r[0]) for r in rows[1:]]
        if steps != sorted(frames):
            fail("outputs at steps %s, dumps at %s (none twice, none missing)"
                 % (steps, sorted(frames)))
    if view is not None:
        # Without this pvbatch ends with an X error (GLXBadContext in X_GLXMakeCurrent) and
        # exit status 1, after the checks.
        from paraview.simple import Delete
        Delete(view)
        del view
    print("insitu check: %s" % ("FAILED" if failures else "PASSED"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
