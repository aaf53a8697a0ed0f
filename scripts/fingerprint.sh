#!/usr/bin/env bash
# Prints one checksum per result of a fixed set of small jobs, so a refactoring can show that it
# changed no result: run it before and after on the same machine and build type, and diff.
#   scripts/fingerprint.sh BUILD_DIR [WORK_DIR]
# Covers: growth (robot files, VXA export), the engine (three scenes, centre-of-mass and voxel
# records), the task (fitness in both environments, a multi-target run, a recorded trajectory) and
# evolution (a tiny run of each condition: results files and checkpoints). Timings are not part of
# any output hashed here.
set -euo pipefail
bin="$(cd "$1" && pwd)/evovox"
root="$(cd "$(dirname "$0")/.." && pwd)"
work="${2:-$(mktemp -d)}"
mkdir -p "$work"
cd "$work"
# The one timing in these outputs, "wall_s", is dropped before hashing.
sum() { printf '%s  %s\n' "$(sed -E 's/"wall_s":[^,}]*//g' "$1" | sha256sum | cut -d' ' -f1)" "$1"; }

for seed in 1 2 3; do
  "$bin" develop --seed "$seed" -o "robot$seed.json" --vxa "robot$seed.vxa" > /dev/null
  "$bin" evaluate "robot$seed.json" --env ground,water --duration 1 --json > "fitness$seed.json"
done
"$bin" evaluate robot1.json --env water --duration 0.5 --record trajectory1.json > /dev/null
"$bin" evaluate "$root/tests/data/task/pusher.json" --env ground --duration 3 \
  --scenario multi-target --json > multi_target.json
for src in "$root/bench/blob110.vxa" "$root/tests/data/voxelyze/gaits/wave_bar.vxa" \
           "$root/tests/data/vxa/fluid.vxa"; do
  name="$(basename "$src" .vxa)"
  "$bin" simulate "$src" --duration 0.3 --record "$name.com.csv" --record-every 0.01 \
    --record-voxels "$name.voxels.csv" > /dev/null
done
"$bin" evolve --config "$root/configs/quick.toml" --out evolve --threads 2 --runs 1 --set evolution.generations=3 \
  --set evolution.population=8 --set task.duration=0.5 > /dev/null
find evolve -type f \( -name '*.csv' -o -name '*.json' -o -name '*.toml' -o -name '*.bin' \) ! -name timing.csv ! -name segments.csv \
  | sort | while read -r f; do sum "$f"; done
for f in robot*.json robot*.vxa fitness*.json trajectory1.json multi_target.json *.csv; do sum "$f"; done
