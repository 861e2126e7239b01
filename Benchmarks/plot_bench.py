#!/usr/bin/python3
"""Plots and Markdown tables of paraviz-bench results (Debian's python3-matplotlib).

usage: plot_bench.py weak|strong|error|paraview|swap OUT_DIR
       plot_bench.py strong OUT_DIR strong-paper    (the --paper run of bench-strong.sh)
       plot_bench.py error-pool DIR [DIR ...]       (--render-cost pairs of several runs pooled)

Reads the CSV files the scripts/bench-*.sh scripts wrote into OUT_DIR and writes OUT_DIR/<name>.png
and OUT_DIR/<name>-table.md. Model rows (from paraviz-bench --model) are drawn dashed and
labelled "model": they are projections, not measurements.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COMPOSITORS = ["ParaViz", "ZBuffer", "IceT-depth", "IceT-ordered"]
COLORS = {"ParaViz": "tab:blue", "ZBuffer": "tab:red", "IceT-depth": "tab:green",
          "IceT-ordered": "tab:purple"}
MARKERS = {"ParaViz": "o", "ZBuffer": "s", "IceT-depth": "^", "IceT-ordered": "v"}


def num(x):
    if x in ("NA", "", None):
        return float("nan")
    if x == "inf":
        return float("inf")
    return float(x)


def read(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(row for row in f if not row.startswith("#")))


def by(rows, key, value):
    return [r for r in rows if r[key] == value]


def spread(frames, compositor, P, column="integration_s"):
    vals = [num(r[column]) for r in frames if r["compositor"] == compositor and int(r["P"]) == P]
    vals = [v for v in vals if not math.isnan(v)]
    return (min(vals), max(vals)) if vals else (float("nan"), float("nan"))


def fmt(x, digits=3):
    if isinstance(x, str):
        return x
    if math.isnan(x):
        return "NA"
    if math.isinf(x):
        return "inf"
    if x != 0 and (abs(x) < 1e-3 or abs(x) >= 1e6):
        return f"{x:.{digits}g}"
    return f"{x:.{digits}g}" if abs(x) < 1000 else f"{x:.0f}"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    for r in rows:
        out.append("| " + " | ".join(fmt(c) for c in r) + " |")
    return "\n".join(out) + "\n"


def ratio(rows, P, column, a, b):
    ra = [num(r[column]) for r in rows if r["compositor"] == a and int(r["P"]) == P]
    rb = [num(r[column]) for r in rows if r["compositor"] == b and int(r["P"]) == P]
    return ra[0] / rb[0] if ra and rb and rb[0] else float("nan")


def scaling_tables(rows, model, name, frames=None):
    """The measured table, and the ratios against ZBuffer and IceT per P."""
    md = []
    frames = frames or []
    header = ["compositor", "P", "grid", "atoms/rank", "render_s", "integration_s (median)",
              "integration_s (best)", "bytes_sent_max", "bytes_sent_total", "bytes_recv_max",
              "messages", "pixels_merged", "err_fraction"]
    md.append(table(header, [[r["compositor"], r["P"], r["grid"], num(r["atoms_per_rank"]),
                              num(r["render_s"]), num(r["integration_s"]),
                              spread(frames, r["compositor"], int(r["P"]))[0],
                              num(r["bytes_sent_max"]), num(r["bytes_sent_total"]),
                              num(r["bytes_recv_max"]), num(r["messages"]),
                              num(r["pixels_merged"]), num(r["err_fraction"])] for r in rows]))
    Ps = sorted({int(r["P"]) for r in rows})
    ratios = []
    for P in Ps:
        if P < 2:
            continue
        ratios.append([P,
                       ratio(rows, P, "integration_s", "ParaViz", "ZBuffer"),
                       ratio(rows, P, "bytes_sent_max", "ParaViz", "ZBuffer"),
                       ratio(rows, P, "bytes_sent_total", "ParaViz", "ZBuffer"),
                       ratio(rows, P, "integration_s", "ParaViz", "IceT-depth"),
                       ratio(rows, P, "integration_s", "ParaViz", "IceT-ordered"),
                       ratio(rows, P, "bytes_sent_max", "ParaViz", "IceT-depth"),
                       ratio(rows, P, "bytes_sent_max", "ParaViz", "IceT-ordered")])
    md.append("\nRatios, ParaViz over the others (measured, same run; < 1 means ParaViz is "
              "cheaper):\n\n")
    md.append(table(["P", "time/ZBuffer", "bytes max/ZBuffer", "bytes total/ZBuffer",
                     "time/IceT-depth", "time/IceT-ordered", "bytes max/IceT-depth",
                     "bytes max/IceT-ordered"], ratios))
    if model:
        md.append("\nMODEL (projection with the calibrated cost model, not measured):\n\n")
        mp = sorted({int(r["P"]) for r in model})
        md.append(table(["P", "grid", "ParaViz integration_s", "ZBuffer integration_s",
                         "time ratio", "ParaViz bytes_sent_max", "ZBuffer bytes_sent_max"],
                        [[P, by(model, "P", str(P))[0]["grid"],
                          num(model_value(model, "ParaViz", P, "integration_s")),
                          num(model_value(model, "ZBuffer", P, "integration_s")),
                          ratio(model, P, "integration_s", "ParaViz", "ZBuffer"),
                          num(model_value(model, "ParaViz", P, "bytes_sent_max")),
                          num(model_value(model, "ZBuffer", P, "bytes_sent_max"))]
                         for P in mp]))
    return "".join(md)


def model_value(model, compositor, P, column):
    for r in model:
        if r["compositor"] == compositor and int(r["P"]) == P:
            return r[column]
    return "NA"


def plot_lines(ax, rows, frames, column, ylabel, logy=True, error_bars=True, min_p=1):
    for c in COMPOSITORS:
        rs = sorted(by(rows, "compositor", c), key=lambda r: int(r["P"]))
        rs = [r for r in rs if int(r["P"]) >= min_p]
        if not rs:
            continue
        P = [int(r["P"]) for r in rs]
        y = [num(r[column]) for r in rs]
        if error_bars and frames:
            lo = [y[i] - spread(frames, c, P[i], column)[0] for i in range(len(P))]
            hi = [spread(frames, c, P[i], column)[1] - y[i] for i in range(len(P))]
            ax.errorbar(P, y, yerr=[lo, hi], color=COLORS[c], marker=MARKERS[c], capsize=3,
                        label=f"{c} (measured)")
        else:
            ax.plot(P, y, color=COLORS[c], marker=MARKERS[c], label=f"{c} (measured)")
    ax.set_xscale("log", base=2)
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel("ranks P")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)


def plot_model(ax, model, column, scale=1.0):
    for c in ("ParaViz", "ZBuffer"):
        rs = sorted(by(model, "compositor", c), key=lambda r: int(r["P"]))
        rs = [r for r in rs if int(r["P"]) > 1]
        if rs:
            ax.plot([int(r["P"]) for r in rs], [num(r[column]) * scale for r in rs], "--",
                    color=COLORS[c], alpha=0.7, label=f"{c} (MODEL, projection)")


def weak(out):
    rows = read(os.path.join(out, "weak.csv"))
    frames = read(os.path.join(out, "weak-frames.csv"))
    model = read(os.path.join(out, "weak-model.csv"))
    if not rows:
        sys.exit("plot_bench: no weak.csv in " + out)
    fig, axes = plt.subplots(1, 3, figsize=(17, 5))
    plot_lines(axes[0], rows, frames, "integration_s", "integration time (s), median, min-max")
    plot_model(axes[0], model, "integration_s")
    axes[0].set_title("Fig. 3(a) integration (P > 2: oversubscribed 2 cores)")
    plot_lines(axes[1], [r for r in rows if r["compositor"] == "ParaViz"], frames, "render_s",
               "render time (s), max over ranks")
    axes[1].set_title("Fig. 3(b) rendering (ranks render in turn)")
    plot_lines(axes[2], rows, None, "bytes_sent_max", "bytes sent, max over ranks",
               error_bars=False, min_p=2)
    plot_model(axes[2], model, "bytes_sent_max")
    axes[2].set_title("bytes sent by the busiest rank (exact counts)")
    for ax in axes:
        ax.legend(fontsize=7)
    fig.suptitle("Weak scaling, %s atoms per rank, %sx%s" % (
        rows[0]["atoms_per_rank"], rows[0]["width"], rows[0]["height"]))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "weak.png"), dpi=90)
    with open(os.path.join(out, "weak-table.md"), "w") as f:
        f.write(scaling_tables(rows, model, "weak", frames))
    print("wrote", os.path.join(out, "weak.png"), os.path.join(out, "weak-table.md"))


def speedup_series(Ps, times):
    """The paper's speedup: speed = 1 / wall time, normalised so that S(8) = 8."""
    t = dict(zip(Ps, times))
    if 8 not in t:
        return None
    return [8.0 * t[8] / t[P] for P in Ps]


