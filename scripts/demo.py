"""ParaViz demo for pvbatch: the nanophase alumina sample rendered with the ParaViz Render View.

Run through scripts/run-demo.sh (it starts Xvfb, finds the plugin and launches pvbatch on 4
ranks). By hand::

    PYTHONPATH=build/lib/paraview-5.11/plugins/ParaViz \\
    mpirun -np 4 -x DISPLAY -x PYTHONPATH -x PARAVIEW_LOG_RENDERING_VERBOSITY=INFO \\
      pvbatch --disable-xdisplay-test --log=out/pvbatch.log,INFO scripts/demo.py --out out

What it does, all in one pvbatch run:
1. reads Data/alumina.lammpstrj with the ParaViz LAMMPS reader (every rank parses 1/P of the
   atom lines and ends with the atoms of its own box: no later redistribution);
2. shows every atom as a sphere (paraviz.md.show_atoms: radius by element, one color per grain,
   like Fig. 6a of the paper: viewed along a diagonal of the y-z plane, x horizontal);
3. renders the same camera path (an orbit about the x axis) with each compositor of the view:
   ParaViz (visibility rank, color only), IceT (ParaView's own, depth) and ZBuffer (the paper's
   global Z-buffer tree), one warm-up frame each, then --frames measured frames;
4. writes demo.png (ParaViz), demo-icet.png (IceT, same camera), demo-table.md and
   demo-results.json: composite time per frame (max over ranks) and bytes sent per frame.

Where the numbers come from: ParaViz and ZBuffer from the view's LastFrameStatistics
(composite_s, bytes_sent); IceT from ParaView's own IceT timer ICET_COMPOSITE_TIME in each rank's
log file (pvbatch --log=PREFIX gives PREFIX.<rank>), the maximum over the ranks per frame.
ParaView's IceT pass does not report the bytes it sends, so that cell says n/a.

Status (written to OUT/demo-status; pvbatch does not pass exit codes on): 0 when the checks
pass (the ParaViz frames were composited by ParaViz with the
readers' metadata, remote rendering really happened, the image is not empty and matches IceT's
within the stated threshold), 3 when pvbatch rendered without compositing (no remote rendering:
the X display test trap, run again), 1 otherwise. Prints "demo: passed" on success.
"""
import argparse
import json
import math
import os
import statistics
import sys
import time

from paraview.simple import *  # noqa: F401,F403 (pvbatch style)
from paraview import servermanager
import paraviz
import paraviz.md as md

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python"))
from paraviz_testing import read_png  # noqa: E402


def parse_args():
    ap = argparse.ArgumentParser(description="ParaViz pvbatch demo")
    ap.add_argument("--data", default=os.path.join(ROOT, "Data", "alumina.lammpstrj"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "demo"))
    ap.add_argument("--size", default="1024x768", help="image WIDTHxHEIGHT")
    ap.add_argument("--frames", type=int, default=8, help="measured frames per compositor")
    ap.add_argument("--small", action="store_true", help="320x240, 3 frames (for the tests)")
    ap.add_argument("--color-by", default="grain")
    ap.add_argument("--types", default="1:Al,2:O", help="LAMMPS type -> element, e.g. 1:Al,2:O")
    ap.add_argument("--log-prefix", default=None,
                    help="the --log file prefix given to pvbatch (IceT timers); "
                         "default OUT/pvbatch.log")
    ap.add_argument("--compositors", default="ParaViz,IceT,ZBuffer")
    # pvbatch passes its own options through to the script on some versions; ignore unknowns.
    a, _ = ap.parse_known_args()
    if a.small:
        a.size, a.frames = "320x240", 3
    a.width, a.height = [int(v) for v in a.size.lower().split("x")]
    a.log_prefix = a.log_prefix or os.path.join(a.out, "pvbatch.log")
    return a


def number_of_ranks():
    pm = servermanager.vtkProcessModule.GetProcessModule()
    return pm.GetNumberOfLocalPartitions()


def icet_lines(path):
    """ICET_COMPOSITE_TIME values in one rank's log, in order."""
    values = []
    if not os.path.exists(path):
        return values
    with open(path, errors="replace") as f:
        for line in f:
            k = line.find("ICET_COMPOSITE_TIME:")
            if k >= 0:
                try:
                    values.append(float(line[k + len("ICET_COMPOSITE_TIME:"):].split()[0]))
                except (ValueError, IndexError):
                    pass
    return values


