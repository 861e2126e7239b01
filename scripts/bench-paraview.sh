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
# ROUNDS (default 1) repeats the set of views, each round starting at the next view (the views
# interleaved in time, so a load change on the machine hits them alike); every run is a CSV row
# with its round. At the end a table compares the views side by side: medians over the rounds
# of frame and first-image times, and the ratios to IceT and to the stock view per round and
# their medians (measured in the same run: compare ratios, not times, on a busy machine). EXCHANGE (Tree, Swap, Auto) and MASKS=1 set the ParaViz view's exchange;
# WHOLE_PASTE=1 makes the ParaViz view paste and antialias the whole view
# (PasteNonEmptyRectangleOnly off; VIEWS may name ParaVizWhole for that next to ParaViz).
# REPRESENTATION="ParaViz Spheres" draws the plugin's ray-cast spheres instead of Point Gaussian.
# VIEWS (default "ParaViz ZBuffer IceT Stock") the views to run.
# Results: $OUT_DIR/paraview.csv, paraview-table.md, paraview-<view>.png.
# Usage: scripts/bench-paraview.sh [NP]
source "$(dirname "$0")/bench-common.sh"
NP="${1:-4}"
ATOMS="${ATOMS:-64000}"
FRAMES="${FRAMES:-5}"
ROUNDS="${ROUNDS:-1}"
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
echo "view,P,grid,atoms_per_rank,width,height,setup_s,first_image_s,frame_s,frame_s_min,frame_s_max,composite_s,bytes_sent,messages,remote,compositor_used,render_s,capture_s,wait_s,span_s,statistics_s,paste_s,view_frame_s,pixels_read,culled,sync_s,display_s,view_render_s,pixels_pasted,icet_composite_s,round" > "$out"
read -r -a views <<< "${VIEWS:-ParaViz ZBuffer IceT Stock}"
for ((round = 1; round <= ROUNDS; round++)); do
for ((i = 0; i < ${#views[@]}; i++)); do
  label="${views[$(( (i + round - 1) % ${#views[@]} ))]}"
  view="$label" whole=""
  if [ "$label" = ParaVizWhole ]; then view=ParaViz whole="--whole-paste"; fi
  [ "${WHOLE_PASTE:-0}" = 1 ] && [ "$view" != Stock ] && whole="--whole-paste"
  log="$OUT_DIR/paraview-$label.log"
  echo "+ [round $round/$ROUNDS, $(cut -d' ' -f1 /proc/loadavg)] mpirun -np $NP pvbatch" \
    "pv_bench.py --view $view $whole" >&2
  PARAVIZ_PLUGIN_DIR="$PLUGIN_DIR" PARAVIEW_LOG_RENDERING_VERBOSITY=INFO \
    "$PYTHON" "$XVFB_RUN" -- "${MPIEXEC[@]}" -np "$NP" -x PARAVIZ_PLUGIN_DIR \
      -x PARAVIEW_LOG_RENDERING_VERBOSITY -x DISPLAY \
      pvbatch --disable-xdisplay-test "$ROOT/Benchmarks/pv_bench.py" --view "$view" \
      --atoms-per-rank "$ATOMS" --frames "$FRAMES" --image "$OUT_DIR/paraview-$label.png" \
      $( [ "$view" = Stock ] || echo --exchange "$EXCHANGE" $MASKS_ARG $whole ) \
      --representation "$REPRESENTATION" \
      > "$log.out" 2> "$log" || { echo "bench-paraview: $label failed, see $log" >&2; continue; }
  row=$(grep -E "^$view," "$log.out" | tail -1 | sed "s/^$view,/$label,/")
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
  [ -n "$row" ] && echo "$row,$icet,$round" >> "$out"
  echo "$row,$icet,$round"
  rm -f "$log" "$log.out"
done
done
# The side-by-side table (stdout): where each view's frame goes, and the ratios.
"$PYTHON" - "$out" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def num(r, k):
    try:
        return float(r[k])
    except (KeyError, ValueError, TypeError):
        return None
def median(v):
    v = sorted(x for x in v if x is not None)
    if not v:
        return None
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])
cols = ("frame_s", "first_image_s", "sync_s", "render_s", "capture_s", "composite_s",
        "statistics_s", "paste_s", "view_frame_s", "display_s", "view_render_s",
        "pixels_pasted", "icet_composite_s")
views = list(dict.fromkeys(r["view"] for r in rows))
rounds = sorted({int(r["round"]) for r in rows})
at = {(r["view"], int(r["round"])): r for r in rows}
print("\nmedians over %d round(s)" % len(rounds))
print("%-13s " % "view" + " ".join("%13s" % c for c in cols))
for v in views:
    meds = [median([num(at[(v, k)], c) for k in rounds if (v, k) in at]) for c in cols]
    print("%-13s " % v + " ".join("%13s" % ("-" if m is None else "%.4f" % m) for m in meds))
def ratios(a, b, col, invert=False):
    out = []
    for k in rounds:
        x, y = at.get((a, k)), at.get((b, k))
        if x and y and num(x, col) and num(y, col):
            out.append(num(y, col) / num(x, col) if invert else num(x, col) / num(y, col))
    return out
for pv in [v for v in views if v.startswith("ParaViz")]:
    for other in [v for v in views if v in ("IceT", "Stock", "ParaVizWhole") and v != pv]:
        r = ratios(pv, other, "frame_s")
        if r:
            print("%s frame / %s frame: median %.3f, per round %s" %
                  (pv, other, median(r), " ".join("%.3f" % x for x in r)))
    r = ratios(pv, "Stock", "first_image_s", invert=True)
    if r:
        print("Stock first image / %s first image: median %.2fx, per round %s" %
              (pv, median(r), " ".join("%.2f" % x for x in r)))
print("(all views on the same machine, interleaved; times are noise on a busy machine, "
      "compare ratios)")
PY
# Two images are enough for the docs (the plugin's views give the same picture).
rm -f "$OUT_DIR/paraview-ZBuffer.png" "$OUT_DIR/paraview-IceT.png" \
  "$OUT_DIR/paraview-ParaVizWhole.png"
"$PYTHON" "$ROOT/Benchmarks/plot_bench.py" paraview "$OUT_DIR"
