#!/usr/bin/env python3
"""The figure of docs/insitu.md: time per output step, LAMMPS dump image against ParaViz in situ
(its parts stacked), for the runs of scripts/bench-insitu.sh.

usage: insitu_plot.py OUT.png DIR[:LABEL] ...   (DIR: an out/bench/insitu-N folder)
"""
import csv
import os
import re
import statistics
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def output_max(log):
    text = open(log, errors="replace").read()
    return sum(float(m) for m in re.findall(
        r"^Output\s+\|\s*[0-9.eE+-]+\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)", text, re.M))


def parts(d):
    outputs = len([f for f in os.listdir(os.path.join(d, "dumpimage")) if f.endswith(".png")])
    dump = (output_max(os.path.join(d, "dumpimage", "log.lammps")) -
            output_max(os.path.join(d, "none", "log.lammps"))) / outputs
    t = list(csv.DictReader(open(os.path.join(d, "paraviz", "timings.csv"))))[1:]
    f = list(csv.DictReader(open(os.path.join(d, "paraviz", "images", "frames.csv"))))[1:]
    med = lambda rows, k: statistics.median(float(r[k]) for r in rows)  # noqa: E731
    total = med(t, "output_s")
    ghosts, update, render = med(t, "ghosts_s"), med(f, "update_s"), med(f, "view_render_s")
    png = med(f, "png_s")
    atoms = int(t[0]["atoms"])
    return atoms, dump, [("gather, ghosts, metadata", ghosts), ("representation update", update),
                         ("view render (incl. compositing)", render), ("capture + PNG", png),
                         ("rest (Python, Catalyst)", max(0.0, total - ghosts - update - render -
                                                         png))]


def main():
    out, dirs = sys.argv[1], sys.argv[2:]
    fig, ax = plt.subplots(figsize=(7, 3.6))
    colors = ["#8da0cb", "#66c2a5", "#fc8d62", "#e78ac3", "#b3b3b3"]
    labels = []
    for i, d in enumerate(dirs):
        atoms, dump, stack = parts(d)
        ax.bar(2 * i, dump, 0.8, color="#444444", label="LAMMPS dump image" if i == 0 else None)
        bottom = 0.0
        for k, (name, v) in enumerate(stack):
            ax.bar(2 * i + 0.9, v, 0.8, bottom=bottom, color=colors[k],
                   label=name if i == 0 else None)
            bottom += v
        ax.text(2 * i + 0.9, bottom + 0.01, "%.2fx" % (bottom / dump), ha="center", fontsize=9)
        labels.append("%s atoms" % format(atoms, ","))
    ax.set_xticks([2 * i + 0.45 for i in range(len(dirs))])
    ax.set_xticklabels(labels)
    ax.set_ylabel("seconds per output step (max over ranks)")
    ax.set_title("4 ranks, 1024x768: dump image (left) vs ParaViz in situ (right)", fontsize=10)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
