// --config and --set on `evovox develop` and `evovox evaluate` (apps/evovox/config_options.h): the
// same keys, readings and messages as `evovox evolve`; one robot grown and scored under any reading.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "develop/body.h"
#include "develop/grow.h"
#include "experiment/config.h"
#include "io/genome_json.h"
#include "io/robot_json.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "task/evaluate.h"
#include "support/text.h"

namespace evovox::test {
namespace {

nlohmann::json first_json(const std::string& output) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] == '{') return nlohmann::json::parse(line);
  return {};
}

const std::string kGenome = std::string(EVOVOX_SOURCE_DIR) + "/tests/data/develop/genome_plus_x.json";

TEST(ConfigOptions, DevelopGrowsUnderTheReadingItIsGiven) {
  const TempDir dir;
  const std::string robot = dir.file("robot.json");
  for (const std::string reading : {"develop.materials=when-added", "develop.bias_units=input",
                                    "develop.morphogen_divisor=occupied", "develop.removals=together"}) {
    const CommandResult r = run_evovox("develop --seed 5 --first -o " + robot + " --set " + reading);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const develop::Genome genome = develop::random_genome(5);
    const experiment::ExperimentConfig config = experiment::parse_experiment("", "test", {reading});
    EXPECT_EQ(develop::body_of(io::read_robot(robot)), develop::grow(genome, config.develop).body) << reading;
  }
}

TEST(ConfigOptions, DevelopReadsAConfigFileAsSetDoes) {
  const TempDir dir;
  const std::string file = dir.file("readings.toml"), a = dir.file("a.json"), b = dir.file("b.json");
  write_file(file, "[develop]\nmaterials = \"when-added\"\n[materials]\nvoxel_size = 0.02\n");
  ASSERT_EQ(run_evovox("develop --seed 3 -o " + a + " --config " + file).exit_code, 0);
  ASSERT_EQ(
      run_evovox("develop --seed 3 -o " + b + " --set develop.materials=when-added --set materials.voxel_size=0.02")
          .exit_code,
      0);
  EXPECT_EQ(read_text(a), read_text(b));
  EXPECT_EQ(io::read_robot(a).voxel_size, 0.02);
}

TEST(ConfigOptions, DevelopRefusesWhatItWouldIgnoreAndBadValues) {
  CommandResult r = run_evovox("develop --seed 1 --set evolution.population=4");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "--set evolution.population=4: develop uses only the keys develop.*, materials.*"))
      << r.output;
  r = run_evovox("develop --seed 1 --set task.duration=1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "only with --evaluate")) << r.output;
  r = run_evovox("develop --seed 1 --set develop.removals=all");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "--set develop.removals=all: develop.removals: expected one of \"one-by-one\", "
                       "\"together\", got \"all\""))
      << r.output;
}

TEST(ConfigOptions, DevelopEvaluatesUnderTheConfigsEnvironment) {
  const CommandResult r = run_evovox("develop --genome " + kGenome +
                                     " --evaluate water --set task.duration=0.05 --set task.fitness_unit=metres");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "water: fitness")) << r.output;
  EXPECT_TRUE(contains(r.output, " metres); ")) << r.output;
  EXPECT_TRUE(contains(r.output, "0.050 s simulated")) << r.output;
}

struct Robot {
  TempDir dir;
  std::string path = dir.file("robot.json");
  Robot() { EXPECT_EQ(run_evovox("develop --seed 1 -o " + path).exit_code, 0); }
};

TEST(ConfigOptions, EvaluateScoresUnderTheReadingItIsGiven) {
  const Robot robot;
  const std::string base = "evaluate " + robot.path + " --env water --duration 0.2 --json";
  const CommandResult r = run_evovox(base + " --set environment.water.global_damper=off");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  physics::Environment env = physics::environment_preset("water");
  env.global_damper = physics::GlobalDamper::Off;
  task::TaskConfig config;
  config.duration = 0.2;
  const task::EvaluationResult expected = task::evaluate(io::read_robot(robot.path), env, config);
  EXPECT_EQ(first_json(r.output)["fitness"].get<double>(), expected.fitness);
  const double ratio = first_json(run_evovox(base).output)["fitness"].get<double>();
  EXPECT_NE(ratio, expected.fitness);
}

// --env names any preset, or with --config one of the file's environments; each is scored as its
// record says, under its name.
TEST(ConfigOptions, EvaluateScoresAnyNamedEnvironment) {
  const Robot robot;
  const TempDir dir;
  const std::string file = dir.file("murky.toml");
  write_file(file, "[environment.murky]\nextends = \"water\"\ndrag_coefficient = 2\n");
  const CommandResult r =
      run_evovox("evaluate " + robot.path + " --env ice,murky --duration 0.2 --json --config " + file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(r.output);
  std::vector<nlohmann::json> results;
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line[0] == '{') results.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(results.size(), 2u);
  task::TaskConfig config;
  config.duration = 0.2;
  physics::Environment murky = physics::environment_preset("water");
  murky.name = "murky", murky.drag_coefficient = 2;
  const develop::Robot grown = io::read_robot(robot.path);
  EXPECT_EQ(results[0]["env"], "ice");
  EXPECT_EQ(results[0]["fitness"].get<double>(),
            task::evaluate(grown, physics::environment_preset("ice"), config).fitness);
  EXPECT_EQ(results[1]["env"], "murky");
  EXPECT_EQ(results[1]["fitness"].get<double>(), task::evaluate(grown, murky, config).fitness);
  // Without the file, murky is no environment: refused before any work, with the names known.
  const CommandResult bad = run_evovox("evaluate " + robot.path + " --env murky --duration 0.2");
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_TRUE(contains(bad.output,
                       "--env: unknown environment 'murky' (expected ground, water, ice, slope, moon or "
                       "river)"))
      << bad.output;
  EXPECT_FALSE(contains(bad.output, "fitness")) << bad.output;
}

TEST(ConfigOptions, EvaluateInMetresScalesTheDistancesByTheVoxelSize) {
  const Robot robot;
  const TempDir dir;
  const std::string file = dir.file("metres.toml");
  write_file(file, "[task]\nfitness_unit = \"metres\"\n");
  const std::string base = "evaluate " + robot.path + " --env ground --duration 0.2 --json";
  const nlohmann::json voxels = first_json(run_evovox(base).output);
  const nlohmann::json metres = first_json(run_evovox(base + " --config " + file).output);
  EXPECT_DOUBLE_EQ(metres["d_box"].get<double>(), voxels["d_box"].get<double>() * 0.01);
  EXPECT_DOUBLE_EQ(metres["d_robot"].get<double>(), voxels["d_robot"].get<double>() * 0.01);
}

TEST(ConfigOptions, EvaluateKeepsTheScenarioUnderTheSets) {
  const Robot robot;
  const CommandResult r =
      run_evovox("evaluate " + robot.path + " --env ground --scenario multi-target --set task.duration=0.05 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = first_json(r.output);
  EXPECT_EQ(j["box_end"].size(), 5u);  // the multi-target scenario's five boxes
  EXPECT_GE(j["t_end"].get<double>(), 0.05);
  EXPECT_LT(j["t_end"].get<double>(), 0.051);
}

TEST(ConfigOptions, EvaluateRefusesGrowthKeys) {
  const Robot robot;
  const CommandResult r = run_evovox("evaluate " + robot.path + " --env ground --set develop.steps=3");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "--set develop.steps=3: evaluate uses only the keys environment.*, task.*"))
      << r.output;
}

}  // namespace
}  // namespace evovox::test
