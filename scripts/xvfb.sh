# Sourced by the scripts that run pvbatch (ParaView renders through GLX only here).
#
# start_private_xvfb [LOG]: starts an Xvfb of its own that picks a free display itself
# (-displayfd, so parallel runs never collide; -noreset, or it would drop connections whenever
# its last client left), exports DISPLAY and kills it when the calling script exits. Its output
# goes to LOG (default /dev/null). Returns 2, saying so, when it did not start within 10 s.
start_private_xvfb() {
  local log="${1:-/dev/null}"
  XVFB_DISPLAY_FILE="$(mktemp)"
  Xvfb -displayfd 3 -noreset -screen 0 1280x1024x24 -nolisten tcp 3> "$XVFB_DISPLAY_FILE" \
    > "$log" 2>&1 &
  XVFB_PID=$!
  trap 'kill "$XVFB_PID" 2> /dev/null || true; rm -f "$XVFB_DISPLAY_FILE"' EXIT
  for _ in $(seq 100); do
    [ -s "$XVFB_DISPLAY_FILE" ] && break
    sleep 0.1
  done
  [ -s "$XVFB_DISPLAY_FILE" ] || { echo "$(basename "$0"): Xvfb did not start" >&2; return 2; }
  export DISPLAY=":$(head -n 1 "$XVFB_DISPLAY_FILE")"
}
