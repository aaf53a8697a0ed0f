// The readings of docs/readings.md as experiment keys: each in the key table with the default of
// docs/model.md, settable by --set with the table's messages, and the removal reading's split
// bodies invalid in the experiment's problem, so that AFP replaces them (docs/model.md §4.5).
#include <gtest/gtest.h>

#include <map>

#include "base/error.h"
#include "develop/body.h"
#include "develop/grow.h"
#include "experiment/config.h"
#include "experiment/robot_problem.h"

namespace evovox::experiment {
namespace {

// Every reading's key and its default, as --list-keys prints it.
const std::map<std::string, std::string> kReadings = {
    {"task.fitness_unit", "\"voxels\""},
    {"environment.water.gravity", "true"},
    {"environment.water.floor", "true"},
    {"environment.water.friction", "true"},
    {"environment.ground.global_damper", "\"ratio\""},
    {"environment.water.global_damper", "\"ratio\""},
    {"environment.water.global_damping", "0.00089"},
    {"environment.ground.global_damping", "1.8e-05"},
    {"environment.water.drag_mode", "\"two-sided\""},
    {"develop.materials", "\"every-step\""},
    {"develop.removals", "\"one-by-one\""},
    {"develop.morphogen_divisor", "\"cells\""},
    {"develop.bias_units", "\"input-and-hidden\""},
    {"task.box.mu_static", "0.6"},
    {"task.box.mu_kinetic", "0.5"},
    {"task.box.density", "1100.0"},
    {"environment.ground.fluid", "true"},
    {"environment.ground.fluid_density", "1.2"},
    {"environment.ground.drag_coefficient", "1.0"},
    {"evolution.crossover_units", "\"any\""},
    {"develop.threshold", "0.5"},
};

TEST(Readings, EveryReadingIsAKeyWithThePapersDefault) {
  std::map<std::string, std::string> found;
  for (const KeyInfo& k : config_keys()) found[k.key] = k.fallback;
  for (const auto& [key, fallback] : kReadings) {
    ASSERT_TRUE(found.count(key)) << key;
    EXPECT_EQ(found[key], fallback) << key;
  }
}

TEST(Readings, SetChoosesAReadingAndTheResolvedConfigSaysSo) {
  const ExperimentConfig c = parse_experiment(
      "", "test.toml",
      {"develop.removals=together", "develop.materials=when-added", "develop.morphogen_divisor=occupied",
       "develop.bias_units=input", "task.fitness_unit=metres", "environment.water.global_damper=viscosity",
       "environment.water.gravity=false", "environment.water.floor=false", "environment.water.friction=false"});
  EXPECT_EQ(c.develop.removals, develop::Removals::Together);
  EXPECT_EQ(c.develop.materials, develop::MaterialUpdate::WhenAdded);
  EXPECT_EQ(c.develop.morphogen_divisor, develop::MorphogenDivisor::Occupied);
  EXPECT_EQ(c.develop.bias_units, develop::BiasUnits::Input);
  EXPECT_EQ(c.task.fitness_unit, task::FitnessUnit::Metres);
  EXPECT_EQ(config_environment(c, "water").global_damper, physics::GlobalDamper::Viscosity);
  EXPECT_FALSE(config_environment(c, "water").gravity || config_environment(c, "water").floor ||
               config_environment(c, "water").friction);
  EXPECT_TRUE(config_environment(c, "ground").gravity && config_environment(c, "ground").floor &&
              config_environment(c, "ground").friction);
  const std::string resolved = resolved_toml(c);
  for (const char* line : {"removals = \"together\"", "materials = \"when-added\"", "bias_units = \"input\"",
                           "global_damper = \"viscosity\"", "fitness_unit = \"metres\""}) {
    EXPECT_NE(resolved.find(line), std::string::npos) << line;
  }
  const ExperimentConfig back = parse_experiment(resolved, "resolved");
  EXPECT_EQ(back.develop.removals, develop::Removals::Together);
  EXPECT_EQ(config_environment(back, "water").global_damper, physics::GlobalDamper::Viscosity);
}

TEST(Readings, AnUnknownReadingIsRefusedWithTheChoices) {
  try {
    parse_experiment("", "test.toml", {"develop.removals=all"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set develop.removals=all: develop.removals: expected one of "
                                         "\"one-by-one\", \"together\", got \"all\""),
              std::string::npos)
        << e.what();
  }
}

TEST(Readings, ASplitBodyIsInvalidInTheProblemAndThusReplaced) {
  const ExperimentConfig together = parse_experiment("", "test.toml", {"develop.removals=together"});
  const RobotProblem problem(together, named_condition("ground"));
  const RobotProblem paper(ExperimentConfig{}, named_condition("ground"));
  develop::Grower grower(together.develop);
  int splits = 0;
  for (std::uint64_t seed = 1; seed <= 300 && splits < 3; ++seed) {
    const develop::Genome g = develop::random_genome(seed);
    if (grower.grow(g).split_at == 0) continue;
    ++splits;
    const evolve::Genes genes(g.begin(), g.end());
    const auto split = problem.develop(genes);
    EXPECT_FALSE(split->valid);
    EXPECT_EQ(split->invalid_reason, "more than one body");
    EXPECT_NE(paper.develop(genes)->invalid_reason, "more than one body");
  }
  EXPECT_GT(splits, 0);
}

}  // namespace
}  // namespace evovox::experiment