def set_camera(view, center, distance, angle):
    """Orbit about the x axis: at angle 0 the eye is on the y-z diagonal, x horizontal."""
    t = math.radians(45.0 + angle)
    d = (0.0, math.sin(t), math.cos(t))
    view.CameraFocalPoint = list(center)
    view.CameraPosition = [center[i] + distance * d[i] for i in range(3)]
    # up = x cross d, so x stays horizontal on screen
    view.CameraViewUp = [0.0, -d[2], d[1]]
    view.CameraViewAngle = 30.0


def image_stats(path):
    """(fraction of non-background pixels, numpy RGB array) of a PNG written by SaveScreenshot."""
    arr = read_png(path).astype(int)
    bg = arr[0, 0]
    nonbg = (abs(arr - bg).sum(axis=2) > 0).mean()
    return float(nonbg), arr


def main():
    a = parse_args()
    os.makedirs(a.out, exist_ok=True)
    paraviz.LoadParaViz(ns=globals())
    P = number_of_ranks()
    types = {}
    for item in a.types.split(","):
        if item:
            k, v = item.split(":")
            types[int(k)] = v

    t0 = time.time()
    atoms = md.open_atoms(a.data)
    atoms.UpdatePipeline()
    read_s = time.time() - t0
    info = atoms.GetDataInformation()
    n_atoms = md.count_atoms(atoms)[0]  # each atom once (not its ghost copies)
    bounds = info.GetBounds()
    center = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    diag = math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))

    view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    view.ViewSize = [a.width, a.height]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.14]
    display, pipeline = md.show_atoms(atoms, view, color_by=a.color_by, types=types)
    distance = 1.9 * diag
    # paraview.simple.Render resets the camera on the very first render of a session: do that
    # render now, so every section below sees exactly the cameras set_camera gives.
    Render(view)

    results = {"atoms": n_atoms, "ranks": P, "width": a.width, "height": a.height,
               "frames": a.frames, "data": os.path.relpath(a.data, ROOT), "read_s": read_s,
               "compositors": {}}
    log0 = a.log_prefix + ".0"
    failures = []
    images = {}
    for name in [c.strip() for c in a.compositors.split(",") if c.strip()]:
        view.Compositor = name
        before = len(icet_lines(log0))
        frames = []
        for k in range(a.frames + 1):  # frame 0 is the warm-up, not measured
            set_camera(view, center, distance, 360.0 * k / max(1, a.frames + 1) if k else 0.0)
            Render(view)
            if k == 0:
                png = os.path.join(a.out, "demo.png" if name == "ParaViz" else
                                   "demo-%s.png" % name.lower())
                SaveScreenshot(png, view, ImageResolution=[a.width, a.height])
                images[name] = png
                set_camera(view, center, distance, 0.0)
                Render(view)
                continue
            frames.append(paraviz.GetFrameStatistics(view))
        after = len(icet_lines(log0))
        results["compositors"][name] = {"stats": frames, "icet_lines": [before, after]}
    # One more (ParaViz) frame so every rank has finished logging the IceT frames.
    view.Compositor = "ParaViz"
    Render(view)
    remote = bool(view.GetClientSideObject().GetRemoteRenderingAvailable())
    results["remote_rendering"] = remote
    results["partition_status"] = paraviz.GetPartitionStatus(view)

    # IceT composite times: each rank's log, the measured frames of the IceT section.
    rows = []
    for name, entry in results["compositors"].items():
        stats = entry["stats"]
        if name == "IceT":
            before, after = entry["icet_lines"]
            per_rank = [icet_lines("%s.%d" % (a.log_prefix, r))[before:after] for r in range(P)]
            usable = all(len(v) >= a.frames for v in per_rank) and after - before >= a.frames
            if usable:
                times = [max(v[-a.frames + i] for v in per_rank) for i in range(a.frames)]
            else:
                times = []
                failures.append("IceT timers not found in %s.<rank> (run pvbatch with "
                                "--log=%s,INFO and PARAVIEW_LOG_RENDERING_VERBOSITY=INFO)"
                                % (a.log_prefix, a.log_prefix))
            entry["composite_s"] = times
            entry["bytes_sent"] = None
            entry["messages"] = None
            entry["render_s"] = None
        else:
            entry["composite_s"] = [s.get("composite_s") for s in stats if "composite_s" in s]
            entry["bytes_sent"] = [s.get("bytes_sent") for s in stats if "bytes_sent" in s]
            entry["messages"] = [s.get("messages") for s in stats if "messages" in s]
            entry["render_s"] = [s.get("render_s") for s in stats if "render_s" in s]
            used = set(s.get("compositor") for s in stats)
            if used != {name}:
                failures.append("%s frames were composited by %s" % (name, sorted(used)))
        rows.append((name, entry))

    def ms(values, f):
        return "%.2f" % (1000.0 * f(values)) if values else "n/a"

    def med(values):
        return "%d" % statistics.median(values) if values else "n/a"

    lines = [
        "# ParaViz demo: %s" % results["data"],
        "",
        "%d atoms, %d ranks (pvbatch), grid %s, %dx%d image, %d measured frames per compositor "
        "(orbit about x), same run." % (n_atoms, P, results["partition_status"], a.width,
                                        a.height, a.frames),
        "Composite time: per frame the maximum over the ranks; IceT's from its own "
        "ICET_COMPOSITE_TIME timer, ParaViz's and ZBuffer's from the view's statistics. "
        "Bytes: total sent by all ranks per frame (IceT's are not reported by ParaView). "
        "Ranks may outnumber cores: times then include waiting for descheduled ranks; the "
        "minimum is the least disturbed frame.",
        "",
        "| compositor | composite min (ms) | median (ms) | mean (ms) | bytes sent / frame "
        "| messages / frame |",
        "|---|---|---|---|---|---|",
    ]
    for name, entry in rows:
        lines.append("| %s | %s | %s | %s | %s | %s |" % (
            name, ms(entry["composite_s"], min), ms(entry["composite_s"], statistics.median),
            ms(entry["composite_s"], statistics.mean),
            med(entry["bytes_sent"]) if entry["bytes_sent"] else "n/a",
            med(entry["messages"]) if entry["messages"] else "n/a"))
    table = "\n".join(lines) + "\n"

    # Checks.
    if not remote:
        failures.append("no remote rendering: pvbatch rendered on rank 0 only (X display test)")
    pv = results["compositors"].get("ParaViz")
    if pv:
        parts = set(s.get("partition") for s in pv["stats"])
        if parts != {"metadata"}:
            failures.append("ParaViz frames' partition is %s, expected the readers' metadata"
                            % sorted(str(p) for p in parts))
    if "ParaViz" in images:
        filled, arr = image_stats(images["ParaViz"])
        results["image_filled"] = filled
        if filled < 0.05:
            failures.append("demo.png is nearly empty (%.1f%% non-background)" % (100 * filled))
        if "IceT" in images:
            _, other = image_stats(images["IceT"])
            diff = abs(arr - other).max(axis=2)
            # Threshold: both composite opaque spheres exactly; differences can only come from
            # depth ties where spheres of two boxes touch (visibility rank vs depth test) on a
            # few edge pixels. 1% of the pixels off by more than 48/255 fails.
            frac = float((diff > 48).mean())
            results["paraviz_vs_icet_pixels_differing"] = frac
            table += ("\nImage check: %.3f%% of the pixels of demo.png and demo-icet.png differ "
                      "by more than 48/255 (threshold 1%%).\n" % (100 * frac))
            if frac > 0.01:
                failures.append("ParaViz and IceT images differ on %.2f%% of the pixels"
                                % (100 * frac))
    results["failures"] = failures
    with open(os.path.join(a.out, "demo-table.md"), "w") as f:
        f.write(table)
    with open(os.path.join(a.out, "demo-results.json"), "w") as f:
        json.dump(results, f, indent=1, default=str)
    print(table)
    for msg in failures:
        print("demo: FAIL", msg)
    if not remote:
        print("demo: no remote rendering")
        return 3
    print("demo: %s" % ("passed" if not failures else "FAILED"))
    return 0 if not failures else 1


if __name__ == "__main__":
    # pvbatch does not pass a script's exit status on (and leaving early would strand the
    # satellite ranks), so the status goes to OUT/demo-status for run-demo.sh.
    _args = parse_args()
    os.makedirs(_args.out, exist_ok=True)
    _code = main()
    with open(os.path.join(_args.out, "demo-status"), "w") as _f:
        _f.write("%d\n" % _code)
    sys.stdout.flush()
