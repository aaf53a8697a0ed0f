// A condition over four environments, two of them new presets (ice, river), at a tiny scale: it
// runs, stops at a generation boundary (--stop-after) and resumes to the uninterrupted files, and
// its report's figure data has the four environments.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "report/figures.h"
#include "report/results_reader.h"
#include "support/results_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "support/text.h"

namespace evovox::report {
namespace {

namespace fs = std::filesystem;
using test::contains;

const std::vector<std::string> kFour = {"ground", "water", "ice", "river"};

std::string four_args() {
  return "evolve --config " + std::string(EVOVOX_SOURCE_DIR) +
         "/configs/quick.toml --runs 1 --threads 1 "
         "--set evolution.population=4 --set evolution.generations=2 --set task.duration=0.2 "
         "--set 'experiment.conditions=[{name = \"all\", environments = [\"ground\", \"water\", \"ice\", \"river\"]}]'";
}

TEST(FourEnvironments, AConditionOverFourRunsResumesToTheSameFilesAndReportsEachEnvironment) {
  const test::TempDir dir;
  // Stopped, then resumed, it ends as the uninterrupted run.
  const test::StoppedAndResumed r = test::run_whole_and_stopped_at_generation_1(
      four_args(), four_args() + " --set evolution.generations=1", dir.file("whole"), dir.file("cut"));
  EXPECT_TRUE(contains(r.stopped.output, "stopped by --stop-after")) << r.stopped.output;
  EXPECT_TRUE(contains(r.rest.output, "resuming after generation 1")) << r.rest.output;

  const fs::path run = fs::path(dir.file("whole")) / "all" / "run-000";
  const std::string gens = test::read_file(run / "generations.csv");
  for (const std::string& env : kFour) {
    EXPECT_TRUE(contains(gens, "best_" + env + ",")) << env;
    EXPECT_TRUE(fs::exists(run / "best" / env / "gen-0002.json")) << env;
  }
  const std::string config = test::read_file(fs::path(dir.file("whole")) / "config.toml");
  EXPECT_TRUE(contains(config, "[environment.ice]") && contains(config, "[environment.river]")) << config;

  const Results results = read_results(dir.file("whole"));
  EXPECT_EQ(results.conditions, std::vector<std::string>{"all"});
  EXPECT_EQ(results.environments(), kFour);
  std::vector<std::string> names;
  for (const Figure& f : build_figures(results)) names.push_back(f.name);
  for (const std::string& env : kFour) {
    EXPECT_NE(std::find(names.begin(), names.end(), "fitness_" + env), names.end()) << env;
    EXPECT_NE(std::find(names.begin(), names.end(), "voxels_" + env), names.end()) << env;
  }
  for (const Figure& f : build_figures(results)) {
    if (f.name != "muscle_share") continue;
    ASSERT_EQ(f.panels.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(f.panels[i].title, "environment: " + kFour[i]);
      ASSERT_EQ(f.panels[i].series.size(), 1u);
      EXPECT_EQ(f.panels[i].series[0].points.size(), 3u);  // generations 0, 1, 2
    }
  }
}

}  // namespace
}  // namespace evovox::report
