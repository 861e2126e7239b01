#!/usr/bin/env bash
# Balanced decompositions (the ParaViz readers' and partition filter's Balance) against the
# uniform grid on a nanoparticle in vacuum, same pvbatch run on NP ranks (default 4):
# scripts/bench_balance.py with ATOMS atoms (default 400000), FRAMES orbit frames (default 12) at
# SIZE (default 1024x768). Results: $OUT_DIR/balance-NP/ (table.md, frames.csv, one image per
# layout, machine.note).
# Usage: scripts/bench-balance.sh [NP]      (OUT_DIR default out/bench)
source "$(dirname "$0")/bench-common.sh"
run_pvbatch_bench balance "${1:-4}" "$ROOT/scripts/bench_balance.py" 400000 12 1024x768
