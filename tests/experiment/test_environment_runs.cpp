// Experiments over named environments as a user runs them: a results folder of today's format (a
// checkpoint written before environments were data, tests/data/experiment/checkpoint-c772532)
// resumes, and its cache keys are today's.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "experiment/checkpoint.h"
#include "experiment/config.h"
#include "experiment/robot_problem.h"
#include "support/results_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "support/text.h"

namespace evovox::experiment {
namespace {

namespace fs = std::filesystem;
using test::contains;

// Written by evovox at c772532 (configs/quick.toml, condition both, population 4, 0.05 s, one run
// to generation 1).
const fs::path kLegacy = fs::path(EVOVOX_SOURCE_DIR) / "tests/data/experiment/checkpoint-c772532";

std::string legacy_args(int generations) {
  return "evolve --config " + std::string(EVOVOX_SOURCE_DIR) +
         "/configs/quick.toml --set task.duration=0.05 "
         "--set evolution.population=4 --set experiment.conditions=both --runs 1 --threads 1 "
         "--set evolution.generations=" +
         std::to_string(generations);
}

TEST(EnvironmentRuns, ACheckpointOfTheFormatBeforeNamedEnvironmentsResumes) {
  const test::TempDir dir;
  const fs::path out = dir.file("results");
  fs::copy(kLegacy, out, fs::copy_options::recursive);
  const std::string before = test::read_file(out / "both/run-000/generations.csv");
  const test::CommandResult r = test::run_evovox(legacy_args(2) + " --resume --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "resuming after generation 1")) << r.output;
  const std::string after = test::read_file(out / "both/run-000/generations.csv");
  EXPECT_EQ(after.substr(0, before.size()), before);  // generations 0 and 1 kept as they were
  EXPECT_TRUE(contains(after.substr(before.size()), "\n") && after.substr(before.size()).rfind("2,", 0) == 0) << after;
}

TEST(EnvironmentRuns, TheCacheKeysOfACheckpointOfBeforeAreTodays) {
  // Every valid robot of the old population, keyed by today's build, is found in the old cache: a
  // resumed experiment simulates nothing again that it had cached.
  const Checkpoint cp = read_checkpoint((kLegacy / "both/run-000/checkpoint.json").string());
  const ExperimentConfig config = parse_experiment(cp.config, "checkpoint");
  const RobotProblem problem(config, named_condition("both"));
  std::set<std::uint64_t> cached;
  for (const auto& [key, evaluation] : cp.cache) cached.insert(key);
  int checked = 0;
  for (const evolve::Individual& i : cp.population) {
    const auto p = problem.develop(i.genes);
    if (!p->valid) continue;
    for (int k = 0; k < 2; ++k, ++checked) EXPECT_EQ(cached.count(problem.cache_key(*p, k)), 1u) << i.id << " " << k;
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace evovox::experiment
