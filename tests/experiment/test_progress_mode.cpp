// Progress lines: the updating terminal line only for a person at a terminal; plain lines in a
// batch job or under an MPI launcher even when the process has a (pseudo-)terminal.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "experiment/progress_mode.h"

namespace evovox::experiment {
namespace {

// An environment holding exactly `vars`.
exec::EnvLookup environment(const std::map<std::string, std::string>& vars) {
  return [vars](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
}

TEST(ProgressMode, ATerminalOutsideBatchJobsAndMpiGetsTheUpdatingLine) {
  EXPECT_TRUE(updating_progress_line(-1, true, environment({{"HOME", "/root"}})));
  EXPECT_FALSE(updating_progress_line(-1, false, environment({})));
}

TEST(ProgressMode, ABatchJobGetsPlainLinesEvenOnATerminal) {
  for (const char* v : {"SLURM_JOB_ID", "PBS_JOBID", "LSB_JOBID", "SGE_TASK_ID", "_CONDOR_JOB_AD"}) {
    EXPECT_TRUE(in_batch_job(environment({{v, "17"}}))) << v;
    EXPECT_FALSE(updating_progress_line(-1, true, environment({{v, "17"}}))) << v;
  }
  EXPECT_FALSE(in_batch_job(environment({{"SLURM_CONF", "/etc/slurm/slurm.conf"}})));
}

TEST(ProgressMode, AnMpiLauncherGetsPlainLinesEvenWithOneRankOnAPty) {
  // mpirun -np 1 gives rank 0 a pseudo-terminal; srun --mpi=pmix sets PMIX_RANK.
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    EXPECT_TRUE(exec::started_by_mpi_launcher(environment({{v, "1"}}))) << v;
    EXPECT_FALSE(updating_progress_line(-1, true, environment({{v, "1"}}))) << v;
  }
}

TEST(ProgressMode, AnExplicitChoiceWins) {
  EXPECT_TRUE(updating_progress_line(1, false, environment({{"SLURM_JOB_ID", "17"}})));
  EXPECT_FALSE(updating_progress_line(0, true, environment({})));
}

}  // namespace
}  // namespace evovox::experiment
