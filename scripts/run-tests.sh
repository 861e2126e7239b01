#!/usr/bin/env bash
# The README's test command: installs dependencies, builds, and runs every test with CTest
# (unit tests, MPI tests at explicit rank counts, pvbatch/pvserver/GUI tests under Xvfb).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh"
# OpenMPI refuses root and oversubscription unless told; CI runs as root on 2 cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
if [ "$#" -eq 0 ]; then
  # The VTK-free core alone, as a simulation code that embeds it builds it (MPI, zlib and
  # GoogleTest; no ParaView, no OSMesa): its unit tests (the MPI ones run in the full build).
  cmake -S "$root" -B "$build/core-only" -DPARAVIZ_CORE_ONLY=ON -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build/core-only" -j"$(nproc)"
  (cd "$build/core-only" && ctest --output-on-failure --timeout 300 -j2 -E "_np[0-9]")
fi
cd "$build"
# MPI tests oversubscribe the cores; run two tests at a time at most.
ctest --output-on-failure --timeout 900 -j2 "$@"
