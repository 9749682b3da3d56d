#!/usr/bin/env bash
# Reproduces the tables of docs/results.md: arena matches over every bundled scenario.
# Usage: scripts/results.sh BUDGET_MS GAMES [OUT_DIR] [pairings|threads]   (needs a release build)
# BIN=path overrides the binary, JOBS the games played at once, SCENARIOS the scenario files.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-5}; N=${2:-100}; OUT=${3:-build/results}
mkdir -p "$OUT"
BIN=${BIN:-./build/release/src/cli/staralgo}
SC=()
for f in ${SCENARIOS:-data/scenarios/*-mirror.json}; do SC+=(--scenario "$f"); done
run() {  # name a b [extra...]
  local name=$1 a=$2 b=$3; shift 3
  echo "== $name: $a vs $b, $N games, ${B} ms" >&2
  "$BIN" arena "${SC[@]}" --a "$a" --b "$b" --games "$N" --budget-ms "${A_MS:-$B}" --jobs "${JOBS:-2}" --combat-noise 0.1 --travel-noise 0.1 \
    --log "$OUT/$name-${B}ms.jsonl" --json "$@" | tee "$OUT/$name-${B}ms.json"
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
    ;;
  time)  # strength with time: 4B ms against B ms, and B ms against one iteration per call
    A_MS=$((4 * B)) run mctscd4x-mctscd mctscd mctscd --budget-ms-b "$B"
    run mctscd-mctscd1it mctscd mctscd --budget-ms-b 0 --iterations-b 1
    ;;
  threads)  # run with JOBS=1: a 2-thread planner needs both cores
    run mctscd2-mctscd1 mctscd:threads=2 mctscd:threads=1
    run mctscd2-mctscd1-double mctscd:threads=2 mctscd:threads=1 --budget-ms-b $((2 * B))
    ;;
esac
