#!/usr/bin/env bash
# ParaViz Spheres (the plugin's ray-cast impostors) against ParaView's Point Gaussian (shader
# preset Sphere) in the same view, on the same scene and camera path (Benchmarks/pv_bench.py):
# NP pvbatch ranks (default 4) x ATOMS atoms per rank (default 500,000: 2,000,000 atoms at 4
# ranks), FRAMES frames per run (default 6), VIEW (default ParaViz: the plugin's Render View with
# its ParaViz compositor, EXCHANGE default Auto; or ZBuffer, IceT, Stock), SIZE="W H" (default
# "1024 768"). ROUNDS rounds (default
# 3), each running both representations one after the other, the order alternating from round
# to round so that a load change on a shared machine hits both alike; every run under its own
# Xvfb. Results: $OUT_DIR/spheres.csv (pv_bench.py's row after representation and round
# columns), spheres-table.md (medians over the rounds, and the per-round ratio
# Spheres / Point Gaussian), spheres.note (machine and load).
# NOCULL=1 adds a third run a round: ParaViz Spheres with SphereOcclusionCulling off.
# Usage: scripts/bench-spheres.sh [NP]
source "$(dirname "$0")/bench-common.sh"
NP="${1:-4}"
ATOMS="${ATOMS:-500000}"
FRAMES="${FRAMES:-6}"
ROUNDS="${ROUNDS:-3}"
VIEW="${VIEW:-ParaViz}"
EXCHANGE="${EXCHANGE:-Auto}"
read -r -a SIZE <<< "${SIZE:-1024 768}"  # image width and height
PLUGIN_DIR="${PARAVIZ_PLUGIN_DIR:-$BUILD_DIR/lib/paraview-5.11/plugins/ParaViz}"
if [ ! -f "$PLUGIN_DIR/ParaViz.so" ]; then
  echo "bench-spheres: no ParaViz.so in $PLUGIN_DIR (build with PARAVIZ_BUILD_PLUGIN=ON)" >&2
  exit 2
fi
machine_note > "$OUT_DIR/spheres.note"
out="$OUT_DIR/spheres.csv"
rm -f "$out"
for round in $(seq 1 "$ROUNDS"); do
  reps=("Point Gaussian" "ParaViz Spheres")
  [ "${NOCULL:-0}" = 1 ] && reps+=("ParaViz Spheres (no culling)")
  [ $((round % 2)) = 0 ] && reps=("${reps[@]:1}" "${reps[0]}")
  for rep in "${reps[@]}"; do
    culling=auto
    representation="$rep"
    if [ "$rep" = "ParaViz Spheres (no culling)" ]; then culling=off; representation="ParaViz Spheres"; fi
    log="$OUT_DIR/spheres-run.log"
    echo "+ mpirun -np $NP pvbatch pv_bench.py --view $VIEW --representation '$rep'" \
      "--atoms-per-rank $ATOMS --frames $FRAMES --size ${SIZE[*]} (round $round)" | tee -a "$OUT_DIR/bench.log" >&2
    PARAVIZ_PLUGIN_DIR="$PLUGIN_DIR" \
      "$PYTHON" "$ROOT/Testing/Python/xvfb_run.py" -- "${MPIEXEC[@]}" -np "$NP" \
        -x PARAVIZ_PLUGIN_DIR -x DISPLAY \
        pvbatch --disable-xdisplay-test "$ROOT/Benchmarks/pv_bench.py" --view "$VIEW" \
        --atoms-per-rank "$ATOMS" --frames "$FRAMES" --representation "$representation" \
        --sphere-culling "$culling" --size "${SIZE[@]}" \
        $( [ "$VIEW" = Stock ] || echo --exchange "$EXCHANGE" ) --header \
        > "$log.out" 2> "$log" || { echo "bench-spheres: '$rep' failed, see $log" >&2; exit 1; }
    [ -s "$out" ] || grep -m1 "^view," "$log.out" | sed 's/^/representation,round,/' > "$out"
    grep -E "^$VIEW," "$log.out" | tail -1 | sed "s/^/$rep,$round,/" | tee -a "$out"
    echo "$(date -u +%FT%TZ) after '$rep' round $round: load $(cut -d' ' -f1-3 /proc/loadavg)" \
      >> "$OUT_DIR/spheres.note"
    rm -f "$log" "$log.out"
  done
done
machine_note >> "$OUT_DIR/spheres.note"
"$PYTHON" - "$out" "$OUT_DIR/spheres-table.md" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
cols = ("first_image_s", "frame_s", "frame_s_min", "render_s", "capture_s", "composite_s",
        "view_frame_s")
def num(r, c):
    try:
        return float(r[c])
    except (KeyError, ValueError):
        return float("nan")
reps = [r for r in ("Point Gaussian", "ParaViz Spheres", "ParaViz Spheres (no culling)")
        if any(row["representation"] == r for row in rows)]
lines = ["| representation | rounds | " + " | ".join(cols) + " |",
         "|" + "---|" * (len(cols) + 2)]
for rep in reps:
    rs = [r for r in rows if r["representation"] == rep]
    lines.append("| %s | %d | " % (rep, len(rs)) + " | ".join(
        "%.4g" % statistics.median(num(r, c) for r in rs) for c in cols) + " |")
for rep in reps[1:]:
    ratios = {c: [] for c in cols}
    for rnd in sorted({r["round"] for r in rows}):
        pair = {r["representation"]: r for r in rows if r["round"] == rnd}
        if rep in pair and reps[0] in pair:
            for c in cols:
                ratios[c].append(num(pair[rep], c) / num(pair[reps[0]], c))
    lines.append("| %s / Point Gaussian (median of the rounds' ratios) | %d | " %
                 (rep, len(ratios["frame_s"])) + " | ".join(
                     "%.3g" % statistics.median(ratios[c]) if ratios[c] else "NA"
                     for c in cols) + " |")
    lines.append("| (the rounds' ratios) | | " + " | ".join(
        ", ".join("%.3g" % x for x in ratios[c]) for c in cols) + " |")
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
