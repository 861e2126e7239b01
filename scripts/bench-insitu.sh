#!/usr/bin/env bash
# ParaViz in situ against LAMMPS's own `dump image`, same run: InSitu/examples/in.melt with N^3
# fcc cells (4 N^3 atoms; default N=63: 1,000,188 atoms), STEPS steps (default 80), an output every
# EVERY steps (default 10: 9 outputs), SIZE=WxH (default 1024x768) on NP ranks (default 4). Three
# runs of the same input, one after the other:
#   none      lmp, no image (the simulation alone: thermo output only)
#   dumpimage lmp with `dump image` every EVERY steps at SIZE (LAMMPS renders and merges)
#   paraviz   paraviz-lammps with InSitu/scripts/paraviz_atoms.py every EVERY steps at SIZE
# Each under /usr/bin/time (peak memory of every rank). Results: $OUT_DIR/insitu-N/ (logs, the
# images, paraviz-lammps's per-output timings and the view's frame statistics) and the table
# $OUT_DIR/insitu-N/table.md (scripts/insitu_table.py).
# Usage: scripts/bench-insitu.sh [NP]      (OUT_DIR default out/bench)
source "$(dirname "$0")/bench-common.sh"
NP="${1:-4}"
N="${N:-63}"
STEPS="${STEPS:-80}"
EVERY="${EVERY:-10}"
SIZE="${SIZE:-1024x768}"
DRIVER="$BUILD_DIR/bin/paraviz-lammps"
PLUGIN_DIR="${PARAVIZ_PLUGIN_DIR:-$BUILD_DIR/lib/paraview-5.11/plugins/ParaViz}"
INPUT="$ROOT/InSitu/examples/in.melt"
if [ ! -x "$DRIVER" ]; then
  echo "bench-insitu: no $DRIVER (install liblammps-dev and rebuild)" >&2
  exit 2
fi
dir="$OUT_DIR/insitu-$N"
rm -rf "$dir"
mkdir -p "$dir"
machine_note > "$dir/machine.note"
start_xvfb
width="${SIZE%x*}"
height="${SIZE#*x}"
vars=(-var n "$N" -var steps "$STEPS" -var every "$EVERY" -var size "$width")
if [ "$height" != 768 ]; then
  echo "bench-insitu: in.melt's dump image is 768 pixels high; SIZE must be Wx768" >&2
  exit 2
fi
timed() { /usr/bin/time -f "peak_rss_kb %M" "$@"; }
export -f timed 2>/dev/null || true
for run in none dumpimage paraviz; do
  mkdir -p "$dir/$run"
  echo "+ $run: N=$N (4 N^3 atoms), $STEPS steps, every $EVERY, $SIZE, $NP ranks" >&2
  case "$run" in
    none)
      (cd "$dir/$run" && "${MPIEXEC[@]}" -np "$NP" /usr/bin/time -f "peak_rss_kb %M" \
        lmp -in "$INPUT" "${vars[@]}" -var image no -log log.lammps > run.log 2>&1) ;;
    dumpimage)
      (cd "$dir/$run" && "${MPIEXEC[@]}" -np "$NP" /usr/bin/time -f "peak_rss_kb %M" \
        lmp -in "$INPUT" "${vars[@]}" -var image yes -log log.lammps > run.log 2>&1) ;;
    paraviz)
      (cd "$dir/$run" && PYTHONPATH="$PLUGIN_DIR" PARAVIZ_IMAGE_SIZE="$SIZE" \
        PARAVIZ_INSITU_TIMINGS=timings.csv "${MPIEXEC[@]}" -np "$NP" -x DISPLAY -x PYTHONPATH \
        -x PARAVIZ_IMAGE_SIZE -x PARAVIZ_INSITU_TIMINGS /usr/bin/time -f "peak_rss_kb %M" \
        "$DRIVER" -in "$INPUT" -catalyst "$ROOT/InSitu/scripts/paraviz_atoms.py" \
        -every "$EVERY" "${vars[@]}" -log log.lammps > run.log 2>&1) ;;
  esac
done
"$PYTHON" "$ROOT/scripts/insitu_table.py" "$dir" "$NP" "$SIZE" "$EVERY" | tee "$dir/table.md"
