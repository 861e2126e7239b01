#!/usr/bin/env bash
# Translucent frames against opaque ones and against the stock Render View (IceT), same pvbatch
# run on NP ranks (default 4): scripts/bench_translucent.py with ATOMS atoms (default 30000),
# FRAMES orbit frames (default 6) at SIZE (default 800x600). Results: $OUT_DIR/translucent-NP/
# (table.md, frames.csv, one image per case, machine.note).
# Usage: scripts/bench-translucent.sh [NP]      (OUT_DIR default out/bench)
source "$(dirname "$0")/bench-common.sh"
NP="${1:-4}"
PLUGIN_DIR="${PARAVIZ_PLUGIN_DIR:-$BUILD_DIR/lib/paraview-5.11/plugins/ParaViz}"
dir="$OUT_DIR/translucent-$NP"
rm -rf "$dir"
mkdir -p "$dir"
machine_note > "$dir/machine.note"
start_xvfb
export PARAVIZ_PLUGIN_DIR="$PLUGIN_DIR"
"${MPIEXEC[@]}" -x PARAVIZ_PLUGIN_DIR -x DISPLAY -np "$NP" pvbatch --disable-xdisplay-test \
  "$ROOT/scripts/bench_translucent.py" --out "$dir" --atoms "${ATOMS:-30000}" \
  --frames "${FRAMES:-6}" --size "${SIZE:-800x600}" 2>"$dir/stderr.log"
echo "bench-translucent: $dir/table.md"
