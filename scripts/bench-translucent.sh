#!/usr/bin/env bash
# Translucent frames against opaque ones and against the stock Render View (IceT), same pvbatch
# run on NP ranks (default 4): scripts/bench_translucent.py with ATOMS atoms (default 30000),
# FRAMES orbit frames (default 6) at SIZE (default 800x600). Results: $OUT_DIR/translucent-NP/
# (table.md, frames.csv, one image per case, machine.note).
# Usage: scripts/bench-translucent.sh [NP]      (OUT_DIR default out/bench)
source "$(dirname "$0")/bench-common.sh"
run_pvbatch_bench translucent "${1:-4}" "$ROOT/scripts/bench_translucent.py" 30000 6 800x600