def fit_render(rows, frames):
    """Least-squares render_s = a + b * atoms_per_rank over the measured ParaViz runs, each run
    taken at its fastest frame (the least disturbed by other load on the machine)."""
    pts = [(num(r["atoms_per_rank"]), spread(frames, "ParaViz", int(r["P"]), "render_s")[0])
           for r in rows if r["compositor"] == "ParaViz"]
    n = len(pts)
    if n < 2:
        return None
    sx = sum(p[0] for p in pts)
    sy = sum(p[1] for p in pts)
    sxx = sum(p[0] ** 2 for p in pts)
    sxy = sum(p[0] * p[1] for p in pts)
    b = (n * sxy - sx * sy) / (n * sxx - sx * sx)
    a = (sy - b * sx) / n
    return a, b


def strong(out, name="strong"):
    rows = read(os.path.join(out, name + ".csv"))
    frames = read(os.path.join(out, name + "-frames.csv"))
    model = read(os.path.join(out, name + "-model.csv"))
    if not rows:
        sys.exit("plot_bench: no %s.csv in %s" % (name, out))
    total = round(num(rows[0]["atoms_per_rank"]) * int(rows[0]["P"]))
    fit = fit_render(rows, frames)
    fig, axes = plt.subplots(1, 3, figsize=(17, 5))
    # Fig. 4: rendering and integration of ParaViz (and the others' integration).
    ax = axes[0]
    pv = sorted(by(rows, "compositor", "ParaViz"), key=lambda r: int(r["P"]))
    ax.plot([int(r["P"]) for r in pv], [num(r["render_s"]) for r in pv], "o-", color="black",
            label="rendering (measured, ranks in turn)")
    plot_lines(ax, rows, frames, "integration_s", "time (s)")
    plot_model(ax, model, "integration_s")
    if fit and model:
        mp = sorted({int(r["P"]) for r in model if int(r["P"]) > 1})
        ax.plot(mp, [fit[0] + fit[1] * total / P for P in mp], "k--", alpha=0.6,
                label="rendering (MODEL: a + b N/P fit)")
    ax.set_title("Fig. 4: rendering and integration, N = %d" % total)
    # Fig. 5: speedup of ParaViz (render + integration), measured and projected.
    ax = axes[1]
    Ps = [int(r["P"]) for r in pv]
    wall = [num(r["render_s"]) + num(r["integration_s"]) for r in pv]
    s = speedup_series(Ps, wall)
    if s:
        ax.plot(Ps, s, "o-", color=COLORS["ParaViz"],
                label="ParaViz (measured render + integration)")
    if fit and model:
        mp = sorted({int(r["P"]) for r in model if int(r["P"]) >= 1})
        mt = [fit[0] + fit[1] * total / P + num(model_value(model, "ParaViz", P, "integration_s"))
              for P in mp]
        ms = speedup_series(mp, mt)
        if ms:
            ax.plot(mp, ms, "--", color=COLORS["ParaViz"], label="ParaViz (MODEL, projection)")
    ideal = sorted(set(Ps) | {int(r["P"]) for r in model})
    ax.plot(ideal, ideal, ":", color="gray", label="ideal")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log", base=2)
    ax.set_xlabel("ranks P")
    ax.set_ylabel("speedup (S(8) = 8, as in the paper)")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title("Fig. 5: strong-scaling speedup")
    ax = axes[2]
    plot_lines(ax, rows, None, "bytes_sent_max", "bytes sent, max over ranks", error_bars=False,
               min_p=2)
    plot_model(ax, model, "bytes_sent_max")
    ax.set_title("bytes sent by the busiest rank (exact counts)")
    for a in axes:
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=90)
    md = [scaling_tables(rows, model, name, frames)]
    if s:
        md.append("\nSpeedup and efficiency (paper's definition: speed = 1/(render + integration) "
                  "of ParaViz, S(8) = 8, E = S/P). Measured rows: render times of ranks rendering "
                  "in turn, integration times of oversubscribed runs for P > 2.\n\n")
        md.append(table(["P", "render_s", "integration_s", "speedup", "efficiency"],
                        [[P, num(r["render_s"]), num(r["integration_s"]), sp, sp / P]
                         for P, r, sp in zip(Ps, pv, s)]))
    if fit and model:
        mp = sorted({int(r["P"]) for r in model})
        mt = [fit[0] + fit[1] * total / P + num(model_value(model, "ParaViz", P, "integration_s"))
              for P in mp]
        ms = speedup_series(mp, mt)
        if ms:
            md.append("\nMODEL (projection): render_s = %.4g + %.4g * N/P (least squares over the "
                      "fastest measured frame of each run) plus the modelled ParaViz "
                      "integration time.\n\n" % fit)
            md.append(table(["P", "render_s (model)", "integration_s (model)", "speedup",
                             "efficiency"],
                            [[P, fit[0] + fit[1] * total / P,
                              num(model_value(model, "ParaViz", P, "integration_s")), sp, sp / P]
                             for P, sp in zip(mp, ms)]))
    paper = read(os.path.join(out, "strong-model-paper.csv")) if name == "strong" else []
    if fit and paper:
        N = 16777216
        mp = sorted({int(r["P"]) for r in paper})
        mt = [fit[0] + fit[1] * N / P + num(model_value(paper, "ParaViz", P, "integration_s"))
              for P in mp]
        ms = speedup_series(mp, mt)
        if ms:
            axes[1].plot(mp, ms, "-.", color="tab:orange",
                         label="ParaViz, N = 16,777,216 (MODEL, projection)")
            axes[1].legend(fontsize=7)
            fig.savefig(os.path.join(out, name + ".png"), dpi=90)
            md.append("\nMODEL (projection) for the paper's system, N = 16,777,216 atoms: "
                      "counts from projected spans, integration from the cost model, rendering "
                      "extrapolated with the fit above (its per-atom cost was measured on larger "
                      "spheres, so this overestimates rendering at small N/P).\n\n")
            md.append(table(["P", "grid", "render_s (model)", "ParaViz integration_s (model)",
                             "ZBuffer integration_s (model)", "speedup", "efficiency"],
                            [[P, by(paper, "P", str(P))[0]["grid"], fit[0] + fit[1] * N / P,
                              num(model_value(paper, "ParaViz", P, "integration_s")),
                              num(model_value(paper, "ZBuffer", P, "integration_s")), sp, sp / P]
                             for P, sp in zip(mp, ms)]))
    with open(os.path.join(out, name + "-table.md"), "w") as f:
        f.write("".join(md))
    print("wrote", os.path.join(out, name + ".png"), os.path.join(out, name + "-table.md"))


