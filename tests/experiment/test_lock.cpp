// A run folder has one writer (docs/reliability.md, "Locking"), and what evolve refuses or says
// about a results folder before and after the work (issue 18): a locked run, a run index given
// twice, a user's config.toml, a damaged best-robot file on resume, a summary with no finite best.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "base/error.h"
#include "io/folder_lock.h"
#include "support/temp_dir.h"

#include "support/run_command.h"
#include "support/text.h"

namespace evovox::evolve {
namespace {

namespace fs = std::filesystem;
using evovox::test::CommandResult;

using test::contains;

// `runs` ground runs of population 4, 0.05 s simulations, on `threads` threads.
std::string tiny_at(int generations, const std::string& out, int runs, int threads) {
  return "evolve --config " + std::string(EVOVOX_SOURCE_DIR) + "/configs/quick.toml --set task.duration=0.05 " +
         "--set evolution.population=4 --set experiment.conditions=ground --runs " + std::to_string(runs) +
         " --set evolution.generations=" + std::to_string(generations) + " --threads " + std::to_string(threads) +
         " --out " + out;
}

// One of them, on one thread.
std::string tiny(int generations, const std::string& out) { return tiny_at(generations, out, 1, 1); }

TEST(FolderLock, ASecondHolderIsRefusedWithThePidAndTheFileGoesWithTheLock) {
  const test::TempDir dir;
  const std::string folder = dir.file("x");
  fs::create_directories(folder);
  {
    const io::FolderLock first(folder);
    EXPECT_EQ(io::lock_holder(folder), ::getpid());
    try {
      const io::FolderLock second(folder);
      ADD_FAILURE() << "a second lock";
    } catch (const InUseError& e) {
      EXPECT_TRUE(contains(e.what(), folder + ": in use by process " + std::to_string(::getpid()))) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(fs::path(folder) / ".lock"));
  EXPECT_EQ(io::lock_holder(folder), 0);
  const io::FolderLock again(folder);
}

// A link planted as a run's .lock: its target was truncated to the PID (O_NOFOLLOW now).
TEST(EvolveLock, ALinkPlantedAsTheLockIsRefusedAndItsTargetKept) {
  const test::TempDir dir;
  const std::string out = dir.file("out");
  fs::create_directories(out + "/ground/run-000");
  std::ofstream(dir.file("precious")) << "precious";
  fs::create_symlink(dir.file("precious"), out + "/ground/run-000/.lock");
  const CommandResult r = evovox::test::run_evovox(tiny(1, out));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(contains(r.output, out + "/ground/run-000/.lock: is a symbolic link")) << r.output;
  EXPECT_EQ(evovox::test::read_text(dir.file("precious")), "precious");
}

// A link planted as a best robots' folder would carry the robot files elsewhere.
TEST(EvolveLock, ALinkPlantedAsABestRobotsFolderIsRefusedAndItsTargetLeftEmpty) {
  const test::TempDir dir;
  const std::string out = dir.file("out");
  fs::create_directories(out + "/ground/run-000/best");
  fs::create_directories(dir.file("elsewhere"));
  fs::create_directory_symlink(dir.file("elsewhere"), out + "/ground/run-000/best/ground");
  const CommandResult r = evovox::test::run_evovox(tiny(1, out));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(contains(r.output, out + "/ground/run-000/best/ground: is a symbolic link")) << r.output;
  EXPECT_TRUE(fs::is_empty(dir.file("elsewhere")));
}

TEST(EvolveLock, ALockedRunIsRefusedAndNothingIsTouched) {
  const test::TempDir dir;
  const std::string out = dir.file("out");
  ASSERT_EQ(evovox::test::run_evovox(tiny(1, out)).exit_code, 0);
  const fs::path run = fs::path(out) / "ground/run-000";
  const auto before = fs::last_write_time(run / "checkpoint.json");
  const io::FolderLock held(run.string());  // as another evolve would hold it
  const CommandResult r = evovox::test::run_evovox(tiny(3, out) + " --resume");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_TRUE(contains(r.output, run.string() + ": in use by process " + std::to_string(::getpid()))) << r.output;
  EXPECT_EQ(fs::last_write_time(run / "checkpoint.json"), before);
}

TEST(EvolveLock, SigtermLeavesNeitherLockNorTemporaryFiles) {
  const test::TempDir dir;
  const std::string out = dir.file("out");
  // SIGTERM once the first checkpoint is there (up to 2 minutes, for the sanitizer build).
  const std::string checkpoint = out + "/ground/run-000/checkpoint.json";
  const CommandResult r = evovox::test::run_command(
      std::string(EVOVOX_BINARY) + " " + tiny(1000, out) + " > /dev/null & pid=$!; for i in $(seq 1200); do [ -f " +
      checkpoint + " ] && break; sleep 0.1; done; kill -TERM $pid; wait $pid");
  EXPECT_EQ(r.exit_code, 128 + SIGTERM) << r.output;
  ASSERT_TRUE(fs::exists(checkpoint)) << r.output;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name != ".lock" && !contains(name, ".tmp-")) << e.path();
  }
}

// A run whose folder is deleted under it (or moved, or replaced) stops with an OutputError naming
// it, exit status 3, instead of recreating it (best/<env>/ is made as needed) beside, or mixed
// with, another process's run of the same name. The program is stopped (SIGSTOP) while the folder
// goes, just after its first checkpoint appears: then it is computing generation 1 (0.5 s
// simulations, far longer than the 2 ms the test takes to see the file), with no write in flight.
TEST(EvolveLock, ARunWhoseFolderIsDeletedUnderItStopsInsteadOfRecreatingIt) {
  const test::TempDir dir;
  const std::string out = dir.file("out"), log = dir.file("log.txt");
  const fs::path run = fs::path(out) / "ground" / "run-000";
  const test::Interrupted r = test::run_evovox_until(
      tiny(100000, out) + " --set task.duration=0.5", run / "checkpoint.json",
      [&](pid_t pid) {
        int status = 0;
        ::kill(pid, SIGSTOP);
        ::waitpid(pid, &status, WUNTRACED);
        std::error_code ec;
        fs::remove_all(run, ec);
        ::kill(pid, SIGCONT);
      },
      log);
  const std::string output = test::read_text(log);
  ASSERT_TRUE(r.reached) << output;
  ASSERT_TRUE(r.ended) << "the run went on writing into the folder it recreated";
  EXPECT_TRUE(WIFEXITED(r.status) && WEXITSTATUS(r.status) == 3) << output;
  EXPECT_TRUE(contains(output, run.string())) << output;
  EXPECT_TRUE(contains(output, "the run's lock (.lock) is gone")) << output;
}

// `evolve ... | head -1`: SIGPIPE ended the process (status 141) without cleanup. Here the pipe's
// reader is gone before the first line (deterministic), with SIGPIPE at its default for the child.
TEST(EvolveLock, AReaderThatGoesAwayStopsThePrintingNotTheRun) {
  const test::TempDir dir;
  const std::string out = dir.file("out");
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  posix_spawnattr_setsigdefault(&attributes, &pipe_signal);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  const std::string command = std::string(EVOVOX_BINARY) + " " + tiny(2, out);
  char* argv[] = {const_cast<char*>("sh"), const_cast<char*>("-c"), const_cast<char*>(command.c_str()), nullptr};
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, "/bin/sh", &actions, &attributes, argv, environ), 0);
  ::close(fds[1]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_TRUE(fs::exists(out + "/ground/run-000/best/ground/gen-0002.json"));  // the run went on to its end
  EXPECT_FALSE(fs::exists(out + "/ground/run-000/.lock"));
}

