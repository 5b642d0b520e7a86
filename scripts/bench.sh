#!/usr/bin/env bash
# The README's bench command: install the Debian packages, configure and build the `bench`
# preset, run the benchmarks (medians of repetitions), print the figures.
#
#   scripts/bench.sh                      everything, 5 repetitions
#   REPS=3 scripts/bench.sh --benchmark_filter=ControllerStep   extra args go to the binary
#
# Results: build/bench/bench-results.json (Google Benchmark JSON) and the tables printed by
# bench/report.py. Not part of the test command; nothing here asserts a time.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake --preset bench
cmake --build --preset bench -j "$(nproc)" --target uuvtrack_bench
lscpu | grep -m1 'Model name' || true
out=build/bench/bench-results.json
build/bench/bench/uuvtrack_bench \
  --benchmark_repetitions="${REPS:-5}" \
  --benchmark_report_aggregates_only=true \
  --benchmark_out="$out" --benchmark_out_format=json "$@"
python3 bench/report.py "$out"
