#!/usr/bin/env bash
# Installs the Debian packages (if missing), configures and builds ParaViz into build/.
# Usage: scripts/build.sh [extra cmake args...]      (BUILD_DIR overrides build/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build" -j"$(nproc)"
