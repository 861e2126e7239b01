#!/usr/bin/env bash
# A large MD system in ParaView (issue 22): the ParaViz Render View with ParaViz Spheres against
# the stock Render View with Point Gaussian, same reader output, one pvbatch run per view on NP
# ranks (default 4) at SIZE (default 1024x768), FRAMES frames per camera path (default 12):
# time to the first image, the orbit, a zoom into one box, a view from inside, and the peak
# memory of every rank (scripts/bench_scale.py). DATA is the dump (default: the alumina
# generator's ATOMS atoms, default 16,777,216, written once to $OUT_DIR/scale/ if missing).
# PATHS may add sweep (the zoom's eye through narrowing view angles; scripts/plot_sweep.py plots
# it). VIEWS (default "paraviz stock"; paraviz-noskip: the ParaViz view with SkipHiddenBoxes off;
# paraviz-ahead, paraviz-noahead: the ParaViz view with the reader's ReadAhead On, Off) and their
# order; PATHS (default orbit,zoom,inside; add playback to play every time step of DATA, see
# scripts/bench-playback.sh); MPI_BIND (scripts/bench-common.sh) Open MPI's --bind-to; STEPS
# (default 1) the time steps of a generated dump. Results: $OUT_DIR/$DIR_NAME/ (default scale-NP: one JSON and an image per
# path and view, machine.note) and the table on stdout (and in table.md).
# Usage: scripts/bench-scale.sh [NP]      (OUT_DIR default out/bench)
source "$(dirname "$0")/bench-common.sh"
NP="${1:-4}"
ATOMS="${ATOMS:-16777216}"
STEPS="${STEPS:-1}"
DATA="${DATA:-$OUT_DIR/scale/alumina-$ATOMS-$STEPS.lammpstrj}"
if [ ! -f "$DATA" ]; then
  mkdir -p "$(dirname "$DATA")"
  echo "bench-scale: writing $DATA ($ATOMS atoms, $STEPS time steps)" >&2
  "$PYTHON" "$ROOT/Data/generate_alumina.py" --atoms "$ATOMS" --grains 512 --timesteps "$STEPS" \
    --out "$DATA" >&2
fi
dir="$OUT_DIR/${DIR_NAME:-scale-$NP}"
# TABLE_ONLY=1: no runs, only the table again from the JSONs already in $dir.
if [ "${TABLE_ONLY:-0}" != 1 ]; then
  rm -rf "$dir"
  mkdir -p "$dir"
  machine_note > "$dir/machine.note"
  echo "# $DATA: $(stat -c %s "$DATA") bytes; MPI_BIND=${MPI_BIND:-}" >> "$dir/machine.note"
  start_xvfb
  export PARAVIZ_PLUGIN_DIR="${PARAVIZ_PLUGIN_DIR:-$BUILD_DIR/lib/paraview-5.11/plugins/ParaViz}"
  read -r -a views <<< "${VIEWS:-paraviz stock}"
  for view in "${views[@]}"; do
    echo "+ mpirun -np $NP pvbatch bench_scale.py --view $view" >&2
    "${MPIEXEC[@]}" -x PARAVIZ_PLUGIN_DIR -x DISPLAY -np "$NP" pvbatch --disable-xdisplay-test \
      "$ROOT/scripts/bench_scale.py" --data "$DATA" --view "$view" --out "$dir" \
      --frames "${FRAMES:-12}" --size "${SIZE:-1024x768}" --paths "${PATHS:-orbit,zoom,inside}" \
      2> "$dir/$view.log" | tee -a "$dir/run.log"
  done
fi
"$PYTHON" - "$dir" <<'PY' | tee "$dir/table.md"
import json, os, sys
d = sys.argv[1]
runs = {}
for v in ("paraviz", "paraviz-noskip", "paraviz-ahead", "paraviz-noahead", "stock"):
    p = os.path.join(d, v + ".json")
    if os.path.exists(p):
        runs[v] = json.load(open(p))
def cell(v, get):
    try:
        return get(runs[v])
    except (KeyError, TypeError):
        return None
