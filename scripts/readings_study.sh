#!/usr/bin/env bash
# The readings' effect (docs/readings.md, "Measured effects"): the same random genomes, grown and
# scored under the default and under each alternative reading, one key changed at a time, in the
# environments the key concerns (both for growth and task keys), written as one TSV; then
# scripts/readings_summary.py makes the Markdown table and the figure.
#
#   scripts/readings_study.sh [--genomes N] [--duration S] [--threads T] [--bin build/evovox]
#                             [--out DIR] [--figure docs/img/readings-study.png]
#
# Genome k (k = 1..N) is the first genome of seed k (`evovox develop --seed k --first`), valid or
# not, so every reading sees the same weights; an invalid body has no fitness. Defaults: 100
# genomes, 2 s of simulated locomotion (the paper's 10 s with --duration 10), every core.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
genomes=100 duration=2 threads="$(nproc)" bin="$root/build/evovox"
out="$root/results/readings" figure="$root/docs/img/readings-study.png"
while [ $# -gt 0 ]; do
  case "$1" in
    --genomes) genomes="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --figure) figure="$2"; shift 2 ;;
    *) echo "readings_study.sh: unknown option $1 (see the comment at the top)" >&2; exit 1 ;;
  esac
done
[ -x "$bin" ] || { echo "readings_study.sh: no evovox at $bin (build it, or give --bin)" >&2; exit 1; }
rm -rf "$out/rows"
mkdir -p "$out/robots" "$out/rows"

# label|name|--set assignments (space-separated; none for the default)|environments
readings() {
  cat <<'EOF'
default|default||ground,water
metres|fitness in metres|task.fitness_unit=metres|ground,water
no-gravity|water without gravity|environment.water.gravity=false|water
no-floor|water without floor|environment.water.floor=false|water
no-friction|water without friction|environment.water.friction=false|water
damper-off|global damper off|environment.ground.global_damper=off environment.water.global_damper=off|ground,water
viscosity|global damper as viscosity|environment.ground.global_damper=viscosity environment.water.global_damper=viscosity|ground,water
one-sided|one-sided drag|environment.ground.drag_mode=one-sided environment.water.drag_mode=one-sided|ground,water
when-added|materials fixed when added|develop.materials=when-added|ground,water
together|removals together|develop.removals=together|ground,water
occupied|morphogens over occupied cells|develop.morphogen_divisor=occupied|ground,water
bias-240|bias in the input layer only|develop.bias_units=input|ground,water
bone-box|box of bone density|task.box.density=2000|ground,water
no-air|no air on the ground|environment.ground.fluid=false|ground
EOF
}

# One genome under one reading: grow, then score each environment; one TSV row per environment.
# Growth keys go to develop, the rest to evaluate (each refuses the other's keys).
rows() {
  local n="$1" label="$2" name="$3" sets="$4" envs="$5" seed="$6"
  local grow=() score=() tag robot
  for s in $sets; do
    case "$s" in develop.*|materials.*) grow+=(--set "$s") ;; *) score+=(--set "$s") ;; esac
  done
  tag="$(printf '%s' "${grow[*]:-default}" | tr -c 'A-Za-z0-9' '_')"
  robot="$out/robots/$seed-$tag.json"
  local grown
  grown="$("$bin" develop --seed "$seed" --first -o "$robot.$$" "${grow[@]}" 2>&1)" || { echo "$grown" >&2; exit 1; }
  mv -f "$robot.$$" "$robot"
  local voxels muscle valid
  voxels="$(sed -n 's/^voxels: \([0-9]*\) (hard muscle \([0-9]*\), soft muscle \([0-9]*\).*/\1/p' <<<"$grown")"
  muscle="$(sed -n 's/^voxels: [0-9]* (hard muscle \([0-9]*\), soft muscle \([0-9]*\).*/\1 \2/p' <<<"$grown" | awk '{print $1 + $2}')"
  valid="$(grep -q '^valid: yes' <<<"$grown" && echo 1 || echo 0)"
  if [ "$valid" = 0 ]; then
    for env in ${envs//,/ }; do
      printf '%s\t%s\t%s\t%s\t%s\t0\t%s\t%s\t\t\t\t\n' "$n" "$label" "$name" "$seed" "$env" "$voxels" "$muscle"
    done
    return
  fi
  "$bin" evaluate "$robot" --env "$envs" --duration "$duration" --json "${score[@]}" |
    /usr/bin/python3 -c '
import json, sys
n, label, name, seed, voxels, muscle = sys.argv[1:7]
for line in sys.stdin:
    r = json.loads(line)
    cells = [n, label, name, seed, r["env"], "1", voxels, muscle]
    cells += ["" if r[k] is None else repr(r[k]) for k in ("fitness", "d_box", "d_robot")]
    print("\t".join(cells + ["1" if r["diverged"] else "0"]))' "$n" "$label" "$name" "$seed" "$voxels" "$muscle"
}
# Each job's rows go to a file of their own: parallel jobs writing one pipe could interleave.
one() {
  rows "$@" > "$out/rows/$1-$6.tsv.part"
  mv -f "$out/rows/$1-$6.tsv.part" "$out/rows/$1-$6.tsv"
}
export -f rows one
export bin out duration

tsv="$out/readings.tsv"
start=$(date +%s)
readings | while IFS='|' read -r label name sets envs; do
  n=$((${n:-0} + 1))
  for seed in $(seq 1 "$genomes"); do printf '%s\0' "$n" "$label" "$name" "$sets" "$envs" "$seed"; done
done | xargs -0 -n 6 -P "$threads" bash -c 'one "$@"' _
{
  printf 'n\tlabel\treading\tseed\tenv\tvalid\tvoxels\tmuscle\tfitness\td_box\td_robot\tdiverged\n'
  cat "$out"/rows/*.tsv | sort -t$'\t' -k1,1n -k4,4n -k5,5
} > "$tsv.part"
mv -f "$tsv.part" "$tsv"
echo "wrote $tsv ($(($(date +%s) - start)) s wall, $genomes genomes, $duration s each, $threads threads)"
/usr/bin/python3 "$root/scripts/readings_summary.py" "$tsv" --duration "$duration" --figure "$figure" \
  > "$out/readings.md"
echo "wrote $out/readings.md and $figure"
