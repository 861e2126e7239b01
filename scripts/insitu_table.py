#!/usr/bin/env python3
"""The table of scripts/bench-insitu.sh: ParaViz in situ against LAMMPS's dump image.

usage: insitu_table.py DIR NP WxH EVERY

Reads DIR/{none,dumpimage,paraviz}/ (log.lammps, run.log, and paraviz's timings.csv and
images/frames.csv) and prints a Markdown table:
- per output step: dump image's Output time (max over ranks, less the run without images, over
  the outputs; it includes waiting in its merge for the slowest rank) against paraviz-lammps's
  output time (max over ranks, from its entry barrier on; median of the outputs after the first,
  the first apart: ParaView and Catalyst start-up), and the same with the wait at the barrier;
- bytes composited per frame: dump image's merge, counted from LAMMPS's Image::merge (src/
  image.cpp: P - 1 messages of W x H x (3 + 8) bytes, RGB and a double depth) against the
  ParaViz view's bytes_sent (median, measured);
- the simulation's slowdown: each run's loop time over the loop time without images (LAMMPS
  times its loop after the run's set-up, where step 0's output and ParaViz's first call fall),
  and, steadier on a shared machine, 1 + the outputs inside the loop times the time per output
  over the loop time without images;
- peak memory per rank (largest over ranks, /usr/bin/time).
"""
import csv
import os
import re
import statistics
import sys


def lammps_log(path):
    text = open(path, errors="replace").read()
    loop = [float(m) for m in re.findall(r"Loop time of ([0-9.eE+-]+) on", text)]
    atoms = re.findall(r"Loop time of .* steps with (\d+) atoms", text)
    rows = {}
    for name in ("Output", "Modify", "Pair", "Comm", "Neigh"):
        m = re.findall(r"^%s\s+\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)"
                       % name, text, re.M)
        rows[name] = sum(float(x[2]) for x in m)  # max over ranks, summed over runs
    return {"loop": sum(loop), "atoms": int(atoms[-1]) if atoms else 0, **rows}


def peak_rss(path):
    return max([int(v) for v in re.findall(r"peak_rss_kb (\d+)", open(path).read())] or [0])


def main():
    d, np_, size, every = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4])
    w, h = (int(v) for v in size.split("x"))
    none = lammps_log(os.path.join(d, "none", "log.lammps"))
    dump = lammps_log(os.path.join(d, "dumpimage", "log.lammps"))
    pv = lammps_log(os.path.join(d, "paraviz", "log.lammps"))
    images = sorted(f for f in os.listdir(os.path.join(d, "dumpimage")) if f.endswith(".png"))
    outputs = len(images)
    dump_per = (dump["Output"] - none["Output"]) / outputs if outputs else float("nan")
    rows = list(csv.DictReader(open(os.path.join(d, "paraviz", "timings.csv"))))
    first = float(rows[0]["output_s"])
    later = [float(r["output_s"]) for r in rows[1:]]
    pv_per = statistics.median(later) if later else float("nan")
    with_wait = statistics.median(float(r["output_s"]) + float(r["wait_s"]) for r in rows[1:])
    frames = list(csv.DictReader(open(os.path.join(d, "paraviz", "images", "frames.csv"))))
    sent = statistics.median(int(r["bytes_sent"]) for r in frames[1:] or frames)
    render = statistics.median(float(r["render_s"]) for r in frames[1:] or frames)
    composite = statistics.median(float(r["composite_s"]) for r in frames[1:] or frames)
    png = statistics.median(float(r["png_s"]) for r in frames[1:] or frames)
    frame = statistics.median(float(r["output_s"]) for r in frames[1:] or frames)
    update = statistics.median(float(r["update_s"]) for r in frames[1:] or frames)
    view_render = statistics.median(float(r["view_render_s"]) for r in frames[1:] or frames)
    merge = (np_ - 1) * w * h * (3 + 8)
    print("| %s atoms, %d ranks, %s, an output every %d steps | LAMMPS dump image | ParaViz "
          "in situ | ParaViz / dump image |" % (format(none["atoms"], ","), np_, size, every))
    print("|---|---|---|---|")
    print("| outputs | %d | %d (+ step 0's first call apart) | |" % (outputs, len(later)))
    print("| time per output step (s, max over ranks) | %.3f | %.3f | %.2f |"
          % (dump_per, pv_per, pv_per / dump_per))
    print("| the same with the wait for the slowest rank at entry (s) | (in the above) | %.3f | "
          "%.2f |" % (with_wait, with_wait / dump_per))
    print("| first output (s) | (in the above) | %.2f | |" % first)
    print("| bytes composited per frame | %s (counted: %d x %d x %d x 11 B) | %s (measured) | "
          "%.3f |" % (format(merge, ","), np_ - 1, w, h, format(int(sent), ","), sent / merge))
    print("| loop time (s) | %.2f (none: %.2f) | %.2f | |" % (dump["loop"], none["loop"],
                                                             pv["loop"]))
    print("| simulation slowdown (loop / loop without images) | %.2fx | %.2fx (the first call "
          "is in the run's set-up, before the loop) | |"
          % (dump["loop"] / none["loop"], pv["loop"] / none["loop"]))
    print("| simulation slowdown from the per-output times (1 + outputs x time / loop without "
          "images) | %.2fx | %.2fx | |" % (1 + (outputs - 1) * dump_per / none["loop"],
                                          1 + (outputs - 1) * pv_per / none["loop"]))
    print("| peak memory per rank (MB, largest rank) | %.0f (none: %.0f) | %.0f | %.2f |"
          % (peak_rss(os.path.join(d, "dumpimage", "run.log")) / 1024,
             peak_rss(os.path.join(d, "none", "run.log")) / 1024,
             peak_rss(os.path.join(d, "paraviz", "run.log")) / 1024,
             peak_rss(os.path.join(d, "paraviz", "run.log")) /
             max(1, peak_rss(os.path.join(d, "dumpimage", "run.log")))))
    print()
    print("ParaViz's output step (medians after the first; the root's times but render_s, the "
          "slowest rank's): the Catalyst script %.3f s = the representations taking the new "
          "atoms %.3f s + the view's render %.3f s (rendering %.3f s, compositing %.4f s) + "
          "capture and PNG %.3f s; before Catalyst, the adaptor's ghost exchange and metadata "
          "%.4f s (max over ranks)."
          % (frame, update, view_render, render, composite, png,
             statistics.median(float(r["ghosts_s"]) for r in rows[1:] or rows)))


if __name__ == "__main__":
    main()
