// Purity: an evaluation depends on (body, environment, task config) only, and the cache key on all
// of them.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <thread>
#include <vector>

#include "develop/body.h"
#include "develop/material_keys.h"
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
      [](auto& c) {
        c.boxes.push_back(BoxSpec{{-15, 0}});
      },
      [](auto& c) { c.targets[0].t_start = 0.5; },
      [](auto& c) { c.targets[0].box = -1; },
      [](auto& c) {
        c.targets.push_back({5.0, -1});
      },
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

// Other values of the kind of `text` (a TOML value): a boolean flipped, a number moved, a string
// renamed, an array with every element halved and moved.
std::vector<std::string> variants(const std::string& text) {
  const toml::table t = toml::parse("v = " + text);
  const toml::node& v = *t.get("v");
  if (v.is_boolean()) return {text == "true" ? "false" : "true"};
  if (v.is_string()) return {"\"another\""};
  if (const toml::array* a = v.as_array()) {
    std::vector<std::string> half, moved;
    for (const toml::node& e : *a) {
      half.push_back(toml_double(e.value<double>().value_or(0.0) / 2));
      moved.push_back(toml_double(e.value<double>().value_or(0.0) / 2 + 0.25));
    }
    return {bracketed(half), bracketed(moved)};
  }
  const double x = v.value<double>().value_or(0.0);
  return {toml_double(x * 2 + 1), toml_double(x / 2), toml_double(0.0)};
}

// Another value `key` accepts for `m`, as TOML text, or "" if it accepts none but the one it has.
std::string other_accepted_value(const Key<develop::RobotMaterial>& key, const develop::RobotMaterial& m) {
  const std::string now = key.get(m);
  for (const std::string& text : variants(now)) {
    develop::RobotMaterial scratch = m;
    const toml::table t = toml::parse("v = " + text);
    try {
      key.set(scratch, *t.get("v"), Site{"test", key.name});
    } catch (const InputError&) {
      continue;
    }
    if (key.get(scratch) != now) return text;
  }
  return "";
}

// The robot part of the cache key is driven by the palette's key table: every field that is not a
// name or a colour changes it, so a field added to the table cannot be missing from the hash.
TEST(CacheKey, EveryPhysicalFieldOfTheMaterialTableChangesTheRobotHash) {
  const develop::Robot robot = testing::seed_robot(5);
  const std::uint64_t base = robot_settings_hash(robot);
  for (const Key<develop::RobotMaterial>& key : develop::robot_material_keys().keys()) {
    for (std::size_t i = 0; i < robot.palette.size(); ++i) {
      const std::string text = other_accepted_value(key, robot.palette[i]);
      if (text.empty()) {
        EXPECT_EQ(key.range, "equal to 0") << key.name << ": only a key fixed to one value cannot change";
        continue;
      }
      develop::Robot other = robot;
      const toml::table t = toml::parse("v = " + text);
      key.set(other.palette[i], *t.get("v"), Site{"test", key.name});
      if (develop::is_appearance_key(key.name)) {
        EXPECT_EQ(robot_settings_hash(other), base) << key.name << " = " << text << " of material " << i;
      } else {
        EXPECT_NE(robot_settings_hash(other), base) << key.name << " = " << text << " of material " << i;
      }
    }
  }
}

// A field set outside the keys' ranges still enters the hash (the hash reads every field's value).
TEST(CacheKey, ThePoissonRatioEntersTheRobotHash) {
  const develop::Robot robot = testing::seed_robot(5);
  develop::Robot other = robot;
  other.palette[2].poisson_ratio = 0.3;
  EXPECT_NE(robot_settings_hash(other), robot_settings_hash(robot));
}

// The keys as the field-by-field hash of before computed them (checked against it when the material
// table came to drive the hash): a running experiment resumes from checkpoints whose cache holds them.
TEST(CacheKey, ThePaperRobotsKeysAreThoseOfBefore) {
  const develop::Robot robot = testing::seed_robot(5);
  EXPECT_EQ(hex64(robot_settings_hash(develop::make_robot(develop::Body{}, nullptr))), "62458e7e487392bc");
  EXPECT_EQ(hex64(cache_key(robot, physics::environment_preset("ground"), TaskConfig{})), "c0fdb4f392d14a2a");
  EXPECT_EQ(hex64(cache_key(robot, physics::environment_preset("water"), TaskConfig{})), "32aca3daa2e822fa");
}

}  // namespace
}  // namespace evovox::task
