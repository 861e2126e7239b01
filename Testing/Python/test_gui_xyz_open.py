"""GUI test: File > Open of *.xyz files in the real paraview client, as a user clicks it.

usage: python3 test_gui_xyz_open.py --paraview PARAVIEW   (PARAVIZ_PLUGIN_DIR set, under X)

The client (paraview --dr, the plugin auto-loaded from PV_PLUGIN_PATH) plays a QtTesting event
script (--test-script, the events ParaView's own GUI tests record): for each file, the Open
toolbar button (pqLoadDataReaction), the file dialog's selection, then OK in the "Open Data
With..." chooser (pqSelectReaderDialog) without touching its list, i.e. the reader it selects
first; at the end File > Save State writes a .pvsm. The state's reader proxies tell which reader
the GUI made for each file:
- XYZ text (plain and extended): the ParaViz XYZ reader (XML name AtomXYZReader);
- PLOT3D files named *.xyz (ASCII multi-grid, binary): ParaView's P3DReader.
ParaView 5.11 shows the chooser whenever more than one reader accepts a file (see docs/data.md,
"XYZ and extended XYZ"); the test fails if it does not appear (the OK event finds no dialog).
Prints each file's reader and "gui xyz open test passed" when all hold.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from test_xyz_reader_choice import write_files  # noqa: E402

EXPECTED = {True: "AtomXYZReader", False: "P3DReader"}  # is XYZ text -> reader XML name

EVENT = '  <pqevent object="%s" command="%s" arguments="%s" />\n'


def event_script(paths, state):
    """The QtTesting XML: open every path through File > Open and the chooser, save the state."""
    events = []
    for path in paths:
        events.append(EVENT % ("pqClientMainWindow/MainControlsToolbar/actionOpenData",
                               "activate", ""))
        events.append(EVENT % ("pqClientMainWindow/FileOpenDialog", "filesSelected", path))
        events.append(EVENT % ("pqClientMainWindow/pqSelectReaderDialog/okButton",
                               "activate", ""))
    events.append(EVENT % ("pqClientMainWindow/menubar/menu_File", "activate",
                           "actionFileSaveServerState"))
    events.append(EVENT % ("pqClientMainWindow/FileSaveServerStateDialog", "filesSelected",
                           state))
    return '<?xml version="1.0" ?>\n<pqevents>\n' + "".join(events) + "</pqevents>\n"


def readers_in_state(state):
    """{file name: reader XML name} of the source proxies of a .pvsm file."""
    found = {}
    for proxy in ET.parse(state).getroot().iter("Proxy"):
        if proxy.get("group") != "sources":
            continue
        for prop in proxy.iter("Property"):
            if prop.get("name") == "FileName":
                for element in prop.iter("Element"):
                    found[element.get("value")] = proxy.get("type")
    return found


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--paraview", default="paraview")
    args = p.parse_args()
    work = tempfile.mkdtemp(prefix="paraviz_gui_xyz_open_")
    files = write_files(work)
    state = os.path.join(work, "opened.pvsm")
    script = os.path.join(work, "open_xyz.xml")
    labels = sorted(files)
    with open(script, "w") as f:
        f.write(event_script([files[label][0] for label in labels], state))
    env = dict(os.environ, PV_PLUGIN_PATH=os.environ["PARAVIZ_PLUGIN_DIR"])
    command = [args.paraview, "--dr", "--test-script=" + script, "--exit"]
    try:
        code = subprocess.call(command, env=env, timeout=180)
    except subprocess.TimeoutExpired:
        code = 124
    failures = []
    found = readers_in_state(state) if os.path.exists(state) else {}
    if not found:
        failures.append("no state saved (paraview exit code %d)" % code)
    for label in labels:
        path, is_xyz = files[label]
        reader = found.get(path)
        print("%s: the GUI opened it with %s" % (label, reader))
        if reader != EXPECTED[is_xyz]:
            failures.append("%s: reader %s, expected %s" % (label, reader, EXPECTED[is_xyz]))
    if code != 0:
        failures.append("paraview exit code %d (an event that found no widget?)" % code)
    for f in failures:
        print("FAIL:", f)
    print("gui xyz open test %s" % ("FAILED" if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
