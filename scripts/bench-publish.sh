#!/usr/bin/env bash
# Copy the benchmark results that docs/benchmarks.md shows from OUT_DIR (default out/bench/, where
# scripts/bench-*.sh write) into docs/bench/, and nothing else: every link into bench/ and every
# `docs/bench/...` path the page names (a name with * is matched against OUT_DIR). Run it after
# rerunning a figure, then update the page's numbers and commit docs/bench/.
# --check: copy nothing; exit 1 unless every file the page links or names is in docs/bench/.
# Usage: scripts/bench-publish.sh [--check]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT_DIR="${OUT_DIR:-$ROOT/out/bench}"
PAGE="$ROOT/docs/benchmarks.md"
DOCS="$ROOT/docs/bench"
check=0
[ "${1:-}" = "--check" ] && check=1

# The page's paths relative to docs/bench/: ](bench/X) links and `docs/bench/X` names (not the
# folder itself).
mapfile -t names < <(
  { grep -o -E '\]\(bench/[^)#]*' "$PAGE" | sed 's|^](bench/||'
    grep -o -E 'docs/bench/[A-Za-z0-9_.*/-]*' "$PAGE" | sed 's|^docs/bench/||'; } |
    grep -v -E '(^|/)$' | sort -u)

missing=0
for name in "${names[@]}"; do
  if [ $check = 1 ]; then
    if [[ "$name" == *"*"* ]]; then
      compgen -G "$DOCS/$name" > /dev/null || { echo "missing: docs/bench/$name" >&2; missing=1; }
    elif [ ! -f "$DOCS/$name" ]; then
      echo "missing: docs/bench/$name" >&2
      missing=1
    fi
    continue
  fi
  found=0
  for src in "$OUT_DIR"/$name; do
    [ -f "$src" ] || continue
    rel="${src#"$OUT_DIR"/}"
    mkdir -p "$(dirname "$DOCS/$rel")"
    cp "$src" "$DOCS/$rel"
    echo "docs/bench/$rel"
    found=1
  done
  [ $found = 1 ] || echo "bench-publish: no $OUT_DIR/$name (kept docs/bench's copy)" >&2
done
exit $missing
