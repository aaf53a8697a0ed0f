#!/usr/bin/env bash
# Installs every build and run dependency of evovox from Debian 12's packages.
# Safe to run again: apt-get skips what is already installed.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
PACKAGES=(
  build-essential g++ cmake ninja-build pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libpugixml-dev zlib1g-dev
  libcairo2-dev libboost-dev gnuplot-nox ffmpeg nodejs chromium clang-format
  openmpi-bin libopenmpi-dev
  python3-dev pybind11-dev python3-numpy python3-pytest python3-deap python3-matplotlib
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# The report's 3D replay (viewer/): three.js, and playwright-core for its test in chromium, from npm,
# installed only when missing or when viewer/package-lock.json changed (scripts/viewer_install.sh).
if ! command -v npm >/dev/null; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends npm
fi
bash "$(dirname "$0")/viewer_install.sh"
