"""A large MD system in ParaView, the ParaViz Render View against the stock Render View
(scripts/bench-scale.sh; issue 22: the paper's 16,777,216 atoms).

Run: mpirun -np N pvbatch --disable-xdisplay-test scripts/bench_scale.py --data FILE
         --view paraviz|paraviz-noskip|paraviz-ahead|paraviz-noahead|stock --out DIR [--frames 12] [--size 1024x768]
         [--paths orbit,zoom,inside[,playback][,sweep]]

One view per run, so that each run's memory is its own: the ParaViz Render View with ParaViz
Spheres, or the stock Render View with Point Gaussian (Sphere shader; what ParaView offers
without the plugin), or (paraviz-noskip) the ParaViz view with SkipHiddenBoxes off, or
(paraviz-ahead, paraviz-noahead) the ParaViz view with the reader's ReadAhead On or Off
instead of Automatic, all showing the ParaViz
LAMMPS reader's output (read partitioned, one box
per rank, ghosts, element radii) through paraviz.md.show_atoms, coloured by type. Measured on
the root, wall time around each Render():

  first_image_s  from the reader's creation to the end of the first Render (the read, the ghost
                 exchange, the first frame; for the stock view also its redistribution);
                 of it read_s: the reader's update alone, show_s: md.show_atoms (Show, the
                 representation type, the colours), reset_camera_s: ResetCamera (the bounds),
                 first_render_s: the first Render (the view's update and the frame)
  orbit          FRAMES frames, the camera turned 3 degrees about the view up between frames
  zoom           FRAMES frames looking down -z at the centre of the first box through a 5-degree
                 view, 1/4 of that box wide at its top: the other boxes of a Px x Py x 1 grid
                 are outside the frustum
  inside         FRAMES frames from the centre of the domain looking along +x, turning 3 degrees
  sweep          (only when --paths names it) the zoom's eye with FRAMES view angles from 80
                 down to 5 degrees (fewer and fewer boxes in the frustum): per angle a render
                 for the guesses, then the timed one, with culled, hidden, render_skipped and
                 rendered (issue 22 item 2: the frame against the boxes left out)
  playback       (only when --paths names it) every time step of the file after the first, in
                 order, the camera of the first image: per step read_s (the reader's update at
                 the step's time: read, partition, ghosts), update_render_s (the Render that
                 follows: the representations' update and the frame; for the stock view also
                 its redistribution) and step_s (both); the first image is step 0; also
                 root's reader: parse_s (its share's parse, wherever it ran: on the read-ahead's
                 thread during the last render, or in the read) and ahead_wait_s (the read's
                 wait for the read-ahead), and steps_read_ahead
  memory         the peak resident memory (VmHWM) of every pvbatch process of the run (the
                 root's siblings under the same mpirun), after the last frame

For the ParaViz view also the medians of the frame statistics (render_s: the slowest rank's
render, capture_s, composite_s, paste_s, view_render_s, culled: ranks with nothing in view,
spheres_drawn: spheres drawn after occlusion culling, over the ranks, hidden, hidden_late,
render_skipped, hidden_wait_s, hidden_bytes: the hidden-box test, render_mean_s; for playback
also ghost_exchange_s). Writes DIR/<view>.json and DIR/<view>-<path>.png.
"""
import argparse
import json
import math
import os
import statistics
import sys
import time

from paraview import simple

sys.path.insert(0, os.environ.get("PARAVIZ_PLUGIN_DIR", ""))
import paraviz  # noqa: E402
import paraviz.md as md  # noqa: E402

BREAKDOWN = ("render_s", "capture_s", "composite_s", "paste_s", "view_render_s", "culled",
             "rendered", "spheres_drawn", "ghost_exchange_s", "hidden", "hidden_late",
             "render_skipped", "hidden_wait_s", "hidden_bytes", "render_mean_s")


def peak_memory_mib():
    """VmHWM (MiB) of this process and of its siblings named pvbatch (the other ranks)."""
    parent = os.getppid()
    peaks = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open("/proc/%s/status" % pid) as f:
                status = dict(l.split(":", 1) for l in f if ":" in l)
        except OSError:
            continue
        if status.get("Name", "").strip() == "pvbatch" and \
                int(status.get("PPid", "0")) == parent and "VmHWM" in status:
            peaks.append(int(status["VmHWM"].split()[0]) / 1024.0)
    return sorted(peaks)


def timed_frames(view, frames, move, stats):
    """Renders `frames` frames, move(k) placing the camera before frame k; the wall times and,
    for the ParaViz view, each frame's statistics."""
    seconds, records = [], []
    for k in range(frames):
        move(k)
        t0 = time.time()
        simple.Render(view)
        seconds.append(time.time() - t0)
        if stats:
            records.append(paraviz.GetFrameStatistics(view))
    return seconds, records


