#!/usr/bin/env bash
# The exchanges side by side (issue "Only what the final image shows travels"): weak scaling at
# P = 8, 16, 32 (default; give others as arguments), ATOMS atoms per rank (default 27,000),
# 1024 x 768, in-box and straddling scenes, every ParaViz configuration (tree, tree + masks,
# swap, swap + masks, direct, auto, auto + masks) beside ZBuffer and both IceT modes on the same
# sub-images, then the cost model to 1,024 ranks (tree and swap) and the plots.
# Results: $OUT_DIR/swap/{inbox,straddle}/weak*.csv, $OUT_DIR/swap/swap.png, swap-table.md.
# Usage: scripts/bench-swap.sh [P ...]
source "$(dirname "$0")/bench-common.sh"
PS=("$@"); [ ${#PS[@]} -gt 0 ] || PS=(8 16 32)
export ATOMS="${ATOMS:-27000}" FRAMES="${FRAMES:-2}" REPEAT="${REPEAT:-2}"
export RENDER_REPEAT="${RENDER_REPEAT:-1}" EXCHANGES="${EXCHANGES:-tree,swap,direct,auto}"
export MASKS="${MASKS:-off,on}" BUILD_DIR
base="$OUT_DIR"
mkdir -p "$base/swap"
[ -f "$base/costs.txt" ] || run_bench 2 --calibrate "$base/costs.txt"
for scene in inbox straddle; do
  mkdir -p "$base/swap/$scene"
  cp "$base/costs.txt" "$base/swap/$scene/costs.txt"
  STRADDLE=$([ $scene = straddle ] && echo 1 || echo 0) OUT_DIR="$base/swap/$scene" \
    "$ROOT/scripts/bench-weak.sh" "${PS[@]}"
done
"$PYTHON" "$ROOT/Benchmarks/plot_bench.py" swap "$base/swap"
