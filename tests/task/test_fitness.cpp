// The fitness f = (1 + D_box) / (1 + D_robot) (docs/model.md §5) and the evaluation's result.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "base/rng.h"
#include "helpers.h"
#include "task/evaluate.h"

namespace evovox::task {
namespace {

using physics::Vec3;

TEST(Fitness, HandSetFinalState) {
  // The box pushed 2 voxels along +x; the robot ends 3 voxels behind its centre, 4 to the side.
  const double s = 0.01;
  const Vec3 box_start = {15 * s, 0, s}, box_end = {17 * s, 0, s}, robot_end = {14 * s, 4 * s, s};
  const Score sc = score(box_start, box_end, robot_end, s);
  EXPECT_NEAR(sc.d_box, 2.0, 1e-12);
  EXPECT_NEAR(sc.d_robot, 5.0, 1e-12);
  EXPECT_NEAR(sc.fitness, 3.0 / 6.0, 1e-12);
  // Distances are 3-D: a lifted box counts.
  EXPECT_NEAR(score(box_start, {15 * s, 0, 4 * s}, box_start, s).d_box, 3.0, 1e-12);
  // The voxel length is the unit.
  EXPECT_NEAR(score({0, 0, 0}, {0.06, 0, 0}, {0.06, 0.08, 0}, 0.02).fitness, 4.0 / 5.0, 1e-12);
}

TEST(Fitness, FormulaProperties) {
  Rng rng(5);
  for (int i = 0; i < 2000; ++i) {
    const double d_box = 30 * rng.uniform(0, 1), d_robot = 30 * rng.uniform(0, 1);
    const double f = fitness_value(d_box, d_robot);
    EXPECT_GT(f, 0.0);
    EXPECT_EQ(f > 1.0, d_box > d_robot) << d_box << " " << d_robot;
    EXPECT_LE(f, 1.0 + d_box);                          // at best the robot is at the box
    EXPECT_GT(fitness_value(d_box + 0.1, d_robot), f);  // pushing further is better
    EXPECT_LT(fitness_value(d_box, d_robot + 0.1), f);  // ending further away is worse
  }
  EXPECT_EQ(fitness_value(3.0, 3.0), 1.0);
  EXPECT_EQ(fitness_value(0.0, 0.0), 1.0);
  EXPECT_EQ(fitness_value(0.0, 15.0), 1.0 / 16.0);
}

TEST(Fitness, PassiveBodyDoesNotMove) {
  // A bone cube centred on the centre column, its centre of mass at (0, 0, 1) voxels: 15 voxels
  // from the box's centre (15, 0, 1); nothing moves, so f = 1 / (1 + 15).
  const develop::Robot robot = testing::centre_cube(develop::kBone);
  for (const std::string env : {"ground", "water"}) {
    const EvaluationResult r = evaluate(robot, physics::environment_preset(env), testing::short_config(0.3));
    ASSERT_FALSE(r.diverged) << r.reason;
    EXPECT_NEAR(r.d_box, 0.0, 0.01) << env;
    EXPECT_NEAR(r.d_robot, 15.0, 0.01) << env;
    EXPECT_NEAR(r.fitness, 1.0 / 16.0, 1e-3) << env;
    EXPECT_LT(r.fitness, 1.0);
    EXPECT_EQ(r.voxels, 27);
    EXPECT_EQ(r.scene_voxels, 54);
    EXPECT_EQ(r.env, env);
    EXPECT_EQ(r.scored_box, 0);
    EXPECT_GE(r.t_end, 0.3);
    EXPECT_NEAR(static_cast<double>(r.steps), 0.3 / r.dt, 1.0);
    EXPECT_GT(r.wall_s, 0.0);
  }
}

TEST(Evaluation, DivergedHasNoFitness) {
  TaskConfig config = testing::short_config(0.05);
  config.max_speed = 1e-9;  // anything that moves diverges
  const EvaluationResult r =
      evaluate(testing::centre_cube(develop::kHardMuscle), physics::environment_preset("ground"), config);
  EXPECT_TRUE(r.diverged);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_NE(r.reason.find("step"), std::string::npos) << r.reason;
  EXPECT_TRUE(std::isnan(r.fitness));
  EXPECT_TRUE(std::isnan(r.d_box));
  EXPECT_TRUE(std::isnan(r.d_robot));
  EXPECT_LT(r.t_end, 0.05);
  const nlohmann::json j = nlohmann::json::parse(result_json(r));
  EXPECT_TRUE(j["fitness"].is_null());
  EXPECT_TRUE(j["diverged"].get<bool>());
  EXPECT_EQ(j["reason"].get<std::string>(), r.reason);
  EXPECT_NE(result_text(r).find("diverged"), std::string::npos);
}

TEST(Evaluation, JsonHasTheDocumentedKeys) {
  const EvaluationResult r =
      evaluate(testing::centre_cube(develop::kBone), physics::environment_preset("water"), testing::short_config(0.01));
  const nlohmann::json j = nlohmann::json::parse(result_json(r));
  for (const char* key :
       {"env", "fitness", "d_box", "d_robot", "diverged", "reason", "steps", "dt", "voxels", "wall_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["env"], "water");
  EXPECT_DOUBLE_EQ(j["fitness"].get<double>(), r.fitness);
  EXPECT_EQ(j["steps"].get<long>(), r.steps);
  EXPECT_EQ(j["voxels"].get<int>(), 27);
  EXPECT_EQ(j["box_end"].size(), 1u);
}

TEST(Evaluation, NoBoxNoFitness) {
  TaskConfig config = testing::short_config(0.01);
  config.boxes.clear();
  config.targets.clear();
  const EvaluationResult r =
      evaluate(testing::centre_cube(develop::kHardMuscle), physics::environment_preset("ground"), config);
  EXPECT_FALSE(r.diverged);
  EXPECT_EQ(r.scored_box, -1);
  EXPECT_TRUE(std::isnan(r.fitness));
}

}  // namespace
}  // namespace evovox::task
