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
# Xvfb picks a free display itself (-displayfd), so parallel runs never collide; -noreset keeps
# it from dropping connections whenever its last client disconnects.
display_file="$(mktemp)"
Xvfb -displayfd 3 -noreset -screen 0 1280x1024x24 -nolisten tcp 3> "$display_file" > /dev/null 2>&1 &
xvfb_pid=$!
cleanup() { kill "$xvfb_pid" 2> /dev/null || true; rm -f "$display_file"; }
trap cleanup EXIT
for _ in $(seq 100); do
  [ -s "$display_file" ] && break
  sleep 0.1
done
[ -s "$display_file" ] || { echo "$(basename "$0"): Xvfb did not start" >&2; exit 2; }
display=":$(head -n 1 "$display_file")"
export DISPLAY="$display"
"$mpiexec" "${flags[@]}" -np "$np" -x DISPLAY pvbatch --disable-xdisplay-test "$@"
