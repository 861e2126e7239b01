"""Screenshots of the real ParaView client for docs/gui.md, taken under Xvfb.

usage: pvpython scripts/gui-screenshots.py [--build DIR] [--out DIR] [--np N] [--only STAGE]

For every stage of the workflow (STAGES) it starts an Xvfb whose screen is a file
(`Xvfb -fbdir`: the framebuffer as an XWD image), `mpirun -np N pvserver` (default 3) and the
`paraview` client connected to it with this file as its --script. Inside the client the file
does the user's steps up to that stage through the proxies the panels set, then returns to
the client's event loop, so the window paints itself. The driver then reads the framebuffer,
crops the client's window (and for some stages a part of it), scales it and writes
docs/gui/<stage>.png with vtkPNGWriter. No package beyond ParaView and Xvfb is needed.

Each stage is a fresh client (a --script blocks the window's painting until it returns, so one
client cannot show several stages). The whole run takes 2-4 minutes on a 2-core machine.
"""
import argparse
import os
import shlex
import struct
import subprocess
import sys
import tempfile
import time

# Inside the client (a --script) __file__ may be undefined: the driver passes the tree.
ROOT = os.environ.get("PARAVIZ_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.abspath(__file__)))
TESTING = os.path.join(ROOT, "Testing", "Python")
sys.path.insert(0, TESTING)
import gui_testing as G  # noqa: E402

#: The stages, in order: (name, what the picture shows, window height, crop (x0, y0, x1, y1)
#: of the window or None for all of it, scale). The window is SCREEN[0] wide.
STAGES = [
    ("01-open", "File > Open, Type Elements typed, before Apply", 1024, (0, 0, 720, 760), 0.8),
    ("02-apply", "after Apply: the stock Render View draws points", 1024, None, 0.5),
    ("03-paraviz-view", "converted to a ParaViz Render View: spheres by radius, by type",
     1024, None, 0.5),
    # A tall window, so that the view's section of the panel is not cut off.
    ("04-view-panel", "the view's panel: Compositor and Frame Statistics", 2000,
     (0, 800, 300, 1600), 1.0),
]
SCREEN = (1280, 2000)


# ---- inside the paraview client (PARAVIZ_GUI_STAGE is set) ----------------------------------
def gui_steps(stage):
    """The user's steps up to `stage`; returns when the client may paint."""
    from paraview import simple
    names = [stage[0] for stage in STAGES]
    upto = names.index(stage)
    # Tools > Manage Plugins > Load New (client and server).
    G.load_plugin(simple, os.path.join(os.environ["PARAVIZ_PLUGIN_DIR"], "ParaViz.so"))
    # Edit > Settings > Render View > Remote Render Threshold: 0.
    simple.GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0
    # File > Open, then Type Elements in the reader's panel.
    reader = simple.OpenDataFile(G.ALUMINA)
    reader.TypeElements = G.ALUMINA_TYPES
    simple.SetActiveSource(reader)
    if upto == 0:
        return
    # Apply: the reader is shown in the initial Render View.
    old = simple.GetActiveView()
    simple.Show(reader, old)
    simple.ResetCamera(old)
    simple.Render(old)
    if upto == 1:
        return
    # The view frame's "Convert To..." > ParaViz Render View, then the reader's eye icon.
    view = G.convert_view(simple, old)
    simple.Show(reader, view)
    G.set_camera(view)
    simple.Render(view)
    if upto == 3:
        # Nothing selected in the Pipeline Browser: the panel shows the view's properties.
        simple.SetActiveSource(None)
        simple.Render(view)


def run_in_client():
    stage = os.environ["PARAVIZ_GUI_STAGE"]
    try:
        gui_steps(stage)
        status = "ready"
    except Exception as e:  # noqa: BLE001 - reported to the driver
        import traceback
        status = "error %s\n%s" % (e, traceback.format_exc())
    with open(os.environ["PARAVIZ_GUI_READY"], "w") as f:
        f.write(status)


# ---- the driver ------------------------------------------------------------------------------
def read_xwd(path):
    """The XWD screen dump of Xvfb -fbdir as an (h, w, 3) uint8 RGB array (24-bit TrueColor,
    32 bits per pixel)."""
    import numpy as np
    with open(path, "rb") as f:
        data = f.read()
    header = struct.unpack(">25I", data[:100])
    header_size, depth, width, height = header[0], header[3], header[4], header[5]
    byte_order, bits_per_pixel, bytes_per_line, ncolors = (header[7], header[11], header[12],
                                                            header[19])
    if depth != 24 or bits_per_pixel != 32:
        raise RuntimeError("%s: depth %d, %d bits per pixel; expected 24 / 32"
                           % (path, depth, bits_per_pixel))
    offset = header_size + 12 * ncolors
    rows = np.frombuffer(data, np.uint8, bytes_per_line * height, offset)
    pixels = rows.reshape(height, bytes_per_line)[:, :4 * width].reshape(height, width, 4)
    order = [2, 1, 0] if byte_order == 0 else [1, 2, 3]  # LSBFirst: B G R X
    return pixels[:, :, order].copy()


def window_box(screen):
    """Bounding box (x0, y0, x1, y1) of what is not black: the client's window (no window
    manager, so it sits at the top left)."""
    import numpy as np
    lit = screen.max(axis=2) > 0
    ys, xs = np.nonzero(lit)
    return int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1


def write_png(image, path, scale, bits=5):
    """Writes `image` scaled by `scale`, with `bits` bits per channel (smaller files: the
    spheres' shading would not compress otherwise)."""
    import numpy as np
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkImagingCore import vtkImageResize
    from vtkmodules.util.numpy_support import numpy_to_vtk
    h, w, _ = image.shape
    data = vtkImageData()
    data.SetDimensions(w, h, 1)
    data.GetPointData().SetScalars(numpy_to_vtk(np.ascontiguousarray(image[::-1]).reshape(-1, 3),
                                                deep=1))
    resize = vtkImageResize()
    resize.SetInputData(data)
    resize.SetOutputDimensions(max(1, round(w * scale)), max(1, round(h * scale)), 1)
    resize.Update()
    scaled = resize.GetOutput().GetPointData().GetScalars()
    from vtkmodules.util.numpy_support import vtk_to_numpy
    step = 1 << (8 - bits)
    quantized = (vtk_to_numpy(scaled) // step) * step + step // 2
    out = vtkImageData()
    out.SetDimensions(resize.GetOutput().GetDimensions())
    out.GetPointData().SetScalars(numpy_to_vtk(quantized.astype(np.uint8), deep=1))
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(out)
    writer.SetCompressionLevel(9)
    writer.Write()


class Xvfb:
    """An Xvfb whose screen is the file <fbdir>/Xvfb_screen0, on a free display."""

    def __init__(self, fbdir):
        import xvfb_run
        self.display = xvfb_run.free_display()
        self.fbdir = fbdir
        self.process = None

    def __enter__(self):
        self.process = subprocess.Popen(
            ["Xvfb", ":%d" % self.display, "-listen", "tcp", "-nolisten", "unix", "-screen", "0",
             "%dx%dx24" % SCREEN, "-fbdir", self.fbdir, "-nocursor"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(1.0)
        os.environ["DISPLAY"] = "localhost:%d" % self.display
        return self

    def __exit__(self, *exc):
        G.stop(self.process, 10)
        return False


def shoot(stage, height, args, work):
    """One stage: server, client, wait until it is ready and has painted, read the screen."""
    ready = os.path.join(work, stage + ".ready")
    env = {k: v for k, v in os.environ.items() if not k.startswith(G.MPI_PREFIXES)}
    env.update(PARAVIZ_GUI_STAGE=stage, PARAVIZ_GUI_READY=ready, PARAVIZ_PLUGIN_DIR=args.plugin,
               PARAVIZ_SOURCE_DIR=ROOT)
    os.environ["PARAVIZ_PLUGIN_DIR"] = args.plugin
    with G.PVServer(args.np, args.mpiexec, args.mpiflags, args.pvserver) as server:
        client = subprocess.Popen(
            [args.paraview, "-geometry", "%dx%d+0+0" % (SCREEN[0], height), "--dr",
             "--url=" + server.url,
             "--script=" + os.path.join(ROOT, "scripts", "gui-screenshots.py")],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
        try:
            deadline = time.time() + 240
            while not os.path.exists(ready) and time.time() < deadline:
                if client.poll() is not None:
                    raise RuntimeError("paraview exited (%d) at stage %s"
                                       % (client.returncode, stage))
                time.sleep(0.5)
            status = open(ready).read() if os.path.exists(ready) else "timed out"
            if status != "ready":
                raise RuntimeError("stage %s: %s" % (stage, status))
            time.sleep(args.settle)  # the event loop paints the window
            return read_xwd(os.path.join(args.fbdir, "Xvfb_screen0"))
        finally:
            G.stop(client)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--out", default=os.path.join(ROOT, "docs", "gui"))
    p.add_argument("--np", type=int, default=3)
    p.add_argument("--only", help="one stage (%s)" % ", ".join(s[0] for s in STAGES))
    p.add_argument("--settle", type=float, default=6.0,
                   help="seconds the client gets to paint after its script (default 6)")
    p.add_argument("--paraview", default="paraview")
    p.add_argument("--pvserver", default="pvserver")
    p.add_argument("--mpiexec", default="mpirun")
    root_flags = " --allow-run-as-root" if os.geteuid() == 0 else ""
    p.add_argument("--mpiflags", default="--oversubscribe" + root_flags)
    args = p.parse_args()
    args.plugin = os.path.join(args.build, "lib", "paraview-5.11", "plugins", "ParaViz")
    if not os.path.exists(os.path.join(args.plugin, "ParaViz.so")):
        sys.exit("no plugin at %s: build first (scripts/build.sh)" % args.plugin)
    os.makedirs(args.out, exist_ok=True)
    os.environ.setdefault("LP_NUM_THREADS", "1")
    work = tempfile.mkdtemp(prefix="paraviz_shots_")
    args.fbdir = work
    with Xvfb(work):
        for stage, what, height, crop, scale in STAGES:
            if args.only and stage != args.only:
                continue
            screen = shoot(stage, height, args, work)
            x0, y0, x1, y1 = window_box(screen)
            image = screen[y0:y1, x0:x1]
            if crop:
                image = image[crop[1]:crop[3], crop[0]:crop[2]]
            path = os.path.join(args.out, stage + ".png")
            write_png(image, path, scale)
            print("%s: %s (%s, %d bytes)" % (path, what, shlex.quote(stage),
                                               os.path.getsize(path)))


if os.environ.get("PARAVIZ_GUI_STAGE"):
    run_in_client()
elif __name__ == "__main__":
    main()
