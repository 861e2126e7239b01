#!/usr/bin/env bash
# Span vs run-length encoding (weak scaling point, 64,000 atoms per rank, 1024 x 768): the same
# sub-images composited by ParaViz and ZBuffer with --encoding span (the paper) and --encoding
# runs (the default), IceT-depth alongside, at P = 2, 4, 8, 16 (oversubscribed past 2).
# Results: $OUT_DIR/encoding/encoding-span.csv, encoding-runs.csv.
# Usage: scripts/bench-encoding.sh [P ...]
source "$(dirname "$0")/bench-common.sh"
PS=("$@"); [ ${#PS[@]} -gt 0 ] || PS=(2 4 8 16)
dir="$OUT_DIR/encoding"
mkdir -p "$dir"
machine_note > "$dir/encoding.note"
for enc in span runs; do
  rm -f "$dir/encoding-$enc.csv"
  first=1
  for p in "${PS[@]}"; do
    hdr=(); [ $first = 1 ] || hdr=(--no-csv-header)
    run_bench "$p" --atoms-per-rank "${ATOMS:-64000}" --frames "${FRAMES:-3}" --encoding "$enc" \
      --compositors ParaViz,ZBuffer,IceT-depth --csv "$dir/encoding-$enc.csv" "${hdr[@]}"
    first=0
  done
done
