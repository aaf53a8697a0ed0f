// Purity: an evaluation depends on (body, environment, task config) only, and the cache key on all
// of them.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <thread>
#include <vector>

#include "develop/body.h"
#include "helpers.h"
#include "task/evaluate.h"

namespace evovox::task {
namespace {

TEST(Determinism, SameBodyTwiceOrInAnotherOrderIsBitIdentical) {
  const develop::Robot a = testing::seed_robot(5);  // 35 hard-muscle voxels
  const develop::Robot b = testing::seed_robot(3);
  const TaskConfig config = testing::short_config(0.05);
  for (const char* env : {"ground", "water"}) {
    const physics::Environment e = physics::environment_preset(env);
    const EvaluationResult a1 = evaluate(a, e, config);
    const EvaluationResult b1 = evaluate(b, e, config);
    const EvaluationResult a2 = evaluate(a, e, config);
    const EvaluationResult b2 = evaluate(b, e, config);
    EXPECT_TRUE(testing::identical(a1, a2)) << env;
    EXPECT_TRUE(testing::identical(b1, b2)) << env;
    EXPECT_FALSE(testing::identical(a1, b1)) << env;
    EXPECT_FALSE(a1.diverged) << a1.reason;
    // The robot moved: this is not a trivially static scene.
    EXPECT_GT(physics::length(a1.robot_end - a1.robot_start), 1e-6);
  }
}

TEST(Determinism, ConcurrentEvaluationsAgree) {
  const develop::Robot a = testing::seed_robot(5);
  const TaskConfig config = testing::short_config(0.03);
  const physics::Environment e = physics::environment_preset("ground");
  const EvaluationResult alone = evaluate(a, e, config);
  EvaluationResult r1, r2;
  std::thread t1([&] { r1 = evaluate(a, e, config); });
  std::thread t2([&] { r2 = evaluate(a, e, config); });
  t1.join();
  t2.join();
  EXPECT_TRUE(testing::identical(alone, r1));
  EXPECT_TRUE(testing::identical(alone, r2));
}

TEST(CacheKey, ChangesWithEveryTaskAndEnvironmentSetting) {
  const develop::Robot robot = testing::seed_robot(5);
  const physics::Environment env = physics::environment_preset("ground");
  const TaskConfig config;
  const std::uint64_t base = cache_key(robot, env, config);
  EXPECT_EQ(base, cache_key(robot, env, TaskConfig{}));  // stable

  using EnvEdit = std::function<void(physics::Environment&)>;
  const std::vector<EnvEdit> env_edits = {
      [](auto& e) { e.name = "water"; },
      [](auto& e) { e.fluid_density = 1.3; },
      [](auto& e) { e.drag_coefficient = 1.1; },
      [](auto& e) { e.drag_mode = physics::DragMode::OneSided; },
      [](auto& e) { e.global_damping = 2e-5; },
      [](auto& e) { e.fluid = false; },
      [](auto& e) { e.global_damper = physics::GlobalDamper::Off; },
      [](auto& e) { e.global_damper = physics::GlobalDamper::Viscosity; },
      [](auto& e) { e.gravity = false; },
      [](auto& e) { e.floor = false; },
      [](auto& e) { e.friction = false; },
  };
  using TaskEdit = std::function<void(TaskConfig&)>;
  const std::vector<TaskEdit> task_edits = {
      [](auto& c) { c.duration = 9.0; },
      [](auto& c) { c.phase_update_interval = 0.002; },
      [](auto& c) { c.box_size[0] = 4; },
      [](auto& c) { c.box_size[2] = 2; },
      [](auto& c) { c.box_material.name = "crate"; },
      [](auto& c) { c.box_material.youngs_modulus = 2e7; },
      [](auto& c) { c.box_material.density = 1000; },
      [](auto& c) { c.box_material.cte = 0.01; },
      [](auto& c) { c.box_material.mu_static = 0.7; },
      [](auto& c) { c.box_material.mu_kinetic = 0.4; },
      [](auto& c) { c.box_material.rgba[1] = 0.5f; },
      [](auto& c) { c.boxes[0].centre[0] = 16; },
      [](auto& c) { c.boxes[0].centre[1] = 1; },
      [](auto& c) { c.boxes.push_back(BoxSpec{{-15, 0}}); },
      [](auto& c) { c.targets[0].t_start = 0.5; },
      [](auto& c) { c.targets[0].box = -1; },
      [](auto& c) { c.targets.push_back({5.0, -1}); },
      [](auto& c) { c.targets.clear(); },
      [](auto& c) { c.scored_box = 0; },
      [](auto& c) { c.dt_frac = 0.8; },
      [](auto& c) { c.bond_damping = 0.9; },
      [](auto& c) { c.collision_damping = 0.4; },
      [](auto& c) { c.max_speed = 50; },
      [](auto& c) { c.max_strain = 50; },
      [](auto& c) { c.fitness_unit = FitnessUnit::Metres; },
  };
  std::set<std::uint64_t> keys = {base};
  for (size_t i = 0; i < env_edits.size(); ++i) {
    physics::Environment e = env;
    env_edits[i](e);
    EXPECT_TRUE(keys.insert(cache_key(robot, e, config)).second) << "environment edit " << i;
  }
  for (size_t i = 0; i < task_edits.size(); ++i) {
    TaskConfig c = config;
    task_edits[i](c);
    EXPECT_TRUE(keys.insert(cache_key(robot, env, c)).second) << "task edit " << i;
  }
  EXPECT_NE(cache_key(robot, physics::environment_preset("water"), config), base);
}

TEST(CacheKey, BodyAndPaletteMatterTheGenomeDoesNot) {
  const develop::Robot robot = testing::seed_robot(5);
  const physics::Environment env = physics::environment_preset("water");
  const TaskConfig config;
  const std::uint64_t base = cache_key(robot, env, config);
  // The key from the body hash alone agrees for robots made with the paper's palette.
  EXPECT_EQ(cache_key(develop::body_hash(robot.cells), env, config), base);
  EXPECT_EQ(cache_key(develop::body_hash(develop::body_of(robot)), env, config), base);

  develop::Robot other = robot;
  other.genome.clear();
  EXPECT_EQ(cache_key(other, env, config), base);
  other.palette[0].name = "red muscle";
  other.palette[0].rgba = {0.9f, 0.1f, 0.1f, 1.0f};
  EXPECT_EQ(cache_key(other, env, config), base);  // names and colours do not enter the physics

  other = robot;
  other.cells.back().material = (other.cells.back().material + 1) % develop::kMaterialCount;
  EXPECT_NE(cache_key(other, env, config), base);
  other = robot;
  other.palette[0].youngs_modulus = 2e7;
  EXPECT_NE(cache_key(other, env, config), base);
  other = robot;
  other.palette[1].amplitude = 6.0;
  EXPECT_NE(cache_key(other, env, config), base);
  other = robot;
  other.voxel_size = 0.02;
  EXPECT_NE(cache_key(other, env, config), base);
  other = robot;
  other.design_space = {13, 13, 13};
  EXPECT_NE(cache_key(other, env, config), base);
}

}  // namespace
}  // namespace evovox::task
