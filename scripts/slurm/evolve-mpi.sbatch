#!/bin/bash
# One MPI job for all runs of one config (docs/cluster.md, "Style 1"): rank 0 runs AFP and writes
# every file, all ranks evaluate, each rank with SLURM_CPUS_PER_TASK threads.
#   sbatch scripts/slurm/evolve-mpi.sbatch --config configs/paper-both.toml [--set K=V ...]
# Any `evovox evolve` arguments pass through (--config, --out, --set, --runs, --parallel-runs, ...).
# srun starts the ranks with its PMIx plugin (or PMI-2 where the site's Slurm has no PMIx), which
# the job asks for itself: no SLURM_MPI_TYPE needed. LAUNCHER=mpirun uses Open MPI's mpirun instead.
# Before the time limit evovox stops at a generation boundary (--stop-after) and the job is
# requeued; it continues with --resume, as a resubmitted job does. The variables it reads are in
# scripts/slurm/job.sh and docs/cluster.md. Adapt the #SBATCH lines to the cluster.
#SBATCH --job-name=evovox-mpi
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=24:00:00
#SBATCH --output=%x-%j.log
#SBATCH --open-mode=append
#SBATCH --requeue
#SBATCH --signal=B:USR1@120
set -euo pipefail
# Slurm runs a copy of this script: its checkout is where the submitted file is.
script=$(scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=\([^ ]*\).*/\1/p' | head -n 1)
# shellcheck source=scripts/slurm/job.sh
source "$(dirname "$script")/job.sh"

evovox=$(find_evovox)
complete_args "$checkout/configs/paper-both.toml" "$@"
stop=$(stop_after_value)
threads=${SLURM_CPUS_PER_TASK:-1}
# Seconds rank 0 waits for one result before it names the rank and ends the job (a hung node).
args=(evolve "${evolve_args[@]}" --threads "$threads" --resume --mpi-timeout "${MPI_TIMEOUT:-600}"
      ${stop:+--stop-after "$stop"})
# The threads of a rank must not be pinned to one core (--cpu-bind=none, --bind-to none).
if [ "${LAUNCHER:-srun}" = srun ]; then
  plugins=$(srun --mpi=list 2>&1 || true)
  plugin=${MPI_PLUGIN:-}
  for p in pmix pmi2; do
    if [ -z "$plugin" ] && grep -qw "$p" <<< "$plugins"; then plugin=$p; fi
  done
  [ -n "$plugin" ] || { echo "evovox-job: this Slurm's srun offers no PMIx or PMI-2 plugin (srun --mpi=list); set LAUNCHER=mpirun" >&2; exit 1; }
  launch=(srun --mpi="$plugin" --cpus-per-task="$threads" --cpu-bind=none)
else
  plugin="mpirun"
  launch=(mpirun -np "$SLURM_NTASKS" --bind-to none)
  # Open MPI refuses root without it (a container or CI; a cluster user is never root).
  [ "$(id -u)" = 0 ] && launch+=(--allow-run-as-root)
fi
echo "evovox-job: $(date -u +%FT%TZ) job $SLURM_JOB_ID: $SLURM_NTASKS rank(s) on ${SLURM_JOB_NUM_NODES:-1} node(s) x $threads thread(s), started by ${launch[*]}, stop after ${stop:-(no limit)}"
run_and_requeue "${launch[@]}" "$evovox" "${args[@]}"
