// Scenario files: keys over a base config, clear errors.
#include <gtest/gtest.h>

#include <fstream>

#include "support/temp_dir.h"
#include "helpers.h"
#include "base/error.h"
#include "task/scenario_toml.h"

namespace evovox::task {
namespace {

const physics::Environment kGround = physics::environment_preset("ground");

std::string write(const test::TempDir& dir, const std::string& text) {
  const std::string path = dir.file("scenario.toml");
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_scenario(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScenarioToml, TheExampleFileIsTheBuiltInMultiTargetScene) {
  const TaskConfig file = read_scenario(std::string(EVOVOX_SOURCE_DIR) + "/configs/scenario-multi-target.toml");
  const std::uint64_t body = 1;
  EXPECT_EQ(cache_key(body, kGround, file), cache_key(body, kGround, multi_target_config()));
  EXPECT_EQ(cache_key(body, kGround, load_scenario("multi-target")), cache_key(body, kGround, multi_target_config()));
  EXPECT_EQ(cache_key(body, kGround, load_scenario("paper")), cache_key(body, kGround, TaskConfig{}));
}

TEST(ScenarioToml, KeysOverrideTheBase) {
  const test::TempDir dir;
  const TaskConfig c = read_scenario(write(dir, R"(
duration = 2
phase_update_interval = 0.005
[box]
size = [2, 3, 1]
density = 1500
[[boxes]]
centre = [-15, 0.5]
[physics]
dt_frac = 0.5
)"));
  EXPECT_EQ(c.duration, 2.0);
  EXPECT_EQ(c.phase_update_interval, 0.005);
  EXPECT_EQ(c.box_size, (std::array<int, 3>{2, 3, 1}));
  EXPECT_EQ(c.box_material.density, 1500.0);
  EXPECT_EQ(c.box_material.youngs_modulus, 1e7);  // kept from the base
  ASSERT_EQ(c.boxes.size(), 1u);
  EXPECT_EQ(c.boxes[0].centre, (std::array<double, 2>{-15, 0.5}));
  ASSERT_EQ(c.targets.size(), 1u);  // the base's schedule: box 0 from t = 0
  EXPECT_EQ(c.dt_frac, 0.5);
  EXPECT_EQ(c.bond_damping, 1.0);
  // On the multi-target base.
  const TaskConfig m = read_scenario(write(dir, "base = \"multi-target\"\nduration = 30\n"));
  EXPECT_EQ(m.boxes.size(), 5u);
  EXPECT_EQ(m.duration, 30.0);
}

TEST(ScenarioToml, ATableInsideAnotherFile) {
  const toml::table t = toml::parse("[task]\nduration = 3.5\n[[task.targets]]\nt_start = 1\nbox = 0\n");
  const TaskConfig c = task_config_from_toml(*t["task"].as_table(), "experiment.toml [task]");
  EXPECT_EQ(c.duration, 3.5);
  ASSERT_EQ(c.targets.size(), 1u);
  EXPECT_EQ(c.targets[0].t_start, 1.0);
  try {
    task_config_from_toml(*toml::parse("base = \"paper\"").as_table(), "experiment.toml [task]");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'base'"), std::string::npos) << e.what();
  }
}

TEST(ScenarioToml, ErrorsNameTheFileAndTheKey) {
  const test::TempDir dir;
  const struct {
    const char* text;
    const char* key;
  } cases[] = {
      {"durations = 3", "unknown key 'durations' (the top-level keys are duration,"},
      {"duration = \"ten\"", ":1: duration: expected a number > 0, got the string \"ten\""},
      {"duration = -1", ":1: duration: expected a number > 0, got -1"},
      {"phase_update_interval = -0.1", "phase_update_interval: expected a number >= 0, got -0.1"},
      {"[box]\nsize = [3, 3]", ":2: box.size: expected an array of 3 integers"},
      {"[box]\nsize = [3, 3, 0]", "box.size: expected an array of 3 integers, each in [1, 100], got [3, 3, 0]"},
      {"[box]\ncolour = 1", "unknown key 'box.colour' (the keys of [box] are size,"},
      {"[box]\ndensity = 0", "box.density: expected a number > 0, got 0"},
      {"[[boxes]]\ncentre = [1, 2, 3]", "boxes[0]: expected {centre = [x, y]}"},
      {"[[boxes]]\nwhere = [1, 2]",
       "boxes[0]: expected {centre = [x, y]} with x and y in [-1000, 1000], got {where = [1, 2]}"},
      {"[[targets]]\nt_start = 0\nbox = 3", "targets[0].box: expected a box index 0..0 or -1"},
      {"[[targets]]\nt_start = 0", "targets[0]: expected {t_start = seconds >= 0, box = an index into boxes or -1}"},
      {"[[targets]]\nt_start = 5\nbox = 0\n[[targets]]\nt_start = 1\nbox = 0",
       "targets[1].t_start: must not be earlier"},
      {"scored_box = 2", "scored_box: expected -1 (the final target) or a box index 0..0, got 2"},
      {"[physics]\ndt = 0.1", "unknown key 'physics.dt' (the keys of [physics] are dt_frac,"},
      {"[physics]\ndt_frac = 0", "physics.dt_frac: expected a number > 0, got 0"},
      {"base = \"nope\"", ":1: base: expected one of \"paper\", \"multi-target\", got \"nope\""},
      {"duration = ", "scenario.toml"},
  };
  for (const auto& c : cases) {
    const std::string path = write(dir, c.text);
    const std::string message = error_of(path);
    EXPECT_NE(message.find(c.key), std::string::npos) << c.text << "\n -> " << message;
    EXPECT_NE(message.find(path), std::string::npos) << message;
  }
  EXPECT_NE(error_of(dir.file("missing.toml")).find("missing.toml"), std::string::npos);
  EXPECT_THROW(load_scenario("no-such-scenario"), InputError);
}

}  // namespace
}  // namespace evovox::task
