#!/usr/bin/env bash
# The README's test command: installs dependencies, builds, and runs every test with CTest
# (unit tests, MPI tests at explicit rank counts, pvbatch/pvserver/GUI tests under Xvfb).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh"
cd "$build"
# OpenMPI refuses root and oversubscription unless told; CI runs as root on 2 cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# MPI tests oversubscribe the cores; run two tests at a time at most.
ctest --output-on-failure --timeout 900 -j2 "$@"
