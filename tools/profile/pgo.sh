#!/usr/bin/env bash
# Profile-guided optimisation end to end (GCC):
#  1. build an instrumented CLI (-fprofile-generate) in build/pgo,
#  2. run the training workload (the behaviour-signature problems and capped searches),
#  3. rebuild the same tree with -fprofile-use (STARALGO_PGO=use: the CMake option that builds
#     with a collected profile),
#  4. compare PGO against the plain release build, iterations/s, interleaved.
# Usage: tools/profile/pgo.sh [ROUNDS]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
BUILD=build/pgo
PROFILES="$ROOT/$BUILD/pgo-data"
cmake --preset release >/dev/null
cmake --build --preset release --target staralgo -j2
rm -rf "$PROFILES"
cmake --preset release -B "$BUILD" -DSTARALGO_PGO=generate -DSTARALGO_PGO_DIR="$PROFILES" \
  -DSTARALGO_BUILD_TESTS=OFF -DSTARALGO_BUILD_BENCH=OFF >/dev/null
cmake --build "$BUILD" --target staralgo -j2
echo "pgo: training" >&2
"$BUILD/src/cli/staralgo" bench --data "$ROOT/data" >/dev/null
for s in data/scenarios/*.json; do
  "$BUILD/src/cli/staralgo" plan --scenario "$s" --budget-ms 0 --iterations 1500 >/dev/null
  "$BUILD/src/cli/staralgo" plan --scenario "$s" --algo negamax --budget-ms 0 --iterations 20000 >/dev/null
done
"$BUILD/src/cli/staralgo" match --scenario data/scenarios/fightingspirit-mirror.json --a mctscd --b simulate-retreat \
  --games 2 --budget-ms 0 --iterations 100 --quiet >/dev/null
cmake "$BUILD" -DSTARALGO_PGO=use >/dev/null
cmake --build "$BUILD" --target staralgo -j2
echo "pgo: A = release, B = release + PGO" >&2
bash tools/profile/compare.sh build/release/src/cli/staralgo "$BUILD/src/cli/staralgo" "${1:-9}"
