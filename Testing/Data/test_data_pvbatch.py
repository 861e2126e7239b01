"""pvbatch test of the ParaViz data proxies (Plugin/ParaVizData.xml) and paraviz.md.

Run: Testing/Data/run_pvbatch.sh NP Testing/Data/test_data_pvbatch.py --plugin-dir DIR --work DIR

Checks, under pvbatch on NP ranks:
- the reader factory offers the ParaViz LAMMPS reader for *.lammpstrj, *.dump, *.lammps and the
  ParaViz XYZ reader for *.xyz, *.extxyz (ReaderFactory hints), gzip-compressed too (*.dump.gz,
  *.lammpstrj.gz, *.extxyz.gz), and OpenDataFile picks them (but for *.xyz, where stock
  ParaView's PLOT3D reader comes first);
- the alumina sample: 12000 atoms over all ranks, time steps 0 1000 2000, its arrays, the
  decomposition metadata in the field data;
- ParaVizPartition: GridDimensions Nx1x1 keeps every atom; a grid whose product is not N gives an
  empty output; DomainBounds and GhostWidth reach the filter;
- the readers' float point array radius (docs/data.md "Atom radii"): the XYZ species' covalent
  radii, 1 for LAMMPS types without element, TypeElements, TypeRadii by symbol and type,
  RadiusScale, the ghost width (the largest radius), and TypeElements "1:Xx" refused;
- paraviz.md: the radius table (Al 1.21, O 0.66 from ELEMENT_RADII; overrides by type and by
  symbol), the radius array the Calculator makes, the display settings (ParaViz Spheres by radius).
Prints "data pvbatch test: passed" when all hold.
"""
import argparse
import gzip
import os
import shutil
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--plugin-dir", required=True)
ap.add_argument("--data-dir", required=True)
ap.add_argument("--work", required=True)
args, _ = ap.parse_known_args()
sys.path.insert(0, args.plugin_dir)

from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
import paraviz  # noqa: E402
import paraviz.md as md  # noqa: E402

paraviz.LoadParaViz(ns=globals())
N = servermanager.ActiveConnection.GetNumberOfDataPartitions()
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


os.makedirs(args.work, exist_ok=True)
lammps = os.path.join(args.data_dir, "alumina.lammpstrj")
extxyz = os.path.join(args.data_dir, "alumina.extxyz")

# ReaderFactory: the ParaViz readers are offered for every extension, and OpenDataFile picks
# them (*.xyz too: the XYZ reader's XML name, AtomXYZReader, sorts before PLOT3D's P3DReader).
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
session = servermanager.ActiveConnection.Session
for ext, xml in ((".lammpstrj", "ParaVizLAMMPSReader"), (".dump", "ParaVizLAMMPSReader"),
                 (".lammps", "ParaVizLAMMPSReader"), (".xyz", "AtomXYZReader"),
                 (".extxyz", "AtomXYZReader"), (".dump.gz", "ParaVizLAMMPSReader"),
                 (".lammpstrj.gz", "ParaVizLAMMPSReader"), (".extxyz.gz", "AtomXYZReader")):
    path = os.path.join(args.work, "sample" + ext)
    source = lammps if xml == "ParaVizLAMMPSReader" else extxyz
    if ext.endswith(".gz"):
        with open(source, "rb") as f, gzip.open(path, "wb") as out:
            out.write(f.read())
    else:
        shutil.copyfile(source, path)
    readers = factory.GetReaders(path, session)
    offered = [readers.GetString(i) for i in range(readers.GetNumberOfStrings())]
    check(xml in offered, "the reader factory does not offer %s for *%s (offers %s)"
          % (xml, ext, offered))
    r = OpenDataFile(path)
    name = r.GetXMLName() if r is not None else None
    check(name == xml, "OpenDataFile(*%s) gave %s, expected %s" % (ext, name, xml))
    if r is not None:
        Delete(r)

def owned_atoms(proxy):
    """Atoms of proxy's output counted once (md.count_atoms: not their ghost copies)."""
    return md.count_atoms(proxy)[0]


reader = ParaVizLAMMPSReader(FileName=lammps)
reader.UpdatePipelineInformation()
check(list(reader.TimestepValues) == [0.0, 1000.0, 2000.0],
      "time steps %s, expected 0 1000 2000" % list(reader.TimestepValues))
