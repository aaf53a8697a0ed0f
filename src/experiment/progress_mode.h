// How evolve's progress is shown (experiment.h): one updating terminal line (CR, ESC[K) for a person
// at a terminal, one plain line per generation everywhere else. A batch job's log is a file, but
// its process may still get a pseudo-terminal (Open MPI's mpirun gives rank 0 one), so isatty alone
// cannot tell: batch schedulers and MPI launchers are recognised by their environment variables.
#pragma once
#include "exec/mpi_backend.h"

namespace evovox::experiment {

// Whether a batch scheduler started this process: Slurm, PBS/Torque, LSF, Grid Engine, HTCondor.
bool in_batch_job(const exec::EnvLookup& env = std::getenv);

// ExperimentOptions::progress: 1 the updating line, 0 plain lines, -1 (automatic) the updating
// line only when the log is a terminal and neither a batch job nor an MPI launcher started evovox.
bool updating_progress_line(int progress, bool log_is_tty, const exec::EnvLookup& env = std::getenv);

}  // namespace evovox::experiment
