"""GUI workflow test: the `paraview` client, connected to `pvserver -np 3`, does what a user
clicks (gui_workflow_script.py: load the plugin, open the alumina dump, set TypeElements, Apply,
convert the view to a ParaViz Render View, pick ParaViz Spheres, colour by grain, save a
screenshot); `pvbatch -np 3` then saves the same file, camera and image size
(gui_workflow_reference.py). Checks: the GUI's representation defaults and statistics (ParaViz
compositor, 3 ranks, the screenshot's size), and the two images against each other.

Threshold: at most 0.01% of the pixels (17 of 480x360) may differ by more than 24 (of 255) in a
channel. Both images are composited by the same three ranks with the same exact compositor at
the same size, so they can differ only where the client's copy of the server's image does:
ParaView compresses the image it sends to a client (LZ4, whose lower quality levels drop low
bits of the colours), which moves channels by a few units, below 24. Measured: 0 pixels differ
at all. A wrong radius, colour map, camera or compositing order changes whole spheres
(thousands of pixels); rendering the reference in tiles (a pvbatch view smaller than the
image) leaves seams of about 90 pixels over 24, and fails too.

usage: pvpython test_gui_workflow.py --paraview P --pvbatch B --pvserver S --mpiexec M
                                     [--mpiflags F]
"""
import argparse
import os
import shlex
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import gui_testing as G  # noqa: E402

MAX_DIFFERING = 0.0001
CHANNEL_TOLERANCE = 24
MIN_FOREGROUND = 20000  # the spheres fill about half of the 480x360 image

p = argparse.ArgumentParser()
p.add_argument("--paraview", default="paraview")
p.add_argument("--pvbatch", default="pvbatch")
p.add_argument("--pvserver", default="pvserver")
p.add_argument("--mpiexec", default="mpirun")
p.add_argument("--mpiflags", default="--oversubscribe")
args = p.parse_args()

out = tempfile.mkdtemp(prefix="paraviz_gui_workflow_")
env = dict(os.environ, PARAVIZ_GUI_OUT=out, PARAVIZ_TESTING_DIR=here, LP_NUM_THREADS="1")
env = {k: v for k, v in env.items() if not k.startswith(G.MPI_PREFIXES)}
failures = []


def read_png(path):
    import numpy as np
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    w, h, _ = r.GetOutput().GetDimensions()
    return np.asarray(vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())).reshape(
        h, w, -1)[:, :, :3].astype(int)


def run(cmd, timeout):
    print("running:", " ".join(cmd))
    try:
        return subprocess.call(cmd, env=env, timeout=timeout)
    except subprocess.TimeoutExpired:
        return 124


with G.PVServer(3, args.mpiexec, args.mpiflags, args.pvserver) as server:
    # --dr: no user settings (a first-start dialog would block the script).
    rc = run([args.paraview, "--dr", "--url=" + server.url,
              "--script=" + os.path.join(here, "gui_workflow_script.py"), "--exit"], 300)
result_path = os.path.join(out, "result.txt")
text = open(result_path).read() if os.path.exists(result_path) else ""
print("paraview exit code:", rc)
print(text)
result = dict(line.split("=", 1) for line in text.splitlines() if "=" in line)
for key, want in (("status", "OK"), ("connected_remote", "True"), ("view", "ParaVizRenderView"),
                  ("representation", "ParaViz Spheres"), ("radius_array", "radius"),
                  ("color_array", G.COLOR_ARRAY)):
    if result.get(key) != want:
        failures.append("GUI %s: %r, want %r" % (key, result.get(key), want))
stats = dict(item.split("=", 1) for item in result.get("frame_statistics", "").split()
             if "=" in item)
for key, want in (("compositor", "ParaViz"), ("ranks", "3"), ("width", str(G.IMAGE_SIZE[0])),
                  ("height", str(G.IMAGE_SIZE[1]))):
    if stats.get(key) != want:
        failures.append("GUI statistics %s: %r, want %r" % (key, stats.get(key), want))

reference = os.path.join(out, "pvbatch.png")
rc = run([args.mpiexec] + shlex.split(args.mpiflags) + [
    "-np", "3", "-x", "PARAVIZ_PLUGIN_DIR", "-x", "PARAVIZ_TESTING_DIR", "-x", "DISPLAY",
    "-x", "LP_NUM_THREADS", args.pvbatch, "--disable-xdisplay-test",
    os.path.join(here, "gui_workflow_reference.py"), reference], 300)
if rc != 0:
    failures.append("pvbatch exited with %d" % rc)

gui_png = os.path.join(out, "gui.png")
if not (os.path.exists(gui_png) and os.path.exists(reference)):
    failures.append("missing image(s): gui %s, pvbatch %s"
                    % (os.path.exists(gui_png), os.path.exists(reference)))
else:
    import numpy as np
    gui, ref = read_png(gui_png), read_png(reference)
    if gui.shape != ref.shape or gui.shape[:2] != (G.IMAGE_SIZE[1], G.IMAGE_SIZE[0]):
        failures.append("image shapes: gui %s, pvbatch %s" % (gui.shape, ref.shape))
    else:
        diff = np.abs(gui - ref).max(axis=2)
        differing = float((diff > CHANNEL_TOLERANCE).mean())
        background = np.array([round(255 * c) for c in G.BACKGROUND])
        foreground = int((np.abs(ref - background).max(axis=2) > 8).sum())
        print("gui vs pvbatch: %.5f of the pixels differ by more than %d (max difference %d, "
              "%d pixels differ at all); %d foreground pixels"
              % (differing, CHANNEL_TOLERANCE, diff.max(), int((diff > 0).sum()), foreground))
        if differing > MAX_DIFFERING:
            failures.append("images differ: %.5f of the pixels (at most %.4f)"
                            % (differing, MAX_DIFFERING))
        if foreground < MIN_FOREGROUND:
            failures.append("reference nearly empty: %d foreground pixels" % foreground)
print("images in", out)
if failures:
    print("---- pvserver output ----\n" + server.log_text)
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("gui workflow test passed")
