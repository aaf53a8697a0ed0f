#!/usr/bin/env bash
# Installs the dependencies, builds evovox and runs the main job: the quick experiment
# (configs/quick.toml: ground, water and both, a few minutes on two cores) and its report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja
cmake --build build
./build/evovox evolve --out results/quick
./build/evovox report results/quick
echo "open results/quick/report/report.html"
