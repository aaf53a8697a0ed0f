#!/usr/bin/env bash
# The precision study of docs/engine.md ("Precision"): the same random robots evaluated by a float
# and a double build of evovox, on the ground and in water, and their fitness distributions
# compared (scripts/precision_study.py: medians, quartiles, two-sample Kolmogorov-Smirnov).
#   scripts/precision_study.sh FLOAT_EVOVOX DOUBLE_EVOVOX OUT_DIR [ROBOTS=200] [SECONDS=10] [JOBS=nproc]
# Robot k is `evovox develop --seed k` (the first valid body of that seed). Writes OUT_DIR/fitness.csv
# (seed,env,precision,fitness,voxels,diverged) and prints the comparison.
set -euo pipefail
[ $# -ge 3 ] || { sed -n 2,7p "$0"; exit 1; }
float_bin=$(realpath "$1") double_bin=$(realpath "$2") out=$3
robots=${4:-200} seconds=${5:-10} jobs=${6:-$(nproc)}
mkdir -p "$out/robots" "$out/json"
for k in $(seq 1 "$robots"); do
  [ -s "$out/robots/$k.json" ] || "$double_bin" develop --seed "$k" -o "$out/robots/$k.json" > /dev/null
done
# One line per evaluation: seed env precision binary.
for k in $(seq 1 "$robots"); do
  for env in ground water; do
    echo "$k $env float $float_bin"
    echo "$k $env double $double_bin"
  done
done | xargs -P "$jobs" -L 1 bash -c '
  f="'"$out"'/json/$0-$1-$2.json"
  [ -s "$f" ] || "$3" evaluate "'"$out"'/robots/$0.json" --env "$1" --duration '"$seconds"' --json > "$f.tmp" || true
  [ -s "$f" ] || mv "$f.tmp" "$f"'
python3 "$(dirname "$0")/precision_study.py" "$out"
