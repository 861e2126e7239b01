#!/usr/bin/env bash
# ParaViz demo: renders the nanophase alumina sample (Data/alumina.lammpstrj) with the ParaViz
# Render View on 4 ranks with pvbatch, and writes the image and a table of ParaViz vs IceT (and
# the paper's Z-buffer) composite time and bytes, all from the same run.
#
# usage: scripts/run-demo.sh [--small] [--np N] [--frames N] [--size WxH]
#                            [--build-dir DIR] [--out-dir DIR] [--data FILE]
#   --small       320x240, 3 frames per compositor (what the test suite runs)
#   --np N        MPI ranks (default 4)
#   --build-dir   use the plugin already built in DIR (default: install the Debian packages if
#                 missing and build into build/ with scripts/build.sh first)
#   --out-dir     where demo.png, demo-icet.png, demo-table.md, demo-results.json go
#                 (default: out/demo/)
#   --data FILE   a LAMMPS dump or (extended) XYZ file instead of the alumina sample
#
# Starts its own Xvfb (pvbatch in this ParaView build renders through GLX only) on a free display
# and stops it at the end. Prints "demo: passed" when the demo's own checks pass (see
# scripts/demo.py). If pvbatch silently rendered on rank 0 only (a known trap of ParaView's X
# display test on these machines), the run is repeated once.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
np=4
build="$root/build"
build_given=0
out="$root/out/demo"
demo_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --small) demo_args+=(--small); shift ;;
    --np) np="$2"; shift 2 ;;
    --frames) demo_args+=(--frames "$2"); shift 2 ;;
    --size) demo_args+=(--size "$2"); shift 2 ;;
    --build-dir) build="$(cd "$2" && pwd)"; build_given=1; shift 2 ;;
    --out-dir) mkdir -p "$2"; out="$(cd "$2" && pwd)"; shift 2 ;;
    --data) demo_args+=(--data "$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"); shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "run-demo.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

if [ "$build_given" = 0 ]; then
  # The README's demo command: set everything up first (idempotent, incremental).
  BUILD_DIR="$build" bash "$root/scripts/build.sh"
fi
plugin_dir="$build/lib/paraview-5.11/plugins/ParaViz"
if [ ! -f "$plugin_dir/ParaViz.so" ]; then
  echo "run-demo.sh: no ParaViz plugin at $plugin_dir/ParaViz.so; build first" \
       "(cmake -S . -B build && cmake --build build -j2)" >&2
  exit 2
fi
for tool in pvbatch mpirun Xvfb; do
  command -v "$tool" > /dev/null || { echo "run-demo.sh: $tool not found" >&2; exit 2; }
done
mkdir -p "$out"

mpi_flags=(--oversubscribe)
[ "$(id -u)" = 0 ] && mpi_flags+=(--allow-run-as-root)

# shellcheck source=xvfb.sh
source "$root/scripts/xvfb.sh"
start_private_xvfb "$out/xvfb.log" || exit 2
display="$DISPLAY"
export PYTHONPATH="$plugin_dir${PYTHONPATH:+:$PYTHONPATH}"
export PARAVIEW_LOG_RENDERING_VERBOSITY=INFO

status=1
for attempt in 1 2; do
  rm -f "$out/demo-status" "$out"/pvbatch.log.*
  echo "run-demo.sh: pvbatch on $np ranks (display $display, attempt $attempt)"
  set +e
  mpirun "${mpi_flags[@]}" -np "$np" -x DISPLAY -x PYTHONPATH -x PARAVIEW_LOG_RENDERING_VERBOSITY \
    pvbatch --disable-xdisplay-test --log="$out/pvbatch.log,INFO" \
    "$root/scripts/demo.py" --out "$out" --log-prefix "$out/pvbatch.log" "${demo_args[@]}" \
    > "$out/demo.log" 2>&1
  rc=$?
  set -e
  # The demo's own report (the table and the checks), without ParaView's log noise.
  grep -v -E '^\s*$|^\x1b|^\(' "$out/demo.log" | grep -E '^(#|\||[A-Z0-9]|demo:)' || true
  status="$(cat "$out/demo-status" 2> /dev/null || echo 1)"
  if [ "$rc" != 0 ] && [ "$status" = 0 ]; then
    status=1
  fi
  [ "$status" = 3 ] && [ "$attempt" = 1 ] && { echo "run-demo.sh: retrying"; continue; }
  break
done

if [ "$status" = 0 ]; then
  echo "run-demo.sh: image $out/demo.png, table $out/demo-table.md"
  exit 0
fi
echo "run-demo.sh: demo failed (status $status, mpirun rc $rc); see $out/demo.log" >&2
exit 1
