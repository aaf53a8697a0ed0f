// The task and environment readings of docs/readings.md: the fitness unit, gravity, the floor and
// its friction, the three readings of the global damper, the box's material, each as the key
// says and with its physical consequence.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "helpers.h"
#include "task/scene.h"
#include "task/task_keys.h"

namespace evovox::task {
namespace {

using testing::centre_cube;
using testing::seed_robot;
using testing::short_config;

physics::Environment water() { return physics::environment_preset("water"); }

TEST(Readings, FitnessInMetresIsTheSameRunScoredInMetres) {
  const develop::Robot robot = seed_robot(1);
  TaskConfig metres = short_config(0.5);
  metres.fitness_unit = FitnessUnit::Metres;
  const EvaluationResult v = evaluate(robot, physics::environment_preset("ground"), short_config(0.5));
  const EvaluationResult m = evaluate(robot, physics::environment_preset("ground"), metres);
  EXPECT_TRUE(testing::same_bits(v.robot_end, m.robot_end));  // the run itself is unchanged
  EXPECT_DOUBLE_EQ(m.d_box, v.d_box * 0.01);                  // voxel size 1 cm
  EXPECT_DOUBLE_EQ(m.d_robot, v.d_robot * 0.01);
  EXPECT_GT(v.d_robot, 1.0);
  EXPECT_EQ(m.fitness, fitness_value(m.d_box, m.d_robot));
  EXPECT_NE(m.fitness, v.fitness);
  EXPECT_EQ(v.unit, "voxels");
  EXPECT_EQ(m.unit, "metres");
}

TEST(Readings, WaterWithoutGravityKeepsAPassiveRobotsHeight) {
  // Bone, never actuated: without gravity (and so without buoyancy) nothing acts on it.
  physics::Environment env = water();
  env.gravity = false;
  const EvaluationResult r = evaluate(centre_cube(develop::kBone), env, short_config(0.5));
  ASSERT_FALSE(r.diverged);
  EXPECT_EQ(r.robot_end.z, r.robot_start.z);
  EXPECT_EQ(r.robot_end.x, r.robot_start.x);
  // With gravity it settles onto the seabed: its weight less its buoyancy on the floor springs.
  const EvaluationResult g = evaluate(centre_cube(develop::kBone), water(), short_config(0.5));
  EXPECT_LT(g.robot_end.z, g.robot_start.z);
  EXPECT_GT(g.robot_end.z, g.robot_start.z - 1e-4);
}

TEST(Readings, WaterWithoutAFloorLetsADenseRobotSink) {
  // Bone (2000 kg/m^3) in water (995): with the seabed it rests, without it it sinks at about
  // (rho - rho_w) V g / c_g = 0.39 m/s per voxel (docs/fluid.md, "Magnitudes").
  physics::Environment env = water();
  env.floor = false;
  const EvaluationResult r = evaluate(centre_cube(develop::kBone), env, short_config(0.5));
  ASSERT_FALSE(r.diverged);
  EXPECT_LT(r.robot_end.z, r.robot_start.z - 0.02);
  EXPECT_LT(r.box_end[0].z, r.box_start[0].z - 0.01);  // the box (1100 kg/m^3) too, slower
}

TaskModel compiled(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config) {
  return compile_task(build_scene(robot, env, config));
}

TEST(Readings, FrictionOffZeroesEveryVoxelsFriction) {
  physics::Environment env = water();
  const TaskModel on = compiled(centre_cube(develop::kBone), env, TaskConfig{});
  env.friction = false;
  const TaskModel off = compiled(centre_cube(develop::kBone), env, TaskConfig{});
  for (int i = 0; i < off.model.n_voxels; ++i) {
    EXPECT_EQ(on.model.mu_static[i], 0.6);
    EXPECT_EQ(on.model.mu_kinetic[i], 0.5);
    EXPECT_EQ(off.model.mu_static[i], 0.0);
    EXPECT_EQ(off.model.mu_kinetic[i], 0.0);
  }
}

TEST(Readings, GlobalDamperAsRatioOffOrViscosity) {
  physics::Environment env = water();
  const develop::Robot robot = centre_cube(develop::kSoftMuscle);
  const TaskModel ratio = compiled(robot, env, TaskConfig{});
  env.global_damper = physics::GlobalDamper::Off;
  const TaskModel off = compiled(robot, env, TaskConfig{});
  env.global_damper = physics::GlobalDamper::Viscosity;
  const TaskModel viscous = compiled(robot, env, TaskConfig{});
  const double s = 0.01, radius = s * std::cbrt(3.0 / (4.0 * std::numbers::pi));
  const double per_face = std::numbers::pi * 8.9e-4 * radius;  // 6 pi mu R / 6
  for (int i = 0; i < ratio.model.n_voxels; ++i) {
    const physics::Model& m = ratio.model;
    EXPECT_DOUBLE_EQ(m.global_damp_lin[i], 8.9e-4 * 2 * std::sqrt(m.mass[i] * m.youngs[i] * s));
    EXPECT_EQ(off.model.global_damp_lin[i], 0.0);
    int exposed = 0;
    for (int f = 0; f < 6; ++f) exposed += m.voxel_link[6 * i + f] == physics::kNoLink ? 1 : 0;
    EXPECT_DOUBLE_EQ(viscous.model.global_damp_lin[i], exposed * per_face);
  }
  // The centre voxel of the robot's 3x3x3 cube has no exposed face: no viscous drag.
  EXPECT_EQ(viscous.model.global_damp_lin[viscous.robot_voxels[13]], 0.0);
}

TEST(Readings, TheBoxMaterialIsTheBoxKeys) {
  TaskConfig config;
  config.box_material.mu_static = 0.1;
  config.box_material.mu_kinetic = 0.05;
  config.box_material.density = 500;
  const TaskModel t = compiled(centre_cube(develop::kBone), water(), config);
  for (int i : t.box_voxels[0]) {
    EXPECT_EQ(t.model.mu_static[i], 0.1);
    EXPECT_EQ(t.model.mu_kinetic[i], 0.05);
    EXPECT_DOUBLE_EQ(t.model.mass[i], 500 * 1e-6);
  }
  for (int i : t.robot_voxels) EXPECT_EQ(t.model.mu_kinetic[i], 0.5);
}

TEST(Readings, AFrictionlessBoxSlidesFartherThanThePapersBox) {
  // The pushing robot of test_pusher.cpp, the paper's 10 s on the ground; the box's own friction
  // is all that differs: nothing holds a frictionless box once it is pushed.
  const develop::Robot robot = io::read_robot(std::string(EVOVOX_TEST_DATA) + "/task/pusher.json");
  TaskConfig slippery;
  slippery.box_material.mu_static = slippery.box_material.mu_kinetic = 0.0;
  const EvaluationResult paper = evaluate(robot, physics::environment_preset("ground"), TaskConfig{});
  const EvaluationResult ice = evaluate(robot, physics::environment_preset("ground"), slippery);
  ASSERT_GT(paper.d_box, 10.0);
  EXPECT_GT(ice.d_box, paper.d_box);
}

TEST(Readings, EveryReadingIsAKeyOfItsTable) {
  for (const char* key : {"fitness_unit"}) EXPECT_NE(task_keys().find(key), nullptr) << key;
  for (const char* key : {"global_damper", "gravity", "floor", "friction", "fluid", "fluid_density", "drag_mode",
                          "drag_coefficient", "global_damping"}) {
    EXPECT_NE(environment_keys().find(key), nullptr) << key;
  }
}

}  // namespace
}  // namespace evovox::task
