#!/usr/bin/env bash
# ParaView-level comparison (pvbatch): the same partitioned MD-like scene (Benchmarks/pv_bench.py)
# in the plugin's "ParaViz Render View" with Compositor = ParaViz, ZBuffer, IceT, and in the
# stock Render View with Point Gaussian spheres (ParaView then redistributes the points with a
# k-d tree first). One pvbatch run per view on NP ranks (default 4), each under its own Xvfb;
# IceT's per-frame ICET_COMPOSITE_TIME is read from ParaView's rendering log
# (PARAVIEW_LOG_RENDERING_VERBOSITY=INFO). Needs the plugin built (PARAVIZ_BUILD_PLUGIN=ON).
# The plugin's views also report where their frame goes (render_s, capture_s, wait_s, span_s,
# composite_s, statistics_s, paste_s, view_frame_s, sync_s, display_s, view_render_s: medians of
# the statistics, docs/plugin.md).
# At the end a table compares the views side by side: frame and first-image times and their
# ratios to IceT and to the stock view (measured in the same run: compare ratios, not times,
# on a busy machine). EXCHANGE (Tree, Swap, Auto) and MASKS=1 set the ParaViz view's exchange;
# REPRESENTATION="ParaViz Spheres" draws the plugin's ray-cast spheres instead of Point Gaussian.
# VIEWS (default "ParaViz ZBuffer IceT Stock") the views to run.
# Results: $OUT_DIR/paraview.csv, paraview-table.md, paraview-<view>.png.
# Usage: scripts/bench-paraview.sh [NP]
source "$(dirname "$0")/bench-common.sh"
NP="${1:-4}"
ATOMS="${ATOMS:-64000}"
FRAMES="${FRAMES:-5}"
EXCHANGE="${EXCHANGE:-Tree}"
REPRESENTATION="${REPRESENTATION:-Point Gaussian}"  # or "ParaViz Spheres" (every view)
MASKS_ARG=""
[ "${MASKS:-0}" = 1 ] && MASKS_ARG="--masks"
PLUGIN_DIR="${PARAVIZ_PLUGIN_DIR:-$BUILD_DIR/lib/paraview-5.11/plugins/ParaViz}"
if [ ! -f "$PLUGIN_DIR/ParaViz.so" ]; then
  echo "bench-paraview: no ParaViz.so in $PLUGIN_DIR (build with PARAVIZ_BUILD_PLUGIN=ON)" >&2
  exit 2
fi
XVFB_RUN="$ROOT/Testing/Python/xvfb_run.py"
machine_note > "$OUT_DIR/paraview.note"
out="$OUT_DIR/paraview.csv"
echo "view,P,grid,atoms_per_rank,width,height,setup_s,first_image_s,frame_s,frame_s_min,frame_s_max,composite_s,bytes_sent,messages,remote,compositor_used,render_s,capture_s,wait_s,span_s,statistics_s,paste_s,view_frame_s,pixels_read,culled,sync_s,display_s,view_render_s,icet_composite_s" > "$out"
for view in ${VIEWS:-ParaViz ZBuffer IceT Stock}; do
  log="$OUT_DIR/paraview-$view.log"
  echo "+ mpirun -np $NP pvbatch pv_bench.py --view $view" >&2
  PARAVIZ_PLUGIN_DIR="$PLUGIN_DIR" PARAVIEW_LOG_RENDERING_VERBOSITY=INFO \
    "$PYTHON" "$XVFB_RUN" -- "${MPIEXEC[@]}" -np "$NP" -x PARAVIZ_PLUGIN_DIR \
      -x PARAVIEW_LOG_RENDERING_VERBOSITY -x DISPLAY \
      pvbatch --disable-xdisplay-test "$ROOT/Benchmarks/pv_bench.py" --view "$view" \
      --atoms-per-rank "$ATOMS" --frames "$FRAMES" --image "$OUT_DIR/paraview-$view.png" \
      $( [ "$view" = Stock ] || echo --exchange "$EXCHANGE" $MASKS_ARG ) \
      --representation "$REPRESENTATION" \
      > "$log.out" 2> "$log" || { echo "bench-paraview: $view failed, see $log" >&2; continue; }
  row=$(grep -E "^$view," "$log.out" | tail -1)
  # Median of the ICET_COMPOSITE_TIME lines logged between the frame markers (all ranks).
  icet=$("$PYTHON" - "$log" <<'PY'
import re, sys
lines = open(sys.argv[1], errors="replace").read().splitlines()
on, vals = False, []
for l in lines:
    if "PVBENCH-FRAMES-BEGIN" in l: on = True
    elif "PVBENCH-FRAMES-END" in l: on = False
    elif on:
        m = re.search(r"ICET_COMPOSITE_TIME: ([0-9.eE+-]+)", l)
        if m: vals.append(float(m.group(1)))
vals.sort()
print("NA" if not vals else "%.6g" % (vals[len(vals)//2] if len(vals) % 2 else 0.5*(vals[len(vals)//2-1]+vals[len(vals)//2])))
PY
)
  [ -n "$row" ] && echo "$row,$icet" >> "$out"
  echo "$row,$icet"
  rm -f "$log" "$log.out"
done
# The side-by-side table (stdout): where each view's frame goes, and the ratios.
"$PYTHON" - "$out" <<'PY'
import csv, sys
rows = {r["view"]: r for r in csv.DictReader(open(sys.argv[1]))}
def num(r, k):
    try:
        return float(r[k])
    except (KeyError, ValueError, TypeError):
        return None
cols = ("frame_s", "first_image_s", "sync_s", "render_s", "capture_s", "composite_s",
        "statistics_s", "paste_s", "view_frame_s", "display_s", "view_render_s",
        "icet_composite_s")
print("\n%-8s " % "view" + " ".join("%13s" % c for c in cols))
for v, r in rows.items():
    print("%-8s " % v + " ".join("%13s" % ("-" if num(r, c) is None else "%.4f" % num(r, c))
                                for c in cols))
pv = rows.get("ParaViz")
for other in ("IceT", "Stock"):
    o = rows.get(other)
    if pv and o and num(pv, "frame_s") and num(o, "frame_s"):
        print("ParaViz frame / %s frame: %.3f" % (other, num(pv, "frame_s") / num(o, "frame_s")))
st = rows.get("Stock")
if pv and st and num(pv, "first_image_s") and num(st, "first_image_s"):
    print("Stock first image / ParaViz first image: %.2fx" %
          (num(st, "first_image_s") / num(pv, "first_image_s")))
print("(one run, all views on the same machine; times are noise on a busy machine, compare ratios)")
PY
# Two images are enough for the docs (the plugin's views give the same picture).
rm -f "$OUT_DIR/paraview-ZBuffer.png" "$OUT_DIR/paraview-IceT.png"
"$PYTHON" "$ROOT/Benchmarks/plot_bench.py" paraview "$OUT_DIR"