// `evolve --threads 3000` under `ulimit -v`: a thread the system refused ended the process
// (std::terminate) or left a pool waiting. A stack limit of ~1 TB makes every thread's stack too
// big to map, so the first is refused: exit status 5 with the count, before any folder is made.
TEST(EvolveLock, AThreadTheSystemRefusesIsAResourceErrorBeforeAnyFolder) {
  const test::TempDir dir;
  const std::string out = dir.file("out");
  const CommandResult r =
      evovox::test::run_command("ulimit -s 1000000000 && " + std::string(EVOVOX_BINARY) + " " + tiny_at(1, out, 1, 8));
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_TRUE(contains(r.output, "cannot start 8 evaluation threads: the system refused thread 1 of 8")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// More runs than `ulimit -n` can hold locks for failed after making ~1,020 run folders: counted
// against the limit first (exit status 5), nothing made.
TEST(EvolveLock, MoreRunsThanOpenFilesAllowIsRefusedBeforeAnyFolder) {
  const test::TempDir dir;
  const std::string out = dir.file("out");
  const CommandResult r =
      evovox::test::run_command("ulimit -n 100 && " + std::string(EVOVOX_BINARY) + " " + tiny_at(1, out, 200, 1));
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_TRUE(contains(r.output, "200 runs need about")) << r.output;
  EXPECT_TRUE(contains(r.output, "that ulimit -n allows")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(EvolveLock, ARunIndexGivenTwiceIsRefused) {
  const test::TempDir dir;
  const CommandResult r = evovox::test::run_evovox(tiny(1, dir.file("out")) + " --run-index 0 --run-index 0");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "--run-index 0: given twice")) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(EvolveLock, AUsersConfigTomlIsNotReplaced) {
  const test::TempDir dir;
  fs::create_directories(dir.file("out"));
  std::ofstream(dir.file("out/config.toml")) << "# my own notes\n";
  const CommandResult r = evovox::test::run_evovox(tiny(1, dir.file("out")));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "config.toml: exists and was not written by evovox evolve")) << r.output;
  EXPECT_EQ(evovox::test::read_text(dir.file("out/config.toml")), "# my own notes\n");
}

TEST(EvolveLock, ResumeRefusesADamagedBestRobotFile) {
  const test::TempDir dir;
  const std::string out = dir.file("out");
  ASSERT_EQ(evovox::test::run_evovox(tiny(1, out)).exit_code, 0);
  const std::string best = out + "/ground/run-000/best/ground/gen-0000.json";
  ASSERT_TRUE(fs::exists(best));
  std::ofstream(best) << "{\"format\": \"evovox-robot\"";
  const CommandResult r = evovox::test::run_evovox(tiny(2, out) + " --resume");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, best + ": not valid JSON")) << r.output;
  EXPECT_TRUE(contains(r.output, "(the best robot of generation 0); cannot resume")) << r.output;
}

