// `evovox evaluate` and `evovox develop --evaluate` as a user runs them.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/temp_dir.h"
#include "helpers.h"
#include "support/text.h"

namespace evovox::task {
namespace {

using test::run_evovox;

using test::contains;

std::vector<nlohmann::json> json_lines(const std::string& output) {
  std::vector<nlohmann::json> out;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] == '{') out.push_back(nlohmann::json::parse(line));
  return out;
}

struct RobotFile {
  test::TempDir dir;
  std::string path = dir.file("robot.json");
  explicit RobotFile(const develop::Robot& robot) { io::write_robot(robot, path); }
};

TEST(EvaluateCommand, JsonOnGroundAndInWater) {
  const RobotFile robot(testing::seed_robot(3));
  const test::CommandResult r = run_evovox("evaluate " + robot.path + " --env ground,water --duration 0.02 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto lines = json_lines(r.output);
  ASSERT_EQ(lines.size(), 2u) << r.output;
  EXPECT_EQ(lines[0]["env"], "ground");
  EXPECT_EQ(lines[1]["env"], "water");
  for (const auto& j : lines) {
    for (const char* key :
         {"env", "fitness", "d_box", "d_robot", "diverged", "reason", "steps", "dt", "voxels", "wall_s"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_GT(j["fitness"].get<double>(), 0.0);
    EXPECT_FALSE(j["diverged"].get<bool>());
    EXPECT_EQ(j["voxels"].get<size_t>(), testing::seed_robot(3).cells.size());
  }
  // The same numbers as the library gives.
  const EvaluationResult lib =
      evaluate(testing::seed_robot(3), physics::environment_preset("water"), testing::short_config(0.02));
  EXPECT_EQ(lines[1]["fitness"].get<double>(), lib.fitness);
  EXPECT_EQ(lines[1]["steps"].get<long>(), lib.steps);
}

TEST(EvaluateCommand, TextRecordAndScenario) {
  const RobotFile robot(testing::seed_robot(3));
  const std::string traj = robot.dir.file("traj.json");
  const test::CommandResult r = run_evovox("evaluate " + robot.path + " --env water --duration 0.05 --record " + traj +
                                           " --frame-rate 100 --scenario multi-target");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "water: fitness ")) << r.output;
  EXPECT_TRUE(contains(r.output, "wrote " + traj)) << r.output;
  std::ifstream in(traj);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["boxes"].size(), 5u);
  EXPECT_EQ(j["frames"].size(), 6u);  // 0, 0.01, ..., 0.04 and the end
  EXPECT_EQ(j["result"]["env"], "water");
  EXPECT_EQ(j["fluid_density"], 995.0);  // the medium, for renders (docs/task.md)
}

TEST(EvaluateCommand, ClearErrors) {
  const RobotFile robot(testing::seed_robot(3));
  auto r = run_evovox("evaluate " + robot.path + " --env lava");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "--env")) << r.output;
  r = run_evovox("evaluate " + robot.dir.file("missing.json") + " --env ground");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "missing.json")) << r.output;
  r = run_evovox("evaluate " + robot.path + " --env ground --duration -1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "duration")) << r.output;
  r = run_evovox("evaluate " + robot.path + " --env ground --scenario " + robot.dir.file("nope.toml"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "nope.toml")) << r.output;
  r = run_evovox("evaluate " + robot.path + " --env ground,water --record " + robot.dir.file("t.json"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "--record")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(robot.dir.file("t.json")));
}

TEST(DevelopCommand, EvaluateChainsTheTwo) {
  // Seed 1 grows 6 voxels; the paper's 10 s on the ground (about two seconds here).
  const test::CommandResult r = run_evovox("develop --seed 1 --evaluate ground");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "body hash: 96f45b60e2cb2c49")) << r.output;
  EXPECT_TRUE(contains(r.output, "ground: fitness ")) << r.output;
  EXPECT_TRUE(contains(r.output, "10.000 s simulated")) << r.output;
  const test::CommandResult bad = run_evovox("develop --seed 1 --evaluate lava");
  EXPECT_NE(bad.exit_code, 0);
}

}  // namespace
}  // namespace evovox::task
