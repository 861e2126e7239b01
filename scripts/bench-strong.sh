#!/usr/bin/env bash
# Strong scaling (paper, Figs. 4-5): a fixed system over P = 1, 2, 4, 8, 16, 32, 3 frames x 5
# repeats. Default 262,144 atoms (64^3, minutes here). --paper: the paper's 16,777,216 atoms
# (256^3) over P = 8, 16, 32 (or the P given), 1 frame x 3 repeats, no warm-up frame and no
# serial reference (rendering 16.7M atoms on one rank takes ~35 s a frame here); its results go
# to strong-paper*. With 2 cores, wall time beyond 2 ranks measures oversubscription: the byte,
# message and pixel counts are exact at any P, ranks render in turn (fastest of 3 renders by
# default), and the calibrated cost model projects ParaViz and ZBuffer to 1,024 ranks (a
# projection), for the run's system and for the paper's.
# Results: $OUT_DIR/strong.csv, strong-frames.csv, strong-model.csv, strong-model-paper.csv
# (projected only), costs.txt, strong.png, strong-table.md; with --paper strong-paper.csv,
# strong-paper-frames.csv, strong-paper-model.csv, strong-paper.png, strong-paper-table.md.
# Usage: scripts/bench-strong.sh [--paper] [P ...]
source "$(dirname "$0")/bench-common.sh"
NAME=strong
TOTAL="${TOTAL:-262144}"
EXTRA=()
DEFAULT_PS=(1 2 4 8 16 32)
FRAMES="${FRAMES:-3}"
REPEAT="${REPEAT:-5}"
if [ "${1:-}" = "--paper" ]; then
  shift
  NAME=strong-paper
  TOTAL=16777216
  DEFAULT_PS=(8 16 32)
  FRAMES="${FRAMES_PAPER:-1}"
  REPEAT="${REPEAT_PAPER:-3}"
  EXTRA=(--no-reference --warmup 0)
fi
PS=("$@"); [ ${#PS[@]} -gt 0 ] || PS=("${DEFAULT_PS[@]}")
machine_note > "$OUT_DIR/$NAME.note"
echo "# total atoms $TOTAL" >> "$OUT_DIR/$NAME.note"
rm -f "$OUT_DIR/$NAME.csv"
first=1
for p in "${PS[@]}"; do
  hdr=(); [ $first = 1 ] || hdr=(--no-csv-header)
  run_bench "$p" --total-atoms "$TOTAL" --frames "$FRAMES" --repeat "$REPEAT" --render-in-turn \
    --render-repeat "${RENDER_REPEAT:-3}" "${EXTRA[@]}" \
    --csv "$OUT_DIR/$NAME.csv" "${hdr[@]}" --frame-csv "$OUT_DIR/$NAME-frames-$p.csv"
  first=0
done
join_frame_csvs "$NAME" "${PS[@]}"
run_bench 1 --model "$OUT_DIR/$NAME-model.csv" --costs "$OUT_DIR/costs.txt" \
  --total-atoms "$TOTAL" --frames "$FRAMES" --model-ranks 1,2,4,8,16,32,64,128,256,512,1024
if [ "$NAME" = strong ]; then
  # The paper's own system, projected (counts from the projected spans, times from the cost
  # model; rendering extrapolated from the measured a + b N/P fit): a projection only.
  run_bench 1 --model "$OUT_DIR/strong-model-paper.csv" --costs "$OUT_DIR/costs.txt" \
    --total-atoms 16777216 --frames 3 --model-ranks 1,2,4,8,16,32,64,128,256,512,1024
fi
"$PYTHON" "$ROOT/Benchmarks/plot_bench.py" strong "$OUT_DIR" "$NAME"
