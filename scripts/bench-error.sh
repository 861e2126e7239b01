#!/usr/bin/env bash
# Error against run time: the same runs with spheres inside their boxes and with spheres
# straddling box faces (radii 0.45/0.40 lattice spacings, faces on lattice planes), P = 8 and 16,
# 64,000 atoms per rank, 1024x768, 5 frames; every compositor's image compared with a serial
# render of all atoms. Results: $OUT_DIR/error.csv, error-frames.csv, error.png.
# Usage: scripts/bench-error.sh [P ...]
source "$(dirname "$0")/bench-common.sh"
PS=("$@"); [ ${#PS[@]} -gt 0 ] || PS=(8 16)
FRAMES="${FRAMES:-5}"
ATOMS="${ATOMS:-64000}"
machine_note > "$OUT_DIR/error.note"
rm -f "$OUT_DIR/error.csv"
echo "scene,compositor,P,grid,atoms_per_rank,width,height,render_s,integration_s,bytes_sent_max,bytes_sent_total,bytes_recv_max,messages,pixels_merged,err_fraction,err_max,psnr" \
  > "$OUT_DIR/error.csv"
frames=()
for p in "${PS[@]}"; do
  for scene in inbox straddle; do
    flag=(); [ $scene = straddle ] && flag=(--straddle)
    run_bench "$p" --atoms-per-rank "$ATOMS" --frames "$FRAMES" --repeat "${REPEAT:-3}" "${flag[@]}" \
      --csv "$OUT_DIR/error-$scene-$p.csv" --frame-csv "$OUT_DIR/error-frames-$scene-$p.csv" \
      --images "$OUT_DIR/error-$scene-$p"
    tail -n +2 "$OUT_DIR/error-$scene-$p.csv" | sed "s/^/$scene,/" >> "$OUT_DIR/error.csv"
    rm -f "$OUT_DIR/error-$scene-$p.csv"
    frames+=("$OUT_DIR/error-frames-$scene-$p.csv")
  done
done
{ head -1 "${frames[0]}" | sed 's/^/scene,/'
  for f in "${frames[@]}"; do
    scene=$(basename "$f" | sed -E 's/error-frames-([a-z]+)-.*/\1/')
    tail -n +2 "$f" | sed "s/^/$scene,/"
  done; } > "$OUT_DIR/error-frames.csv"
rm -f "${frames[@]}"
# Keep the straddling reference and ParaViz image of the largest P (plot_bench.py draws their
# difference); the in-box images equal the reference and IceT-depth/ZBuffer always do.
last="${PS[-1]}"
for f in "$OUT_DIR"/error-inbox-*.png "$OUT_DIR"/error-straddle-*.png; do
  case "$(basename "$f")" in
    "error-straddle-$last-reference.png"|"error-straddle-$last-ParaViz.png") ;;
    *) rm -f "$f" ;;
  esac
done
"$PYTHON" "$ROOT/Benchmarks/plot_bench.py" error "$OUT_DIR"
