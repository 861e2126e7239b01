"""Helpers of the GUI-path tests (test_gui_defaults.py, test_gui_workflow.py) and of
scripts/gui-screenshots.py: the sample dump and its types, the camera of its pictures,
and a pvserver for a client.

PVServer starts `mpirun -np N pvserver` for a test client (pvpython or the paraview GUI) and
stops it:

    with PVServer(np=3, mpiexec="mpirun", mpiflags="--oversubscribe") as server:
        simple.Connect("localhost", server.port)     # or paraview --url=server.url
        ...
    print(server.log_text)

The server gets a free port, --disable-xdisplay-test and the variables the plugin tests need
(PARAVIZ_PLUGIN_DIR, DISPLAY, LP_NUM_THREADS). The client's own Open MPI / PMIx variables are
kept away from mpirun (pvpython is itself an MPI singleton).
"""
import os
import shlex
import socket
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
ALUMINA = os.path.join(SOURCE_DIR, "Data", "alumina.lammpstrj")

#: The reader's TypeElements for the alumina sample (what the user types in the reader's panel):
#: with it every atom gets its element's covalent radius.
ALUMINA_TYPES = "1:Al 2:O"

#: The camera of the GUI pictures and tests (position, focal point, view up, view angle):
#: the alumina box (0 .. 52.65 A) from a corner, all three ranks' boxes in view.
CAMERA = ((130.0, 95.0, 150.0), (26.3, 26.3, 26.3), (0.0, 1.0, 0.0), 30.0)

MPI_PREFIXES = ("OMPI_", "PMIX_", "OPAL_", "PRTE_", "HYDRA_", "PMI_")


def set_camera(view):
    position, focal_point, view_up, angle = CAMERA
    view.CameraPosition = list(position)
    view.CameraFocalPoint = list(focal_point)
    view.CameraViewUp = list(view_up)
    view.CameraViewAngle = angle
    view.CameraParallelProjection = 0


#: Size of the compared screenshots (pixels).
IMAGE_SIZE = (480, 360)
#: The view background of the compared pictures (the GUI's palette is not pvbatch's).
BACKGROUND = (0.32, 0.34, 0.43)
#: What the user picks in the Coloring combo box.
COLOR_ARRAY = "grain"


def run_in_gui(steps):
    """Runs steps(note) as the paraview GUI's --script: note(text) records a "key=value" line
    (also appended at once to $PARAVIZ_GUI_OUT/progress.txt, to see how far a hung client got);
    at the end $PARAVIZ_GUI_OUT/result.txt holds the lines and status=OK, or status=ERROR and
    the traceback."""
    out = os.environ["PARAVIZ_GUI_OUT"]
    lines = []

    def note(text):
        lines.append(text)
        with open(os.path.join(out, "progress.txt"), "a") as f:
            f.write(text + "\n")

    try:
        steps(note)
        note("status=OK")
    except Exception as e:  # noqa: BLE001 - reported to the runner
        import traceback
        note("status=ERROR %s" % e)
        note(traceback.format_exc().replace("\n", " | "))
    with open(os.path.join(out, "result.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


def load_plugin(simple, path):
    """Tools > Manage Plugins > Load New, on the client and, when connected, on the server."""
    from paraview import servermanager
    simple.LoadPlugin(path, remote=False, ns=None)
    if servermanager.ActiveConnection.IsRemote():
        simple.LoadPlugin(path, remote=True, ns=None)


def open_alumina(simple):
    """File > Open the sample, type its elements into TypeElements, Apply."""
    reader = simple.OpenDataFile(ALUMINA)
    reader.TypeElements = ALUMINA_TYPES
    reader.UpdatePipeline()
    return reader


def convert_view(simple, old):
    """The view frame's "Convert To..." > ParaViz Render View: the old view goes, a new one
    takes its cell of the layout and becomes the active view. Returns it."""
    layout = simple.GetLayout(old)
    cell = layout.GetViewLocation(old)
    simple.Delete(old)
    view = simple.CreateView("ParaVizRenderView")
    layout.AssignView(cell, view)
    simple.SetActiveView(view)
    return view


def style_and_save(simple, reader, view, path):
    """In the ParaViz Render View: the eye icon (Show), the Representation combo box, the
    Coloring combo box, the scalar bar toggle off, the view's background and orientation axes,
    the camera, then File > Save Screenshot at IMAGE_SIZE. Returns the representation."""
    rep = simple.Show(reader, view)
    rep.SetRepresentationType("ParaViz Spheres")
    simple.ColorBy(rep, ("POINTS", COLOR_ARRAY))
    rep.SetScalarBarVisibility(view, False)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = list(BACKGROUND)
    set_camera(view)
    simple.SaveScreenshot(path, view, ImageResolution=list(IMAGE_SIZE), TransparentBackground=0)
    return rep


def stop(process, timeout=20):
    """Terminates `process` (a subprocess.Popen this program started), kills it after
    `timeout` seconds."""
    if process.poll() is None:
        process.terminate()
    try:
        process.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


class PVServer:
    def __init__(self, np=3, mpiexec="mpirun", mpiflags="--oversubscribe", pvserver="pvserver",
                 wait_s=60):
        self.port = free_port()
        self.url = "cs://localhost:%d" % self.port
        self.cmd = [mpiexec] + shlex.split(mpiflags) + [
            "-np", str(np), "-x", "PARAVIZ_PLUGIN_DIR", "-x", "DISPLAY", "-x", "LP_NUM_THREADS",
            pvserver, "--disable-xdisplay-test", "--server-port=%d" % self.port]
        self.wait_s = wait_s
        self.process = None
        self.log_text = ""
        self._log = None

    def __enter__(self):
        os.environ.setdefault("LP_NUM_THREADS", "1")
        self._log = tempfile.NamedTemporaryFile("w+", suffix=".log", delete=False)
        env = {k: v for k, v in os.environ.items() if not k.startswith(MPI_PREFIXES)}
        self.process = subprocess.Popen(self.cmd, stdout=self._log, stderr=subprocess.STDOUT,
                                        env=env)
        deadline = time.time() + self.wait_s
        while time.time() < deadline:
            time.sleep(0.1)
            if "Accepting connection" in self._read_log():
                return self
            if self.process.poll() is not None:
                break
        self.__exit__(None, None, None)
        raise RuntimeError("pvserver did not start:\n" + self.log_text)

    def _read_log(self):
        with open(self._log.name) as f:
            return f.read()

    def __exit__(self, *exc):
        time.sleep(0.5)
        stop(self.process)
        self.log_text = self._read_log()
        os.remove(self._log.name)
        return False
