#!/usr/bin/env bash
# Command 1 of the README: install what is missing, build the release preset, and plan for the
# bundled Fighting Spirit scenario (a real competition map, analysed from its walkability grid).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target staralgo
# The Python module (docs/python.md), registered with Debian's python3 so that
# `python3 -c "import staralgo"` works from anywhere.
if cmake --build --preset release --target staralgo_python >/dev/null 2>&1; then
  bash scripts/register_python.sh build/release/python
fi
exec ./build/release/src/cli/staralgo plan --scenario data/scenarios/fightingspirit-mid.json --budget-ms 50 "$@"