def mode_of(r):
    """A row's mode; rows written before exact mode existed are the paper's approximate mode."""
    return r.get("mode") or "approximate"


def error_scatter(axes, rows):
    """Error (left) and PSNR (right) against integration time: filled exact, hollow approximate."""
    for mode in ("exact", "approximate"):
        for scene in ("inbox", "straddle"):
            for c in COMPOSITORS:
                rs = [r for r in rows if r["scene"] == scene and r["compositor"] == c
                      and mode_of(r) == mode]
                if not rs:
                    continue
                x = [num(r["integration_s"]) for r in rs]
                # Exact images have error 0: shown at the bottom edge of the log axis.
                y = [max(num(r["err_fraction"]), 1e-7) for r in rs]
                style = dict(color=COLORS[c], marker=MARKERS[c],
                             s=60 if scene == "straddle" else 25,
                             facecolors=COLORS[c] if mode == "exact" else "none")
                axes[0].scatter(x, y, label=f"{c}, {mode}, "
                                f"{'in-box' if scene == 'inbox' else 'straddling'}", **style)
                for r, xi, yi in zip(rs, x, y):
                    axes[0].annotate("P=" + r["P"], (xi, yi), fontsize=6, xytext=(3, 3),
                                     textcoords="offset points")
                ps = [min(num(r["psnr"]), 99.0) for r in rs]
                axes[1].scatter(x, ps, **style)
    axes[0].set_xscale("log")
    axes[0].set_yscale("log")
    axes[0].set_ylim(5e-8, 1)
    axes[0].set_xlabel("integration time (s), median over frames")
    axes[0].set_ylabel("fraction of pixels differing from the serial render (worst frame)\n"
                       "(exact = 0, drawn at 1e-7)")
    axes[0].legend(fontsize=5, ncol=2)
    axes[0].grid(True, which="both", alpha=0.3)
    axes[1].set_xscale("log")
    axes[1].set_xlabel("integration time (s)")
    axes[1].set_ylabel("PSNR (dB), worst frame (identical = inf, drawn at 99)")
    axes[1].grid(True, which="both", alpha=0.3)


