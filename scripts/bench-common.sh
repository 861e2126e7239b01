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
# MPI_BIND: Open MPI's --bind-to for every run (core, socket, none; default: Open MPI's, which
# binds each rank to one core for 1 or 2 ranks and to the socket for more).
if [ -n "${MPI_BIND:-}" ]; then MPIEXEC+=(--bind-to "$MPI_BIND"); fi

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

# run_pvbatch_bench NAME NP SCRIPT ATOMS FRAMES SIZE: a pvbatch benchmark (scripts/bench_NAME.py
# style: --out DIR --atoms --frames --size) on NP ranks, its own Xvfb unless DISPLAY is set,
# results in $OUT_DIR/NAME-NP/ (emptied first; machine.note, stderr.log and what the script
# writes). ATOMS, FRAMES and SIZE are the defaults; the environment's ATOMS, FRAMES and SIZE win.
run_pvbatch_bench() {
  local name="$1" np="$2" script="$3"
  local dir="$OUT_DIR/$name-$np"
  rm -rf "$dir"
  mkdir -p "$dir"
  machine_note > "$dir/machine.note"
  start_xvfb
  export PARAVIZ_PLUGIN_DIR="${PARAVIZ_PLUGIN_DIR:-$BUILD_DIR/lib/paraview-5.11/plugins/ParaViz}"
  "${MPIEXEC[@]}" -x PARAVIZ_PLUGIN_DIR -x DISPLAY -np "$np" pvbatch --disable-xdisplay-test \
    "$script" --out "$dir" --atoms "${ATOMS:-$4}" --frames "${FRAMES:-$5}" --size "${SIZE:-$6}" \
    2>"$dir/stderr.log"
  echo "bench-$name: $dir/table.md"
}

# join_frame_csvs NAME P...: the per-frame CSVs of the runs at rank counts P
# ($OUT_DIR/NAME-frames-P.csv, one header each) into $OUT_DIR/NAME-frames.csv (one header), then
# the cost calibration ($OUT_DIR/costs.txt, on 2 ranks) when there is none yet.
join_frame_csvs() {
  local name="$1"; shift
  local files=()
  for p in "$@"; do files+=("$OUT_DIR/$name-frames-$p.csv"); done
  awk 'FNR==1 && NR!=1 {next} {print}' "${files[@]}" > "$OUT_DIR/$name-frames.csv"
  rm -f "${files[@]}"
  [ -f "$OUT_DIR/costs.txt" ] || run_bench 2 --calibrate "$OUT_DIR/costs.txt"
}

machine_note() {
  echo "# $(date -u +%FT%TZ) $(nproc) cores, $(uname -r), load $(cut -d' ' -f1-3 /proc/loadavg)"
}

# start_xvfb: when DISPLAY is unset, starts a private Xvfb (scripts/xvfb.sh), exports DISPLAY
# and kills it on exit.
# shellcheck source=xvfb.sh
source "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"
start_xvfb() {
  if [ -z "${DISPLAY:-}" ]; then
    start_private_xvfb || exit 2
  fi
}
