#!/usr/bin/env bash
# Installs every Debian 12 package ParaViz needs to build, test, run the demo and make the docs.
# Idempotent; run as root (or with sudo). Nothing is downloaded from anywhere but apt.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake pkg-config git
  # ParaView 5.11 with its VTK, IceT and MPI support, and Python
  paraview paraview-dev python3-paraview
  # paraview-dev's CMake config looks for these but the package does not depend on them
  libglew-dev libdouble-conversion-dev liblz4-dev liblzma-dev libexpat1-dev libfreetype-dev
  libgl2ps-dev libjpeg-dev libpng-dev libtiff-dev libxml2-dev libtheora-dev zlib1g-dev
  libutfcpp-dev libx11-dev libgl-dev libeigen3-dev
  # MPI, the headless renderer, tests
  libopenmpi-dev openmpi-bin libosmesa6-dev googletest libgtest-dev
  # one C++ style, checked by the test paraviz_clang_format
  clang-format
  # in situ: LAMMPS as a library (paraviz-lammps) and its potentials
  lammps liblammps-dev lammps-data
  # headless X server for pvbatch/pvserver/paraview (Debian's ParaView renders through GLX)
  xvfb xauth
  # plots for docs/benchmarks.md
  python3-matplotlib python3-numpy
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
