// The environment keys added after the paper's two environments (docs/environments.md):
// gravity_acc, floor_slope, floor_slope_direction, friction_scale and current. At their neutral
// values they leave the evaluation cache key of today's configs as it was; set, they reach the
// scene and the key; out of range, they fail naming the key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/error.h"
#include "task/evaluate.h"
#include "task/scene.h"
#include "task/task_keys.h"

namespace evovox::task {
namespace {

using E = physics::Environment;

// The environment keys that existed before these, in table order.
const std::vector<std::string> kKeysOfBefore = {"fluid_density", "global_damping", "drag_coefficient",
                                                "drag_mode",     "fluid",          "global_damper",
                                                "gravity",       "floor",          "friction"};

// The text task_hash hashed before the new keys: the keys of before only.
std::uint64_t hash_of_before(const std::string& name, const E& env, const TaskConfig& c) {
  std::vector<Key<E>> old;
  for (const Key<E>& k : environment_keys().keys()) {
    if (std::find(kKeysOfBefore.begin(), kKeysOfBefore.end(), k.name) != kKeysOfBefore.end()) old.push_back(k);
  }
  EXPECT_EQ(old.size(), kKeysOfBefore.size());
  return key_text_hash(name + "\n" + KeyTable<E>(old).toml(env, false) + task_keys().toml(c, false));
}

// `env` with `text` (TOML of environment keys) applied.
E with(E env, const std::string& text) {
  environment_keys().apply(toml::parse(text), env, [](const std::string&, const toml::node&) { return "test"; });
  return env;
}

TEST(EnvironmentKeys, TodaysGroundAndWaterKeepTheirCacheKeys) {
  for (const char* name : {"ground", "water"}) {
    const E env = physics::environment_preset(name);
    EXPECT_EQ(task_hash(env, TaskConfig{}), hash_of_before(name, env, TaskConfig{})) << name;
    // An old key set to a non-default value is hashed as before, too (old configs and checkpoints
    // that say gravity = false).
    const E off = with(env, "gravity = false\nfriction = false");
    EXPECT_EQ(task_hash(off, TaskConfig{}), hash_of_before(name, off, TaskConfig{})) << name;
  }
}

// The paper's two environments as the code of before made them (a default record with the medium
// set), not through the presets table: the preset's cache key is theirs.
TEST(EnvironmentKeys, GroundAndWaterPresetsHashAsTheRecordsOfBefore) {
  E ground, water;
  ground.fluid_density = 1.2, ground.global_damping = 1.8e-5;
  water.fluid_density = 995.0, water.global_damping = 8.9e-4;
  EXPECT_EQ(task_hash(physics::environment_preset("ground"), TaskConfig{}),
            hash_of_before("ground", ground, TaskConfig{}));
  EXPECT_EQ(task_hash(physics::environment_preset("water"), TaskConfig{}),
            hash_of_before("water", water, TaskConfig{}));
}

TEST(EnvironmentKeys, AnEnvironmentSectionOfBeforeReadsAsTheSamePhysics) {
  // What an older resolved config.toml (or checkpoint) says of water: the keys of before only,
  // gravity as a boolean. Read now, it is the same environment, with the new keys at neutral.
  const E water = physics::environment_preset("water");
  std::vector<Key<E>> old;
  for (const std::string& name : kKeysOfBefore) old.push_back(*environment_keys().find(name));
  E read = with(physics::environment_preset("ground"), KeyTable<E>(old).toml(water, false));
  read.name = water.name;
  EXPECT_EQ(environment_keys().toml(read, false), environment_keys().toml(water, false));
  EXPECT_EQ(task_hash(read, TaskConfig{}), task_hash(water, TaskConfig{}));
}

TEST(EnvironmentKeys, EachNewKeySetAwayFromNeutralChangesTheCacheKey) {
  const E water = physics::environment_preset("water");
  const std::uint64_t base = task_hash(water, TaskConfig{});
  for (const char* text : {"gravity_acc = 1.62", "floor_slope = 10", "floor_slope_direction = 90",
                           "friction_scale = 0.1", "current = [0.05, 0, 0]"}) {
    EXPECT_NE(task_hash(with(water, text), TaskConfig{}), base) << text;
  }
}

TEST(EnvironmentKeys, TheResolvedConfigWritesEveryNewKey) {
  const std::string text = environment_keys().toml(physics::environment_preset("ground"), false);
  for (const char* key :
       {"\ngravity_acc = ", "\nfloor_slope = ", "\nfloor_slope_direction = ", "\nfriction_scale = ", "\ncurrent = ["}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  // And reads back to the same environment.
  const E river = with(physics::environment_preset("water"), "current = [0.05, 0, 0]\nfloor_slope = 5");
  const E back = with(E{}, environment_keys().toml(river, false));
  EXPECT_EQ(environment_keys().toml(back, false), environment_keys().toml(river, false));
}

TEST(EnvironmentKeys, TheKeysReachTheScenesSettings) {
  const E env = with(physics::environment_preset("water"),
                     "gravity_acc = 1.62\nfloor_slope = 10\nfloor_slope_direction = 45\n"
                     "friction_scale = 0.25\ncurrent = [0.05, -0.01, 0]");
  physics::Settings s;
  physics::apply_environment(env, s);
  EXPECT_EQ(s.gravity_acc, -1.62);
  EXPECT_EQ(s.floor_slope, 10.0);
  EXPECT_EQ(s.floor_slope_direction, 45.0);
  EXPECT_EQ(s.friction_scale, 0.25);
  EXPECT_EQ(s.fluid.current, (std::array<double, 3>{0.05, -0.01, 0}));
}

TEST(EnvironmentKeys, OutOfRangeValuesNameTheKey) {
  const E ground = physics::environment_preset("ground");
  for (const char* text : {"floor_slope = 90", "floor_slope = -1", "friction_scale = -0.5", "gravity_acc = -9.8",
                           "current = [0.05, 0]", "floor_slope_direction = \"east\""}) {
    try {
      with(ground, text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      const std::string key(text, std::string(text).find(' '));
      EXPECT_NE(std::string(e.what()).find(key + ": expected"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace evovox::task
