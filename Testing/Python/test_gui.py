#!/usr/bin/env python3
"""GUI test: runs the `paraview` client (under the driver's Xvfb) with gui_script.py as a test
script (--script) and --exit, then checks what the script wrote: the view was a ParaVizRenderView, its
default compositor ParaViz, the ZBuffer compositor was selected, and the saved image has the
requested size and shows spheres (at least 500 pixels that are not background).

usage: test_gui.py PARAVIEW_EXECUTABLE
"""
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)

paraview = sys.argv[1] if len(sys.argv) > 1 else "paraview"
out = tempfile.mkdtemp(prefix="paraviz_gui_")
env = dict(os.environ, PARAVIZ_GUI_OUT=out, PARAVIZ_TESTING_DIR=here)
# --dr: no user settings (a first-start dialog otherwise blocks layout calls of the script).
cmd = [paraview, "--dr", "--script=" + os.path.join(here, "gui_script.py"), "--exit"]
try:
    rc = subprocess.call(cmd, env=env, timeout=90)
except subprocess.TimeoutExpired:
    rc = 124
result = os.path.join(out, "result.txt")
text = open(result).read() if os.path.exists(result) else ""
print("paraview exit code:", rc)
print(text)
failures = []
for want in ("status=OK", "xml_name=ParaVizRenderView", "default_compositor=ParaViz",
             "selected_compositor=ZBuffer"):
    if want not in text:
        failures.append("missing %r" % want)
png = os.path.join(out, "view.png")
if not os.path.exists(png):
    failures.append("no image saved")
else:
    from vtkmodules.vtkIOImage import vtkPNGReader
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    dims = img.GetDimensions()
    scalars = img.GetPointData().GetScalars()
    # The background is the most frequent color (the GUI may apply its own palette).
    from collections import Counter
    tuples = [tuple(int(v) for v in scalars.GetTuple(i)[:3])
              for i in range(scalars.GetNumberOfTuples())]
    bg = Counter(tuples).most_common(1)[0][0]
    fg = sum(1 for t in tuples if max(abs(t[c] - bg[c]) for c in range(3)) > 8)
    print("image %dx%d, %d foreground pixels" % (dims[0], dims[1], fg))
    if dims[0] != 300 or dims[1] != 240:
        failures.append("image size %s" % (dims,))
    if fg < 500:
        failures.append("image nearly empty (%d foreground pixels)" % fg)
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("OK")
