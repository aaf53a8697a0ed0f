// Experiments longer than one sitting (docs/evolve.md, "Long experiments"): --stop-after ends every
// run at a generation boundary with exit status 6, --resume continues to the same files, a finished
// experiment is extended by raising evolution.generations and nothing else, a results folder
// moved elsewhere resumes, and each segment's machine and build are in segments.csv.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/checkpoint.h"
#include "experiment/config.h"
#include "support/results_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "support/text.h"

namespace evovox::experiment {
namespace {

namespace fs = std::filesystem;
using test::contains;

const std::string kQuickToml = std::string(EVOVOX_SOURCE_DIR) + "/configs/quick.toml";

// Two runs of 60 generations of 4 robots, 0.05 s each: several seconds of one thread's work, so a
// 1 s limit always falls inside them, even on a fast machine.
std::string long_tiny(int generations) {
  return "evolve --config " + kQuickToml +
         " --set task.duration=0.05 --set evolution.population=4 --set "
         "experiment.conditions=ground,both --runs 1 --threads 1 --set evolution.generations=" +
         std::to_string(generations);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Runs one at a time under a limit shorter than a generation: the first run stops at its first
// boundary and the second never starts. Its missing best once crashed the summary (a read past
// an empty row); now it is left out of the mean and resumed later like the first.
TEST(LongRuns, ARunThatStopAfterKeptFromStartingIsLeftOutOfTheSummaryAndResumes) {
  const test::TempDir dir;
  const std::string args = "evolve --config " + kQuickToml +
                           " --set task.duration=0.2 --set evolution.population=4 "
                           "--set experiment.conditions=ground --runs 2 --parallel-runs 1 --threads 1 "
                           "--set evolution.generations=2 --out ";
  const test::CommandResult whole = test::run_evovox(args + dir.file("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const test::CommandResult stopped = test::run_evovox(args + dir.file("cut") + " --stop-after 0.001s");
  ASSERT_EQ(stopped.exit_code, 6) << stopped.output;
  EXPECT_TRUE(contains(stopped.output, "of 2 run(s) incomplete")) << stopped.output;
  EXPECT_FALSE(contains(stopped.output, "(2 run(s) new")) << stopped.output;  // run 1 did not start
  EXPECT_FALSE(fs::exists(fs::path(dir.file("cut")) / "ground" / "run-001" / "checkpoint.json"));
  const test::CommandResult rest = test::run_evovox(args + dir.file("cut") + " --resume");
  ASSERT_EQ(rest.exit_code, 0) << rest.output;
  test::expect_same_results(dir.file("whole"), dir.file("cut"));
}

TEST(LongRuns, StopAfterEndsEveryRunAtAGenerationBoundaryAndResumeGivesTheUninterruptedFiles) {
  const test::TempDir dir;
  // Each run is at a checkpoint short of the end after the stop, and holds no lock.
  const auto each_run_at_a_checkpoint = [&] {
    int checkpoints = 0;
    for (const char* condition : {"ground", "both"}) {
      const fs::path run = fs::path(dir.file("cut")) / condition / "run-000";
      EXPECT_FALSE(fs::exists(run / ".lock")) << run;
      if (!fs::exists(run / "checkpoint.json")) continue;
      ++checkpoints;
      EXPECT_LT(read_checkpoint((run / "checkpoint.json").string()).generation, 60);
    }
    EXPECT_EQ(checkpoints, 2);
  };
  const test::StoppedAndResumed r = test::run_whole_and_stopped_at_generation_1(
      long_tiny(60), long_tiny(1), dir.file("whole"), dir.file("cut"), each_run_at_a_checkpoint);
  EXPECT_TRUE(contains(r.stopped.output, "stopped by --stop-after 0.001s at a generation boundary"))
      << r.stopped.output;
  EXPECT_TRUE(contains(r.stopped.output, "best fitness so far")) << r.stopped.output;
  EXPECT_TRUE(contains(r.stopped.output, "continue with --resume")) << r.stopped.output;
}

TEST(LongRuns, EverySegmentRecordsItsFirstGenerationMachineAndBuild) {
  const test::TempDir dir;
  ASSERT_EQ(test::run_evovox(long_tiny(2) + " --out " + dir.file("r")).exit_code, 0);
  ASSERT_EQ(test::run_evovox(long_tiny(4) + " --resume --out " + dir.file("r")).exit_code, 0);
  // A complete run continued again computes nothing and records no segment.
  ASSERT_EQ(test::run_evovox(long_tiny(4) + " --resume --out " + dir.file("r")).exit_code, 0);
  const std::vector<std::string> rows =
      lines_of(test::read_file(fs::path(dir.file("r")) / "ground" / "run-000" / "segments.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "first_generation,started_utc,host,cpu,isa,build,threads");
  EXPECT_EQ(rows[1].substr(0, 2), "0,");
  EXPECT_EQ(rows[2].substr(0, 2), "3,");
  for (const std::string& row : {rows[1], rows[2]}) {
    EXPECT_TRUE(contains(row, "\"evovox ")) << row;
    EXPECT_TRUE(contains(row, ", commit ")) << row;
    EXPECT_TRUE(contains(row, ", link stage ")) << row;
    EXPECT_EQ(row.substr(row.size() - 2), ",1") << row;  // one thread
  }
}

TEST(LongRuns, AFinishedExperimentIsExtendedByItsGenerationsAndByNothingElse) {
  const test::TempDir dir;
  ASSERT_EQ(test::run_evovox(long_tiny(4) + " --out " + dir.file("whole")).exit_code, 0);
  ASSERT_EQ(test::run_evovox(long_tiny(2) + " --out " + dir.file("grown")).exit_code, 0);
  const test::CommandResult refused =
      test::run_evovox(long_tiny(4) + " --set task.duration=0.06 --resume --out " + dir.file("grown"));
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_TRUE(contains(refused.output, "was written with a different config (task.duration)")) << refused.output;
  EXPECT_TRUE(contains(refused.output, "only experiment.runs, experiment.conditions and evolution.generations"))
      << refused.output;
  const test::CommandResult grown = test::run_evovox(long_tiny(4) + " --resume --out " + dir.file("grown"));
  ASSERT_EQ(grown.exit_code, 0) << grown.output;
  EXPECT_TRUE(contains(grown.output, "resuming after generation 2")) << grown.output;
  test::expect_same_results(dir.file("whole"), dir.file("grown"));
}

// Four generations computed as two segments, 2 then --resume to 4, with `between` done to the
// folder in between (it returns the folder to resume), equal four computed in one go.
void expect_two_segments_equal_one(const std::function<fs::path(const fs::path&)>& between) {
  const test::TempDir dir;
  ASSERT_EQ(test::run_evovox(long_tiny(4) + " --out " + dir.file("whole")).exit_code, 0);
  ASSERT_EQ(test::run_evovox(long_tiny(2) + " --out " + dir.file("first")).exit_code, 0);
  const fs::path folder = between(dir.file("first"));
  const test::CommandResult r = test::run_evovox(long_tiny(4) + " --resume --out " + folder.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  test::expect_same_results(dir.file("whole"), folder);
}

TEST(LongRuns, AResultsFolderMovedElsewhereResumesToTheSameFiles) {
  expect_two_segments_equal_one([](const fs::path& first) {
    const fs::path there = first.parent_path() / "there";
    fs::rename(first, there);
    return there;
  });
}

// The MPI time-out test's flake: rank 0 aborted while another run wrote, and the temporary file
// it left stayed in the run folder through the resume (24 files against 23).
TEST(LongRuns, TemporariesAKilledWriterLeftAreGoneAfterTheResume) {
  expect_two_segments_equal_one([](const fs::path& first) {
    const fs::path run = first / "both" / "run-000";
    std::ofstream(run / "checkpoint.json.tmp-999999-0") << "{";
    std::ofstream(run / "best" / "water" / "gen-0003.json.tmp-999999-1") << "{";
    return first;
  });
}

TEST(LongRuns, BadStopAfterValuesAreRefusedBeforeAnyWork) {
  const test::TempDir dir;
  for (const char* bad : {"''", "10x", "0", "-5m", "inf", "1e3s"}) {
    const test::CommandResult r = test::run_evovox(long_tiny(2) + " --stop-after " + bad + " --out " + dir.file("x"));
    EXPECT_EQ(r.exit_code, 1) << bad << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "--stop-after: expected a duration such as 2h30m, 90m, 600s")) << r.output;
    EXPECT_FALSE(fs::exists(dir.file("x"))) << bad;
  }
}

// A checkpoint written before a key existed resumes: the key counts as its default there.
TEST(LongRuns, AKeyAddedAfterACheckpointCountsAsItsDefault) {
  const std::string now = resolved_toml(ExperimentConfig());
  std::string older = now;
  const std::size_t at = older.find("\ntournament_size = ");
  ASSERT_NE(at, std::string::npos);
  older.erase(at + 1, older.find('\n', at + 1) - at);
  EXPECT_TRUE(incompatible_keys(older, now).empty());
  std::string changed = now;
  const std::size_t value = changed.find("\ntournament_size = 2");
  ASSERT_NE(value, std::string::npos);
  changed.replace(value, 20, "\ntournament_size = 3");
  EXPECT_EQ(incompatible_keys(changed, now), std::vector<std::string>{"evolution.tournament_size"});
  EXPECT_EQ(incompatible_keys(changed, older), std::vector<std::string>{"evolution.tournament_size"});
}

}  // namespace
}  // namespace evovox::experiment
