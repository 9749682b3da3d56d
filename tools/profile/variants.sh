#!/usr/bin/env bash
# Compares build variants against the release build, iterations/s, interleaved:
# LTO (CMAKE_INTERPROCEDURAL_OPTIMIZATION) and -march=native.
# Usage: tools/profile/variants.sh [ROUNDS]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
cmake --preset release >/dev/null
cmake --build --preset release --target staralgo -j2
common=(-DSTARALGO_BUILD_TESTS=OFF -DSTARALGO_BUILD_BENCH=OFF)
cmake --preset release -B build/lto -DCMAKE_INTERPROCEDURAL_OPTIMIZATION=ON "${common[@]}" >/dev/null
cmake --build build/lto --target staralgo -j2
cmake --preset release -B build/native -DCMAKE_CXX_FLAGS=-march=native "${common[@]}" >/dev/null
cmake --build build/native --target staralgo -j2
echo "== LTO vs release" >&2
bash tools/profile/compare.sh build/release/src/cli/staralgo build/lto/src/cli/staralgo "${1:-9}"
echo "== -march=native vs release (note: changes floating point contraction, so plans may differ)" >&2
bash tools/profile/compare.sh build/release/src/cli/staralgo build/native/src/cli/staralgo "${1:-9}"
