#!/usr/bin/env bash
# Quick mode (under a minute): 4 ranks, 4096 atoms each, 256x192, 3 frames; checks that every
# compositor reproduces the serial render where it must (exit 1 otherwise). Same as the CTest
# tests bench_quick_np4 and bench_quick_straddle_np4 (exact mode: 0 differing pixels for every
# compositor, straddling spheres included).
source "$(dirname "$0")/bench-common.sh"
run_bench 4 --quick --check --csv "$OUT_DIR/quick.csv"
run_bench 4 --quick --straddle --check --csv "$OUT_DIR/quick-straddle.csv"
