#!/usr/bin/env bash
# Balanced decompositions (the ParaViz readers' and partition filter's Balance) against the
# uniform grid on a nanoparticle in vacuum, same pvbatch run on NP ranks (default 4):
# scripts/bench_balance.py with ATOMS atoms (default 400000), FRAMES orbit frames (default 12) at
# SIZE (default 1024x768). Results: $OUT_DIR/balance-NP/ (table.md, frames.csv, one image per
# layout, machine.note).
# Usage: scripts/bench-balance.sh [NP]      (OUT_DIR default out/bench)
source "$(dirname "$0")/bench-common.sh"
NP="${1:-4}"
PLUGIN_DIR="${PARAVIZ_PLUGIN_DIR:-$BUILD_DIR/lib/paraview-5.11/plugins/ParaViz}"
dir="$OUT_DIR/balance-$NP"
rm -rf "$dir"
mkdir -p "$dir"
machine_note > "$dir/machine.note"
start_xvfb
export PARAVIZ_PLUGIN_DIR="$PLUGIN_DIR"
"${MPIEXEC[@]}" -x PARAVIZ_PLUGIN_DIR -x DISPLAY -np "$NP" pvbatch --disable-xdisplay-test \
  "$ROOT/scripts/bench_balance.py" --out "$dir" --atoms "${ATOMS:-400000}" \
  --frames "${FRAMES:-12}" --size "${SIZE:-1024x768}" 2>"$dir/stderr.log"
echo "bench-balance: $dir/table.md"
