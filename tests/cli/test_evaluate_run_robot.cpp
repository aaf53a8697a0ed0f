// `evovox evaluate` on a robot file that a run wrote (RUN/best/<env>/gen-NNNN.json): scored under
// the run's RUN/config.toml, found from the file's folder, it gets the fitness that the run
// recorded in generations.csv, bit for bit; --config, --scenario and --set choose otherwise, and
// the printed result names the settings used (docs/task.md, "Re-scoring a run's robot").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/temp_dir.h"
#include "support/text.h"

namespace evovox::test {
namespace {

namespace fs = std::filesystem;

// One tiny run of condition both (0.3 s evaluations, not the paper's 10 s), for every test here.
class RunRobot : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const CommandResult r = run_evovox(
        "evolve --set experiment.conditions=both --set experiment.runs=1 --set evolution.population=4 "
        "--set evolution.generations=1 --set task.duration=0.3 --threads 2 --out " +
        dir_->file("out"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path run_dir() { return fs::path(dir_->file("out")) / "both" / "run-000"; }
  static std::string robot(const std::string& env) { return (run_dir() / "best" / env / "gen-0001.json").string(); }
  static TempDir* dir_;
};
TempDir* RunRobot::dir_ = nullptr;

// generations.csv's value in column `column` of generation 1, as written (shortest round-trip text).
double recorded(const fs::path& run, const std::string& column) {
  std::ifstream in(run / "generations.csv");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  for (size_t c = 0; c < rows.at(0).size(); ++c)
    if (rows[0][c] == column) return std::stod(rows.at(2).at(c));
  ADD_FAILURE() << "no column " << column;
  return 0.0;
}

// The fitness of `evovox evaluate ARGS --json` (one environment).
double fitness_of(const std::string& args) {
  const CommandResult r = run_evovox("evaluate " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(r.output.substr(0, r.output.find('\n'))).at("fitness").get<double>();
}

TEST_F(RunRobot, ABestRobotReScoredGetsItsRecordedFitnessBitForBit) {
  for (const std::string env : {"ground", "water"}) {
    const double run_fitness = recorded(run_dir(), "best_" + env);
    EXPECT_EQ(fitness_of(robot(env) + " --env " + env), run_fitness) << env;
  }
}

TEST_F(RunRobot, FromItsOwnFolderAndWithRecordTheFitnessIsTheRecordedOne) {
  const double run_fitness = recorded(run_dir(), "best_water");
  const CommandResult r = run_command("cd " + (run_dir() / "best" / "water").string() + " && " + EVOVOX_BINARY +
                                      " evaluate gen-0001.json --env water --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output).at("fitness").get<double>(), run_fitness);
  EXPECT_EQ(fitness_of(robot("water") + " --env water --record " + dir_->file("water.json")), run_fitness);
}

TEST_F(RunRobot, ThePrintedResultNamesTheRunsConfig) {
  const CommandResult r = run_evovox("evaluate " + robot("ground") + " --env ground");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "settings: " + (run_dir() / "config.toml").string() +
                                     " (the run's config, found from the robot file's folder)"))
      << r.output;
}

TEST_F(RunRobot, SetAndScenarioChooseOtherSettings) {
  const double run_fitness = recorded(run_dir(), "best_ground");
  const CommandResult set = run_evovox("evaluate " + robot("ground") + " --env ground --set task.duration=0.2");
  EXPECT_TRUE(contains(set.output, "(the run's config, found from the robot file's folder), --set task.duration=0.2"))
      << set.output;
  EXPECT_NE(fitness_of(robot("ground") + " --env ground --set task.duration=0.2"), run_fitness);
  const CommandResult paper =
      run_evovox("evaluate " + robot("ground") + " --env ground --scenario paper --duration 0.3");
  EXPECT_TRUE(contains(paper.output, "settings: scenario paper")) << paper.output;
}

TEST_F(RunRobot, ARobotFileOutsideARunUsesThePapersTask) {
  fs::copy_file(robot("ground"), dir_->file("loose.json"));
  const CommandResult r = run_evovox("evaluate " + dir_->file("loose.json") + " --env ground --duration 0.3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(
      contains(r.output, "settings: scenario paper (docs/task.md), docs/model.md's environments, --duration 0.3"))
      << r.output;
}

}  // namespace
}  // namespace evovox::test
