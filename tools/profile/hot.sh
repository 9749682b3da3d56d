#!/usr/bin/env bash
# Records a profile of one capped MCTSCD (or --algo negamax) search on the mid-size scenario
# and prints the hottest functions: perf when the kernel allows it, else callgrind.
# Usage: tools/profile/hot.sh [extra 'staralgo plan' arguments]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
cmake --preset release >/dev/null
cmake --build --preset release --target staralgo -j2
BIN=build/release/src/cli/staralgo
ARGS=(plan --scenario data/scenarios/fightingspirit-mid.json --budget-ms 0 --iterations 4000 "$@")
OUT=build/profile
mkdir -p "$OUT"
if command -v perf >/dev/null && perf record -q -g -o "$OUT/perf.data" "$BIN" "${ARGS[@]}" >/dev/null 2>&1; then
  perf report -i "$OUT/perf.data" --no-children --stdio 2>/dev/null | grep -E '^ +[0-9.]+%' | head -25
elif command -v valgrind >/dev/null; then
  valgrind --tool=callgrind --callgrind-out-file="$OUT/callgrind.out" "$BIN" "${ARGS[@]}" >/dev/null
  callgrind_annotate "$OUT/callgrind.out" 2>/dev/null | head -40
else
  echo "hot.sh: neither perf nor valgrind is installed (apt-get install linux-perf valgrind)" >&2
  exit 1
fi
