"""Which readers ParaView offers for *.xyz files, with the ParaViz plugin loaded.

Run (PARAVIZ_PLUGIN_DIR set, under an X display):
  pvpython test_xyz_reader_choice.py                   the checks in pvpython;
  pvpython test_xyz_reader_choice.py --gui PARAVIEW    the same checks inside the paraview client
    (paraview --dr --script=this file --exit: the client's own reader factory, the one that
    File > Open asks); the client writes its lines to $PARAVIZ_GUI_OUT/result.txt.

*.xyz is claimed by three readers in ParaView 5.11: PLOT3D (P3DReader), the stock XMol reader
(xyzreader) and the ParaViz XYZ reader, whose XML name is AtomXYZReader (label "ParaViz XYZ
Reader"; the old name ParaVizXYZReader stays defined, without reader hints, for state files).
The reader factory (vtkSMReaderFactory) lists, for a file, every reader whose ReaderFactory hint
matches the extension and whose VTK class's CanReadFile accepts the file (a class without
CanReadFile, as the two stock ones, accepts every file), in the order of proxy name + group;
paraview.simple.OpenDataFile takes the first, and the GUI's "Open Data With..." chooser selects
the first.

Checks, for XYZ text (plain and extended) and for PLOT3D-looking files (ASCII multi-grid and
binary) named *.xyz:
- XYZ text: the factory offers AtomXYZReader first (vtkParaVizXYZReader::CanReadFile accepts it)
  and OpenDataFile opens it with AtomXYZReader;
- PLOT3D: the ParaViz reader is not offered (CanReadFile refuses it), OpenDataFile picks
  P3DReader;
- paraview.simple.ParaVizXYZReader(FileName=...) makes an AtomXYZReader that reads the XYZ text:
  3 atoms, radius O 0.66 and H 0.31;
- a state file saved with the old name (ParaVizXYZReader) loads and reads the same 3 atoms.
Prints each file's offered readers and OpenDataFile's pick; "xyz reader choice: passed" when all
checks hold.
"""
import os
import struct
import sys
import tempfile

NEW_NAME = "AtomXYZReader"  # the XML name the reader factory knows
OLD_NAME = "ParaVizXYZReader"  # the name before, kept for state files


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
        offered = [n for n in names if n in (NEW_NAME, OLD_NAME)]
        if is_xyz and (names[:1] != [NEW_NAME] or pick != NEW_NAME):
            failures.append("%s (XYZ text): offered %s, OpenDataFile picks %s (expected %s "
                            "first and picked)" % (label, names, pick, NEW_NAME))
        if OLD_NAME in names:
            failures.append("%s: the old name %s is offered too" % (label, OLD_NAME))
        if not is_xyz and offered:
            failures.append("%s (PLOT3D): the ParaViz reader is offered" % label)
        if not is_xyz and pick != "P3DReader":
            failures.append("%s (PLOT3D): OpenDataFile picks %s, not P3DReader" % (label, pick))
    path = os.path.join(work, "xyz_text.xyz")
    reader = simple.ParaVizXYZReader(FileName=path)
    lines.append("ParaVizXYZReader() makes %s" % reader.GetXMLName())
    if reader.GetXMLName() != NEW_NAME:
        failures.append("ParaVizXYZReader() makes %s, not %s" % (reader.GetXMLName(), NEW_NAME))
    check_water(reader, "ParaVizXYZReader()", lines, failures)
    # A state file of the old name: save one, rename the proxy type, load it.
    state = os.path.join(work, "old.pvsm")
    simple.SaveState(state)
    simple.Delete(reader)
    with open(state) as f:
        text = f.read()
    with open(state, "w") as f:
        f.write(text.replace('type="%s"' % NEW_NAME, 'type="%s"' % OLD_NAME))
    simple.LoadState(state)
    old = [p for p in simple.GetSources().values() if p.GetXMLName() == OLD_NAME]
    lines.append("state with %s: %d reader(s) loaded" % (OLD_NAME, len(old)))
    if len(old) != 1:
        failures.append("the state file with %s loaded %d such readers" % (OLD_NAME, len(old)))
    else:
        check_water(old[0], "the old-name reader of the state file", lines, failures)
    for p in list(simple.GetSources().values()):
        simple.Delete(p)
    return lines, failures