reader.UpdatePipeline(1000.0)
info = reader.GetDataInformation()
owned = owned_atoms(reader)
check(owned == 12000, "%d atoms, expected 12000" % owned)
check(info.GetNumberOfCells() == info.GetNumberOfPoints(),
      "%d vertex cells for %d points" % (info.GetNumberOfCells(), info.GetNumberOfPoints()))
check(N == 1 or info.GetNumberOfPoints() > owned, "no ghost atoms on %d ranks" % N)
arrays = sorted(reader.PointData.keys())
check(arrays == ["grain", "id", "radius", "type", "vtkGhostType", "vx", "vy", "vz"],
      "arrays %s" % arrays)
check(reader.PointData["type"].GetRange() == (1.0, 2.0), "type range")
check(reader.PointData["grain"].GetRange() == (1.0, 27.0), "grain range")
field = [reader.FieldData.GetArray(i).GetName() for i in range(len(reader.FieldData))]
for name in ("ParaVizGridDimensions", "ParaVizBox", "ParaVizCutsX", "ParaVizGhostWidth",
             "LAMMPSBox", "LAMMPSTimestep"):
    check(name in field, "field data %s missing (have %s)" % (name, field))

xyz = ParaVizXYZReader(FileName=extxyz)
xyz.UpdatePipeline()
check(owned_atoms(xyz) == 12000, "extxyz atoms")
check(sorted(xyz.PointData.keys()) ==
      ["atomic_number", "grain", "id", "radius", "type", "vtkGhostType"],
      "extxyz arrays %s" % sorted(xyz.PointData.keys()))

# ReadAhead through the proxies: Automatic by default on both readers; On takes steps 1000 and
# 2000 from the read-ahead (rank 0's StepsReadAhead) and reads what Off reads.
for r in (reader, xyz):
    check(r.ReadAhead == "Automatic", "%s: ReadAhead %s, expected Automatic by default"
          % (r.GetXMLName(), r.ReadAhead))
ahead = ParaVizLAMMPSReader(FileName=lammps, ReadAhead="On")
plain = ParaVizLAMMPSReader(FileName=lammps, ReadAhead="Off")
for t in (0.0, 1000.0, 2000.0):
    ranges = []
    for r in (ahead, plain):
        r.UpdatePipeline(t)
        ranges.append([r.PointData[a].GetRange() for a in ("vx", "vy", "vz", "id")] +
                      [r.GetDataInformation().GetBounds(), owned_atoms(r)])
    check(ranges[0] == ranges[1], "ReadAhead On and Off read differently at t=%g: %s against %s"
          % (t, ranges[0], ranges[1]))
ahead.UpdatePropertyInformation()
taken = ahead.GetPropertyValue("StepsReadAhead")
check(taken == 2, "ReadAhead On: %s steps taken from the read-ahead, expected 2" % taken)
Delete(ahead)
Delete(plain)


def near(a, b):
    return all(abs(x - y) < 1e-6 for x, y in zip(a, b))


def radius_and_ghost(source, time=0.0):
    """(radius range, ghost width) of a reader's output over all ranks."""
    source.UpdatePipeline(time)
    r = source.PointData["radius"]
    return (r.GetRange() if r is not None else None,
            source.FieldData["ParaVizGhostWidth"].GetRange()[0])


# The readers' radius (TypeElements, TypeRadii, RadiusScale; docs/data.md "Atom radii").
rr, gw = radius_and_ghost(xyz)
check(near(rr, (0.66, 1.21)) and abs(gw - 1.21) < 1e-6,
      "extxyz radius from the species: %s, ghost %s (expected O 0.66, Al 1.21)" % (rr, gw))
rr, gw = radius_and_ghost(reader, 1000.0)
check(near(rr, (1.0, 1.0)) and abs(gw - 1.0) < 1e-6,
      "LAMMPS types without elements: radius %s, ghost %s (expected 1)" % (rr, gw))
reader.TypeElements = "1:Al 2:O"
rr, gw = radius_and_ghost(reader, 1000.0)
check(near(rr, (0.66, 1.21)) and abs(gw - 1.21) < 1e-6,
      "TypeElements 1:Al 2:O: radius %s, ghost %s" % (rr, gw))
