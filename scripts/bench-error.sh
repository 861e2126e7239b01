#!/usr/bin/env bash
# Error against run time, exact against approximate: the same scenes and cameras with spheres
# inside their boxes (inbox) and with spheres straddling box faces (straddle: radii 0.45/0.40
# lattice spacings, faces on lattice planes), each run in paraviz-bench's exact mode (the
# default: own atoms + ghosts within the largest radius, clipped to the rank's owned region) and
# with --approximate (the paper's mode: own atoms, no clip), one after the other, in ROUNDS
# rounds (default 3; the order of the two modes alternates from round to round, so a load change
# on the shared machine does not favour one mode); P = 4 and 8, 64,000 atoms per rank, 1024x768,
# 5 frames x 3 repeats. Ranks render in turn, each keeping its fastest of 3 renders (render times
# free of oversubscription). Every compositor's image is compared with a serial render of all
# atoms (no clip).
# Results: $OUT_DIR/error.csv (one row per scene, round, mode, P, compositor: the paraviz-bench
# --csv columns after scene and round columns), error-frames.csv, error-render-cost.csv (the
# --render-cost runs: one row per scene, P and camera, and an "all" row), error-render-cost-
# pairs.csv (one row per pair of frames), error.png, error-diff.png, error-table.md (medians
# over the rounds).
# Usage: scripts/bench-error.sh [P ...]   (ROUNDS=0: only the --render-cost runs; COST_PS="2 4
# 8": their P values, default the same as the rounds'; PAIRS: pairs per camera, default 8;
# COST_RENDER_REPEAT: renders per frame and mode, fastest kept, default 1)
source "$(dirname "$0")/bench-common.sh"
PS=("$@"); [ ${#PS[@]} -gt 0 ] || PS=(4 8)
FRAMES="${FRAMES:-5}"
ATOMS="${ATOMS:-64000}"
machine_note >> "$OUT_DIR/error.note"
ROUNDS="${ROUNDS:-3}"
read -r -a COST_PS <<< "${COST_PS:-}"
# ROUNDS=0: only the --render-cost runs (the rounds' results in OUT_DIR stay).
[ "$ROUNDS" = 0 ] || rm -f "$OUT_DIR/error.csv" "$OUT_DIR/error-frames.csv"
# append_rows SRC DST SCENE ROUND: SRC's rows (and, for a new DST, its header) after scene and
# round columns.
append_rows() {
  [ -s "$2" ] || head -1 "$1" | sed 's/^/scene,round,/' > "$2"
  tail -n +2 "$1" | sed "s/^/$3,$4,/" >> "$2"
  rm -f "$1"
}
for p in "${PS[@]}"; do
  for scene in inbox straddle; do
    for round in $(seq 1 "$ROUNDS"); do
      modes=(exact approximate); [ $((round % 2)) = 0 ] && modes=(approximate exact)
      for mode in "${modes[@]}"; do
        flag=(); [ $scene = straddle ] && flag+=(--straddle)
        [ $mode = approximate ] && flag+=(--approximate)
        run_bench "$p" --atoms-per-rank "$ATOMS" --frames "$FRAMES" --repeat "${REPEAT:-3}" \
          --render-in-turn --render-repeat "${RENDER_REPEAT:-3}" "${flag[@]}" \
          --csv "$OUT_DIR/error-$scene-$mode-$p.csv" \
          --frame-csv "$OUT_DIR/error-frames-$scene-$mode-$p.csv" \
          --images "$OUT_DIR/error-$scene-$mode-$p"
        append_rows "$OUT_DIR/error-$scene-$mode-$p.csv" "$OUT_DIR/error.csv" $scene $round
        append_rows "$OUT_DIR/error-frames-$scene-$mode-$p.csv" "$OUT_DIR/error-frames.csv" \
          $scene $round
      done
    done
  done
done
# Frame time (render + composite) of exact against approximate mode side by side in one run per
# scene and P (paraviz-bench --render-cost): per camera PAIRS pairs of frames, one of each mode
# back to back (each rank renders its two atom sets one after the other), the order alternating;
# the ranks render at once when there is a core per rank, in turn otherwise; the composite is
# the view's default exchange (auto). The rounds above compare separate runs, whose times a
# shared machine's load moves more than exact mode does; the pairs cancel that.
rm -f "$OUT_DIR/error-render-cost.csv" "$OUT_DIR/error-render-cost-pairs.csv"
[ ${#COST_PS[@]} -gt 0 ] || COST_PS=("${PS[@]}")
for p in "${COST_PS[@]}"; do
  for scene in inbox straddle; do
    flag=(); [ $scene = straddle ] && flag+=(--straddle)
    [ "$p" -gt "$(nproc)" ] && flag+=(--render-in-turn)
    run_bench "$p" --render-cost --atoms-per-rank "$ATOMS" --frames "$FRAMES" \
      --repeat "${PAIRS:-8}" --render-repeat "${COST_RENDER_REPEAT:-1}" --exchange auto \
      "${flag[@]}" \
      --csv "$OUT_DIR/error-render-cost-$scene-$p.csv" \
      --frame-csv "$OUT_DIR/error-render-cost-pairs-$scene-$p.csv"
    for kind in render-cost render-cost-pairs; do
      f="$OUT_DIR/error-$kind-$scene-$p.csv"
      [ -s "$OUT_DIR/error-$kind.csv" ] || head -1 "$f" > "$OUT_DIR/error-$kind.csv"
      tail -n +2 "$f" >> "$OUT_DIR/error-$kind.csv"
      rm -f "$f"
    done
  done
done
# Keep the straddling reference and the ParaViz images of both modes at the largest P
# (plot_bench.py draws where each differs from the reference); the others are not shown.
last="${PS[-1]}"
for f in "$OUT_DIR"/error-inbox-*.png "$OUT_DIR"/error-straddle-*.png; do
  case "$(basename "$f")" in
    "error-straddle-approximate-$last-reference.png"|"error-straddle-approximate-$last-ParaViz.png"|\
"error-straddle-exact-$last-ParaViz.png") ;;
    *) rm -f "$f" ;;
  esac
done
"$PYTHON" "$ROOT/Benchmarks/plot_bench.py" error "$OUT_DIR"
