"""Which readers ParaView offers for *.xyz files, with the ParaViz plugin loaded.

Run: pvpython test_xyz_reader_choice.py [--out DIR]   (PARAVIZ_PLUGIN_DIR set; also imported by
gui_xyz_script.py, which runs check_reader_choice() inside the paraview client.)

*.xyz is claimed by three readers in ParaView 5.11: PLOT3D (P3DReader), the stock XMol reader
(xyzreader) and the ParaViz XYZ reader. The reader factory (vtkSMReaderFactory) lists, for a
file, every reader whose ReaderFactory hint matches the extension and whose VTK class's
CanReadFile accepts the file (a class without CanReadFile, as the two stock ones, accepts every
file); the GUI's File > Open shows that list in its "Open Data With..." chooser when it holds
more than one reader, and paraview.simple.OpenDataFile takes the first of the list.

Checks, for XYZ text (plain and extended) and for PLOT3D-looking files (ASCII multi-grid and
binary) named *.xyz:
- XYZ text: the factory offers ParaVizXYZReader (vtkParaVizXYZReader::CanReadFile accepts it);
- PLOT3D: ParaVizXYZReader is not offered (CanReadFile refuses it), P3DReader still is;
- the reader the user picks for the XYZ text reads it: 3 atoms, radius O 0.66 and H 0.31.
Prints each file's offered readers and OpenDataFile's pick; "xyz reader choice: passed" when all
checks hold.
"""
import os
import struct
import sys
import tempfile


def write_files(directory):
    """{label: (path, is XYZ text)} of four small *.xyz files written into `directory`."""
    files = {}

    def put(label, data, is_xyz):
        path = os.path.join(directory, label + ".xyz")
        with open(path, "wb") as f:
            f.write(data if isinstance(data, bytes) else data.encode())
        files[label] = (path, is_xyz)

    put("xyz_text", "3\nwater\nO 0.0 0.0 0.0\nH 0.96 0.0 0.0\nH -0.24 0.93 0.0\n", True)
    put("extxyz_text", '2\nLattice="5 0 0 0 5 0 0 0 5" Properties=species:S:1:pos:R:3 Time=0\n'
        "Al 1 1 1\nO 2 2 2\n", True)
    grid = [float(v) for v in range(8)] * 3
    put("plot3d_ascii", "1\n2 2 2\n" + " ".join("%g" % v for v in grid) + "\n", False)
    put("plot3d_binary", struct.pack("<4i", 1, 2, 2, 2) + struct.pack("<24f", *grid), False)
    return files


def check_reader_choice():
    """(lines to print, failures) of the checks in this module's docstring."""
    from paraview import servermanager, simple
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    session = servermanager.ActiveConnection.Session
    lines, failures = [], []
    work = tempfile.mkdtemp(prefix="paraviz_xyz_choice_")
    for label, (path, is_xyz) in sorted(write_files(work).items()):
        listed = factory.GetReaders(path, session)
        names = [listed.GetString(i) for i in range(1, listed.GetNumberOfStrings(), 3)]
        picked = simple.OpenDataFile(path)
        pick = picked.GetXMLName() if picked is not None else None
        if picked is not None:
            simple.Delete(picked)
        lines.append("%s: offered %s; OpenDataFile picks %s" % (label, " ".join(names), pick))
        offered = "ParaVizXYZReader" in names
        if is_xyz and not offered:
            failures.append("%s (XYZ text): ParaVizXYZReader not offered" % label)
        if not is_xyz and offered:
            failures.append("%s (PLOT3D): ParaVizXYZReader offered" % label)
        if not is_xyz and "P3DReader" not in names:
            failures.append("%s (PLOT3D): the PLOT3D reader is not offered" % label)
    path = os.path.join(work, "xyz_text.xyz")
    reader = simple.ParaVizXYZReader(FileName=path)
    reader.UpdatePipeline()
    n = reader.GetDataInformation().GetNumberOfPoints()
    r = reader.PointData["radius"].GetRange() if "radius" in reader.PointData.keys() else None
    lines.append("ParaVizXYZReader on xyz_text: %d atoms, radius range %s" % (n, r))
    if n != 3 or r is None or abs(r[0] - 0.31) > 1e-6 or abs(r[1] - 0.66) > 1e-6:
        failures.append("ParaVizXYZReader read %d atoms, radius %s (expected 3, 0.31..0.66)"
                        % (n, r))
    simple.Delete(reader)
    return lines, failures


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import paraviz_testing as T
    T.setup_paths()
    import paraviz
    paraviz.LoadParaViz()
    lines, failures = check_reader_choice()
    for line in lines:
        print(line)
    for f in failures:
        print("FAIL:", f)
    print("xyz reader choice: %s" % ("FAILED" if failures else "passed"))
    sys.exit(1 if failures else 0)
