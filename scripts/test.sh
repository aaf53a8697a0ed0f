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
# The Python module (docs/python.md) into this user's site-packages, where python3 finds it.
if compgen -G "$build/python/evovox*.so" > /dev/null; then
  cmake --install "$build" --prefix "$HOME/.local" > /dev/null
  (cd / && /usr/bin/python3 -c "import evovox")  # the installed copy, from outside the tree
fi
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
# The report's 3D replay in headless chromium (viewer/, node's test runner).
EVOVOX_BINARY="$(cd "$build" && pwd)/evovox" npm --prefix viewer test
# The sbatch scripts under a running Slurm (docs/cluster.md); once, with the plain build (Open MPI leaks to LeakSanitizer).
grep -q "^EVOVOX_SANITIZE:BOOL=ON" "$build/CMakeCache.txt" || bash scripts/test_slurm.sh "$build"