def error_diff(out, P):
    """Where ParaViz differs from the serial render, straddling spheres at P, both modes."""
    ref = os.path.join(out, "error-straddle-approximate-%d-reference.png" % P)
    shots = [(m, os.path.join(out, "error-straddle-%s-%d-ParaViz.png" % (m, P)))
             for m in ("approximate", "exact")]
    if not os.path.exists(ref) or not all(os.path.exists(f) for _, f in shots):
        return
    import numpy as np
    a = plt.imread(ref)[:, :, :3]
    gray = a.mean(axis=2)
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.6))
    for x, (mode, path) in zip(ax, shots):
        diff = np.abs(a - plt.imread(path)[:, :, :3]).max(axis=2) > 0
        shown = np.stack([gray, gray, gray], axis=2) * 0.6 + 0.4
        shown[diff] = [1.0, 0.0, 0.0]
        x.imshow(shown)
        x.set_title("ParaViz %s, P = %d: %d pixels differ (red, %.3f%%)"
                    % (mode, P, int(diff.sum()), 100.0 * diff.mean()), fontsize=9)
        x.axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "error-diff.png"), dpi=60)


def med(rs, column):
    """Median of a column over rows."""
    vals = sorted(num(r[column]) for r in rs)
    n = len(vals)
    return vals[n // 2] if n % 2 else 0.5 * (vals[n // 2 - 1] + vals[n // 2])


def error_rows(rows):
    """One row per scene, mode, P and compositor: times and bytes as medians over the rounds,
    differing pixels and error fraction of the worst round, PSNR of the worst round."""
    out = []
    keys = []
    for r in rows:
        k = (r["scene"], mode_of(r), int(r["P"]), r["compositor"])
        if k not in keys:
            keys.append(k)
    for scene, mode, P, c in keys:
        rs = [r for r in rows if (r["scene"], mode_of(r), int(r["P"]), r["compositor"])
              == (scene, mode, P, c)]
        out.append([scene, mode, c, P, rs[0]["grid"], med(rs, "render_s"),
                    med(rs, "integration_s"), med(rs, "frame_s"), med(rs, "bytes_sent_max"),
                    max(num(r["diff_pixels_max"]) for r in rs),
                    max(num(r["err_fraction"]) for r in rs), min(num(r["psnr"]) for r in rs)])
    return out


def exact_cost_rows(rows):
    """ParaViz exact against approximate, per scene and P: what exactness costs (medians over
    the rounds of scripts/bench-error.sh; differing pixels: the worst round)."""
    out = []
    for scene in ("inbox", "straddle"):
        for P in sorted({int(r["P"]) for r in rows}):
            pick = {m: [r for r in rows if r["scene"] == scene and int(r["P"]) == P
                        and r["compositor"] == "ParaViz" and mode_of(r) == m]
                    for m in ("exact", "approximate")}
            e, a = pick["exact"], pick["approximate"]
            if not e or not a:
                continue
            out.append([scene, P, len(e), med(e, "ghost_atoms_mean"), med(e, "ghost_s"),
                        max(num(r["diff_pixels_max"]) for r in a),
                        max(num(r["diff_pixels_max"]) for r in e),
                        med(a, "render_s"), med(e, "render_s"),
                        med(a, "integration_s"), med(e, "integration_s"),
                        med(a, "frame_s"), med(e, "frame_s"),
                        med(e, "frame_s") / med(a, "frame_s"),
                        (med(e, "frame_s") + med(e, "ghost_s")) / med(a, "frame_s")])
    return out


def best_cost_rows(frames):
    """ParaViz exact against approximate from the fastest samples: per frame (camera) the
    minimum over rounds and repeats of render_s, integration_s and their sum, then the median
    over the frames of those minima (load on a shared machine only ever adds time)."""
    def best(rs, f, column):
        return min(column(r) for r in rs if int(r["frame"]) == f)

    out = []
    render = lambda r: num(r["render_s"])
    integ = lambda r: num(r["integration_s"])
    frame = lambda r: num(r["render_s"]) + num(r["integration_s"])
    for scene in ("inbox", "straddle"):
        for P in sorted({int(r["P"]) for r in frames}):
            pick = {m: [r for r in frames if r["scene"] == scene and int(r["P"]) == P
                        and r["compositor"] == "ParaViz" and mode_of(r) == m]
                    for m in ("exact", "approximate")}
            e, a = pick["exact"], pick["approximate"]
            if not e or not a:
                continue
            fs = sorted({int(r["frame"]) for r in e} & {int(r["frame"]) for r in a})
            cols = []
            for column in (render, integ, frame):
                be = sorted(best(e, f, column) for f in fs)
                ba = sorted(best(a, f, column) for f in fs)
                cols += [ba[len(ba) // 2], be[len(be) // 2]]
            out.append([scene, P, len(fs)] + cols + [cols[5] / cols[4]])
    return out


def render_cost_rows(rows):
    """paraviz-bench --render-cost runs, one row per scene and P: its "all" row (medians over
    every camera's pairs, the per-pair ratio's median, quartiles and ~95% confidence interval
    of the median)."""
    out = []
    for scene in ("inbox", "straddle"):
        for P in sorted({int(r["P"]) for r in rows}):
            rs = [r for r in rows if r["scene"] == scene and int(r["P"]) == P
                  and r["frame"] == "all"]
            for r in rs:
                out.append([scene, P, r["render_in_turn"], r["pairs"], r["exchange"],
                            r["ghost_atoms_mean"], r["ghost_s"], r["render_approx_s"],
                            r["render_exact_s"], r["composite_approx_s"],
                            r["composite_exact_s"], r["frame_approx_s"], r["frame_exact_s"],
                            r["frame_ratio"],
                            "%.3g - %.3g" % (num(r["frame_ratio_q1"]), num(r["frame_ratio_q3"])),
                            "%.3g - %.3g" % (num(r["frame_ratio_ci_lo"]),
                                             num(r["frame_ratio_ci_hi"])),
                            r["rank_render_ratio_max"], r["frame_ratio_bound"],
                            "%.3g - %.3g" % (num(r["frame_ratio_bound_ci_lo"]),
                                             num(r["frame_ratio_bound_ci_hi"])),
                            r["diff_pixels_approx"], r["diff_pixels_exact"]])
    return out


RENDER_COST_HEADER = ["scene", "P", "in turn", "pairs", "exchange", "ghosts/rank", "ghost_s",
                      "render approx", "render exact", "composite approx", "composite exact",
                      "frame approx", "frame exact", "frame exact/approx (median of pairs)",
                      "quartiles", "~95% CI", "largest rank's own render ratio",
                      "frame ratio bound", "bound ~95% CI", "diff px approx", "diff px exact"]


def error_cost(out):
    """error-cost-table.md from error-render-cost.csv alone (ROUNDS=0 runs)."""
    cost_rows = read(os.path.join(out, "error-render-cost.csv"))
    if cost_rows:
        with open(os.path.join(out, "error-cost-table.md"), "w") as f:
            f.write(table(RENDER_COST_HEADER, render_cost_rows(cost_rows)))
        print("wrote", os.path.join(out, "error-cost-table.md"))


def error(out):
    error_cost(out)
    rows = read(os.path.join(out, "error.csv"))
    if not rows:
        if os.path.exists(os.path.join(out, "error-render-cost.csv")):
            return
        sys.exit("plot_bench: no error.csv in " + out)
    fig, axes = plt.subplots(1, 2, figsize=(13, 5))
    error_scatter(axes, rows)
    fig.suptitle("Error against integration time (filled: exact, hollow: approximate; large: "
                 "spheres straddling box faces, small: inside their boxes)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "error.png"), dpi=90)
    error_diff(out, max(int(r["P"]) for r in rows))
    header = ["scene", "mode", "compositor", "P", "grid", "render_s", "integration_s",
              "frame_s", "bytes_sent_max", "diff_pixels_max", "err_fraction", "psnr"]
    cost = ["scene", "P", "rounds", "ghosts/rank", "ghost_s", "diff px approx", "diff px exact",
            "render approx", "render exact", "integr approx", "integr exact",
            "frame approx", "frame exact", "frame exact/approx",
            "(frame + ghost_s) exact/approx"]
    with open(os.path.join(out, "error-table.md"), "w") as f:
        f.write(table(header, error_rows(rows)))
        f.write("\n")
        f.write(table(cost, exact_cost_rows(rows)))
        frames = read(os.path.join(out, "error-frames.csv"))
        if frames:
            f.write("\n")
            f.write(table(["scene", "P", "frames", "best render approx", "best render exact",
                           "best integr approx", "best integr exact", "best frame approx",
                           "best frame exact", "best frame exact/approx"],
                          best_cost_rows(frames)))
    print("wrote", os.path.join(out, "error.png"), os.path.join(out, "error-table.md"))


def paraview(out):
    rows = read(os.path.join(out, "paraview.csv"))
    if not rows:
        sys.exit("plot_bench: no paraview.csv in " + out)
    header = list(rows[0].keys())
    with open(os.path.join(out, "paraview-table.md"), "w") as f:
        f.write(table(header, [[r[h] for h in header] for r in rows]))
    print("wrote", os.path.join(out, "paraview-table.md"))


SWAP_CONFIGS = ["ParaViz", "ParaViz-tree-masks", "ParaViz-swap", "ParaViz-swap-masks",
                "ParaViz-auto", "ParaViz-auto-masks", "ParaViz-direct", "ZBuffer", "IceT-depth",
                "IceT-ordered"]
SWAP_STYLE = {"ParaViz": ("tab:blue", "o", "-"), "ParaViz-tree-masks": ("tab:blue", "o", ":"),
              "ParaViz-swap": ("tab:orange", "D", "-"),
              "ParaViz-swap-masks": ("tab:orange", "D", ":"),
              "ParaViz-auto": ("tab:olive", "x", "-"), "ParaViz-auto-masks": ("tab:olive", "x", ":"),
              "ParaViz-direct": ("black", "*", "-"),
              "ZBuffer": ("tab:red", "s", "-"), "IceT-depth": ("tab:green", "^", "-"),
              "IceT-ordered": ("tab:purple", "v", "-")}
SWAP_MODEL = {"ParaViz": "ParaViz (tree)", "ParaViz-swap": "ParaViz-swap",
              "ParaViz-direct": "ParaViz-direct"}


def swap_targets(rows):
    """Per P and ParaViz configuration: the issue's four ratios against IceT and the image."""
    out = []
    for P in sorted({int(r["P"]) for r in rows}):
        at = {r["compositor"]: r for r in rows if int(r["P"]) == P}
        ordered, depth = at.get("IceT-ordered"), at.get("IceT-depth")
        if not ordered or not depth:
            continue
        fastest = min(num(ordered["integration_s"]), num(depth["integration_s"]))
        for c in SWAP_CONFIGS[:7]:
            r = at.get(c)
            if not r:
                continue
            final = 4 * num(r["pixels_final"])
            out.append([P, c, r["exchange"],
                        num(r["bytes_sent_max"]) / num(ordered["bytes_sent_max"]),
                        num(r["bytes_sent_total"]) / num(ordered["bytes_sent_total"]),
                        num(r["integration_s"]) / fastest,
                        num(r["bytes_recv_root"]) / final if final else float("nan"),
                        num(r["err_fraction"])])
    return out


def swap(out):
    """OUT_DIR/{inbox,straddle}/weak*.csv of scripts/bench-swap.sh -> swap.png, swap-table.md."""
    scenes = [s for s in ("inbox", "straddle") if read(os.path.join(out, s, "weak.csv"))]
    if not scenes:
        sys.exit("plot_bench: no inbox/weak.csv or straddle/weak.csv in " + out)
    columns = [("bytes_sent_max", "bytes sent, busiest rank"),
               ("bytes_sent_total", "bytes sent, all ranks"),
               ("integration_s", "integration time (s), median (oversubscribed)")]
    fig, axes = plt.subplots(len(scenes), 3, figsize=(17, 5 * len(scenes)), squeeze=False)
    md = []
    for i, scene in enumerate(scenes):
        rows = read(os.path.join(out, scene, "weak.csv"))
        model = read(os.path.join(out, scene, "weak-model.csv"))
        for j, (column, label) in enumerate(columns):
            ax = axes[i][j]
            for c in SWAP_CONFIGS:
                rs = sorted(by(rows, "compositor", c), key=lambda r: int(r["P"]))
                if rs:
                    color, marker, style = SWAP_STYLE[c]
                    ax.plot([int(r["P"]) for r in rs], [num(r[column]) for r in rs], style,
                            color=color, marker=marker, label=c)
            for c, name in SWAP_MODEL.items():
                rs = [r for r in sorted(by(model, "compositor", c), key=lambda r: int(r["P"]))
                      if int(r["P"]) >= 8]
                if rs:
                    ax.plot([int(r["P"]) for r in rs], [num(r[column]) for r in rs], "--",
                            color=SWAP_STYLE[c][0], alpha=0.5, label=f"{name} MODEL, spans")
            ax.set_xscale("log", base=2)
            ax.set_yscale("log")
            ax.set_xlabel("ranks P")
            ax.set_ylabel(label)
            ax.set_title(f"{scene}: {label}")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=6)
        header = ["P", "compositor", "exchange", "integration_s", "bytes_sent_max",
                  "bytes_sent_total", "mask_bytes_total", "bytes_recv_root", "pixels_final",
                  "err_fraction"]
        md.append(f"### {scene}: measured\n\n")
        md.append(table(header, [[r[h] if h in ("compositor", "exchange") else num(r[h])
                                  for h in header]
                                 for r in sorted(rows, key=lambda r: int(r["P"]))]))
        md.append(f"\n### {scene}: targets (ratios; met when <= 1, <= 0.5, <= 0.35, <= 1.25, 0)\n\n")
        md.append(table(["P", "ParaViz config", "exchange ran", "sent max / IceT-ordered",
                         "total / IceT-ordered", "time / faster IceT",
                         "root recv / (4 B x pixels_final)", "err_fraction"],
                        swap_targets(rows)))
        if model:
            md.append(f"\n### {scene}: MODEL (projection on projected spans; direct: dense rectangles)\n\n")
            mh = ["P", "grid", "compositor", "integration_s", "bytes_sent_max",
                  "bytes_sent_total", "bytes_recv_root"]
            md.append(table(mh, [[int(r["P"]), r["grid"], r["compositor"], num(r["integration_s"]),
                                  num(r["bytes_sent_max"]), num(r["bytes_sent_total"]),
                                  num(r.get("bytes_recv_root", "NA"))]
                                 for r in model if int(r["P"]) >= 8]))
        md.append("\n")
    fig.suptitle("Exchanges side by side, weak scaling, %s atoms per rank, %sx%s" % (
        rows[0]["atoms_per_rank"], rows[0]["width"], rows[0]["height"]))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "swap.png"), dpi=70)
    with open(os.path.join(out, "swap-table.md"), "w") as f:
        f.write("".join(md))
    print("wrote", os.path.join(out, "swap.png"), os.path.join(out, "swap-table.md"))


def median_interval(v):
    """~95% distribution-free confidence interval of the median (paraviz-bench's MedianInterval:
    order statistics floor((n - 1.96 sqrt n) / 2) and ceil(1 + (n + 1.96 sqrt n) / 2))."""
    v = sorted(v)
    n, w = len(v), 1.96 * math.sqrt(len(v))
    j = max(1, math.floor((n - w) / 2))
    k = min(n, math.ceil(1 + (n + w) / 2))
    return v[j - 1], v[k - 1]



def error_pool(dirs):
    """The per-pair frame ratios exact/approximate of several --render-cost runs
    (error-render-cost-pairs.csv in each of dirs) pooled per scene and P: median and ~95%
    confidence interval of the median. Printed as a Markdown table."""
    pooled = {}
    for d in dirs:
        for r in read(os.path.join(d, "error-render-cost-pairs.csv")):
            pooled.setdefault((r["scene"], int(r["P"])), []).append(num(r["frame_ratio"]))
    rows = []
    for (scene, P), v in sorted(pooled.items()):
        lo, hi = median_interval(v)
        rows.append([scene, P, len(v), "%.3f" % med([{"x": x} for x in v], "x"),
                     "%.3f - %.3f" % (lo, hi)])
    print(table(["scene", "P", "pairs (runs pooled)", "frame exact/approx (median of pairs)",
                 "~95% CI of the median"], rows), end="")


def main():
    if len(sys.argv) >= 3 and sys.argv[1] == "error-pool":
        error_pool(sys.argv[2:])
        return
    if len(sys.argv) not in (3, 4) or sys.argv[1] not in ("weak", "strong", "error", "paraview",
                                                        "swap"):
        sys.exit(__doc__)
    if sys.argv[1] == "strong":
        strong(sys.argv[2], sys.argv[3] if len(sys.argv) == 4 else "strong")
        return
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    {"weak": weak, "error": error, "paraview": paraview, "swap": swap}[sys.argv[1]](sys.argv[2])


if __name__ == "__main__":
    main()
