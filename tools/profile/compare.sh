#!/usr/bin/env bash
# Interleaved A/B comparison of two staralgo binaries on the same fixed search workload:
# each round runs A then B (then B then A the next round, to cancel drift) and takes the ratio
# of their iterations per second; prints the median ratio and its range.
# Usage: tools/profile/compare.sh BIN_A BIN_B [ROUNDS] [ITERATIONS]
#   SCENARIO=name (default fightingspirit-mid) and ALGO=spec (default: the planner's default)
#   choose the workload; both binaries read this checkout's data/.
set -euo pipefail
A=$1; B=$2; ROUNDS=${3:-9}; ITER=${4:-4000}
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
SCEN="$ROOT/data/scenarios/${SCENARIO:-fightingspirit-mid}.json"
ALGO_ARGS=()
if [[ -n "${ALGO:-}" ]]; then ALGO_ARGS=(--algo "$ALGO"); fi
rate() {  # iterations per second of one capped search
  local out; out=$("$1" plan --scenario "$SCEN" "${ALGO_ARGS[@]}" --budget-ms 0 --iterations "$ITER" --seed 3 --json)
  local it us
  it=$(grep -o '"iterations":[0-9]*' <<<"$out" | head -1 | cut -d: -f2)
  us=$(grep -o '"elapsed_us":[0-9]*' <<<"$out" | head -1 | cut -d: -f2)
  awk -v i="$it" -v u="$us" 'BEGIN { printf "%.3f\n", i / (u / 1e6) }'
}
ratios=()
for ((r = 0; r < ROUNDS; r++)); do
  if ((r % 2 == 0)); then a=$(rate "$A"); b=$(rate "$B"); else b=$(rate "$B"); a=$(rate "$A"); fi
  ratios+=("$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.4f", b / a }')")
  echo "round $r: A $a it/s, B $b it/s, B/A $(tail -n1 <<<"${ratios[-1]}")" >&2
done
printf '%s\n' "${ratios[@]}" | sort -g | awk '{ v[NR] = $1 } END {
  m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
  printf "B/A iterations/s: median %.3f (range %.3f-%.3f, %d interleaved rounds)\n", m, v[1], v[NR], NR }'
