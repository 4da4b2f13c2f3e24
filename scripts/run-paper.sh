#!/usr/bin/env bash
# Set up a fresh Debian machine and run the main job: the paper's vehicle from
# leg design through the leap to flapping flight, with its report; then the design
# that flies (examples/flies.ini, docs/flies.md), with its report's section "What it
# takes to fly".
# Output: out/paper/ and out/flies/ (run_summary.json/.csv, CSV time series, figures,
# reproduction.md, index.html).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j"$(nproc)" --target leapflap_cli
./build/release/leapflap run --config examples/paper.ini --out out/paper "$@"
./build/release/leapflap run --config examples/flies.ini --out out/flies "$@"
echo "report: $PWD/out/paper/index.html (the paper's vehicle)"
echo "report: $PWD/out/flies/index.html (the design that flies)"
