#!/usr/bin/env bash
# Strong scaling (paper, Figs. 4-5): a fixed system over P = 1, 2, 4, 8, 16, 32. Default
# 262,144 atoms (64^3, minutes here); --paper uses the paper's 16,777,216 atoms (256^3; measured
# runs then take far longer on 2 cores). With 2 cores, wall time beyond 2 ranks measures
# oversubscription: the byte, message and pixel counts are exact at any P, ranks render in turn,
# and the calibrated cost model projects ParaViz and ZBuffer to 1,024 ranks (a projection).
# Results: $OUT_DIR/strong.csv, strong-frames.csv, strong-model.csv, strong-model-paper.csv
# (the paper's 16,777,216 atoms, projected only), costs.txt, strong.png, strong-table.md.
# Usage: scripts/bench-strong.sh [--paper] [P ...]
source "$(dirname "$0")/bench-common.sh"
TOTAL="${TOTAL:-262144}"
if [ "${1:-}" = "--paper" ]; then TOTAL=16777216; shift; fi
PS=("$@"); [ ${#PS[@]} -gt 0 ] || PS=(1 2 4 8 16 32)
FRAMES="${FRAMES:-3}"
machine_note > "$OUT_DIR/strong.note"
echo "# total atoms $TOTAL" >> "$OUT_DIR/strong.note"
rm -f "$OUT_DIR/strong.csv"
first=1
for p in "${PS[@]}"; do
  hdr=(); [ $first = 1 ] || hdr=(--no-csv-header)
  run_bench "$p" --total-atoms "$TOTAL" --frames "$FRAMES" --repeat "${REPEAT:-5}" --render-in-turn --render-repeat "${RENDER_REPEAT:-3}" \
    --csv "$OUT_DIR/strong.csv" "${hdr[@]}" --frame-csv "$OUT_DIR/strong-frames-$p.csv"
  first=0
done
awk 'FNR==1 && NR!=1 {next} {print}' $(for p in "${PS[@]}"; do echo "$OUT_DIR/strong-frames-$p.csv"; done) \
  > "$OUT_DIR/strong-frames.csv"
for p in "${PS[@]}"; do rm -f "$OUT_DIR/strong-frames-$p.csv"; done
[ -f "$OUT_DIR/costs.txt" ] || run_bench 2 --calibrate "$OUT_DIR/costs.txt"
run_bench 1 --model "$OUT_DIR/strong-model.csv" --costs "$OUT_DIR/costs.txt" \
  --total-atoms "$TOTAL" --frames "$FRAMES" --model-ranks 1,2,4,8,16,32,64,128,256,512,1024
# The paper's own system, projected (counts from the projected spans, times from the cost model;
# rendering extrapolated from the measured a + b N/P fit): a projection, no measurement.
run_bench 1 --model "$OUT_DIR/strong-model-paper.csv" --costs "$OUT_DIR/costs.txt" \
  --total-atoms 16777216 --frames "$FRAMES" --model-ranks 1,2,4,8,16,32,64,128,256,512,1024
"$PYTHON" "$ROOT/Benchmarks/plot_bench.py" strong "$OUT_DIR"
