#!/usr/bin/env bash
# Runs a pvbatch script on NP ranks with its own Xvfb (ParaView renders through GLX here).
# usage: run_pvbatch.sh NP SCRIPT [script args...]
# Uses PARAVIZ_MPIEXEC / PARAVIZ_MPIEXEC_FLAGS from the environment when set (CTest sets them).
set -euo pipefail
np="$1"
shift
mpiexec="${PARAVIZ_MPIEXEC:-mpirun}"
read -r -a flags <<< "${PARAVIZ_MPIEXEC_FLAGS:---oversubscribe}"
if [ "$(id -u)" = 0 ] && [[ " ${flags[*]} " != *" --allow-run-as-root "* ]]; then
  flags+=(--allow-run-as-root)
fi
# shellcheck source=../../scripts/xvfb.sh
source "$(dirname "$0")/../../scripts/xvfb.sh"
start_private_xvfb || exit 2
"$mpiexec" "${flags[@]}" -np "$np" -x DISPLAY pvbatch --disable-xdisplay-test "$@"
