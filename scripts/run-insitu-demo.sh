#!/usr/bin/env bash
# ParaViz in situ demo: a running LAMMPS simulation (InSitu/examples/in.melt, a two-type
# Lennard-Jones melt of 32,000 atoms) rendered by ParaViz every 50 steps on 4 ranks through
# Catalyst, on the simulation's own decomposition (paraviz-lammps with the shipped script
# InSitu/scripts/paraviz_atoms.py). Writes out/insitu/images/atoms_STEP.png, the view's frame
# statistics (images/frames.csv), paraviz-lammps's per-output timings (timings.csv) and LAMMPS's
# log.
#
# usage: scripts/run-insitu-demo.sh [--np N] [--n CELLS] [--steps S] [--every E]
#                                   [--build-dir DIR] [--out-dir DIR]
#   --n CELLS   fcc cells per edge (4 CELLS^3 atoms; default 20)
#   --build-dir use the build in DIR (default: install the Debian packages if missing and build
#               into build/ with scripts/build.sh first)
# Starts its own Xvfb (this ParaView renders through GLX) unless DISPLAY is set.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
np=4
n=20
steps=200
every=50
build="$root/build"
build_given=0
out="$root/out/insitu"
while [ $# -gt 0 ]; do
  case "$1" in
    --np) np="$2"; shift 2 ;;
    --n) n="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --every) every="$2"; shift 2 ;;
    --build-dir) build="$(cd "$2" && pwd)"; build_given=1; shift 2 ;;
    --out-dir) mkdir -p "$2"; out="$(cd "$2" && pwd)"; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "run-insitu-demo.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
if [ "$build_given" = 0 ]; then
  bash "$root/scripts/build.sh"
fi
driver="$build/bin/paraviz-lammps"
if [ ! -x "$driver" ]; then
  echo "run-insitu-demo.sh: $driver was not built (is liblammps-dev installed?)" >&2
  exit 2
fi
mkdir -p "$out"
if [ -z "${DISPLAY:-}" ]; then
  display=$((300 + $$ % 200))
  Xvfb ":$display" -noreset -screen 0 1280x1024x24 >/dev/null 2>&1 &
  xvfb=$!
  trap 'kill $xvfb 2>/dev/null || true' EXIT
  export DISPLAY=":$display"
  sleep 1
fi
mpi=(mpirun --oversubscribe)
if [ "$(id -u)" = 0 ]; then mpi+=(--allow-run-as-root); fi
export PYTHONPATH="$build/lib/paraview-5.11/plugins/ParaViz${PYTHONPATH:+:$PYTHONPATH}"
export PARAVIZ_INSITU_TIMINGS="$out/timings.csv" LP_NUM_THREADS=1
cd "$out"
rm -rf images
echo "+ mpirun -np $np paraviz-lammps -in InSitu/examples/in.melt -catalyst" \
  "InSitu/scripts/paraviz_atoms.py -every $every -var n $n -var steps $steps"
"${mpi[@]}" -np "$np" -x DISPLAY -x PYTHONPATH -x PARAVIZ_INSITU_TIMINGS -x LP_NUM_THREADS \
  "$driver" -in "$root/InSitu/examples/in.melt" -catalyst "$root/InSitu/scripts/paraviz_atoms.py" \
  -every "$every" -var n "$n" -var steps "$steps" -var every "$every" -log log.lammps \
  -screen none
echo "insitu demo: $(ls images/atoms_*.png | wc -l) images in $out/images; frame statistics" \
  "in images/frames.csv, per-output timings in timings.csv"
