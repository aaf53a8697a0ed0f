// The MPI backend as a user runs it: `mpirun -np N evovox evolve ...` on a tiny experiment gives
// results files byte-identical to a threaded run for any rank count; a worker that dies or never
// answers ends the job with a message naming the rank and a non-zero exit, and --resume completes
// the runs to the same files; --run-index under MPI equals the same run of the whole experiment.
// Built only when CMake found MPI (EVOVOX_MPIEXEC is its mpirun). Every mpirun is wrapped in
// `timeout`, so a hang fails the test instead of stalling CI.
#ifdef EVOVOX_MPIEXEC
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.h"
#include "support/results_files.h"
#include "support/temp_dir.h"
#include "experiment/checkpoint.h"
#include "support/text.h"

namespace evovox::exec {
namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string out, err;
};

using test::contains;

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// Runs `prefix evovox args` in a shell with stdout and stderr kept apart (in files of `dir`).
Result shell(const test::TempDir& dir, const std::string& prefix, const std::string& args) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string command = prefix + std::string(EVOVOX_BINARY) + " " + args + " > " + out + " 2> " + err;
  const int status = std::system(command.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = test::read_file(out);
  r.err = test::read_file(err);
  return r;
}

Result threaded(const test::TempDir& dir, const std::string& args) { return shell(dir, "", args); }

// Under mpirun, with `env` (e.g. a test fault) for every rank. CI runs as root, which mpirun refuses
// unless told; one node, so shared memory only, and no single-copy mechanism (CMA), which
// containers often forbid. Leak checking is off in the ranks (ASAN_OPTIONS, sanitizer builds only
// care): Open MPI leaves allocations behind at exit, made by its plugins, which MPI_Finalize has
// unloaded by then, so their stacks end in "<unknown module>" and no suppressions file can name
// them. The threaded runs of these tests, and every other test, keep leak checking on.
Result mpirun(const test::TempDir& dir, int ranks, const std::string& args, const std::string& env = "") {
  const std::string prefix =
      "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
      "OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none ASAN_OPTIONS=detect_leaks=0 " +
      env + " timeout -k 5 90 " + EVOVOX_MPIEXEC + " -np " + std::to_string(ranks) + " --oversubscribe ";
  Result r = shell(dir, prefix, args);
  EXPECT_NE(r.exit_code, 124) << "mpirun did not end within 90 s\n" << r.err;
  return r;
}

const std::string kConfig = std::string(EVOVOX_SOURCE_DIR) + "/configs/quick.toml";

// Under AddressSanitizer a simulation is about ten times slower: shorter ones keep the tests fast.
#if defined(__SANITIZE_ADDRESS__)
const std::string kDuration = "0.05";
#else
const std::string kDuration = "0.2";
#endif

// A tiny experiment: conditions ground and both, population 4, short simulations, one thread a rank.
std::string tiny(int generations, int runs, int threads = 1) {
  return "evolve --config " + kConfig + " --set task.duration=" + kDuration + " --set evolution.population=4 --set " +
         "experiment.conditions=ground,both --set evolution.generations=" + std::to_string(generations) + " --runs " +
         std::to_string(runs) + " --threads " + std::to_string(threads);
}

TEST(MpiEvolve, ResultsAreByteIdenticalToAThreadedRunForAnyRankCount) {
  const test::TempDir dir;
  const std::string args = tiny(2, 2);  // two runs per condition share the workers
  const Result ref = threaded(dir, args + " --out " + dir.file("threaded"));
  ASSERT_EQ(ref.exit_code, 0) << ref.err;

  const Result three = mpirun(dir, 3, args + " --out " + dir.file("np3"));
  ASSERT_EQ(three.exit_code, 0) << three.out << three.err;
  EXPECT_TRUE(contains(three.out, "3 MPI ranks x 1 thread(s)")) << three.out;
  EXPECT_EQ(count(three.out, "evovox evolve:"), 1) << three.out;  // only rank 0 speaks
  EXPECT_TRUE(contains(three.out, "[both run 2/2] complete")) << three.out;
  test::expect_same_results(dir.file("threaded"), dir.file("np3"));

  // Two jobs in flight on the worker (--threads 2), two on rank 0.
  const Result two = mpirun(dir, 2, tiny(2, 2, 2) + " --out " + dir.file("np2"));
  ASSERT_EQ(two.exit_code, 0) << two.out << two.err;
  test::expect_same_results(dir.file("threaded"), dir.file("np2"));
}

