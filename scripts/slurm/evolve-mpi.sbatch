#!/bin/bash
# One MPI job for all runs of one experiment config (docs/cluster.md, style 1): rank 0 runs AFP and
# writes every file, all ranks evaluate, one rank per node with every core of it a thread.
#   sbatch --export=ALL,CONFIG=configs/paper-both.toml scripts/slurm/evolve-mpi.sbatch
# Submitting it again continues from the checkpoints (--resume; on a fresh folder it just starts).
# Adapt the #SBATCH lines to the cluster (partition, account, cores per node).
#SBATCH --job-name=evovox-mpi
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=24:00:00
#SBATCH --output=%x-%j.log
set -euo pipefail

CONFIG=${CONFIG:-configs/paper-both.toml}
OUT=${OUT:-results/$(basename "$CONFIG" .toml)}
EVOVOX=${EVOVOX:-build/evovox}
# Seconds rank 0 waits for one result before it names the rank and ends the job (a hung node).
MPI_TIMEOUT=${MPI_TIMEOUT:-600}

args=(evolve --config "$CONFIG" --out "$OUT" --threads "$SLURM_CPUS_PER_TASK" --resume
      --mpi-timeout "$MPI_TIMEOUT")
# The threads of a rank must not be pinned to one core.
if [ "${LAUNCHER:-srun}" = srun ]; then
  # Needs an MPI built with Slurm's PMI (PMIx); otherwise set LAUNCHER=mpirun.
  srun --cpu-bind=none "$EVOVOX" "${args[@]}"
else
  mpirun -np "$SLURM_NTASKS" --map-by ppr:1:node --bind-to none "$EVOVOX" "${args[@]}"
fi
