#!/usr/bin/env bash
# Measures the readers' index pass and first read, a previous build against this one in the same
# run (docs/data.md, "Index"): for every FILE and 1, 2 and 4 ranks, MeasureParaVizRead of OLD_BUILD
# then of this build, alternating; prints a Markdown table (times of rank 0, which waits for all,
# bytes summed over ranks, peak memory of the largest rank). Raw output under out/measure-index/.
# Usage: scripts/measure-index.sh OLD_BUILD FILE...      (RANKS="1 2 4" overrides the rank counts;
# BUILDS="old new new-4k" adds this build with PARAVIZ_HUGE_PAGES=0, 4 KiB pages, src/HugePages.h)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
old=$1
shift
out=$root/out/measure-index
mkdir -p "$out"
mpi=(mpirun --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1)
echo "| file | ranks | build | index (s) | first read (s) | index bytes (sum; max rank) | step bytes from file (sum) | rchar (sum) | VmHWM max (MiB) |"
echo "|---|---|---|---|---|---|---|---|---|"
for f in "$@"; do
  for np in ${RANKS:-1 2 4}; do
    for build in ${BUILDS:-old new}; do
      bin=$root/build/bin/MeasureParaVizRead
      [ "$build" = old ] && bin=$old/bin/MeasureParaVizRead
      pages=1
      [ "$build" = new-4k ] && pages=0
      log=$out/$(basename "$f")_np${np}_$build.txt
      PARAVIZ_HUGE_PAGES=$pages "${mpi[@]}" -x PARAVIZ_HUGE_PAGES -np "$np" "$bin" "$f" > "$log" 2>&1
      awk -v file="$(basename "$f")" -v np="$np" -v build="$build" '
        /^rank [0-9]+\// {
          for (i = 1; i <= NF; ++i) {
            if ($i == "index" && $(i+2) == "s,") { if ($2 ~ /^0\//) idx = $(i+1) }
            if ($i == "read" && $(i+2) == "s,") { if ($2 ~ /^0\//) rd = $(i+1) }
            if ($i == "index" && $(i+1) == "bytes") { b = $(i+2) + 0; ib += b; if (b > ibmax) ibmax = b }
            if ($i == "step" && $(i+1) == "bytes") sb += $(i+2)
            if ($i == "rchar") rc += $(i+1)
            if ($i == "VmHWM") { h = $(i+1) + 0; if (h > hwm) hwm = h }
          }
        }
        END { printf "| %s | %d | %s | %s | %s | %.1f MB; %.1f MB | %.1f MB | %.1f MB | %d |\n",
              file, np, build, idx, rd, ib / 1e6, ibmax / 1e6, sb / 1e6, rc / 1e6, hwm }' "$log"
    done
  done
done
