#!/usr/bin/env bash
# Playing a trajectory in ParaView (issue 22, item 3): ATOMS atoms (default 2,000,000) and STEPS
# time steps (default 20) of the alumina generator's dump (written once to
# $OUT_DIR/scale/alumina-ATOMS-STEPS.lammpstrj), played through step by step on NP ranks (default
# 4) in the ParaViz Render View with ParaViz Spheres and in the stock Render View with Point
# Gaussian, one pvbatch run each (scripts/bench_scale.py --paths playback): seconds per step, of
# them the read (read, partition, ghosts) and the render, with the ParaViz view's breakdown.
# Results: $OUT_DIR/playback-NP/ and the table on stdout.
# Usage: scripts/bench-playback.sh [NP]   (OUT_DIR default out/bench)
NP="${1:-4}"
export ATOMS="${ATOMS:-2000000}" STEPS="${STEPS:-20}" PATHS="${PATHS:-playback}"
export DIR_NAME="${DIR_NAME:-playback-$NP}"
exec bash "$(dirname "$0")/bench-scale.sh" "$NP"