TEST(MpiEvolve, EachAlgorithmGivesTheThreadedResultsUnderMpi) {
  const test::TempDir dir;
  for (const std::string algorithm : {"nsga2", "map-elites"}) {
    const std::string args = tiny(2, 1) + " --set evolution.algorithm=" + algorithm + " --out ";
    const Result ref = threaded(dir, args + dir.file(algorithm + "-threaded"));
    ASSERT_EQ(ref.exit_code, 0) << ref.err;
    const Result two = mpirun(dir, 2, args + dir.file(algorithm + "-np2"));
    ASSERT_EQ(two.exit_code, 0) << two.out << two.err;
    test::expect_same_results(dir.file(algorithm + "-threaded"), dir.file(algorithm + "-np2"));
  }
}

// A job names its environment by its index in the condition's list (RemoteJob::objective), over
// rank 0's resolved config: a config's own environment (extends, a current) and a new preset reach
// the workers as the threaded run has them.
TEST(MpiEvolve, NamedEnvironmentsReachTheWorkersByIndexIntoTheResolvedConfig) {
  const test::TempDir dir;
  const std::string config = dir.file("envs.toml");
  std::ofstream(config)
      << "[experiment]\nruns = 1\nconditions = [{name = \"wet\", environments = [\"ice\", \"murky\"]}]\n"
         "[evolution]\npopulation = 4\ngenerations = 1\n[task]\nduration = " +
             kDuration +
             "\n"
             "[environment.murky]\nextends = \"water\"\ncurrent = [0, 0.05, 0]\n";
  const std::string args = "evolve --threads 1 --config " + config;
  const Result ref = threaded(dir, args + " --out " + dir.file("threaded"));
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  const Result two = mpirun(dir, 2, args + " --out " + dir.file("np2"));
  ASSERT_EQ(two.exit_code, 0) << two.out << two.err;
  EXPECT_TRUE(contains(two.out, "[wet run 1/1] complete")) << two.out;
  test::expect_same_results(dir.file("threaded"), dir.file("np2"));
}

// Every checkpoint a killed job left behind reads back (written atomically), and at least one is
// there.
void expect_intact_checkpoints(const fs::path& out) {
  int found = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (e.path().filename() != "checkpoint.json") continue;
    ++found;
    EXPECT_NO_THROW(experiment::read_checkpoint(e.path().string())) << e.path();
  }
  EXPECT_GT(found, 0) << "no checkpoint under " << out;
}

