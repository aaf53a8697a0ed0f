#!/bin/bash
# A job array of single runs (docs/cluster.md, "Style 2"): array task I runs run I of the config,
# threaded on the cores of its allocation; all tasks write into the same results folder. No MPI.
#   sbatch scripts/slurm/evolve-array.sbatch --config configs/paper-ground.toml [--set K=V ...]
# Any `evovox evolve` arguments pass through (--config, --out, --set, --runs, ...). The array must
# cover experiment.runs (30 in the paper's configs; --array on the command line overrides this one).
# Before the time limit evovox stops at a generation boundary (--stop-after) and the task is
# requeued; it continues with --resume, as a resubmitted task does. The variables it reads are in
# scripts/slurm/job.sh and docs/cluster.md. Adapt the #SBATCH lines to the cluster.
#SBATCH --job-name=evovox-run
#SBATCH --array=0-29
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=8
#SBATCH --time=06:00:00
#SBATCH --output=%x-%A_%a.log
#SBATCH --open-mode=append
#SBATCH --requeue
#SBATCH --signal=B:USR1@120
set -euo pipefail
# Slurm runs a copy of this script: its checkout is where the submitted file is.
script=$(scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=\([^ ]*\).*/\1/p' | head -n 1)
# shellcheck source=scripts/slurm/job.sh
source "$(dirname "$script")/job.sh"

evovox=$(find_evovox)
complete_args "$checkout/configs/paper-ground.toml" "$@"
stop=$(stop_after_value)
echo "evovox-job: $(date -u +%FT%TZ) array task $SLURM_ARRAY_TASK_ID (job $SLURM_JOB_ID) on $(hostname), ${SLURM_CPUS_PER_TASK:-1} thread(s), stop after ${stop:-(no limit)}"
run_and_requeue "$evovox" evolve "${evolve_args[@]}" --run-index "$SLURM_ARRAY_TASK_ID" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --resume ${stop:+--stop-after "$stop"}