// A best-robot file deleted after its generation: the resume exited 0 and the file stayed missing.
// Refused before any run starts (another condition added by the same --resume is not begun).
TEST(EvolveLock, ResumeRefusesAMissingBestRobotFile) {
  const test::TempDir dir;
  const std::string out = dir.file("out");
  ASSERT_EQ(evovox::test::run_evovox(tiny(2, out)).exit_code, 0);
  const std::string best = out + "/ground/run-000/best/ground/gen-0001.json";
  ASSERT_TRUE(fs::remove(best));
  const CommandResult r = evovox::test::run_evovox(tiny(3, out) + " --set experiment.conditions=ground,water --resume");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, best + ": missing, but generations.csv has its best robot (the best robot of "
                                        "generation 1); cannot resume"))
      << r.output;
  EXPECT_FALSE(fs::exists(out + "/water")) << r.output;
  // With output.best_robots = "changed" the files of generations whose best is unchanged are not promised.
  const std::string changed = dir.file("changed");
  const std::string keep = tiny(2, changed) + " --set output.best_robots=changed";
  ASSERT_EQ(evovox::test::run_evovox(keep).exit_code, 0);
  EXPECT_EQ(evovox::test::run_evovox(keep + " --resume").exit_code, 0);
}

// One experiment per results folder: another seed, condition or key into the same --out mixed two
// experiments and rewrote config.toml. The same config (a job array's jobs) and --resume's
// extension of runs, conditions or generations are allowed.
TEST(EvolveLock, AnotherExperimentIntoTheSameOutIsRefused) {
  const test::TempDir dir;
  const std::string out = dir.file("out");
  ASSERT_EQ(evovox::test::run_evovox(tiny(1, out)).exit_code, 0);
  const std::string config = evovox::test::read_text(out + "/config.toml");
  const CommandResult seed = evovox::test::run_evovox(tiny(1, out) + " --set experiment.seed=7 --resume");
  EXPECT_EQ(seed.exit_code, 1) << seed.output;
  EXPECT_TRUE(contains(seed.output, out + "/config.toml: was written with a different config (experiment.seed)"))
      << seed.output;
  const CommandResult water = evovox::test::run_evovox(tiny(1, out) + " --set experiment.conditions=water");
  EXPECT_EQ(water.exit_code, 1) << water.output;
  EXPECT_TRUE(contains(water.output, "pass --resume to extend it")) << water.output;
  EXPECT_FALSE(fs::exists(out + "/water"));
  EXPECT_EQ(evovox::test::read_text(out + "/config.toml"), config);
  const CommandResult job = evovox::test::run_evovox(tiny(1, out) + " --run-index 0");  // the same config
  EXPECT_EQ(job.exit_code, 1) << job.output;
  EXPECT_TRUE(contains(job.output, "already holds a run (checkpoint.json); pass --resume")) << job.output;
  const CommandResult more =
      evovox::test::run_evovox(tiny(2, out) + " --set experiment.conditions=ground,water --resume");
  EXPECT_EQ(more.exit_code, 0) << more.output;
  EXPECT_TRUE(fs::exists(out + "/water/run-000/checkpoint.json"));
}

TEST(EvolveLock, ASummaryWithEveryRobotDivergedSaysSo) {
  const test::TempDir dir;
  const CommandResult r = evovox::test::run_evovox(tiny(1, dir.file("out")) + " --set task.physics.max_speed=1e-9");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "final best fitness, mean of 1 run(s): ground none (no run has a finite best)"))
      << r.output;
  EXPECT_FALSE(contains(r.output, "nan")) << r.output;
}

}  // namespace
}  // namespace evovox::evolve
