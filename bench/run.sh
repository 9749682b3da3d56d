#!/usr/bin/env bash
# The whole bench suite on this machine (2 cores): builds the release preset, runs the Google
# Benchmark model benches (3 repetitions, interleaved) and the paired search measurements, and
# prints the tables docs/benchmarks.md quotes, then plays a full-length game at 5 ms per call.
# Takes about 10 minutes (--quick: about 1, without the long game).
# Usage: bench/run.sh [--quick]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
cmake --preset release >/dev/null
cmake --build --preset release --target staralgo_model_bench staralgo_search_bench staralgo -j2 >/dev/null
echo "## model and map analysis (Google Benchmark; median of 3 interleaved repetitions)"
./build/release/bench/staralgo_model_bench --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_min_time=0.2 2>/dev/null | grep -E "median|Benchmark|---"
echo
echo "## search (paired, interleaved rounds; ratios within this run)"
./build/release/bench/staralgo_search_bench "$@"
echo
echo "## behaviour signature"
./build/release/src/cli/staralgo bench --data data --expect data/bench_signature.json
if [[ "${1:-}" != "--quick" ]]; then
  echo
  echo "## a full-length game at 5 ms per call (bench/long_game.py)"
  python3 bench/long_game.py build/release/src/cli/staralgo
fi
