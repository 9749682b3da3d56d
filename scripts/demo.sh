#!/usr/bin/env bash
# Command 1 of the README: install what is missing, build the release preset, and plan for the
# bundled Fighting Spirit scenario (a real competition map, analysed from its walkability grid).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target staralgo
exec ./build/release/src/cli/staralgo plan --scenario data/scenarios/fightingspirit-mid.json --budget-ms 50 "$@"
