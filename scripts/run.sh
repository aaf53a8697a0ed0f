#!/usr/bin/env bash
# Installs the dependencies, builds evovox and runs the main job: the quick experiment
# (configs/quick.toml: ground, water and both, a few minutes on two cores) and its report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# The same unity build as scripts/test.sh's (sources compiled in batches of 8: about half the
# time of a file-by-file build), in the same folder, so that either script reuses the other's.
cmake -S . -B build -G Ninja -DCMAKE_UNITY_BUILD=ON
cmake --build build
# The program into ~/.local/bin and the Python module into this user's site-packages.
bash scripts/install.sh build
# A second run continues (or finds complete) the runs already in results/quick.
resume=()
[ -f results/quick/config.toml ] && resume=(--resume)
./build/evovox evolve --out results/quick "${resume[@]}"
./build/evovox report results/quick