def summary(seconds, records):
    out = {"frame_s": statistics.median(seconds), "frame_s_min": min(seconds),
           "frame_s_max": max(seconds), "fps": 1.0 / statistics.median(seconds)}
    for key in BREAKDOWN:
        values = [r[key] for r in records if isinstance(r.get(key), (int, float))]
        if values:
            out[key] = statistics.median(values)
    return out


def save_image(view, a, name, width, height):
    simple.SaveScreenshot(os.path.join(a.out, "%s-%s.png" % (a.view, name)), view,
                          ImageResolution=[width, height], TransparentBackground=0)


def play_steps(reader, view, stats):
    """Every time step after the first: the reader's update at its time (read_s), then the
    Render (update_render_s); medians, the per-step lists and, for the ParaViz view, the medians of
    the frame statistics."""
    times = list(reader.TimestepValues) if reader.TimestepValues else []
    reads, renders, records, parses, waits = [], [], [], [], []
    timed = reader.GetProperty("LastParseSeconds") is not None  # the ParaViz readers
    for t in times[1:]:
        t0 = time.time()
        reader.UpdatePipeline(t)
        t1 = time.time()
        if timed:  # the first rank's reader, its information properties
            reader.UpdatePropertyInformation()
            parses.append(reader.GetPropertyValue("LastParseSeconds"))
            waits.append(reader.GetPropertyValue("LastReadAheadWaitSeconds"))
        view.ViewTime = t
        t2 = time.time()  # the property information above is neither the read nor the render
        simple.Render(view)
        reads.append(t1 - t0)
        renders.append(time.time() - t2)
        if stats:
            records.append(paraviz.GetFrameStatistics(view))
    steps = [r + d for r, d in zip(reads, renders)]
    if not steps:
        return {"steps": 0}
    out = summary(steps, records)
    out.update({"steps": len(steps), "step_s": statistics.median(steps),
                "read_s": statistics.median(reads), "update_render_s": statistics.median(renders),
                "step_seconds": steps, "read_seconds": reads, "render_seconds": renders})
    if parses:
        out.update({"parse_s": statistics.median(parses), "ahead_wait_s": statistics.median(waits),
                    "steps_read_ahead": reader.GetPropertyValue("StepsReadAhead"),
                    "parse_seconds": parses, "ahead_wait_seconds": waits})
    print("%s playback: %d steps, median step %.3f s (read %.3f, render %.3f, parse %s, wait %s)"
          % ("ParaViz" if stats else "stock", len(steps), out["step_s"], out["read_s"],
             out["update_render_s"], out.get("parse_s"), out.get("ahead_wait_s")), flush=True)
    return out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--data", required=True)
    p.add_argument("--view", choices=("paraviz", "paraviz-noskip", "paraviz-ahead",
                                      "paraviz-noahead", "stock"), required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--frames", type=int, default=12)
    p.add_argument("--size", default="1024x768")
    p.add_argument("--paths", default="orbit,zoom,inside")
    a = p.parse_args()
    paths = a.paths.split(",")
    os.makedirs(a.out, exist_ok=True)
    width, height = (int(v) for v in a.size.split("x"))
    paraviz.LoadParaViz()
    plugin_view = a.view.startswith("paraviz")

    t0 = time.time()
    reader = md.open_atoms(a.data)
    md.set_reader_radii(reader)
    if a.view in ("paraviz-ahead", "paraviz-noahead"):
        # The read-ahead forced On, or Off (every step parsed when asked for: its control).
        reader.ReadAhead = "On" if a.view == "paraviz-ahead" else "Off"
    reader.UpdatePipeline()  # the read: index, parse, partition, ghosts (every rank)
    read_s = time.time() - t0
    view = paraviz.CreateParaVizRenderView() if plugin_view else simple.CreateView("RenderView")
    if a.view == "paraviz-noskip":
        view.SkipHiddenBoxes = 0  # every rank in view draws: the control of hidden-box skipping
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    t1 = time.time()
    md.show_atoms(reader, view, representation="ParaViz Spheres" if plugin_view
                  else "Point Gaussian")
    t2 = time.time()
    simple.ResetCamera(view)
    t3 = time.time()
    simple.Render(view)
    result = {"view": a.view, "first_image_s": time.time() - t0, "read_s": read_s,
              "show_s": t2 - t1, "reset_camera_s": t3 - t2, "first_render_s": time.time() - t3,
              "width": width,
              "height": height, "frames": a.frames,
              "ranks": simple.servermanager.ActiveConnection.GetNumberOfDataPartitions()}
    info = reader.GetDataInformation()
    result["points_with_ghosts"] = info.GetNumberOfPoints()
    bounds = info.GetBounds()
    centre = [0.5 * (bounds[2 * i] + bounds[2 * i + 1]) for i in range(3)]
    extent = [bounds[2 * i + 1] - bounds[2 * i] for i in range(3)]
    if plugin_view:
        result["first_frame"] = paraviz.GetFrameStatistics(view)

    cam = view.GetActiveCamera()
    home = (list(cam.GetPosition()), list(cam.GetFocalPoint()), list(cam.GetViewUp()))

    def orbit(k):
        if k == 0:
            cam.SetPosition(*home[0])
            cam.SetFocalPoint(*home[1])
            cam.SetViewUp(*home[2])
            cam.Elevation(20)
            cam.OrthogonalizeViewUp()
        else:
            cam.Azimuth(3)

    # The first box of the grid: the reader's boxes are the core's FactorGrid of the ranks.
    dims = paraviz.FactorGrid(simple.servermanager.ActiveConnection.GetNumberOfDataPartitions())
    box_centre = [bounds[2 * i] + 0.5 * extent[i] / dims[i] for i in range(3)]
    box_width = extent[0] / dims[0]

    def above_first_box(angle):
        """The zoom's eye: above the first box's column, looking down -z at its centre, at the
        distance where a 5-degree view is 1/4 of the box wide at the domain's top."""
        cam.SetFocalPoint(*box_centre)
        distance = 0.25 * box_width / (2 * math.tan(math.radians(2.5)))
        cam.SetPosition(box_centre[0], box_centre[1], bounds[5] + distance)
        cam.SetViewUp(0, 1, 0)
        cam.SetViewAngle(angle)

    def zoom(k):
        above_first_box(5)  # narrow: the frustum stays inside the box's column to its far end
        cam.Roll(3 * k)

    def inside(k):
        cam.SetPosition(*centre)
        angle = math.radians(3 * k)
        cam.SetFocalPoint(centre[0] + math.cos(angle), centre[1] + math.sin(angle), centre[2])
        cam.SetViewUp(0, 0, 1)
        cam.SetViewAngle(60)

    def sweep_cameras():
        """The zoom's eye (above the first box's column, looking down -z) with view angles
        from 80 down to 5 degrees: fewer and fewer boxes in the frustum."""
        for k in range(a.frames):
            angle = 80 * (5.0 / 80) ** (k / max(1, a.frames - 1))
            above_first_box(angle)
            yield angle

    if "playback" in paths:
        # Before the other paths move the camera: the first image's view, every later step.
        result["playback"] = play_steps(reader, view, plugin_view)
        save_image(view, a, "playback", width, height)
    for name, move in (("orbit", orbit), ("zoom", zoom), ("inside", inside)):
        if name not in paths:
            continue
        seconds, records = timed_frames(view, a.frames, move, plugin_view)
        result[name] = summary(seconds, records)
        result[name]["frame_seconds"] = seconds
        save_image(view, a, name, width, height)
        print("%s %s: median frame %.3f s (%.2f fps)" % (a.view, name, result[name]["frame_s"],
                                                       result[name]["fps"]), flush=True)
    if "sweep" in paths:
        # Per view angle: one render for the guesses (the last frame's visible spheres and
        # hidden ranks), then the timed one.
        rows = []
        for angle in sweep_cameras():
            simple.Render(view)
            t0 = time.time()
            simple.Render(view)
            row = {"angle": angle, "frame_s": time.time() - t0}
            if plugin_view:
                st = paraviz.GetFrameStatistics(view)
                for key in ("culled", "hidden", "render_skipped", "rendered", "spheres_drawn",
                            "render_s", "render_mean_s", "hidden_wait_s"):
                    row[key] = st.get(key)
            rows.append(row)
            print("%s sweep: angle %.1f frame %.3f s %s" % (
                a.view, angle, row["frame_s"],
                " ".join("%s=%s" % (k, row.get(k)) for k in ("culled", "hidden", "rendered"))),
                flush=True)
        result["sweep"] = rows
        save_image(view, a, "sweep", width, height)
    result["peak_memory_mib"] = peak_memory_mib()
    with open(os.path.join(a.out, a.view + ".json"), "w") as f:
        json.dump(result, f, indent=1)
    print("%s: first image %.1f s, peak memory per rank %s MiB" % (
        a.view, result["first_image_s"], ", ".join("%.0f" % m for m in result["peak_memory_mib"])))


main()
