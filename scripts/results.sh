#!/usr/bin/env bash
# Reproduces the tables of docs/results.md: matches over every bundled mirror scenario.
# Usage: scripts/results.sh BUDGET_MS GAMES [OUT_DIR] [pairings|time|threads]   (needs a release build)
# BIN=path overrides the binary, JOBS the games played at once, SCENARIOS the scenario files.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-5}; N=${2:-100}; OUT=${3:-build/results}
mkdir -p "$OUT"
BIN=${BIN:-./build/release/src/cli/staralgo}
SC=()
for f in ${SCENARIOS:-data/scenarios/*-mirror.json}; do SC+=(--scenario "$f"); done
run() {  # name a b [extra...]; A_MS overrides player A's budget
  local name=$1 a=$2 b=$3; shift 3
  echo "== $name: $a vs $b, $N games, ${A_MS:-$B} ms" >&2
  "$BIN" match "${SC[@]}" --a "$a" --b "$b" --games "$N" --budget-ms "${A_MS:-$B}" --jobs "${JOBS:-2}" --combat-noise 0.1 --travel-noise 0.1 \
    --log "$OUT/$name-${B}ms.jsonl" --json --quiet "$@" > "$OUT/$name-${B}ms.json"
}
case "${4:-pairings}" in
  pairings)
    run mctscd-hold mctscd hold
    run mctscd-attack mctscd attack-nearest
    run mctscd-simret mctscd simulate-retreat
    run mctscd-random mctscd random
    run mctscd-negamax mctscd negamax
    run negamax-hold negamax hold
    run negamax-attack negamax attack-nearest
    run negamax-simret negamax simulate-retreat
    run mctscd-orders mctscd mctscd:actions=orders
    run orders-hold mctscd:actions=orders hold
    ;;
  time)  # strength with time: 4B ms against B ms, and B ms against one iteration per call
    run mctscd-1it mctscd mctscd --budget-ms-b 0 --iterations-b 1
    A_MS=$((4 * B)) run mctscd4x-mctscd mctscd mctscd --budget-ms-b "$B"
    ;;
  threads)  # run with JOBS=1: a 2-thread planner needs both cores
    run mctscd2-mctscd1 mctscd:threads=2 mctscd:threads=1
    run mctscd2-mctscd1-double mctscd:threads=2 mctscd:threads=1 --budget-ms-b $((2 * B))
    ;;
esac
# One line per match: name, games, A wins, B wins, draws, score A, 95 % interval.
for f in "$OUT"/*-"${B}"ms.json; do
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(sys.argv[1].split('/')[-1][:-5], d['games'], d['a_wins'], d['b_wins'], d['draws'], round(d['score_a'], 3), [round(x, 3) for x in d['ci95']], round(d['a_iterations_per_call']))" "$f"
done