rows = [("first image (s)", lambda r: r["first_image_s"])]
present = lambda p: any(p in r for r in runs.values())
for path in ("orbit", "zoom", "inside"):
    if present(path):
        rows.append(("%s: median frame (s)" % path, lambda r, p=path: r[p]["frame_s"]))
        rows.append(("%s: frames per second" % path, lambda r, p=path: r[p]["fps"]))
if present("playback"):
    for key, label in (("step_s", "median step"), ("read_s", "of it the read"),
                       ("update_render_s", "of it the render"),
                       ("parse_s", "the root's parse (read-ahead: during the render before)"),
                       ("ahead_wait_s", "the root's wait for the read-ahead")):
        rows.append(("playback: %s (s)" % label, lambda r, k=key: r["playback"][k]))
rows.append(("peak memory, largest rank (MiB)", lambda r: max(r["peak_memory_mib"])))
rows.append(("peak memory, all ranks (MiB)", lambda r: sum(r["peak_memory_mib"])))
cols = [v for v in ("paraviz", "paraviz-noskip", "paraviz-ahead", "paraviz-noahead", "stock")
        if v in runs]
names = {"paraviz": "ParaViz view, ParaViz Spheres", "paraviz-noskip": "same, SkipHiddenBoxes off",
         "paraviz-ahead": "same, ReadAhead On", "paraviz-noahead": "same, ReadAhead Off",
         "stock": "stock view, Point Gaussian"}
ratios = [(a, b) for a, b in (("paraviz", "stock"), ("paraviz", "paraviz-noskip"),
                              ("paraviz", "paraviz-ahead"), ("paraviz", "paraviz-noahead"))
          if a in runs and b in runs]
if not ratios:
    ratios = [("paraviz", "stock")]
print("| | " + " | ".join(names[v] for v in cols) + " | "
      + " | ".join("%s / %s" % (a, b) for a, b in ratios) + " |")
print("|---|" + "---|" * (len(cols) + len(ratios)))
f = lambda x: "NA" if x is None else ("%.3g" % x if x < 100 else "%.0f" % x)
for label, get in rows:
    values = [cell(v, get) for v in cols]
    rs = []
    for a, b in ratios:
        x, y = cell(a, get), cell(b, get)
        rs.append("NA" if x is None or y is None or not y else "%.3f" % (x / y))
    print("| %s | " % label + " | ".join(f(x) for x in values) + " | " + " | ".join(rs) + " |")
sweeps = [v for v in ("paraviz", "paraviz-noskip", "stock") if "sweep" in runs.get(v, {})]
if sweeps:
    print()
    print("Sweep (the zoom's eye, narrowing view angle): the frame and the ranks that drew nothing "
          "(skipped = culled + hidden, of %d ranks):" % runs[sweeps[0]].get("ranks", 0))
    print()
    print("| view angle | " + " | ".join("%s: frame (s) | %s: skipped (culled + hidden)" % (v, v)
                                        for v in sweeps) + " |")
    print("|---|" + "---|---|" * len(sweeps))
    for i, row in enumerate(runs[sweeps[0]]["sweep"]):
        cells = []
        for v in sweeps:
            r = runs[v]["sweep"][i]
            skipped = "NA" if r.get("render_skipped") is None else "%d (%s + %s)" % (
                r["render_skipped"], r.get("culled"), r.get("hidden"))
            cells.append("%.3f | %s" % (r["frame_s"], skipped))
        print("| %.1f | " % row["angle"] + " | ".join(cells) + " |")
for v in ("paraviz", "paraviz-noskip", "paraviz-ahead", "paraviz-noahead"):
    if v not in runs:
        continue
    print()
    print("%s, medians of the frame statistics (s; culled: ranks with nothing in view; hidden: "
          "ranks the nearer ranks hid; render_skipped: both):" % names[v])
    print()
    keys = ("render_s", "render_mean_s", "capture_s", "composite_s", "paste_s", "view_render_s",
            "culled", "hidden", "render_skipped", "spheres_drawn")
    print("| path | " + " | ".join(keys) + " |")
    print("|---|" + "---|" * len(keys))
    for path in ("orbit", "zoom", "inside", "playback"):
        if path not in runs[v]:
            continue
        r = runs[v][path]
        print("| %s | " % path + " | ".join("%.3g" % r[k] if k in r else "NA" for k in keys) + " |")
PY
