#!/usr/bin/env bash
# Installs the dependencies, builds evovox and runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja
cmake --build build
mkdir -p results
./build/evovox simulate bench/blob110.vxa --record results/blob110-com.csv
