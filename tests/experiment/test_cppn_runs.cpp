// Evolution with develop.encoding = cppn (docs/develop.md, "CPPN encoding"): the same driver,
// results folder, stop and resume as the developmental encoding, with 157-gene genomes whose best
// robots are the bodies their CPPN paints.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "develop/encoding.h"
#include "experiment/checkpoint.h"
#include "experiment/robot_problem.h"
#include "io/robot_json.h"
#include "support/results_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "support/text.h"

namespace evovox::experiment {
namespace {

namespace fs = std::filesystem;

// One ground run of 4 CPPN robots, 0.05 s each: a few seconds of one thread's work (a CPPN body
// fills about half the design space), so a 1 s limit falls inside it.
std::string cppn_tiny(int generations) {
  return "evolve --config " + std::string(EVOVOX_SOURCE_DIR) +
         "/configs/quick.toml --set task.duration=0.05 "
         "--set evolution.population=4 --set experiment.conditions=ground --runs 1 --threads 1 "
         "--set develop.encoding=cppn --set evolution.generations=" +
         std::to_string(generations);
}

TEST(CppnEvolution, TheProblemHasTheCppnsGenesAndUnits) {
  ExperimentConfig config;
  config.develop.encoding = develop::Encoding::Cppn;
  const RobotProblem problem(config, named_condition("ground"));
  EXPECT_EQ(problem.genome_size(), 157);
  EXPECT_EQ(problem.units(), cppn_units(UnitSet::Any));
  const evolve::Genes genes(157, 0.25);  // every weight 0.25: presence is above 0 in every cell
  EXPECT_EQ(problem.robot(genes).cells.size(), 11u * 11u * 11u);
}

TEST(CppnEvolution, StopAfterAndResumeGiveTheUninterruptedFiles) {
  const test::TempDir dir;
  const fs::path checkpoint = fs::path(dir.file("cut")) / "ground" / "run-000" / "checkpoint.json";
  test::run_whole_and_stopped_at_generation_1(cppn_tiny(16), cppn_tiny(1), dir.file("whole"), dir.file("cut"), [&] {
    ASSERT_TRUE(fs::exists(checkpoint));
    EXPECT_LT(read_checkpoint(checkpoint.string()).generation, 16);
  });
}

TEST(CppnEvolution, BestRobotsArePaintedByTheirGenomesAndTheFolderReports) {
  const test::TempDir dir;
  const test::CommandResult r = test::run_evovox(cppn_tiny(2) + " --out " + dir.file("r"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  develop::DevelopConfig cppn;
  cppn.encoding = develop::Encoding::Cppn;
  int robots = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(dir.file("r")) / "ground" / "run-000" / "best" / "ground")) {
    const develop::Robot robot = io::read_robot(entry.path().string());
    ASSERT_EQ(robot.genome.size(), 157u) << entry.path();
    EXPECT_EQ(robot.cells, develop::develop_body(robot.genome, cppn).cells) << entry.path();
    ++robots;
  }
  EXPECT_GE(robots, 1);
  const test::CommandResult report = test::run_evovox("report " + dir.file("r"));
  EXPECT_EQ(report.exit_code, 0) << report.output;
  EXPECT_TRUE(fs::exists(fs::path(dir.file("r")) / "report" / "report.html"));
}

}  // namespace
}  // namespace evovox::experiment
