// `evovox evolve` as a user runs it, with the real evaluation on tiny settings (a few robots,
// 0.05 s of simulation): the results tree, determinism across thread counts, stopping and resuming
// (also after a kill -9), and errors before any work.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "experiment/checkpoint.h"
#include "io/robot_json.h"
#include "support/temp_dir.h"

#include "support/run_command.h"
#include "support/results_files.h"
#include "support/text.h"

namespace evovox::experiment {
namespace {

namespace fs = std::filesystem;

using evovox::test::CommandResult;
CommandResult run(const std::string& args) { return evovox::test::run_evovox(args); }

using test::contains;

const std::string kConfig = std::string(EVOVOX_SOURCE_DIR) + "/configs/quick.toml";

// A tiny experiment: ground and both, one run, population 4, 0.05 s simulations.
std::string tiny(int generations, int runs = 1) {
  return "evolve --config " + kConfig + " --set task.duration=0.05 --set evolution.population=4 --set " +
         "experiment.conditions=ground,both --set evolution.generations=" + std::to_string(generations) + " --runs " +
         std::to_string(runs);
}

// The lines of `output` that hold `part`, in order.
std::vector<std::string> lines_with(const std::string& output, const std::string& part) {
  std::vector<std::string> out;
  std::stringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (contains(line, part)) out.push_back(line);
  return out;
}

TEST(EvolveCommand, TheFirstEtaWaitsForARateMeasuredOnCompletedGenerations) {
  const test::TempDir dir;
  const CommandResult r = run(tiny(2) + " --set experiment.conditions=ground --threads 1 --out " + dir.file("a"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> gens = lines_with(r.output, "] gen ");
  ASSERT_EQ(gens.size(), 3u) << r.output;
  EXPECT_TRUE(contains(gens[0], "ETA when a 2nd generation is done")) << gens[0];
  EXPECT_TRUE(contains(gens[1], " (rate of 1 generation(s) done in ")) << gens[1];
  EXPECT_TRUE(contains(gens[2], " (rate of 2 generation(s) done in ")) << gens[2];
}

TEST(EvolveCommand, WritesTheResultsTreeAndIsDeterministicForAnyThreadCount) {
  const test::TempDir dir;
  const CommandResult a = run(tiny(3) + " --threads 1 --parallel-runs 1 --out " + dir.file("a"));
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_TRUE(contains(a.output, "[ground run 1/1] gen 3/3")) << a.output;
  EXPECT_TRUE(contains(a.output, "eval/s")) << a.output;
  EXPECT_TRUE(contains(a.output, "ETA")) << a.output;
  EXPECT_TRUE(contains(a.output, "best ground")) << a.output;
  const fs::path run0 = fs::path(dir.file("a")) / "both" / "run-000";
  for (const char* f : {"config.toml", "generations.csv", "individuals.csv", "population.csv", "timing.csv",
                        "checkpoint.json", "best/ground/gen-0000.json", "best/water/gen-0003.json"}) {
    EXPECT_TRUE(fs::exists(run0 / f)) << f;
  }
  EXPECT_TRUE(fs::exists(fs::path(dir.file("a")) / "ground" / "run-000" / "best" / "ground" / "gen-0002.json"));
  EXPECT_FALSE(fs::exists(fs::path(dir.file("a")) / "water"));
  EXPECT_TRUE(fs::exists(fs::path(dir.file("a")) / "config.toml"));
  // The override is recorded in the resolved config; the best robot is a robot file with its genome.
  const std::string config = test::read_file(run0 / "config.toml");
  EXPECT_TRUE(contains(config, "# --set task.duration=0.05\n")) << config;
  EXPECT_TRUE(contains(config, "\nduration = 0.05")) << config;
  EXPECT_TRUE(contains(config, "# this run: condition both, run 0")) << config;
  const develop::Robot best = io::read_robot((run0 / "best/water/gen-0003.json").string());
  EXPECT_EQ(best.genome.size(), 245u);
  const std::string gens = test::read_file(run0 / "generations.csv");
  EXPECT_TRUE(contains(gens, "best_ground,best_ground_id,best_ground_voxels,best_ground_hard_muscle")) << gens;
  EXPECT_TRUE(contains(gens, "best_water_fat,mean_water,voxel_steps\n0,4,4,8,0,")) << gens;

  const CommandResult b = run(tiny(3) + " --threads 2 --out " + dir.file("b"));
  ASSERT_EQ(b.exit_code, 0) << b.output;
  test::expect_same_results(dir.file("a"), dir.file("b"));
  const std::string timing = test::read_file(fs::path(dir.file("b")) / "both" / "run-000" / "timing.csv");
  EXPECT_TRUE(contains(timing, "generation,wall_s,simulations,simulations_per_s,voxel_steps_per_s,threads,host\n"));
  EXPECT_TRUE(contains(timing, ",2,")) << timing;  // the thread count is there, and only there

  // Without --resume, existing results are not touched.
  const CommandResult again = run(tiny(3) + " --out " + dir.file("b"));
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_TRUE(contains(again.output, "already holds a run")) << again.output;
  EXPECT_TRUE(contains(again.output, "--resume")) << again.output;

  // Stopping after generation 1 and resuming to 3 gives the same files.
  const CommandResult first = run(tiny(1) + " --out " + dir.file("c"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const CommandResult rest = run(tiny(3) + " --resume --out " + dir.file("c"));
  ASSERT_EQ(rest.exit_code, 0) << rest.output;
  EXPECT_TRUE(contains(rest.output, "resuming after generation 1")) << rest.output;
  test::expect_same_results(dir.file("a"), dir.file("c"));
  // Resuming a finished experiment does nothing.
  const CommandResult done = run(tiny(3) + " --resume --out " + dir.file("c"));
  ASSERT_EQ(done.exit_code, 0) << done.output;
  EXPECT_TRUE(contains(done.output, "already complete")) << done.output;
  test::expect_same_results(dir.file("a"), dir.file("c"));

  // A mismatched or corrupt checkpoint is refused before any work.
  CommandResult bad = run(tiny(4) + " --set evolution.blx_alpha=0.3 --resume --out " + dir.file("c"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_TRUE(contains(bad.output, "different config (evolution.blx_alpha)")) << bad.output;
  {
    std::ofstream f(fs::path(dir.file("c")) / "both" / "run-000" / "checkpoint.json", std::ios::trunc);
    f << "{\"format\": \"evovox-checkpoint\"";
  }
  bad = run(tiny(4) + " --resume --out " + dir.file("c"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_TRUE(contains(bad.output, "checkpoint.json: corrupt checkpoint")) << bad.output;
  EXPECT_FALSE(contains(bad.output, "gen 4/4")) << bad.output;  // nothing ran, not even the ground run
}

TEST(EvolveCommand, ARunOfAJobArrayEqualsTheSameRunOfTheWholeExperiment) {
  const test::TempDir dir;
  const std::string args = tiny(1, 2) + " --set experiment.conditions=ground ";
  const CommandResult whole = run(args + "--out " + dir.file("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const CommandResult one = run(args + "--run-index 1 --out " + dir.file("one"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_FALSE(fs::exists(fs::path(dir.file("one")) / "ground" / "run-000"));
  test::expect_same_results(fs::path(dir.file("whole")) / "ground" / "run-001",
                            fs::path(dir.file("one")) / "ground" / "run-001");
  // Runs differ from each other.
  EXPECT_NE(test::read_file(fs::path(dir.file("whole")) / "ground" / "run-000" / "individuals.csv"),
            test::read_file(fs::path(dir.file("whole")) / "ground" / "run-001" / "individuals.csv"));
}

TEST(EvolveCommand, AKilledRunResumesToTheSameFiles) {
  const test::TempDir dir;
  const std::string args = tiny(6) + " --set experiment.conditions=ground --threads 1 ";
  const CommandResult whole = run(args + "--out " + dir.file("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  // Start the same experiment, kill -9 it once its first checkpoint is there, resume.
  const fs::path cp = fs::path(dir.file("killed")) / "ground" / "run-000" / "checkpoint.json";
  const test::Killed kill = test::run_evovox_until_then_kill(args + "--out " + dir.file("killed"), cp);
  ASSERT_TRUE(kill.reached);
  const Checkpoint at_kill = read_checkpoint(cp.string());
  const CommandResult resumed = run(args + "--resume --out " + dir.file("killed"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  if (kill.killed) {
    EXPECT_LT(at_kill.generation, 6);
  }
  test::expect_same_results(dir.file("whole"), dir.file("killed"));
  // timing.csv holds one row per generation, in order, whatever was cut.
  const std::string timing = test::read_file(fs::path(dir.file("killed")) / "ground" / "run-000" / "timing.csv");
  std::istringstream lines(timing);
  std::string line;
  std::getline(lines, line);
  for (int g = 0; g <= 6; ++g) {
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line.substr(0, line.find(',')), std::to_string(g));
  }
  EXPECT_FALSE(std::getline(lines, line));
}

TEST(EvolveCommand, BadConfigsFailBeforeAnyWork) {
  const test::TempDir dir;
  CommandResult r = run("evolve --config /nonexistent.toml --out " + dir.file("x"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "/nonexistent.toml: cannot read the config file")) << r.output;

  r = run("evolve --config " + kConfig + " --set evolution.population=1 --out " + dir.file("x"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "evolution.population: expected an integer from 2 to 100000, got 1")) << r.output;

  r = run("evolve --config " + kConfig + " --set evolution.popsize=3 --out " + dir.file("x"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "unknown key 'evolution.popsize'")) << r.output;

  r = run("evolve --config " + kConfig + " --set task.duration=fast --out " + dir.file("x"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "duration")) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("x")));  // nothing written

  r = run("evolve --config " + kConfig + " --print-config --set evolution.generations=3");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "\ngenerations = 3  #")) << r.output;
  EXPECT_TRUE(contains(r.output, "# --set evolution.generations=3")) << r.output;
}

}  // namespace
}  // namespace evovox::experiment
