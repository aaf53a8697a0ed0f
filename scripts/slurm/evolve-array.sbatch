#!/bin/bash
# A job array of single runs (docs/cluster.md, style 2): array task I runs run I of the config,
# threaded on the cores of its allocation; all tasks write into the same --out. No MPI needed.
#   for c in ground water both; do
#     sbatch --export=ALL,CONFIG=configs/paper-$c.toml scripts/slurm/evolve-array.sbatch
#   done
# The array must cover experiment.runs (30 in the paper's configs). Resubmitting a task (or the
# array) continues its run from its checkpoint (--resume; a run without one starts afresh).
# Adapt the #SBATCH lines to the cluster (partition, account).
#SBATCH --job-name=evovox-run
#SBATCH --array=0-29
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=8
#SBATCH --time=06:00:00
#SBATCH --output=%x-%A_%a.log
set -euo pipefail

CONFIG=${CONFIG:-configs/paper-ground.toml}
OUT=${OUT:-results/$(basename "$CONFIG" .toml)}
EVOVOX=${EVOVOX:-build/evovox}

"$EVOVOX" evolve --config "$CONFIG" --out "$OUT" --run-index "$SLURM_ARRAY_TASK_ID" \
  --threads "$SLURM_CPUS_PER_TASK" --resume
