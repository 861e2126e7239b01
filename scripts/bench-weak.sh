#!/usr/bin/env bash
# Weak scaling (paper, Fig. 3): 64,000 atoms per rank, P = 1, 2, 4, 8, 16, 32 (oversubscribed on
# this machine), grid from paraviz::FactorGrid (x, y, z doubled cyclically), eye moved back for a
# fixed horizontal view angle. Ranks render in turn, each keeping its fastest of 3 renders
# (render times free of oversubscription and of short load spikes);
# compositing runs concurrently. Then the calibrated cost model projects ParaViz and ZBuffer to
# 1,024 ranks (a projection). Results: $OUT_DIR/weak.csv, weak-frames.csv, weak-model.csv,
# costs.txt, weak.png.  Usage: scripts/bench-weak.sh [P ...]
# EXCHANGES (default tree) and MASKS (default off) are ParaViz's --exchange and --masks lists: one
# ParaViz row per combination (e.g. EXCHANGES=tree,swap,auto MASKS=off,on); STRADDLE=1 runs the
# straddling scene.
source "$(dirname "$0")/bench-common.sh"
PS=("$@"); [ ${#PS[@]} -gt 0 ] || PS=(1 2 4 8 16 32)
FRAMES="${FRAMES:-3}"
ATOMS="${ATOMS:-64000}"
SCENE=(); [ "${STRADDLE:-0}" = 1 ] && SCENE=(--straddle)
machine_note > "$OUT_DIR/weak.note"
rm -f "$OUT_DIR/weak.csv" "$OUT_DIR/weak-frames.csv"
first=1
for p in "${PS[@]}"; do
  hdr=(); [ $first = 1 ] || hdr=(--no-csv-header)
  run_bench "$p" --atoms-per-rank "$ATOMS" --frames "$FRAMES" --repeat "${REPEAT:-5}" --render-in-turn --render-repeat "${RENDER_REPEAT:-3}" \
    --exchange "${EXCHANGES:-tree}" --masks "${MASKS:-off}" "${SCENE[@]}" \
    --csv "$OUT_DIR/weak.csv" "${hdr[@]}" --frame-csv "$OUT_DIR/weak-frames-$p.csv"
  first=0
done
join_frame_csvs weak "${PS[@]}"
run_bench 1 --model "$OUT_DIR/weak-model.csv" --costs "$OUT_DIR/costs.txt" "${SCENE[@]}" \
  --atoms-per-rank "$ATOMS" --frames "$FRAMES" --model-ranks 1,2,4,8,16,32,64,128,256,512,1024
"$PYTHON" "$ROOT/Benchmarks/plot_bench.py" weak "$OUT_DIR"