TEST(MpiEvolve, AKilledWorkerEndsTheJobAndResumeCompletesTheRuns) {
  const test::TempDir dir;
  const std::string args = tiny(3, 1);
  const Result ref = threaded(dir, tiny(3, 1, 2) + " --out " + dir.file("whole"));  // both cores: quicker
  ASSERT_EQ(ref.exit_code, 0) << ref.err;

  // Rank 1 kills itself (SIGKILL) when a job of rank 0's 3rd batch or later arrives. The two runs
  // each queue one batch for generation 0 and write their checkpoint before queueing the next, so
  // a checkpoint is there by then however the jobs were shared out. mpirun then ends the job and
  // names the rank. (Rank 0's own note on SIGTERM may or may not make it out before mpirun's
  // SIGKILL.)
  const Result killed = mpirun(dir, 3, args + " --out " + dir.file("killed"), "EVOVOX_MPI_TEST_FAULT=kill:1:3");
  EXPECT_NE(killed.exit_code, 0) << killed.out << killed.err;
  EXPECT_TRUE(contains(killed.err, "rank 1")) << killed.err;
  // The run whose job died with rank 1 cannot finish; the other may have (they run side by side,
  // and a fast engine can complete one before mpirun has ended the job).
  EXPECT_FALSE(contains(killed.out, "[both run 1/1] complete") && contains(killed.out, "[ground run 1/1] complete"))
      << killed.out;
  expect_intact_checkpoints(dir.file("killed"));

  const Result resumed = mpirun(dir, 2, args + " --resume --out " + dir.file("killed"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  test::expect_same_results(dir.file("whole"), dir.file("killed"));
}

TEST(MpiEvolve, AResultThatNeverComesBackTimesOutAndResumeCompletesTheRuns) {
  const test::TempDir dir;
  const std::string args = tiny(3, 1);
  const Result ref = threaded(dir, tiny(3, 1, 2) + " --out " + dir.file("whole"));
  ASSERT_EQ(ref.exit_code, 0) << ref.err;

  // Rank 2 never answers the first job of batch 3 or later it gets (after a checkpoint, as above):
  // rank 0 names it after --mpi-timeout and aborts the job. (The timeout is well above the time of
  // one job, even under the sanitizers on a busy machine.)
  const Result hung =
      mpirun(dir, 3, args + " --mpi-timeout 4 --out " + dir.file("hung"), "EVOVOX_MPI_TEST_FAULT=hang:2:3");
  EXPECT_NE(hung.exit_code, 0) << hung.out << hung.err;
  EXPECT_TRUE(contains(hung.err, "evovox: error: MPI rank 2 did not return its job (condition ")) << hung.err;
  EXPECT_TRUE(contains(hung.err, "within 4 s (--mpi-timeout)")) << hung.err;
  EXPECT_TRUE(contains(hung.err, "--resume to continue")) << hung.err;
  expect_intact_checkpoints(dir.file("hung"));

  // Threaded, this time: the checkpoints do not care how they were computed.
  const Result resumed = threaded(dir, tiny(3, 1, 2) + " --resume --out " + dir.file("hung"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  test::expect_same_results(dir.file("whole"), dir.file("hung"));
}

TEST(MpiEvolve, ARunIndexUnderMpiEqualsTheSameRunOfTheWholeExperiment) {
  const test::TempDir dir;
  const std::string ground = " --set experiment.conditions=ground";
  const Result whole = threaded(dir, tiny(2, 2, 2) + ground + " --out " + dir.file("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const Result one = mpirun(dir, 3, tiny(2, 2) + ground + " --run-index 1 --out " + dir.file("one"));
  ASSERT_EQ(one.exit_code, 0) << one.out << one.err;
  EXPECT_FALSE(fs::exists(fs::path(dir.file("one")) / "ground" / "run-000"));
  const fs::path run = fs::path("ground") / "run-001";
  test::expect_same_results(fs::path(dir.file("whole")) / run, fs::path(dir.file("one")) / run);
}

TEST(MpiEvolve, WorkersStopCleanlyWhenRank0HasNoWorkForThem) {
  const test::TempDir dir;
  // --print-config: printed once, and every rank exits.
  Result r = mpirun(dir, 3, tiny(2, 1) + " --print-config");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count(r.out, "[experiment]"), 1) << r.out;
  // A bad value: one message, from rank 0, a non-zero exit, nothing written.
  r = mpirun(dir, 3, tiny(2, 1) + " --set evolution.population=1 --out " + dir.file("bad"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(count(r.err, "evolution.population: expected an integer from 2 to 100000, got 1"), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("bad")));
  // One rank: the threaded path.
  r = mpirun(dir, 1, tiny(0, 1) + " --out " + dir.file("one"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "1 thread(s)")) << r.out;
  EXPECT_FALSE(contains(r.out, "MPI ranks")) << r.out;
}

// A scheduler's time limit sends SIGTERM to every process of the job (slurmstepd does, under srun):
// rank 0, of one rank too, says on its stderr that the checkpoints are intact, and removes its locks.
TEST(MpiEvolve, ASingleRankEndedBySigtermSaysItsCheckpointsAreIntact) {
  const test::TempDir dir;
  const std::string out = dir.file("ended"), pid = dir.file("rank0.pid");
  const std::string cp = out + "/ground/run-000/checkpoint.json";
  // Far more generations than run before the first checkpoint is seen and the rank is ended.
  const std::string args = tiny(100000, 1) + " --set experiment.conditions=ground --out " + out;
  const std::string prefix = "sh -c 'echo $$ > " + pid + "; exec \"$0\" \"$@\"' ";
  const std::string rank = "(" +
                           std::string(
                               "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                               "OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none "
                               "ASAN_OPTIONS=detect_leaks=0 timeout -k 5 90 ") +
                           EVOVOX_MPIEXEC + " -np 1 " + prefix;
  const std::string watch = " & m=$!; i=0; while [ ! -f " + cp +
                            " ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i+1)); done; "
                            "kill -TERM $(cat " +
                            pid + "); wait $m)";
  const Result r = shell(dir, rank, args + " 2> " + dir.file("rank0.err") + watch);
  EXPECT_NE(r.exit_code, 0);  // mpirun: its rank ended by a signal
  const std::string err = test::read_file(dir.file("rank0.err"));
  EXPECT_TRUE(fs::exists(cp)) << err;
  EXPECT_TRUE(contains(err, "The last checkpoint of every run is intact")) << err;
  EXPECT_NO_THROW(experiment::read_checkpoint(cp));
  // The note chains to the handler that removes the lock files (io/temp_files.h).
  EXPECT_FALSE(fs::exists(out + "/ground/run-000/.lock"));
}

}  // namespace
}  // namespace evovox::exec
#endif  // EVOVOX_MPIEXEC
