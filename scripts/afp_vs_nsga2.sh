#!/usr/bin/env bash
# AFP against NSGA-II (pagmo) on ZDT1 at equal evaluations (docs/evolve.md): installs pagmo from
# Debian's packages, builds the comparison in build-nsga2/ and runs it. Arguments: seeds (10)
# and AFP generations (60).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
dpkg-query -W -f='${Status}' libpagmo-dev 2>/dev/null | grep -q "install ok installed" ||
  { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends libpagmo-dev; }
cmake -S . -B build-nsga2 -G Ninja -DCMAKE_BUILD_TYPE=Release -DEVOVOX_PAGMO=ON -DEVOVOX_TESTS=OFF -DEVOVOX_BENCH=OFF
cmake --build build-nsga2 --target afp_vs_nsga2
./build-nsga2/afp_vs_nsga2 "${1:-10}" "${2:-60}"