def check_water(reader, what, lines, failures):
    """Appends a failure unless `reader` reads the water molecule: 3 atoms, radii 0.31-0.66."""
    reader.UpdatePipeline()
    n = reader.GetDataInformation().GetNumberOfPoints()
    r = reader.PointData["radius"].GetRange() if "radius" in reader.PointData.keys() else None
    lines.append("%s on xyz_text: %d atoms, radius range %s" % (what, n, r))
    if n != 3 or r is None or abs(r[0] - 0.31) > 1e-6 or abs(r[1] - 0.66) > 1e-6:
        failures.append("%s read %d atoms, radius %s (expected 3, 0.31..0.66)" % (what, n, r))


def report(lines, failures, label):
    """Prints the lines and failures and the verdict; returns the exit code."""
    for line in lines:
        print(line)
    for f in failures:
        print("FAIL:", f)
    print("%s: %s" % (label, "FAILED" if failures else "passed"))
    return 1 if failures else 0


def run_in_client(paraview):
    """Runs this file as the client's --script and checks what it wrote (exit code)."""
    import subprocess
    out = tempfile.mkdtemp(prefix="paraviz_gui_xyz_")
    env = dict(os.environ, PARAVIZ_GUI_OUT=out, PARAVIZ_TESTING_DIR=HERE)
    # --dr: no user settings (a first-start dialog would block the script).
    command = [paraview, "--dr", "--script=" + os.path.join(HERE, "test_xyz_reader_choice.py"),
               "--exit"]
    try:
        code = subprocess.call(command, env=env, timeout=120)
    except subprocess.TimeoutExpired:
        code = 124
    result = os.path.join(out, "result.txt")
    lines = open(result).read().splitlines() if os.path.exists(result) else []
    failures = [line[len("FAIL: "):] for line in lines if line.startswith("FAIL: ")]
    if "status=OK" not in lines:
        failures.append("the client's script did not finish (paraview exit code %d)" % code)
    for label in ("xyz_text", "extxyz_text", "plot3d_ascii", "plot3d_binary"):
        if not any(line.startswith(label + ": offered") for line in lines):
            failures.append("the client listed no readers for %s" % label)
    return report([line for line in lines if not line.startswith("FAIL: ")], failures,
                  "gui xyz reader choice")


def load_and_check():
    """Loads the plugin (from PARAVIZ_PLUGIN_DIR) and runs check_reader_choice()."""
    sys.path.insert(0, HERE)
    import paraviz_testing as T
    T.setup_paths()
    import paraviz
    paraviz.LoadParaViz()
    return check_reader_choice()


def run_as_client_script(out):
    """Inside the paraview client: the checks, written to OUT/result.txt (never raises)."""
    try:
        lines, failures = load_and_check()
        lines += ["FAIL: " + f for f in failures] + ["status=OK"]
    except Exception as e:  # noqa: BLE001 - reported to the runner
        import traceback
        lines = ["status=ERROR %s" % e, traceback.format_exc().replace("\n", " | ")]
    with open(os.path.join(out, "result.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


# The client runs --script files with a __name__ of its own and no __file__.
HERE = os.environ.get("PARAVIZ_TESTING_DIR") or os.path.dirname(os.path.abspath(__file__))
if os.environ.get("PARAVIZ_GUI_OUT"):
    run_as_client_script(os.environ["PARAVIZ_GUI_OUT"])
elif __name__ == "__main__":
    if "--gui" in sys.argv:
        sys.exit(run_in_client(sys.argv[sys.argv.index("--gui") + 1]))
    sys.exit(report(*load_and_check(), label="xyz reader choice"))