reader.TypeRadii = "O:0.5, 1:0.9"
reader.RadiusScale = 2.0
rr, gw = radius_and_ghost(reader, 1000.0)
check(near(rr, (1.0, 1.8)) and abs(gw - 1.8) < 1e-6,
      "TypeRadii O:0.5 1:0.9 x 2: radius %s, ghost %s (expected 1.0 1.8)" % (rr, gw))
reader.TypeElements = "1:Xx"
reader.UpdatePipeline(1000.0)
refused = reader.GetDataInformation().GetNumberOfPoints()
check(refused == 0, "TypeElements 1:Xx was not refused (%d atoms)" % refused)
reader.TypeElements = ""
reader.TypeRadii = ""
reader.RadiusScale = 1.0

# Partition filter.
p = ParaVizPartition(Input=reader, GridDimensions=[N, 1, 1])
p.UpdatePipeline(0.0)
check(owned_atoms(p) == 12000, "partition %dx1x1 lost atoms" % N)
bad = ParaVizPartition(Input=reader, GridDimensions=[N + 1, 1, 1])
bad.UpdatePipeline(0.0)
check(bad.GetDataInformation().GetNumberOfPoints() == 0,
      "a %dx1x1 grid on %d ranks did not give an empty output" % (N + 1, N))
p2 = ParaVizPartition(Input=reader, DomainBounds=[10, 40, 10, 40, 10, 40], GhostWidth=0.75)
p2.UpdatePipeline(0.0)
# With GhostWidth > 0 the output also holds ghost copies (vtkGhostType = DUPLICATEPOINT, which
# ParaView's data information counts): every atom must be owned exactly once.
owned, ghost_copies = md.count_atoms(p2)
check(owned == 12000, "DomainBounds lost atoms (%d owned)" % owned)
check(N == 1 or ghost_copies > 0, "DomainBounds: no ghost atoms")
g = p2.FieldData["ParaVizGhostWidth"].GetRange()
check(g == (0.75, 0.75), "GhostWidth %s, expected 0.75" % (g,))
cx = p2.FieldData["ParaVizCutsX"].GetRange()
check(cx == (10.0, 40.0), "cuts x range %s, expected (10, 40)" % (cx,))

# paraviz.md
array, table = md.radius_table(reader, types={1: "Al", 2: "O"})
check(array == "type" and table == {1: 1.21, 2: 0.66}, "radius table %s %s" % (array, table))
array, table = md.radius_table(reader, radii={1: 0.5, 2: 1.5})
check(table == {1: 0.5, 2: 1.5}, "radii by type not used: %s" % table)
array, table = md.radius_table(reader, radii={1: 0.5}, types={1: "Al", 2: "O"})
check(table == {1: 0.5, 2: 0.66}, "a type without radius did not get its element: %s" % table)
array, table = md.radius_table(xyz, radii={"O": 1.4})
check(array == "atomic_number" and table.get(8) == 1.4 and table.get(13) == 1.21,
      "radius table by atomic number %s %s" % (array, table))
array, table = md.radius_table(reader)
check(array is None and table == {None: md.DEFAULT_RADIUS}, "default radius %s" % table)
view = paraviz.CreateParaVizRenderView()
view.ViewSize = [200, 150]
display, last = md.show_atoms(reader, view, color_by="grain", types={1: "Al", 2: "O"},
                              scale=2.0)
last.UpdatePipeline(0.0)
rr = last.PointData["radius"].GetRange()
check(abs(rr[0] - 1.32) < 1e-6 and abs(rr[1] - 2.42) < 1e-6, "radius range %s" % (rr,))
gw = last.FieldData["ParaVizGhostWidth"].GetRange()
check(abs(gw[0] - 2.42) < 1e-6, "ghost width after show_atoms %s, expected 2.42" % (gw,))
check(display.Representation == "ParaViz Spheres" and display.SphereRadiusArray == "radius",
      "display settings %s %s" % (display.Representation, display.SphereRadiusArray))
check(display.ColorArrayName[1] == "grain", "colored by %s" % display.ColorArrayName)
Render(view)
stats = paraviz.GetFrameStatistics(view)
if N > 1:
    check(stats.get("compositor") == "ParaViz" and stats.get("partition") == "metadata",
          "view did not composite with the readers' metadata: %s" % stats)

print("data pvbatch test on %d ranks: %s" % (N, "passed" if not failures else "FAILED"))
