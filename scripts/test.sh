#!/usr/bin/env bash
# Command 2 of the README: install what is missing, build the release preset and run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release "$@"
