#!/usr/bin/env bash
# Before/after in one run: paraviz-bench (the core, headless) and the ParaViz Render View in
# pvbatch (Benchmarks/pv_bench.py, the plugin's frame path: compositing, statistics, paste) of an
# older checkout OLD (its tree with a build in OLD/build, e.g. a clean clone made by .ci/run)
# against this tree's build, ROUNDS rounds (default 4), the order of the two alternating per
# round (old first in odd rounds). 4 ranks, 64,000 atoms a rank, 1024 x 768.
# paraviz-bench: straddling spheres (exact mode), 5 frames x 3 repeats; pv_bench: ParaViz Spheres,
# 8 frames. Results: $OUT_DIR/ab/ (one CSV per run) and a table on stdout: medians over the
# frames per run, and the per-round ratios new / old with their median.
# Usage: scripts/measure-ab.sh OLD        (OUT_DIR default out/bench)
source "$(dirname "$0")/bench-common.sh"
OLD="$(cd "$1" && pwd)"
ROUNDS="${ROUNDS:-4}"
dir="$OUT_DIR/ab"
rm -rf "$dir"
mkdir -p "$dir"
machine_note > "$dir/machine.note"
echo "# old: $(git -C "$OLD" log --oneline -1 | cut -c1-60); new: $(git -C "$ROOT" log --oneline -1 | cut -c1-60)$(git -C "$ROOT" diff --quiet HEAD || echo ' (+ uncommitted)')" >> "$dir/machine.note"
for ((round = 1; round <= ROUNDS; round++)); do
  order=(old new); [ $((round % 2)) = 0 ] && order=(new old)
  for b in "${order[@]}"; do
    tree="$ROOT"; build="$BUILD_DIR"
    [ "$b" = old ] && { tree="$OLD"; build="$OLD/build"; }
    "${MPIEXEC[@]}" -np 4 "$build/bin/paraviz-bench" --frames 5 --repeat 3 \
      --compositors ParaViz,ZBuffer --straddle --no-reference --csv "$dir/bench-$b-$round.csv" \
      > "$dir/bench-$b-$round.log" 2>&1
    PARAVIZ_PLUGIN_DIR="$build/lib/paraview-5.11/plugins/ParaViz" \
      "$PYTHON" "$ROOT/Testing/Python/xvfb_run.py" -- "${MPIEXEC[@]}" -np 4 -x PARAVIZ_PLUGIN_DIR \
      -x DISPLAY pvbatch --disable-xdisplay-test "$tree/Benchmarks/pv_bench.py" --view ParaViz \
      --representation "ParaViz Spheres" --atoms-per-rank 64000 --frames 8 --header \
      > "$dir/view-$b-$round.csv" 2> "$dir/view-$b-$round.log"
    echo "round $round: $b done" >&2
  done
done
"$PYTHON" - "$dir" "$ROUNDS" <<'PY'
import csv, os, statistics, sys
d, rounds = sys.argv[1], int(sys.argv[2])
def bench(b, r, key):
    rows = [x for x in csv.DictReader(open(os.path.join(d, "bench-%s-%d.csv" % (b, r))))
            if x["compositor"] == "ParaViz"]
    return float(rows[0][key]) if rows else float("nan")
def view(b, r, key):
    lines = [l for l in open(os.path.join(d, "view-%s-%d.csv" % (b, r))) if l.strip()]
    head = [l for l in lines if l.startswith("view,")][:1]
    rows = list(csv.DictReader(head + [l for l in lines if l.startswith("ParaViz,")]))
    return float(rows[-1][key]) if rows else float("nan")
print("| | old | new | new / old per round |")
print("|---|---|---|---|")
for label, get, key in (("paraviz-bench ParaViz render_s", bench, "render_s"),
                        ("paraviz-bench ParaViz integration_s", bench, "integration_s"),
                        ("paraviz-bench bytes_sent_total", bench, "bytes_sent_total"),
                        ("ParaViz view frame_s", view, "frame_s"),
                        ("ParaViz view composite_s", view, "composite_s"),
                        ("ParaViz view statistics_s", view, "statistics_s"),
                        ("ParaViz view bytes_sent", view, "bytes_sent")):
    old = [get("old", r, key) for r in range(1, rounds + 1)]
    new = [get("new", r, key) for r in range(1, rounds + 1)]
    ratios = [n / o if o else float("nan") for n, o in zip(new, old)]
    fmt = lambda v: ", ".join("%.4g" % x for x in v)
    print("| %s | %s | %s | %s (median %.3f) |" % (label, fmt(old), fmt(new), fmt(ratios),
                                                     statistics.median(ratios)))
PY
