"""Client-server test: `mpirun -np N pvserver` and this pvpython client.

usage: pvpython test_client_server.py --np N --mpiexec MPIRUN [--mpiflags "..."]
The script starts the server itself (free port, --disable-xdisplay-test), connects, loads the
plugin on client and server and renders partitioned spheres remotely (RemoteRenderThreshold 0)
in a ParaViz Render View. Checks, with the statistics fetched from the render-server root:
compositor=ParaViz, ranks=N, messages > 0; the image equals a serial render (all atoms on rank 0,
IceT) within 0.5% of the pixels; an interactive render (image reduction factor 2) composites a
half-size image; a window resize reaches the compositor; the view survives a state file
round trip (Compositor restored).
"""
import argparse
import os
import shlex
import socket
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402

T.setup_paths()

p = argparse.ArgumentParser()
p.add_argument("--np", type=int, default=3)
p.add_argument("--mpiexec", default="mpirun")
p.add_argument("--mpiflags", default="--oversubscribe")
p.add_argument("--pvserver", default="pvserver")
args = p.parse_args()

os.environ.setdefault("LP_NUM_THREADS", "1")
with socket.socket() as s:
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
cmd = [args.mpiexec] + shlex.split(args.mpiflags) + [
    "-np", str(args.np), "-x", "PARAVIZ_PLUGIN_DIR", "-x", "DISPLAY", "-x", "LP_NUM_THREADS",
    args.pvserver,
    "--disable-xdisplay-test", "--server-port=%d" % port]
log = tempfile.NamedTemporaryFile("w+", suffix=".log", delete=False)
# pvpython is itself an MPI singleton: keep its Open MPI / PMIx variables away from mpirun.
env = {k: v for k, v in os.environ.items()
       if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_", "HYDRA_", "PMI_"))}
server = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
failures = []
try:
    for _ in range(600):
        time.sleep(0.1)
        with open(log.name) as f:
            if "Accepting connection" in f.read():
                break
        if server.poll() is not None:
            raise RuntimeError("pvserver exited early")
    from paraview import simple  # noqa: E402
    import paraviz  # noqa: E402
    simple.Connect("localhost", port)
    paraviz.LoadParaViz()
    N = args.np

    ref_view = paraviz.CreateParaVizRenderView(Compositor="IceT")
    view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    for v, mode in ((ref_view, "all_on_root"), (view, "partitioned")):
        v.RemoteRenderThreshold = 0  # render on the server
        T.style_view(v)
        T.show_spheres(T.make_source(mode, N), v, nboxes=N)
        simple.Render(v)
        T.set_camera(v, T.CAMERAS[0])
    ref = T.capture(ref_view)
    img = T.capture(view)
    frac, fg = T.compare(img, ref)
    stats = paraviz.GetFrameStatistics(view)
    print("np=%d client-server differing=%.5f foreground_px=%d stats=%s"
          % (N, frac, fg, paraviz.GetFrameStatisticsString(view)))
    if frac > 0.005 or fg < 500:
        failures.append("image: %.4f differ, %d foreground pixels" % (frac, fg))
    if stats.get("compositor") != "ParaViz" or stats.get("ranks") != N:
        failures.append("stats: %s" % stats)
    elif stats.get("messages", 0) <= 0:
        failures.append("no messages: nothing composited on the server")

    # Image reduction factor 2 (what interactive renders use): the server composites a
    # half-size image, the client shows it scaled up.
    view.StillRenderImageReductionFactor = 2
    simple.Render(view)
    istats = paraviz.GetFrameStatistics(view)
    print("reduced stats=%s" % paraviz.GetFrameStatisticsString(view))
    w, h = view.ViewSize
    if istats.get("width") != w // 2 or istats.get("frame", 0) <= stats.get("frame", 0):
        failures.append("reduced render: %s (view %dx%d)" % (istats, w, h))
    view.StillRenderImageReductionFactor = 1
    # An interactive render (ParaView's interactive settings) still composites with ParaViz.
    view.SMProxy.InteractiveRender()
    print("interactive stats=%s" % paraviz.GetFrameStatisticsString(view))
    if paraviz.GetFrameStatistics(view).get("compositor") != "ParaViz":
        failures.append("interactive render not composited by ParaViz")

    # Window resize.
    view.ViewSize = [200, 160]
    simple.Render(view)
    rstats = paraviz.GetFrameStatistics(view)
    print("resized stats=%s" % paraviz.GetFrameStatisticsString(view))
    if rstats.get("width") != 200 or rstats.get("height") != 160:
        failures.append("resize: %s" % rstats)

    # State file round trip.
    view.Compositor = "ZBuffer"
    simple.Render(view)
    state = os.path.join(tempfile.gettempdir(), "paraviz_state_%d.pvsm" % os.getpid())
    simple.SaveState(state)
    for v in (view, ref_view):
        simple.Delete(v)
    simple.LoadState(state)
    os.remove(state)
    restored = [v for v in simple.GetViews() if v.GetXMLName() == "ParaVizRenderView"]
    comps = sorted(str(v.Compositor).strip("'") for v in restored)
    print("restored views:", comps)
    if comps != ["IceT", "ZBuffer"]:
        failures.append("state: restored compositors %s" % comps)
    else:
        zview = [v for v in restored if str(v.Compositor).strip("'") == "ZBuffer"][0]
        zview.RemoteRenderThreshold = 0
        simple.Render(zview)
        zstats = paraviz.GetFrameStatistics(zview)
        print("restored stats=%s" % paraviz.GetFrameStatisticsString(zview))
        if zstats.get("compositor") != "ZBuffer":
            failures.append("restored view composited by %s" % zstats.get("compositor"))
    simple.Disconnect()
finally:
    time.sleep(0.5)
    if server.poll() is None:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
    with open(log.name) as f:
        print("---- pvserver output ----\n" + f.read())
    os.remove(log.name)

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("OK")
