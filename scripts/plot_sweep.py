"""Plots the sweep path of scripts/bench-scale.sh (PATHS=...,sweep): the frame time against the
fraction of ranks that drew nothing (culled + hidden), the ParaViz view with hidden-box skipping
on and off.

Usage: python3 scripts/plot_sweep.py DIR [OUT.png]   (DIR holds paraviz.json, paraviz-noskip.json)
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    d = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(d, "sweep.png")
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for view, label, marker in (("paraviz", "SkipHiddenBoxes on", "o"),
                                ("paraviz-noskip", "SkipHiddenBoxes off", "s")):
        path = os.path.join(d, view + ".json")
        if not os.path.exists(path):
            continue
        run = json.load(open(path))
        ranks = run["ranks"]
        rows = run["sweep"]
        x = [r["render_skipped"] / ranks for r in rows]
        y = [r["frame_s"] for r in rows]
        ax.plot(x, y, marker=marker, label=label)
        for r, xi, yi in zip(rows, x, y):
            ax.annotate("%.0f" % r["angle"], (xi, yi), textcoords="offset points", xytext=(4, 4),
                        fontsize=7)
    ax.set_xlabel("fraction of the %d ranks that drew nothing (culled + hidden)" % ranks)
    ax.set_ylabel("frame (s)")
    ax.set_ylim(bottom=0)
    ax.set_title("Zoom sweep (labels: view angle, degrees)", fontsize=10)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote", out)


main()
