#!/usr/bin/env python3
"""GUI test of the readers offered for *.xyz: runs the `paraview` client (under the driver's
Xvfb) with gui_xyz_script.py (--script, --exit), which applies the checks of
test_xyz_reader_choice.py to the client's reader factory, the one File > Open uses. Passes when
the script ran, no check failed and every file was looked at.

usage: test_gui_xyz.py PARAVIEW_EXECUTABLE
"""
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
paraview = sys.argv[1] if len(sys.argv) > 1 else "paraview"
out = tempfile.mkdtemp(prefix="paraviz_gui_xyz_")
env = dict(os.environ, PARAVIZ_GUI_OUT=out, PARAVIZ_TESTING_DIR=here)
# --dr: no user settings (a first-start dialog otherwise blocks the script).
cmd = [paraview, "--dr", "--script=" + os.path.join(here, "gui_xyz_script.py"), "--exit"]
try:
    rc = subprocess.call(cmd, env=env, timeout=120)
except subprocess.TimeoutExpired:
    rc = 124
result = os.path.join(out, "result.txt")
text = open(result).read() if os.path.exists(result) else ""
print("paraview exit code:", rc)
print(text)
failures = [line for line in text.splitlines() if line.startswith("FAIL")]
if "status=OK" not in text:
    failures.append("the script did not finish (status=OK missing)")
for label in ("xyz_text", "extxyz_text", "plot3d_ascii", "plot3d_binary"):
    if label + ": offered" not in text:
        failures.append("no reader list for %s" % label)
print("gui xyz test: %s" % ("FAILED" if failures else "passed"))
sys.exit(1 if failures else 0)
