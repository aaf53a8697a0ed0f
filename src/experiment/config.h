// Experiments in TOML (docs/evolve.md): every parameter of the model with docs/model.md's default, the
// conditions, runs and seed. A config file holds any subset of the keys; the rest keep their
// defaults. --set KEY=VALUE overrides a key after the file is read. Every value is checked before
// any work starts: an unknown key, a wrong type or a value out of range is an InputError naming
// the file (or --set) and the key, and what was expected. docs/evolve.md lists every key.
//
// Sections: [experiment] [evolution] [develop] [materials] [materials.<material>]
// [environment.NAME] (any name: a preset's edits it, a new one starts from `extends`, docs/
// environments.md) [output], and [task] — the task's own keys, those of a
// scenario file (task/scenario_toml.h, docs/task.md), read by the task's parser.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "develop/config.h"
#include "experiment/condition.h"
#include "evolve/afp.h"
#include "evolve/make_algorithm.h"
#include "evolve/crossover.h"
#include "experiment/network_units.h"
#include "develop/robot.h"
#include "physics/environment.h"
#include "task/scenario.h"

namespace evovox::experiment {

// What the best robot of each generation is written for.
enum class BestRobots : int { Every, Changed, None };
inline constexpr NameTable<BestRobots, 3> kBestRobotsNames{"best robots", {"every", "changed", "none"}};

struct ExperimentConfig {
  // [experiment]
  std::vector<Condition> conditions = paper_conditions();
  int runs = 30;
  std::int64_t seed = 1;

  // [evolution]
  evolve::AfpConfig afp;              // afp.offspring 0 means: the population size (effective_afp)
  evolve::AlgorithmConfig algorithm;  // evolution.algorithm and its keys (docs/algorithms.md)
  int generations = 200;              // generations after generation 0 (the initial population)
  UnitSet crossover_units = UnitSet::Any;

  // [develop]
  develop::DevelopConfig develop;

  // [materials]
  double voxel_size = 0.01;                     // m
  std::vector<develop::RobotMaterial> palette;  // the paper's four materials (develop/materials.h)

  // [environment.NAME]: the presets (physics/environment.h) as the config edits them, then the
  // environments it defines, each with its keys resolved (`extends` followed).
  std::vector<physics::Environment> environments = physics::environment_presets();

  // [task]
  task::TaskConfig task;

  // [output]
  BestRobots best_robots = BestRobots::Every;
  bool population_csv = true;

  // Provenance, recorded in the resolved config.
  std::string source;                  // the config file ("" for the defaults)
  std::vector<std::string> overrides;  // "KEY=VALUE", as given to --set, in order

  ExperimentConfig();
};

// The AFP settings with evolution.offspring = 0 resolved to the population size.
evolve::AfpConfig effective_afp(const ExperimentConfig& config);

// The config's environment named `name` (a preset or one it defines); InputError naming `source`.
const physics::Environment& config_environment(const ExperimentConfig& config, std::string_view name,
                                               const std::string& source = "environment");
// The environments of a condition, in objective order (both: ground, then water).
std::vector<physics::Environment> condition_environments(const ExperimentConfig& config, const Condition& condition);
// The environments the resolved config writes: ground and water (always, as before), then every
// other one the conditions use, in the order they are first used.
std::vector<std::string> written_environments(const ExperimentConfig& config);

// Reads `path` and applies `overrides` ("KEY=VALUE" each; VALUE in TOML syntax, or a bare word
// taken as a string, or for a list of strings a comma-separated list). Throws InputError. `base`
// holds the value of every key the file and the overrides leave alone (evovox evaluate's
// --scenario gives the [task] this way). Without `task_used` (evovox develop, which grows and
// evaluates nothing) the task's boxes are not checked against develop.design_size.
ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides = {},
                                 const ExperimentConfig& base = ExperimentConfig(), bool task_used = true);
// The same from TOML text; `source` names it in messages.
ExperimentConfig parse_experiment(const std::string& text, const std::string& source,
                                  const std::vector<std::string>& overrides = {},
                                  const ExperimentConfig& base = ExperimentConfig(), bool task_used = true);

// The same from a table laid out as a config file (built in code: the Python module's keyword
// settings, docs/python.md); `source` names it in messages.
ExperimentConfig experiment_from_toml(const toml::table& root, const std::string& source);

// The resolved config: every key with its value, as TOML that parse_experiment reads back to the
// same config; comments record the source file and the overrides.
std::string resolved_toml(const ExperimentConfig& config);
// Its first line begins so: how a results folder's config.toml is known as evovox's own.
inline constexpr const char* kResolvedHeader = "# evovox experiment, resolved";

// The keys a checkpoint must agree on to be resumed: every key except experiment.runs,
// experiment.conditions and evolution.generations. Returns the keys whose values differ between
// two resolved configs (empty: compatible), each read with today's keys and defaults, so that a key
// added after a checkpoint was written counts as its default there.
std::vector<std::string> incompatible_keys(const std::string& resolved_a, const std::string& resolved_b);
// Keys for a message: "a, b, c", the first 8 and then ", ...".
std::string key_list(const std::vector<std::string>& keys);

// Every key of the config with its kind, default and range, for docs and --help-config.
struct KeyInfo {
  std::string key;
  std::string type;      // "integer", "number", "boolean", "string", "list of strings", ...
  std::string fallback;  // the default, as TOML
  std::string range;     // what is accepted
  std::string doc;
};
std::vector<KeyInfo> config_keys();
// The keys as --list-keys and docs/evolve.md show them: config_keys(), with the sections of the
// environments written once, as environment.NAME.KEY (ground's default shown) and
// environment.NAME.extends.
std::vector<KeyInfo> listed_keys();

}  // namespace evovox::experiment
