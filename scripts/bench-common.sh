#!/usr/bin/env bash
# Shared settings of the benchmark scripts (scripts/bench-*.sh); sourced, not run.
# BUILD_DIR: the CMake build holding bin/paraviz-bench (default: build/). OUT_DIR: where CSV and
# PNG results go (default: out/bench/, git-ignored; scripts/bench-publish.sh copies what
# docs/benchmarks.md shows into docs/bench/).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
OUT_DIR="${OUT_DIR:-$ROOT/out/bench}"
BENCH="$BUILD_DIR/bin/paraviz-bench"
# Debian's python3 (python3-matplotlib, python3-numpy); a python3 earlier on PATH may lack them.
PYTHON="${PYTHON:-/usr/bin/python3}"
MPIEXEC=(mpirun --oversubscribe)
if [ "$(id -u)" = 0 ]; then MPIEXEC+=(--allow-run-as-root); fi
# One llvmpipe thread per rank: a rank's render time is that of one core.
export LP_NUM_THREADS="${LP_NUM_THREADS:-1}"
MPIEXEC+=(-x LP_NUM_THREADS)

if [ ! -x "$BENCH" ]; then
  echo "bench: $BENCH not found; build first (scripts/build.sh, or BUILD_DIR=...)" >&2
  exit 2
fi
mkdir -p "$OUT_DIR"

# BENCH_ARGS: extra paraviz-bench flags for every run, e.g. BENCH_ARGS="--encoding span" for the
# paper's plain spans (the default is run-length encoded spans).
read -r -a EXTRA_ARGS <<< "${BENCH_ARGS:-}"

# run_bench NP ARGS...: one paraviz-bench run; its table goes to stdout and to $OUT_DIR/log.
run_bench() {
  local np="$1"; shift
  echo "+ mpirun -np $np paraviz-bench $* ${EXTRA_ARGS[*]}" | tee -a "$OUT_DIR/bench.log" >&2
  "${MPIEXEC[@]}" -np "$np" "$BENCH" "$@" "${EXTRA_ARGS[@]}" 2>>"$OUT_DIR/bench.log" \
    | tee -a "$OUT_DIR/bench.log"
}

machine_note() {
  echo "# $(date -u +%FT%TZ) $(nproc) cores, $(uname -r), load $(cut -d' ' -f1-3 /proc/loadavg)"
}

# start_xvfb: when DISPLAY is unset, starts Xvfb (-noreset: it would drop connections whenever
# its last client left) on a free-ish display, exports DISPLAY and kills it on exit.
start_xvfb() {
  if [ -n "${DISPLAY:-}" ]; then
    return
  fi
  local display=$((200 + $$ % 300))
  Xvfb ":$display" -noreset -screen 0 1280x1024x24 >/dev/null 2>&1 &
  XVFB_PID=$!
  trap 'kill $XVFB_PID 2>/dev/null || true' EXIT
  export DISPLAY=":$display"
  sleep 1
}
