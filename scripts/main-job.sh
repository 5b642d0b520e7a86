#!/usr/bin/env bash
# The README's main-job command: install, build, run both paper scenarios with all four
# controllers, write CSV logs, summaries and plots to out/, print the tables.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
out="${1:-out}"
./build/release/apps/uuvsim run scenarios/scenario1.yaml scenarios/scenario2.yaml \
  --controller all --out "$out"
python3 scripts/plot.py "$out"
