#!/usr/bin/env bash
# scripts/compare_algorithms.sh at a tiny scale (one run of 4 robots, one generation, 0.1 s): every
# pairing runs as its own experiment, the curves and MAP-Elites' coverage are written and printed,
# and a second call resumes the complete experiments without computing anything.
#   tests/scripts/test_compare_algorithms.sh BUILD_DIR
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "$1" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export GENERATIONS=1 POPULATION=4 DURATION=0.1 RUNS=1 THREADS=1
bash "$root/scripts/compare_algorithms.sh" "$build" "$work/c" > "$work/out.txt" || fail "exit status $?: $(cat "$work/out.txt")"
for p in developmental-afp developmental-nsga2 developmental-map-elites cppn-afp cppn-map-elites; do
  [ -f "$work/c/$p/ground/run-000/generations.csv" ] || fail "$p: no run"
  grep -q "^  $p: 1 " "$work/out.txt" || fail "$p: no final best printed: $(cat "$work/out.txt")"
done
[ "$(grep -c '^# ' "$work/c/best_fitness.dat")" -eq 5 ] || fail "best_fitness.dat: expected 5 curves"
for p in developmental-map-elites cppn-map-elites; do
  grep -q "^# $p: generation, coverage in % of 100 cells" "$work/c/coverage.dat" || fail "coverage.dat: no $p curve"
done
[ -f "$work/c/developmental-map-elites/ground/run-000/archive.csv" ] || fail "no archive.csv"
bash "$root/scripts/compare_algorithms.sh" "$build" "$work/c" > "$work/again.txt"
grep -q "0 generation(s) computed" "$work/again.txt" || fail "the second call computed again: $(cat "$work/again.txt")"
echo "ok"
