#!/usr/bin/env bash
# Interleaved A/B comparison of two staralgo binaries on the same fixed search workload:
# each round runs A then B (then B then A the next round, to cancel drift) and takes the ratio
# of their iterations per second; prints the median ratio and its range.
# Usage: tools/profile/compare.sh BIN_A BIN_B [ROUNDS] [ITERATIONS]
#   SCENARIO=name (default fightingspirit-mid) and ALGO=spec (default: the planner's default)
#   choose the workload; ALGO_A / ALGO_B give one binary its own spec (an older build may lack
#   a key the newer one needs for the same settings). Both binaries read this checkout's data/.
set -euo pipefail
A=$1; B=$2; ROUNDS=${3:-9}; ITER=${4:-4000}
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
SCEN="$ROOT/data/scenarios/${SCENARIO:-fightingspirit-mid}.json"
SPEC_A=${ALGO_A:-${ALGO:-}}; SPEC_B=${ALGO_B:-${ALGO:-}}
rate() {  # iterations per second of one capped search: rate BIN SPEC
  local args=(); if [[ -n "$2" ]]; then args=(--algo "$2"); fi
  local out; out=$("$1" plan --scenario "$SCEN" "${args[@]}" --budget-ms 0 --iterations "$ITER" --seed 3 --json)
  local it us
  it=$(grep -o '"iterations":[0-9]*' <<<"$out" | head -1 | cut -d: -f2)
  us=$(grep -o '"elapsed_us":[0-9]*' <<<"$out" | head -1 | cut -d: -f2)
  awk -v i="$it" -v u="$us" 'BEGIN { printf "%.3f\n", i / (u / 1e6) }'
}
ratios=()
for ((r = 0; r < ROUNDS; r++)); do
  if ((r % 2 == 0)); then a=$(rate "$A" "$SPEC_A"); b=$(rate "$B" "$SPEC_B"); else b=$(rate "$B" "$SPEC_B"); a=$(rate "$A" "$SPEC_A"); fi
  ratios+=("$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.4f", b / a }')")
  echo "round $r: A $a it/s, B $b it/s, B/A $(tail -n1 <<<"${ratios[-1]}")" >&2
done
printf '%s\n' "${ratios[@]}" | sort -g | awk '{ v[NR] = $1 } END {
  m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
  printf "B/A iterations/s: median %.3f (range %.3f-%.3f, %d interleaved rounds)\n", m, v[1], v[NR], NR }'
