// Recording: the trajectory file, and that recording never changes the evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/temp_dir.h"
#include "helpers.h"
#include "base/error.h"
#include "task/simulation.h"
#include "task/trajectory.h"

namespace evovox::task {
namespace {

TEST(Trajectory, RecordingGivesTheSameResultAndEveryVoxel) {
  const test::TempDir dir;
  const develop::Robot robot = testing::seed_robot(5);
  const physics::Environment env = physics::environment_preset("ground");
  const TaskConfig config = testing::short_config(0.1);
  const EvaluationResult plain = evaluate(robot, env, config);
  const std::string path = dir.file("traj.json");
  const EvaluationResult recorded = evaluate_and_record(robot, env, config, path, 60.0);
  EXPECT_TRUE(testing::identical(plain, recorded));

  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "evovox-trajectory");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["env"], "ground");
  EXPECT_EQ(j["frame_rate"], 60.0);
  EXPECT_EQ(j["palette"].size(), 5u);
  EXPECT_EQ(j["palette"][4]["part"], "box");
  const int n = plain.scene_voxels;
  ASSERT_EQ(j["voxels"].size(), static_cast<size_t>(n));
  int robot_voxels = 0;
  for (const auto& v : j["voxels"]) robot_voxels += v["part"].get<int>() == -1;
  EXPECT_EQ(robot_voxels, plain.voxels);
  // Frames at 0, 1/60, ..., 5/60 (< 0.1 s) and the final state.
  const auto& frames = j["frames"];
  ASSERT_EQ(frames.size(), 7u);
  for (size_t k = 0; k < frames.size(); ++k) {
    const double t = frames[k]["t"].get<double>();
    if (k + 1 < frames.size()) {
      EXPECT_GE(t, k / 60.0 - 1e-6);
      EXPECT_LT(t, k / 60.0 + plain.dt + 1e-6);
    } else {
      EXPECT_NEAR(t, plain.t_end, 1e-6);
    }
    EXPECT_EQ(frames[k]["p"].size(), static_cast<size_t>(3 * n));
    EXPECT_EQ(frames[k]["q"].size(), static_cast<size_t>(4 * n));
    EXPECT_EQ(frames[k]["target"], 0);
  }
  // The last frame's robot centre is the result's (to the file's 1e-6 m).
  const auto& last = frames.back()["p"];
  double sum[3] = {0, 0, 0}, mass = 0;
  const TaskSimulation sim(robot, env, config);
  for (int i = 0; i < n; ++i) {
    if (j["voxels"][i]["part"].get<int>() != -1) continue;
    const double m = sim.model().mass[i];
    for (int a = 0; a < 3; ++a) sum[a] += m * last[3 * i + a].get<double>();
    mass += m;
  }
  EXPECT_NEAR(sum[0] / mass, plain.robot_end.x, 2e-6);
  EXPECT_NEAR(sum[1] / mass, plain.robot_end.y, 2e-6);
  EXPECT_NEAR(sum[2] / mass, plain.robot_end.z, 2e-6);
  EXPECT_DOUBLE_EQ(j["result"]["fitness"].get<double>(), plain.fitness);
  // Frame 0: the box at rest 15 voxels out, unrotated.
  const auto& first = frames[0];
  for (int i = 0; i < n; ++i) {
    if (j["voxels"][i]["part"].get<int>() != 0) continue;
    EXPECT_NEAR(first["q"][4 * i].get<double>(), 1.0, 1e-9);
    EXPECT_GE(first["p"][3 * i].get<double>(), 0.14 - 1e-9);
    EXPECT_LE(first["p"][3 * i].get<double>(), 0.16 + 1e-9);
  }
}

TEST(Trajectory, PiecewiseAdvanceEqualsOneRun) {
  const develop::Robot robot = testing::seed_robot(3);
  TaskConfig config = testing::short_config(0.04);
  config.boxes.push_back(BoxSpec{{0, 15}});
  config.targets.push_back({0.0137, 1});
  const physics::Environment env = physics::environment_preset("water");
  TaskSimulation whole(robot, env, config), pieces(robot, env, config);
  whole.run();
  for (double t = 0.0; t < 0.04; t += 0.0011) pieces.advance_to(t);
  pieces.run();
  EXPECT_TRUE(testing::identical(whole.result(), pieces.result()));
}

TEST(Trajectory, UnwritablePathIsAnError) {
  EXPECT_THROW(evaluate_and_record(testing::seed_robot(3), physics::environment_preset("ground"),
                                   testing::short_config(0.01), "/nonexistent-dir/x/traj.json"),
               OutputError);
}

}  // namespace
}  // namespace evovox::task
