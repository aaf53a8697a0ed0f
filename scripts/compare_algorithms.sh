#!/usr/bin/env bash
# Compares the algorithms and the encodings at one small fixed scale on one
# condition (docs/algorithms.md, "The comparison"): every pairing below is run as its own evovox
# experiment in OUT/<pairing>/ (resumable: run the script again to continue), then the best
# ground fitness per generation (mean over the runs) and MAP-Elites' coverage are printed, written as
# OUT/best_fitness.dat and OUT/coverage.dat, and drawn in OUT/compare.png with gnuplot.
#   scripts/compare_algorithms.sh [BUILD_DIR (build)] [OUT (compare)]
# The scale: environment variables GENERATIONS (10), POPULATION (10), DURATION (2 s), RUNS (3: the
# runs 0, 1, 2 of experiment seed SEED (1), the same initial populations for every pairing),
# THREADS (all).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$(cd "${1:-$root/build}" && pwd)/evovox"
out="${2:-compare}"
generations="${GENERATIONS:-10}" population="${POPULATION:-10}" duration="${DURATION:-2}"
runs="${RUNS:-3}" seed="${SEED:-1}" threads="${THREADS:-0}"

# One pairing a line: its name and the --set settings that make it. A new encoding or algorithm
# is one more line, e.g.  "cppn-afp  develop.encoding=cppn evolution.algorithm=afp".
pairings=(
  "developmental-afp         evolution.algorithm=afp"
  "developmental-nsga2       evolution.algorithm=nsga2"
  "developmental-map-elites  evolution.algorithm=map-elites"
  "cppn-afp                  develop.encoding=cppn evolution.algorithm=afp"
  "cppn-map-elites           develop.encoding=cppn evolution.algorithm=map-elites"
)

mkdir -p "$out"
for pairing in "${pairings[@]}"; do
  read -r name settings <<< "$pairing"
  sets=()
  for s in $settings; do sets+=(--set "$s"); done
  echo "== $name: ${settings}"
  status=0
  "$bin" evolve --out "$out/$name" --resume --threads "$threads" \
    --set experiment.conditions=ground --set experiment.runs="$runs" --set experiment.seed="$seed" \
    --set evolution.generations="$generations" --set evolution.population="$population" \
    --set task.duration="$duration" "${sets[@]}" > "$out/$name.log" 2>&1 || status=$?
  tail -n 1 "$out/$name.log"
  [ "$status" -eq 0 ] || { echo "$name: evovox evolve exited with $status (see $out/$name.log)" >&2; exit "$status"; }
done

# Column NAME of every run's generations.csv, averaged over the runs per generation: "generation mean".
mean_column() {
  awk -F, -v want="$2" -v scale="$3" '
    FNR == 1 { col = 0; for (i = 1; i <= NF; i++) if ($i == want) col = i; next }
    col && $col != "" { sum[$1] += $col * scale; n[$1]++; if ($1 > last) last = $1 }
    END { for (g = 0; g <= last; g++) if (n[g]) printf "%d %.6g\n", g, sum[g] / n[g] }' "$1"/ground/run-*/generations.csv
}

: > "$out/best_fitness.dat"
: > "$out/coverage.dat"
plots=() coverage_plots=()
index=0 coverage_index=0
for pairing in "${pairings[@]}"; do
  read -r name _ <<< "$pairing"
  { echo "# $name: generation, best ground fitness (mean over $runs runs)"; mean_column "$out/$name" best_ground 1
    printf '\n\n'; } >> "$out/best_fitness.dat"
  plots+=("'$out/best_fitness.dat' index $index using 1:2 with linespoints title '$name'")
  index=$((index + 1))
  if grep -q '^algorithm = "map-elites"' "$out/$name/config.toml"; then
    cells=$(sed -n 's/^map_elites_bins = \[\([0-9]*\), \([0-9]*\)\].*/\1 * \2/p' "$out/$name/config.toml")
    cells=$((cells))
    { echo "# $name: generation, coverage in % of $cells cells (mean over $runs runs)"
      mean_column "$out/$name" population "$(awk -v c="$cells" 'BEGIN { print 100 / c }')"; printf '\n\n'; } >> "$out/coverage.dat"
    coverage_plots+=("'$out/coverage.dat' index $coverage_index using 1:2 with linespoints title '$name'")
    coverage_index=$((coverage_index + 1))
  fi
done

echo
echo "best ground fitness at the last generation, mean over $runs runs (scale: population $population," \
     "$generations generations, $duration s, seed $seed):"
awk '/^# / { name = $2 } NF == 2 && $1 ~ /^[0-9]+$/ { last[name] = $0 } END { for (n in last) print "  " n " " last[n] }' \
  "$out/best_fitness.dat" | sort
if [ "$coverage_index" -gt 0 ]; then
  echo "MAP-Elites coverage at the last generation (%):"
  awk '/^# / { name = $2 } NF == 2 && $1 ~ /^[0-9]+$/ { last[name] = $0 } END { for (n in last) print "  " n " " last[n] }' \
    "$out/coverage.dat" | sort
fi

if command -v gnuplot > /dev/null; then
  join_plots() { local IFS=,; echo "$*"; }
  {
    echo "set terminal pngcairo size 1100,450; set output '$out/compare.png'"
    echo "set multiplot layout 1,2; set grid; set key below; set xlabel 'generation'"
    echo "set title 'Best ground fitness (mean over $runs runs)'; set ylabel 'best fitness'"
    echo "plot $(join_plots "${plots[@]}")"
    echo "set title 'MAP-Elites coverage'; set ylabel '% of cells'; set yrange [0:100]"
    if [ "$coverage_index" -gt 0 ]; then echo "plot $(join_plots "${coverage_plots[@]}")"; else echo "plot -1 notitle"; fi
    echo "unset multiplot"
  } > "$out/compare.gp"
  gnuplot "$out/compare.gp" && echo "drawn: $out/compare.png"
fi
