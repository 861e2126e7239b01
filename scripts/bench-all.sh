#!/usr/bin/env bash
# Every benchmark figure in one go (about 10-15 minutes on 2 cores): calibration, weak scaling
# (Fig. 3), strong scaling (Figs. 4-5), error against run time. The ParaView-level comparison is
# scripts/bench-paraview.sh.
set -euo pipefail
here="$(dirname "$0")"
source "$here/bench-common.sh"
rm -f "$OUT_DIR/bench.log"
run_bench 2 --calibrate "$OUT_DIR/costs.txt"
bash "$here/bench-weak.sh"
bash "$here/bench-strong.sh"
bash "$here/bench-error.sh"
