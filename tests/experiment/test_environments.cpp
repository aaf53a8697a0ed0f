// Named environments in a config (docs/environments.md, "Defining an environment"): a preset's
// section edits it, a new name starts from `extends` (chains, cycles refused), --set reaches any
// name, the resolved config writes the environments the conditions use; conditions as named sets,
// and every refusal with its key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/error.h"
#include "experiment/config.h"
#include "support/text.h"
#include "task/evaluate.h"
#include "task/task_keys.h"

namespace evovox::experiment {
namespace {

using test::contains;

// The message parse_experiment throws for `text` and `sets`, or "" if it reads.
std::string config_refusal(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_experiment(text, "x.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The environment's keys as TOML (its name aside): what two records share when they are the same world.
std::string keys_text(const physics::Environment& e) { return task::environment_keys().toml(e, false); }

TEST(Environments, APresetsSectionEditsThePreset) {
  const ExperimentConfig c = parse_experiment("[environment.ice]\nfriction_scale = 0.2\n", "x.toml");
  physics::Environment expected = physics::environment_preset("ice");
  expected.friction_scale = 0.2;
  EXPECT_TRUE(config_environment(c, "ice") == expected);
  EXPECT_TRUE(config_environment(c, "ground") == physics::environment_preset("ground"));
}

TEST(Environments, ANewNameStartsFromGroundOrFromWhatItExtends) {
  const ExperimentConfig c = parse_experiment(
      "[environment.sand]\nfriction_scale = 2\n[environment.murky]\nextends = \"water\"\ndrag_coefficient = 2\n",
      "x.toml");
  physics::Environment sand = physics::environment_preset("ground"), murky = physics::environment_preset("water");
  sand.name = "sand", sand.friction_scale = 2;
  murky.name = "murky", murky.drag_coefficient = 2;
  EXPECT_TRUE(config_environment(c, "sand") == sand);
  EXPECT_TRUE(config_environment(c, "murky") == murky);
}

TEST(Environments, ExtendsFollowsChainsAndTheConfigsEditsOfItsBase) {
  // deep extends mid extends water, whose section here edits it: each starts from its base as edited.
  const ExperimentConfig c = parse_experiment(
      "[environment.deep]\nextends = \"mid\"\ncurrent = [0.1, 0, 0]\n"
      "[environment.mid]\nextends = \"water\"\nfriction_scale = 0.5\n"
      "[environment.water]\ndrag_coefficient = 3\n",
      "x.toml");
  physics::Environment expected = physics::environment_preset("water");
  expected.name = "deep", expected.drag_coefficient = 3, expected.friction_scale = 0.5, expected.current = {0.1, 0, 0};
  EXPECT_TRUE(config_environment(c, "deep") == expected);
  EXPECT_EQ(config_environment(c, "mid").current, (std::array<double, 3>{0, 0, 0}));
}

TEST(Environments, SetReachesAnyEnvironmentName) {
  const ExperimentConfig c = parse_experiment(
      "", "x.toml",
      {"environment.mud.extends=water", "environment.mud.friction_scale=3", "environment.river.current=[0, 0.05, 0]"});
  EXPECT_EQ(config_environment(c, "mud").friction_scale, 3.0);
  EXPECT_EQ(config_environment(c, "mud").fluid_density, 995.0);
  EXPECT_EQ(config_environment(c, "river").current, (std::array<double, 3>{0, 0.05, 0}));
}

TEST(Environments, CyclesUnknownBasesAndBadSectionsAreRefusedNamingTheKey) {
  EXPECT_EQ(config_refusal("[environment.a]\nextends = \"b\"\n[environment.b]\nextends = \"a\"\n"),
            "x.toml:4: environment.b.extends: expected an environment that does not extend b (a cycle: a -> b -> a), "
            "got \"a\"");
  EXPECT_EQ(
      config_refusal("[environment.a]\nextends = \"a\"\n"),
      "x.toml:2: environment.a.extends: expected an environment that does not extend a (a cycle: a -> a), got \"a\"");
  EXPECT_EQ(config_refusal("[environment.a]\nextends = \"lava\"\n"),
            "x.toml:2: environment.a.extends: expected a preset or an environment of this config (ground, water, ice, "
            "slope, moon or river), got \"lava\"");
  EXPECT_EQ(config_refusal("[environment.a]\nextends = 3\n"),
            "x.toml:2: environment.a.extends: expected an environment's name, got the integer 3");
  EXPECT_EQ(config_refusal("", {"environment.a.viscosity=3"}),
            "--set environment.a.viscosity=3: unknown key 'environment.a.viscosity' (the keys of [environment.a] are "
            "extends, fluid_density, global_damping, drag_coefficient, drag_mode, fluid, global_damper, gravity, "
            "gravity_acc, floor, floor_slope, floor_slope_direction, friction, friction_scale, current)");
  EXPECT_EQ(config_refusal("[environment.\"a b\"]\nfluid = true\n"),
            "x.toml:1: environment.a b: expected a name of letters, digits, '_' and '-', not \"both\", got \"a b\"");
  EXPECT_EQ(config_refusal("[environment.both]\nfluid = true\n"),
            "x.toml:1: environment.both: expected a name of letters, digits, '_' and '-', not \"both\", got \"both\"");
  EXPECT_EQ(config_refusal("[environment]\nice = 3\n"),
            "x.toml:2: environment.ice: expected a table ([environment.ice]), got the integer 3");
  EXPECT_EQ(config_refusal("environment = 3\n"),
            "x.toml:1: environment: expected a table ([environment.NAME]), got the integer 3");
  EXPECT_EQ(config_refusal("[environment.ice]\nfriction_scale = -1\n"),
            "x.toml:2: environment.ice.friction_scale: expected a number >= 0, got -1");
}

TEST(Conditions, AStringIsAnEnvironmentOrBothAndATableAnySet) {
  const ExperimentConfig c = parse_experiment(
      "[experiment]\nconditions = [\"ice\", \"both\", {name = \"all\", environments = [\"ground\", \"water\", "
      "\"ice\", \"river\"]}, {name = \"mine\", environments = [\"mud\"]}]\n[environment.mud]\nextends = \"water\"\n",
      "x.toml");
  EXPECT_EQ(c.conditions, (std::vector<Condition>{{"ice", {"ice"}},
                                                  {"both", {"ground", "water"}},
                                                  {"all", {"ground", "water", "ice", "river"}},
                                                  {"mine", {"mud"}}}));
  const std::vector<physics::Environment> all = condition_environments(c, c.conditions[2]);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[3].name, "river");
  // A table that says what a string would is the same condition, written back as the string.
  const ExperimentConfig same = parse_experiment(
      "[experiment]\nconditions = [{name = \"both\", environments = [\"ground\", \"water\"]}]\n", "x.toml");
  EXPECT_EQ(same.conditions, (std::vector<Condition>{named_condition("both")}));
  EXPECT_TRUE(contains(resolved_toml(same), "\nconditions = [\"both\"]  #")) << resolved_toml(same);
}

TEST(Conditions, BadNamesDuplicatesAndEmptySetsAreRefusedNamingTheKey) {
  const std::string head = "[experiment]\nconditions = ";
  EXPECT_EQ(config_refusal(head + "[]\n"),
            "x.toml:2: experiment.conditions: expected a list of one or more conditions, got an array");
  EXPECT_EQ(config_refusal(head + "[\"ice\", \"ice\"]\n"),
            "x.toml:2: experiment.conditions[1]: expected distinct condition names, got \"ice\" twice");
  EXPECT_EQ(config_refusal(head + "[{name = \"a\", environments = []}]\n"),
            "x.toml:2: experiment.conditions[0].environments: expected a list of one or more distinct of \"ground\", "
            "\"water\", \"ice\", \"slope\", \"moon\", \"river\", got 0 items");
  EXPECT_EQ(config_refusal(head + "[{name = \"a\", environments = [\"ice\", \"ice\"]}]\n"),
            "x.toml:2: experiment.conditions[0].environments: expected a list of one or more distinct of \"ground\", "
            "\"water\", \"ice\", \"slope\", \"moon\", \"river\", got \"ice\" twice");
  EXPECT_EQ(config_refusal(head + "[{name = \"a\", environments = [\"lava\"]}]\n"),
            "x.toml:2: experiment.conditions[0].environments: expected a list of one or more distinct of \"ground\", "
            "\"water\", \"ice\", \"slope\", \"moon\", \"river\", got the item \"lava\"");
  EXPECT_EQ(config_refusal(head + "[{name = \"a b\", environments = [\"ice\"]}]\n"),
            "x.toml:2: experiment.conditions[0].name: expected a name of letters, digits, '_' and '-', got \"a b\"");
  EXPECT_EQ(config_refusal(head + "[{environments = [\"ice\"]}]\n"),
            "x.toml:2: experiment.conditions[0].name: expected a name of letters, digits, '_' and '-', got nothing");
  EXPECT_EQ(config_refusal(head + "[{name = \"a\"}]\n"),
            "x.toml:2: experiment.conditions[0].environments: expected a list of environments, got nothing");
  EXPECT_EQ(config_refusal(head + "[{name = \"a\", environments = [\"ice\"], seed = 1}]\n"),
            "x.toml:2: unknown key 'experiment.conditions[0].seed' (the keys of [experiment.conditions[0]] are name, "
            "environments)");
  EXPECT_EQ(config_refusal(head + "[{name = \"ice\", environments = [\"ground\"]}]\n"),
            "x.toml:2: experiment.conditions[0].environments: expected [\"ice\"] (what condition \"ice\" means), or "
            "another name, got [\"ground\"]");
  EXPECT_EQ(config_refusal(head + "[3]\n"),
            "x.toml:2: experiment.conditions[0]: expected an environment (ground, water, ice, slope, moon or river), "
            "\"both\" or a table {name, environments}, got the integer 3");
  EXPECT_EQ(config_refusal("", {"experiment.conditions=ground,lava"}),
            "--set experiment.conditions=ground,lava: experiment.conditions[1]: expected an environment (ground, "
            "water, ice, slope, moon or river), \"both\" or a table {name, environments}, got \"lava\"");
}

TEST(Environments, TheResolvedConfigWritesTheEnvironmentsTheConditionsUseFlattened) {
  const ExperimentConfig c = parse_experiment(
      "[experiment]\nconditions = [\"ground\", {name = \"wet\", environments = [\"murky\", \"river\"]}]\n"
      "[environment.murky]\nextends = \"water\"\ndrag_coefficient = 2\n[environment.sand]\nfriction_scale = 2\n",
      "x.toml");
  const std::string text = resolved_toml(c);
  for (const char* section :
       {"[environment.ground]", "[environment.water]", "[environment.murky]", "[environment.river]"})
    EXPECT_TRUE(contains(text, section)) << section;
  EXPECT_FALSE(contains(text, "[environment.sand]")) << "unused";
  EXPECT_FALSE(contains(text, "[environment.ice]")) << "unused";
  EXPECT_FALSE(contains(text, "extends")) << "flattened: every key resolved";
  EXPECT_TRUE(contains(text, "{name = \"wet\", environments = [\"murky\", \"river\"]}")) << text;
  const ExperimentConfig back = parse_experiment(text, "config.toml");
  EXPECT_EQ(back.conditions, c.conditions);
  for (const char* name : {"murky", "river"}) {
    EXPECT_EQ(keys_text(config_environment(back, name)), keys_text(config_environment(c, name))) << name;
    EXPECT_EQ(task::task_hash(config_environment(back, name), back.task),
              task::task_hash(config_environment(c, name), c.task));
  }
  EXPECT_EQ(resolved_toml(back).substr(resolved_toml(back).find("[experiment]")),
            text.substr(text.find("[experiment]")));
}

TEST(Environments, TodaysConfigsResolveAndHashGroundAndWaterAsBefore) {
  // Other environments defined and used beside them change nothing of ground's and water's.
  const ExperimentConfig plain;
  const ExperimentConfig more = parse_experiment(
      "[experiment]\nconditions = [\"both\", {name = \"all\", environments = [\"ground\", \"water\", \"ice\", "
      "\"river\"]}]\n[environment.mud]\nextends = \"water\"\n",
      "x.toml");
  for (const char* name : {"ground", "water"}) {
    EXPECT_EQ(task::task_hash(config_environment(more, name), more.task),
              task::task_hash(physics::environment_preset(name), task::TaskConfig{}));
    EXPECT_EQ(task::task_hash(config_environment(plain, name), plain.task),
              task::task_hash(physics::environment_preset(name), task::TaskConfig{}));
  }
  // The default config writes ground and water only, as it always has.
  const std::string text = resolved_toml(plain);
  EXPECT_TRUE(contains(text, "[environment.ground]") && contains(text, "[environment.water]"));
  EXPECT_FALSE(contains(text, "[environment.ice]") || contains(text, "[environment.river]"));
}

TEST(Environments, AnEnvironmentOnlyOneConfigUsesIsNoIncompatibility) {
  // A checkpoint of ground and both, resumed with a condition over ice added: compatible.
  const std::string old = resolved_toml(parse_experiment("", "x.toml", {"experiment.conditions=ground,both"}));
  const std::string added = resolved_toml(parse_experiment("", "x.toml", {"experiment.conditions=ground,both,ice"}));
  EXPECT_EQ(incompatible_keys(old, added), std::vector<std::string>{});
  const std::string changed = resolved_toml(
      parse_experiment("", "x.toml", {"experiment.conditions=ground,both", "environment.water.fluid=false"}));
  EXPECT_EQ(incompatible_keys(old, changed), std::vector<std::string>{"environment.water.fluid"});
}

TEST(Environments, ListedKeysShowEachEnvironmentKeyOnceUnderNAME) {
  int extends = 0, density = 0;
  for (const KeyInfo& k : listed_keys()) {
    EXPECT_NE(k.key.rfind("environment.ground.", 0), 0u) << k.key;
    EXPECT_NE(k.key.rfind("environment.water.", 0), 0u) << k.key;
    extends += k.key == "environment.NAME.extends";
    density += k.key == "environment.NAME.fluid_density";
  }
  EXPECT_EQ(extends, 1);
  EXPECT_EQ(density, 1);
  EXPECT_EQ(listed_keys().size(), config_keys().size() - task::environment_keys().keys().size() + 1);
}

}  // namespace
}  // namespace evovox::experiment
