// Experiment configs: defaults, the shipped files, --set, the resolved config, and errors that
// name the key and what was expected.
#include <gtest/gtest.h>

#include <filesystem>

#include <fstream>
#include <sstream>

#include "experiment/config.h"
#include "experiment/quick_config.h"
#include "base/error.h"
#include "task/evaluate.h"
#include "support/temp_dir.h"
#include "support/text.h"
#include "support/results_files.h"

namespace evovox::experiment {
namespace {

const std::string kConfigs = std::string(EVOVOX_SOURCE_DIR) + "/configs/";

// The message of the InputError that parsing `text` (with `sets`) throws, or "" if none.
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_experiment(text, "test.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

using test::contains;

TEST(Config, DefaultsAreThePapers) {
  const ExperimentConfig c;
  EXPECT_EQ(c.conditions,
            (std::vector<Condition>{named_condition("ground"), named_condition("water"), named_condition("both")}));
  EXPECT_EQ(c.runs, 30);
  EXPECT_EQ(c.afp.population, 30);
  EXPECT_EQ(c.generations, 200);
  EXPECT_EQ(effective_afp(c).offspring, 30);
  EXPECT_EQ(c.afp.newcomers, 1);
  EXPECT_EQ(c.afp.crossover_rate, 0.9);
  EXPECT_EQ(c.afp.blx_alpha, 0.5);
  EXPECT_EQ(c.afp.tournament_size, 2);
  EXPECT_EQ(c.task.duration, 10.0);
  EXPECT_EQ(c.develop.steps, 100);
  EXPECT_EQ(c.palette.size(), 4u);
  EXPECT_EQ(config_environment(c, "ground").fluid_density, 1.2);
  EXPECT_EQ(config_environment(c, "water").fluid_density, 995.0);
}

TEST(Condition, NamesReadBackToTheirConditions) {
  EXPECT_EQ(paper_conditions(),
            (std::vector<Condition>{{"ground", {"ground"}}, {"water", {"water"}}, {"both", {"ground", "water"}}}));
  for (const Condition& c : paper_conditions()) EXPECT_EQ(named_condition(to_string(c)), c);
  try {
    parse_experiment("", "x.toml", {"experiment.conditions=lava"});
    FAIL() << "lava is not a condition";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--set experiment.conditions=lava: experiment.conditions[0]: expected an environment "
                 "(ground, water, ice, slope, moon or river), \"both\" or a table {name, environments}, "
                 "got \"lava\"");
  }
}

TEST(Config, PaperConfigsAreThePaperExactly) {
  const std::pair<const char*, std::vector<Condition>> files[] = {{"paper-ground.toml", {named_condition("ground")}},
                                                                  {"paper-water.toml", {named_condition("water")}},
                                                                  {"paper-both.toml", {named_condition("both")}}};
  const std::string defaults = resolved_toml(ExperimentConfig{});
  for (const auto& [file, conditions] : files) {
    const ExperimentConfig c = load_experiment(kConfigs + file);
    EXPECT_EQ(c.conditions, conditions) << file;
    EXPECT_EQ(c.runs, 30) << file;
    EXPECT_EQ(c.afp.population, 30) << file;
    EXPECT_EQ(c.generations, 200) << file;
    EXPECT_EQ(c.task.duration, 10.0) << file;
    // Everything else is the default.
    EXPECT_EQ(incompatible_keys(resolved_toml(c), defaults), std::vector<std::string>{}) << file;
  }
}

TEST(Config, QuickConfigIsBuiltInVerbatim) {
  EXPECT_EQ(test::read_file(kConfigs + "quick.toml"), std::string(kQuickConfig));
  const ExperimentConfig c = parse_experiment(kQuickConfig, "quick");
  EXPECT_EQ(c.conditions.size(), 3u);
  EXPECT_LE(c.runs, 5);
  EXPECT_LT(c.task.duration, 10.0);
}

TEST(Config, ResolvedConfigReadsBackToTheSameConfig) {
  const ExperimentConfig c = parse_experiment("[evolution]\npopulation = 7\n[task]\nduration = 0.25\n", "x.toml",
                                              {"materials.fat.density=950", "experiment.conditions=water,both",
                                               "develop.neighbourhood=face6", "environment.water.drag_mode=one-sided"});
  const std::string text = resolved_toml(c);
  const ExperimentConfig back = parse_experiment(text, "resolved.toml");
  EXPECT_EQ(resolved_toml(back).substr(resolved_toml(back).find("[experiment]")),
            text.substr(text.find("[experiment]")));
  EXPECT_EQ(back.afp.population, 7);
  EXPECT_EQ(back.task.duration, 0.25);
  EXPECT_EQ(back.palette[3].density, 950.0);
  EXPECT_EQ(back.conditions, (std::vector<Condition>{named_condition("water"), named_condition("both")}));
  EXPECT_EQ(config_environment(back, "water").drag_mode, physics::DragMode::OneSided);
  EXPECT_EQ(task::task_hash(config_environment(back, "water"), back.task),
            task::task_hash(config_environment(c, "water"), c.task));
  // The defaults round-trip too, the task's keys included.
  const ExperimentConfig d;
  const ExperimentConfig d2 = parse_experiment(resolved_toml(d), "resolved.toml");
  EXPECT_EQ(task::task_hash(config_environment(d2, "ground"), d2.task),
            task::task_hash(config_environment(d, "ground"), d.task));
  EXPECT_EQ(incompatible_keys(resolved_toml(d), resolved_toml(d2)), std::vector<std::string>{});
}

TEST(Config, SetOverridesAndIsRecorded) {
  const ExperimentConfig c =
      parse_experiment("[evolution]\npopulation = 7\n", "x.toml",
                       {"evolution.population=5", "task.duration=0.1", "experiment.conditions=[\"ground\"]",
                        "evolution.crossover_units=output", "output.best_robots=changed", "task.box.size=[2, 2, 2]",
                        "evolution.distinct_parents=false"});
  EXPECT_EQ(c.afp.population, 5);
  EXPECT_EQ(c.task.duration, 0.1);
  EXPECT_EQ(c.conditions, std::vector<Condition>{named_condition("ground")});
  EXPECT_EQ(c.crossover_units, UnitSet::Output);
  EXPECT_EQ(c.best_robots, BestRobots::Changed);
  EXPECT_EQ(c.task.box_size, (std::array<int, 3>{2, 2, 2}));
  EXPECT_FALSE(c.afp.distinct_parents);
  const std::string text = resolved_toml(c);
  EXPECT_TRUE(contains(text, "# config: x.toml\n")) << text;
  EXPECT_TRUE(contains(text, "# --set evolution.population=5\n")) << text;
  EXPECT_TRUE(contains(text, "# --set task.duration=0.1\n")) << text;
  EXPECT_TRUE(contains(text, "\npopulation = 5  #")) << text;
}

TEST(ExperimentConfig, TheResolvedConfigIsTheSameHoweverThePathToTheFileWasWritten) {
  const std::string relative = resolved_toml(parse_experiment("[evolution]\npopulation = 6\n", "configs/x.toml"));
  // An absolute spelling made here, so that no path of any machine is written in the test.
  const std::string path = std::filesystem::absolute("configs/x.toml").string();
  const std::string absolute = resolved_toml(parse_experiment("[evolution]\npopulation = 6\n", path));
  const std::string dotted =
      resolved_toml(parse_experiment("[evolution]\npopulation = 6\n", "./../evovox/configs/x.toml"));
  EXPECT_TRUE(contains(relative, "# config: x.toml\n")) << relative;
  EXPECT_EQ(relative, absolute);
  EXPECT_EQ(relative, dotted);
  EXPECT_TRUE(contains(resolved_toml(ExperimentConfig{}), "# config: (defaults)\n"));
}

TEST(Config, ErrorsNameTheKeyAndWhatWasExpected) {
  std::string e = error_of("[evolution]\npopsize = 3\n");
  EXPECT_TRUE(contains(e, "test.toml:2")) << e;
  EXPECT_TRUE(contains(e, "unknown key 'evolution.popsize'")) << e;
  EXPECT_TRUE(contains(e, "population")) << e;  // the known keys are listed

  e = error_of("[evolution]\npopulation = \"ten\"\n");
  EXPECT_TRUE(contains(e, "evolution.population: expected an integer from 2 to 100000, got the string \"ten\"")) << e;

  e = error_of("[evolution]\npopulation = 1\n");
  EXPECT_TRUE(contains(e, "evolution.population: expected an integer from 2 to 100000, got 1")) << e;

  e = error_of("[evolution]\ncrossover_rate = 1.5\n");
  EXPECT_TRUE(contains(e, "evolution.crossover_rate: expected a number in [0, 1], got 1.5")) << e;

  e = error_of("[experiment]\nconditions = [\"ground\", \"space\"]\n");
  EXPECT_TRUE(contains(e, "experiment.conditions")) << e;
  EXPECT_TRUE(contains(e, "\"space\"")) << e;

  e = error_of("[experiment]\nruns = 2.5\n");
  EXPECT_TRUE(contains(e, "experiment.runs: expected an integer")) << e;

  e = error_of("[materials.hard_muscle]\ndensity = -3\n");
  EXPECT_TRUE(contains(e, "materials.hard_muscle.density: expected a number > 0, got -3")) << e;

  e = error_of("[materials.soft_muscle]\nperiod = 0.03\n");
  EXPECT_TRUE(contains(e, "materials.soft_muscle.period")) << e;

  e = error_of("[develop]\ndesign_size = 10\n");
  EXPECT_TRUE(contains(e, "develop.design_size")) << e;

  e = error_of("[environment.mars]\nviscosity = 0\n");
  EXPECT_TRUE(contains(e, "unknown key 'environment.mars.viscosity'")) << e;

  e = error_of("[output]\nbest_robots = \"all\"\n");
  EXPECT_TRUE(contains(e, "output.best_robots: expected one of \"every\", \"changed\", \"none\"")) << e;

  e = error_of("[nonsense]\nx = 1\n");
  EXPECT_TRUE(contains(e, "unknown key 'nonsense'")) << e;

  e = error_of("evolution = 3\n");
  EXPECT_TRUE(contains(e, "evolution: expected a table")) << e;

  e = error_of("[evolution\npopulation = 3\n");
  EXPECT_TRUE(contains(e, "test.toml:1")) << e;
  EXPECT_TRUE(contains(e, "not valid TOML")) << e;

  e = error_of("[task]\nduration = -1.0\n");
  EXPECT_TRUE(contains(e, "duration")) << e;

  e = error_of("[task]\nspeed = 3\n");
  EXPECT_TRUE(contains(e, "speed")) << e;
}

TEST(Config, SetErrorsNameTheOverride) {
  std::string e = error_of("", {"evolution.popsize=4"});
  EXPECT_TRUE(contains(e, "--set evolution.popsize=4")) << e;
  EXPECT_TRUE(contains(e, "unknown key 'evolution.popsize'")) << e;
  e = error_of("", {"evolution.population=many"});
  EXPECT_TRUE(contains(e, "--set evolution.population=many: evolution.population: expected an integer")) << e;
  e = error_of("", {"noequals"});
  EXPECT_TRUE(contains(e, "expected KEY=VALUE")) << e;
  e = error_of("", {"task.duration=-2"});
  EXPECT_TRUE(contains(e, "duration")) << e;
}

// A line break in a --set (or a Python set= value) was parsed as more TOML ("v = 4\n[x]": half used)
// and written raw into config.toml's "# --set" line, which then no longer read back.
TEST(Config, ASetWithALineBreakIsRefusedAndCommentsAlwaysReadBack) {
  for (const std::string set : {"evolution.population=4\n[x]", "evolution.population=4\r", "task.duration=1\n"}) {
    const std::string e = error_of("", {set});
    EXPECT_TRUE(contains(e, "a control character (a line break?) in KEY=VALUE")) << e;
    EXPECT_FALSE(contains(e, "\n")) << e;  // quoted as \x0a, on one line
  }
  ExperimentConfig c = parse_experiment("", "c", {"evolution.population=6"});
  c.overrides.push_back("evolution.population=6\n[experiment]\nruns = 2");  // not through --set
  const std::string text = resolved_toml(c);
  EXPECT_TRUE(contains(text, "# --set evolution.population=6\\x0a[experiment]\\x0aruns = 2\n")) << text;
  const ExperimentConfig back = parse_experiment(text, "config.toml");
  EXPECT_EQ(back.afp.population, 6);
  EXPECT_EQ(back.runs, c.runs);
}

TEST(Config, MissingFile) {
  try {
    load_experiment("/nonexistent/experiment.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "/nonexistent/experiment.toml: cannot read the config file")) << e.what();
  }
}

TEST(Config, CompatibilityForResume) {
  const std::string a = resolved_toml(parse_experiment("", "a", {"evolution.generations=5"}));
  const std::string b = resolved_toml(parse_experiment("", "b", {"evolution.generations=9", "experiment.runs=3"}));
  EXPECT_EQ(incompatible_keys(a, b), std::vector<std::string>{});
  const std::string c = resolved_toml(parse_experiment("", "c", {"evolution.population=12", "task.duration=2"}));
  EXPECT_EQ(incompatible_keys(a, c), (std::vector<std::string>{"evolution.population", "task.duration"}));
}

TEST(Config, DocsListEveryKeyAsTheKeyTableDeclaresIt) {
  const std::string docs = test::read_file(std::string(EVOVOX_SOURCE_DIR) + "/docs/evolve.md");
  ASSERT_FALSE(docs.empty());
  for (const KeyInfo& k : listed_keys()) {
    // One row per key in the docs' tables, with the table's default, type, range and meaning.
    const std::string row =
        "| `" + k.key + "` | `" + k.fallback + "` | " + k.type + ", " + k.range + " | " + k.doc + " |";
    EXPECT_TRUE(contains(docs, row)) << "docs/evolve.md lacks the row\n" << row;
  }
}

}  // namespace
}  // namespace evovox::experiment
