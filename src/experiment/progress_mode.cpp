#include "experiment/progress_mode.h"

namespace evovox::experiment {

bool in_batch_job(const exec::EnvLookup& env) {
  for (const char* v : {"SLURM_JOB_ID", "PBS_JOBID", "LSB_JOBID", "SGE_TASK_ID", "_CONDOR_JOB_AD"}) {
    if (env(v)) return true;
  }
  return false;
}

bool updating_progress_line(int progress, bool log_is_tty, const exec::EnvLookup& env) {
  if (progress >= 0) return progress == 1;
  return log_is_tty && !in_batch_job(env) && !exec::started_by_mpi_launcher(env);
}

}  // namespace evovox::experiment
