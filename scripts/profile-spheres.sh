#!/usr/bin/env bash
# Where a ParaViz Spheres frame goes, against Point Gaussian: one pvbatch rank (no MPI),
# ATOMS atoms (default 500,000), 1024x768, the ParaViz Render View (Benchmarks/pv_bench.py).
# 1. perf record (Debian's linux-perf, run as root) of 20 frames per representation, recording
#    after the source and the first image (DELAY_PG / DELAY_SPHERES ms, default 3500 / 6000);
#    perf report by thread and DSO: llvmpipe-N are llvmpipe's rasterizer threads (fragment
#    shading: [JIT] is the generated shader code), pvbatch the main thread (vertex and geometry
#    shaders, triangle setup).
# 2. frame_s with ParaView's light kit against one headlight (a copy of pv_bench.py that sets
#    view.UseLight = 0 and adds simple.AddLight when PVBENCH_HEADLIGHT is set), 6 frames.
# Results: $OUT_DIR/profile-<representation>-dso.txt, -sym.txt, -total.txt, .out (pv_bench
# rows), profile-light.csv (representation,lights,pv_bench row).
# Usage: scripts/profile-spheres.sh
source "$(dirname "$0")/bench-common.sh"
ATOMS="${ATOMS:-500000}"
P="${PARAVIZ_PLUGIN_DIR:-$BUILD_DIR/lib/paraview-5.11/plugins/ParaViz}"
run_pv() { # SCRIPT REPRESENTATION FRAMES: one pvbatch rank under Xvfb, its CSV row on stdout
  PARAVIZ_PLUGIN_DIR="$P" timeout 300 "$PYTHON" "$ROOT/Testing/Python/xvfb_run.py" -- \
    pvbatch --disable-xdisplay-test "$1" --view ParaViz --atoms-per-rank "$ATOMS" \
    --frames "$3" --representation "$2" --header
}
for rep in "Point Gaussian" "ParaViz Spheres"; do
  delay="${DELAY_PG:-3500}"; [ "$rep" = "ParaViz Spheres" ] && delay="${DELAY_SPHERES:-6000}"
  base="$OUT_DIR/profile-${rep// /_}"
  PARAVIZ_PLUGIN_DIR="$P" timeout 300 perf record -F 499 -g --delay="$delay" -o "$base.data" \
    -- "$PYTHON" "$ROOT/Testing/Python/xvfb_run.py" -- pvbatch --disable-xdisplay-test \
    "$ROOT/Benchmarks/pv_bench.py" --view ParaViz --atoms-per-rank "$ATOMS" --frames 20 \
    --representation "$rep" --header > "$base.out" 2> "$base.err"
  perf report -i "$base.data" --no-children --sort comm,dso -g none -q 2>/dev/null | sed -n '1,12p' \
    > "$base-dso.txt"
  perf report -i "$base.data" --no-children --sort comm,dso,sym -g none -q 2>/dev/null \
    | sed -n '1,40p' > "$base-sym.txt"
  perf report -i "$base.data" --stdio --no-children --sort comm -g none 2>/dev/null \
    | grep -E "Samples|Event count|%" > "$base-total.txt"
  rm -f "$base.data" "$base.data.old"
done
light="$OUT_DIR/pv_bench_light.py"
"$PYTHON" - "$ROOT/Benchmarks/pv_bench.py" "$light" <<'PY'
import sys
s = open(sys.argv[1]).read()
old = "    view.Background = [1, 1, 1]\n"
assert old in s
s = s.replace(old, old + "    if os.environ.get('PVBENCH_HEADLIGHT'):\n"
              "        view.UseLight = 0\n        simple.AddLight(view=view)\n", 1)
open(sys.argv[2], "w").write(s)
PY
for rep in "ParaViz Spheres" "Point Gaussian"; do
  for lights in kit head; do
    if [ $lights = head ]; then export PVBENCH_HEADLIGHT=1; else unset PVBENCH_HEADLIGHT; fi
    run_pv "$light" "$rep" 6 2>/dev/null | grep "^ParaViz," | sed "s/^/$rep,$lights,/"
  done
done > "$OUT_DIR/profile-light.csv"
unset PVBENCH_HEADLIGHT
cat "$OUT_DIR"/profile-*-dso.txt "$OUT_DIR/profile-light.csv"
