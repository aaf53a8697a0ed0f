#!/usr/bin/env bash
# Instructions per voxel-step of `evovox simulate SCENE`, counted by callgrind (repeatable on a
# busy machine, unlike wall time). Two durations are run and differenced to remove start-up.
# usage: scripts/instructions_per_voxel_step.sh BUILD/evovox SCENE.vxa [short_s long_s]
set -euo pipefail
bin=$1 scene=$2 short=${3:-0.01} long=${4:-0.03}
count() {
  local out; out=$(mktemp -d)
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bin" simulate "$scene" --duration "$1" >"$out/log" 2>&1
  local ir; ir=$(grep -E '^summary:' "$out/cg" | awk '{print $2}')
  local steps; steps=$(awk '/^steps/ {print $2}' "$out/log")
  local voxels; voxels=$(awk '/^voxels/ {print $2}' "$out/log")
  echo "$ir $steps $voxels"; rm -rf "$out"
}
read -r ir1 s1 v < <(count "$short")
read -r ir2 s2 _ < <(count "$long")
echo "$(( (ir2 - ir1) / ((s2 - s1) * v) )) instructions per voxel-step ($v voxels, $((s2 - s1)) steps differenced)"
