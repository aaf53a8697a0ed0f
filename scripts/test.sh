#!/usr/bin/env bash
# Installs the dependencies, builds evovox and runs every test.
# Environment: BUILD_DIR (default build), CMAKE_ARGS (extra configure arguments).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${BUILD_DIR:-build}
# A unity build: each target's sources compiled in batches of 8, so that the heavy headers
# (CLI11, nlohmann/json, GoogleTest) are parsed and instantiated once per batch, not per file.
# shellcheck disable=SC2086
cmake -S . -B "$build" -G Ninja -DCMAKE_UNITY_BUILD=ON ${CMAKE_ARGS:-}
cmake --build "$build"
# The program into ~/.local/bin and the Python module into this user's site-packages.
bash scripts/install.sh "$build"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
# The report's 3D replay in headless chromium (viewer/, node's test runner), when its packages are
# installed (scripts/setup.sh said why not otherwise).
if bash scripts/viewer_install.sh --installed viewer; then
  EVOVOX_BINARY="$(cd "$build" && pwd)/evovox" npm --prefix viewer test
else
  echo "scripts/test.sh: the viewer's test skipped: viewer/node_modules is not installed (see scripts/setup.sh)"
fi
# The sbatch scripts under a running Slurm (docs/cluster.md); once, with the plain build (Open MPI leaks to LeakSanitizer).
grep -q "^EVOVOX_SANITIZE:BOOL=ON" "$build/CMakeCache.txt" || bash scripts/test_slurm.sh "$build"
