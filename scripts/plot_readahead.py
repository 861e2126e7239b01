"""The read-ahead's playback runs as one figure (docs/benchmarks.md, "Playback: reading ahead"):
for each run directory of scripts/bench-playback.sh, the median step of the ParaViz view with
the reader's ReadAhead on and off, split into the read (the reader's update) and the render.

Usage: python3 scripts/plot_readahead.py OUT.png LABEL=DIR [LABEL=DIR ...]
Each DIR holds paraviz.json and paraviz-ahead.json or paraviz-noahead.json; which of them read
ahead is taken from their steps_read_ahead.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def runs(directory):
    """(on, off): the playback results of the view that read ahead and of the one that did not."""
    found = {}
    for view in ("paraviz", "paraviz-ahead", "paraviz-noahead"):
        path = os.path.join(directory, view + ".json")
        if os.path.exists(path):
            play = json.load(open(path))["playback"]
            found["on" if play.get("steps_read_ahead", 0) > 0 else "off"] = play
    if set(found) != {"on", "off"}:
        sys.exit("%s: no pair of runs with and without the read-ahead" % directory)
    return found["on"], found["off"]


def main():
    out, pairs = sys.argv[1], [a.split("=", 1) for a in sys.argv[2:]]
    fig, ax = plt.subplots(figsize=(7, 3.8))
    top = 0
    for i, (label, directory) in enumerate(pairs):
        on, off = runs(directory)
        for j, (name, run) in enumerate((("off", off), ("on", on))):
            x = 3 * i + j
            read, render = run["read_s"], run["update_render_s"]
            ax.bar(x, read, color="#4c72b0" if j else "#8fa8d0",
                   label="read (ReadAhead %s)" % name if i == 0 else None)
            ax.bar(x, render, bottom=read, color="#dd8452" if j else "#efb890",
                   label="render (ReadAhead %s)" % name if i == 0 else None)
            ax.text(x, read + render + 0.01, "%.2f" % run["step_s"], ha="center", fontsize=8)
            top = max(top, read + render)
    ax.set_ylim(0, 1.35 * top)  # room for the legend above the bars
    ax.set_xticks([3 * i + 0.5 for i in range(len(pairs))])
    ax.set_xticklabels([label for label, _ in pairs], fontsize=8)
    ax.set_ylabel("median step (s)")
    ax.set_title("2,000,000 atoms, 20 steps: read-ahead off / on", fontsize=10)
    ax.legend(fontsize=7, loc="upper left", ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
