#include "experiment/config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "develop/material_keys.h"
#include "develop/materials.h"
#include "base/text.h"
#include "base/error.h"
#include "base/toml_read.h"
#include "io/text_file.h"
#include "base/keys.h"
#include "experiment/robot_problem.h"
#include "task/box_layout.h"
#include "task/task_keys.h"

namespace evovox::experiment {

ExperimentConfig::ExperimentConfig() : palette(develop::paper_palette()) { afp.offspring = 0; }

evolve::AfpConfig effective_afp(const ExperimentConfig& c) {
  evolve::AfpConfig afp = c.afp;
  if (afp.offspring == 0) afp.offspring = afp.population;
  return afp;
}

const physics::Environment& config_environment(const ExperimentConfig& c, std::string_view name,
                                               const std::string& source) {
  return physics::find_environment(c.environments, name, source);
}

std::vector<physics::Environment> condition_environments(const ExperimentConfig& c, const Condition& condition) {
  std::vector<physics::Environment> envs;
  for (const std::string& name : condition.environments) envs.push_back(config_environment(c, name, condition.name));
  return envs;
}

std::vector<std::string> written_environments(const ExperimentConfig& c) {
  std::vector<std::string> names = {"ground", "water"};
  for (const Condition& condition : c.conditions) {
    for (const std::string& e : condition.environments) {
      if (std::find(names.begin(), names.end(), e) == names.end()) names.push_back(e);
    }
  }
  return names;
}

namespace {

// Text for a comment line of config.toml: a control character (which TOML does not allow in a
// comment, and a line break would end it) as \xNN, so the file always reads back.
std::string comment_text(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t') || u == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", u);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

using C = ExperimentConfig;

const std::vector<std::string> kMaterialKeys = develop::material_words();

std::vector<std::string> material_names() {
  std::vector<std::string> names;
  for (int m = 0; m < develop::kMaterialCount; ++m) names.push_back(develop::material_name(m));
  return names;
}

int index_of(const std::vector<std::string>& names, const std::string& v) {
  return static_cast<int>(std::find(names.begin(), names.end(), v) - names.begin());
}

// ---- conditions ---------------------------------------------------------------------------------

// A name that can be a folder, a CSV column's suffix and a bare TOML key.
bool plain_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
}
const char* kPlainName = "a name of letters, digits, '_' and '-'";

std::vector<std::string> names_of(const std::vector<physics::Environment>& envs) {
  std::vector<std::string> names;
  for (const physics::Environment& e : envs) names.push_back(e.name);
  return names;
}

bool has_environment(const C& c, const std::string& name) {
  const std::vector<std::string> names = names_of(c.environments);
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string condition_choices(const C& c) {
  return "an environment (" + join_or(names_of(c.environments)) + "), \"both\" or a table {name, environments}";
}

// A condition given as a string: an environment alone, or "both".
Condition string_condition(const toml::node& n, const C& c, const Site& at) {
  const std::string name = n.as_string()->get();
  if (name != kBothCondition && !has_environment(c, name)) fail_key(at, condition_choices(c), toml_string(name));
  return named_condition(name);
}

// environments = [...]: one or more distinct names of the config's environments.
std::vector<std::string> condition_set(const toml::node& n, const C& c, const Site& at) {
  const std::vector<std::string> envs = names_of(c.environments);
  return read_string_list(n, envs, 0, at, "a list of one or more distinct of " + quoted_list(envs));
}

// {name = "all", environments = [...]}: any set, named; a name that is already an environment's or
// "both" means what it means as a string.
Condition table_condition(const toml::table& t, const C& c, const Site& at) {
  for (auto&& [k, v] : t) {
    if (k.str() != "name" && k.str() != "environments") {
      fail_unknown_key(at.where, at.key + "." + std::string(k.str()), {at.key + ".name", at.key + ".environments"});
    }
  }
  const toml::node* name = t.get("name");
  const Site name_at{at.where, at.key + ".name"};
  if (!name || !name->is_string()) fail_key(name_at, kPlainName, name ? describe(*name) : "nothing");
  Condition out{name->as_string()->get(), {}};
  if (!plain_name(out.name)) fail_key(name_at, kPlainName, toml_string(out.name));
  const Site set_at{at.where, at.key + ".environments"};
  const toml::node* set = t.get("environments");
  if (!set) fail_key(set_at, "a list of environments", "nothing");
  out.environments = condition_set(*set, c, set_at);
  const bool reserved = out.name == kBothCondition || has_environment(c, out.name);
  if (reserved && out != named_condition(out.name)) {
    fail_key(set_at,
             list_text(named_condition(out.name).environments) + " (what condition \"" + out.name +
                 "\" means), or another name",
             list_text(out.environments));
  }
  return out;
}

std::vector<Condition> read_conditions(const toml::node& n, const C& c, const Site& site) {
  const toml::array* a = n.as_array();
  if (!a || a->empty()) fail_key(site, "a list of one or more conditions", describe(n));
  std::vector<Condition> out;
  for (const toml::node& item : *a) {
    const Site at{site.where, site.key + "[" + std::to_string(out.size()) + "]"};
    if (item.is_string()) out.push_back(string_condition(item, c, at));
    else if (item.is_table()) out.push_back(table_condition(*item.as_table(), c, at));
    else fail_key(at, condition_choices(c), describe(item));
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
      if (out[i].name == out.back().name)
        fail_key(at, "distinct condition names", toml_string(out.back().name) + " twice");
    }
  }
  return out;
}

std::string condition_text(const Condition& condition) {
  if (is_named(condition)) return toml_string(condition.name);
  return "{name = " + toml_string(condition.name) + ", environments = " + list_text(condition.environments) + "}";
}

Key<C> conditions_key() {
  Key<C> k{"experiment.conditions",
           "list of conditions",
           "each an environment's name, \"both\" or {name, environments = [...]}, names distinct",
           "conditions to run: one environment, both (ground and water) or a named set (objectives: fitness per "
           "environment and age)",
           {},
           {},
           true};
  k.set = [](C& c, const toml::node& n, const Site& site) { c.conditions = read_conditions(n, c, site); };
  k.get = [](const C& c) {
    std::vector<std::string> items;
    for (const Condition& condition : c.conditions) items.push_back(condition_text(condition));
    return bracketed(items);
  };
  return k;
}

// ---- the key table ------------------------------------------------------------------------------

// The config's environment `name` (one the config holds: the table's keys are built from its names).
physics::Environment& environment_named(C& c, const std::string& name) {
  for (physics::Environment& e : c.environments)
    if (e.name == name) return e;
  throw std::logic_error("no environment " + name + " in the config");
}

// The keys of [environment.NAME], reached by name in the config's environments.
// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
std::vector<Key<C>> environment_section(const std::string& name) {
  return nested_keys<C, physics::Environment>(task::environment_keys().keys(), "environment." + name,
                                              [name](C& c) -> physics::Environment& { return environment_named(c, name); });
}
// clang-format on

// Every key, the environment sections those of `environments`.
// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
std::vector<Key<C>> build_keys(const std::vector<std::string>& environments) {
  std::vector<Key<C>> s;
  // [experiment]
  s.push_back(conditions_key());
  s.push_back(int_key<C, int>("experiment.runs", [](C& c) -> int& { return c.runs; }, 1, 100000,
                           "independent runs per condition"));
  s.push_back(int_key<C, std::int64_t>("experiment.seed", [](C& c) -> std::int64_t& { return c.seed; }, 0,
                                    std::numeric_limits<std::int64_t>::max(),
                                    "experiment seed; run r's seed is derived from it and r",
                                    "from 0 to 2^63-1"));
  // [evolution]
  s.push_back(int_key<C, int>("evolution.population", [](C& c) -> int& { return c.afp.population; }, 2, 100000,
                           "N: individuals kept after each selection"));
  s.push_back(int_key<C, int>("evolution.generations", [](C& c) -> int& { return c.generations; }, 0, 1000000,
                           "generations after the initial population (generation 0)"));
  s.push_back(int_key<C, int>("evolution.offspring", [](C& c) -> int& { return c.afp.offspring; }, 0, 100000,
                           "children per generation; 0: as many as the population (docs/model.md §6: N)"));
  s.push_back(int_key<C, int>("evolution.newcomers", [](C& c) -> int& { return c.afp.newcomers; }, 0, 100000,
                           "random individuals of age 0 per generation"));
  s.push_back(num_key<C>("evolution.crossover_rate", [](C& c) -> double& { return c.afp.crossover_rate; },
                      closed(0, 1), "probability that a child is a crossover rather than a copy of parent 1"));
  s.push_back(num_key<C>("evolution.blx_alpha", [](C& c) -> double& { return c.afp.blx_alpha; }, closed(0, 10),
                      "alpha of BLX-alpha"));
  s.push_back(enum_key<C>("evolution.crossover_units", kUnitSetNames, [](C& c) -> UnitSet& { return c.crossover_units; },
                          "units whose incoming weights a crossover blends (one, drawn uniformly) [reading]"));
  s.push_back(int_key<C, int>("evolution.tournament_size", [](C& c) -> int& { return c.afp.tournament_size; }, 2,
                           1000, "individuals drawn per Pareto tournament"));
  s.push_back(bool_key<C>("evolution.distinct_parents", [](C& c) -> bool& { return c.afp.distinct_parents; },
                       "the two parents of a child are different individuals [reading]"));
  s.push_back(enum_key<C>("evolution.algorithm", evolve::kAlgorithmNames,
                          [](C& c) -> evolve::AlgorithmKind& { return c.algorithm.kind; },
                          "the algorithm: the paper's AFP, NSGA-II or MAP-Elites (docs/algorithms.md)"));
  s.push_back(num_key<C>("evolution.mutation_rate", [](C& c) -> double& { return c.afp.mutation_rate; },
                         closed(0, 1),
                         "per gene probability of a Gaussian step after crossover (0: none, the paper's)"));
  s.push_back(num_key<C>("evolution.mutation_sigma", [](C& c) -> double& { return c.afp.mutation_sigma; },
                         Bounds{0, 100, true, false}, "standard deviation of the Gaussian step, in gene units"));
  s.push_back(bool_key<C>("evolution.nsga2_age", [](C& c) -> bool& { return c.algorithm.nsga2_age; },
                          "NSGA-II: the age (minimised) is an objective besides the fitnesses"));
  using Grid = evolve::MapElitesGrid;
  const auto grid = [](C& c) -> Grid& { return c.algorithm.grid; };
  s.push_back(list_key<C>(
      "evolution.map_elites_descriptors", robot_descriptor_names(), 2,
      [grid](C& c, const std::vector<std::string>& v) { std::copy(v.begin(), v.end(), grid(c).descriptors.begin()); },
      [grid](const C& c) {
        const Grid& g = grid(unconst(c));
        return std::vector<std::string>(g.descriptors.begin(), g.descriptors.end());
      },
      "MAP-Elites: the two body descriptors of the archive's grid"));
  s.push_back(numbers_key<C, std::array<int, 2>>(
      "evolution.map_elites_bins", [grid](C& c) -> std::array<int, 2>& { return grid(c).bins; }, closed(1, 1000),
      "MAP-Elites: bins per descriptor", true));
  s.push_back(numbers_key<C, std::array<double, 2>>(
      "evolution.map_elites_min", [grid](C& c) -> std::array<double, 2>& { return grid(c).min; }, finite(),
      "MAP-Elites: each descriptor's low end (lower values: the first bin)"));
  s.push_back(numbers_key<C, std::array<double, 2>>(
      "evolution.map_elites_max", [grid](C& c) -> std::array<double, 2>& { return grid(c).max; }, finite(),
      "MAP-Elites: each descriptor's high end (higher values: the last bin)"));
  // [develop]
  s.push_back(neutral_at(enum_key<C>("develop.encoding", develop::kEncodingNames,
                                     [](C& c) -> develop::Encoding& { return c.develop.encoding; },
                                     "how a genome becomes a body: the paper's growth network (245 genes) or a "
                                     "CPPN over the design space (157 genes; docs/develop.md)"),
                          "\"developmental\""));
  s.push_back(int_key<C, int>("develop.design_size", [](C& c) -> int& { return c.develop.design_size; }, 3, 255,
                           "cells per side of the design space", "odd, from 3 to 255"));
  s.push_back(int_key<C, int>("develop.steps", [](C& c) -> int& { return c.develop.steps; }, 0, 100000,
                           "N_dev: development steps"));
  s.push_back(int_key<C, int>("develop.max_voxels", [](C& c) -> int& { return c.develop.max_voxels; }, 1,
                           16581375, "voxel cap of a body"));
  s.push_back(num_key<C>("develop.threshold", [](C& c) -> double& { return c.develop.threshold; }, finite(),
                      "an output's bit is 1 above this [reading]"));
  s.push_back(enum_key<C>("develop.neighbourhood", develop::kNeighbourhoodNames,
                          [](C& c) -> develop::Neighbourhood& { return c.develop.neighbourhood; },
                          "cells the morphogen inputs count [reading]"));
  s.push_back(enum_key<C>("develop.position_input", develop::kPositionInputNames,
                          [](C& c) -> develop::PositionInput& { return c.develop.position_input; },
                          "x, y, z inputs: centred in [-1, 1] or unit in [0, 1] [reading]"));
  s.push_back(enum_key<C>("develop.morphogen_divisor", develop::kMorphogenDivisorNames,
                          [](C& c) -> develop::MorphogenDivisor& { return c.develop.morphogen_divisor; },
                          "morphogen counts divided by the neighbourhood's cells or by its occupied cells [reading]"));
  s.push_back(enum_key<C>("develop.materials", develop::kMaterialUpdateNames,
                          [](C& c) -> develop::MaterialUpdate& { return c.develop.materials; },
                          "a voxel's material set by its outputs every step, or fixed when it is added [reading]"));
  s.push_back(enum_key<C>("develop.removals", develop::kRemovalsNames,
                          [](C& c) -> develop::Removals& { return c.develop.removals; },
                          "a step's removals checked one by one (a split is skipped), or together (a split body is "
                          "replaced) [reading]"));
  s.push_back(enum_key<C>("develop.bias_units", develop::kBiasUnitsNames,
                          [](C& c) -> develop::BiasUnits& { return c.develop.bias_units; },
                          "layers with a bias unit: input and hidden (245 genes) or input only (240) [reading]"));
  s.push_back(list_key<C>(
      "develop.actions", develop::kActionNames.list(), 8,
      [](C& c, const std::vector<std::string>& v) {
        for (int i = 0; i < 8; ++i) c.develop.actions[i] = develop::kActionNames.parse(v[i], "develop.actions");
      },
      [](const C& c) {
        std::vector<std::string> v;
        for (develop::Action a : c.develop.actions) v.push_back(develop::kActionNames.name(a));
        return v;
      },
      "action of bits (xadd, yadd, zadd) = 000, 001, ..., 111 [reading]"));
  s.push_back(list_key<C>(
      "develop.material_bits", material_names(), 4,
      [](C& c, const std::vector<std::string>& v) {
        for (int i = 0; i < 4; ++i) c.develop.material_bits[i] = index_of(material_names(), v[i]);
      },
      [](const C& c) {
        std::vector<std::string> v;
        for (int m : c.develop.material_bits) v.push_back(develop::material_name(m));
        return v;
      },
      "material of bits (m1, m2) = 00, 01, 10, 11 [reading]"));
  s.push_back(int_key<C, int>("develop.max_attempts", [](C& c) -> int& { return c.develop.max_attempts; }, 1,
                           100000000, "genomes tried for one valid body before the run fails (docs/model.md §4.5)"));
  // [materials]
  s.push_back(num_key<C>("materials.voxel_size", [](C& c) -> double& { return c.voxel_size; }, positive(),
                      "m, voxel edge"));
  // Each palette entry's keys from the material table; a passive material has no actuation keys.
  for (int m = 0; m < develop::kMaterialCount; ++m) {
    std::vector<std::string> without = {"name", "rgba", "poisson_ratio", "actuated"};
    if (!develop::is_muscle(m)) without.insert(without.end(), {"amplitude", "period"});
    for (Key<C>& k : develop::record_keys<C, develop::RobotMaterial>(
             develop::robot_material_keys(), "materials." + kMaterialKeys[m],
             [m](C& c) -> develop::RobotMaterial& { return c.palette[static_cast<std::size_t>(m)]; }, without))
      s.push_back(std::move(k));
  }
  // [environment.*]
  const auto append = [&s](std::vector<Key<C>> keys) {
    for (Key<C>& k : keys) s.push_back(std::move(k));
  };
  for (const std::string& name : environments) append(environment_section(name));
  // [output]
  s.push_back(enum_key<C>("output.best_robots", kBestRobotsNames, [](C& c) -> BestRobots& { return c.best_robots; },
                          "best robot file per environment: every generation, only when the best changes, or none"));
  s.push_back(bool_key<C>("output.population", [](C& c) -> bool& { return c.population_csv; },
                       "write population.csv (every generation's population and its non-dominated set)"));
  // [task]: the task's own keys, as in a scenario file
  append(nested_keys<C, task::TaskConfig>(task::task_keys().keys(), "task", [](C& c) -> task::TaskConfig& { return c.task; }));
  return s;
}
// clang-format on

// The table of today's default config (ground and water): --set's key kinds, the sections known.
const KeyTable<C>& keys() {
  static const KeyTable<C> table(build_keys({"ground", "water"}));
  return table;
}

// ---- reading ------------------------------------------------------------------------------------

struct Context {
  std::string source;
  std::set<std::string> overridden;                // keys set by --set
  std::map<std::string, std::string> assignments;  // key -> "KEY=VALUE" as given
  bool task_used = true;                           // false: the boxes are not checked against the design space
  std::string where(const std::string& key, const toml::node& n) const {
    if (const auto it = assignments.find(key); it != assignments.end()) return "--set " + it->second;
    const auto line = n.source().begin.line;
    return line ? source + ":" + std::to_string(line) : source;
  }
};

// Where a key's value came from: the --set that gave it (or gave a table or array holding it:
// task.boxes for task.boxes[0].centre), else the config file.
std::string origin_of(const Context& ctx, std::string key) {
  while (!key.empty()) {
    if (const auto it = ctx.assignments.find(key); it != ctx.assignments.end()) return "--set " + it->second;
    const std::size_t cut = key.find_last_of(".[");
    key = cut == std::string::npos ? std::string() : key.substr(0, cut);
  }
  return ctx.source;
}

// Runs a check whose messages begin with their key ("develop.steps: expected ..."), and names
// where that key came from.
template <class Check>
void named_by_origin(const Context& ctx, Check&& check) {
  try {
    check();
  } catch (const InputError& e) {
    const std::string m = e.what();
    throw InputError(origin_of(ctx, m.substr(0, m.find(':'))) + ": " + m);
  }
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// A line break or another control character in an assignment (`--set 'a=1\n[b]'`) would be parsed as
// more TOML than one value and written raw into config.toml: refused before anything is read.
void check_one_line(const std::string& assignment) {
  for (const char c : assignment) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
      throw InputError("--set " + comment_text(assignment) +
                       ": a control character (a line break?) in KEY=VALUE; give one key and one value per --set");
    }
  }
}

void apply_override(toml::table& root, const std::string& assignment, Context& ctx) {
  check_one_line(assignment);
  const auto eq = assignment.find('=');
  const std::string key = eq == std::string::npos ? "" : trim(assignment.substr(0, eq));
  if (key.empty()) throw InputError("--set " + assignment + ": expected KEY=VALUE, e.g. evolution.population=10");
  const std::string value = trim(assignment.substr(eq + 1));
  std::vector<std::string> parts;
  for (std::size_t b = 0;;) {
    const auto d = key.find('.', b);
    parts.push_back(key.substr(b, d == std::string::npos ? std::string::npos : d - b));
    if (parts.back().empty()) throw InputError("--set " + assignment + ": '" + key + "' is not a key");
    if (d == std::string::npos) break;
    b = d + 1;
  }

  toml::table parsed;
  const toml::node* node = nullptr;
  try {
    parsed = parse_toml("v = " + value, "--set " + key);
    node = parsed.get("v");
  } catch (const toml::parse_error&) {
    node = nullptr;
  }
  toml::array words;
  toml::value<std::string> word(value);
  const Key<C>* spec = keys().find(key);
  if (!node || (spec && spec->string_list && node->is_string())) {
    const std::string text = node ? node->as_string()->get() : value;
    if (spec && spec->string_list) {
      for (std::size_t b = 0;;) {
        const auto d = text.find(',', b);
        words.push_back(trim(text.substr(b, d == std::string::npos ? std::string::npos : d - b)));
        if (d == std::string::npos) break;
        b = d + 1;
      }
      node = &words;
    } else {
      node = &word;
    }
  }

  toml::table* table = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* child = table->get(parts[i]);
    if (!child) {
      table->insert_or_assign(parts[i], toml::table{});
      child = table->get(parts[i]);
    }
    if (!child->is_table()) {
      throw InputError("--set " + assignment + ": '" + parts[i] + "' in '" + key +
                       "' is not a table (an array of tables is set as a whole, in TOML syntax)");
    }
    table = child->as_table();
  }
  table->insert_or_assign(parts.back(), *node);
  ctx.overridden.insert(key);
  ctx.assignments[key] = assignment;
}

// A box where a robot may grow (task/box_layout.h): the boxes and the design size both count.
void check_task_geometry(const ExperimentConfig& c, const Context& ctx) {
  const int d = c.develop.design_size;
  const std::string from =
      origin_of(ctx, "task.boxes") != ctx.source ? origin_of(ctx, "task.boxes") : origin_of(ctx, "develop.design_size");
  task::check_boxes_clear(c.task, {d, d, d}, from + ": task.", "develop.design_size = " + std::to_string(d));
}

void check_whole(const ExperimentConfig& c, const Context& ctx) {
  // One actuation waveform per scene (develop/robot_scene.h).
  const double period = c.palette[develop::kHardMuscle].period;
  if (c.palette[develop::kSoftMuscle].period != period) {
    throw InputError(origin_of(ctx, "materials.soft_muscle.period") +
                     ": materials.soft_muscle.period: expected the same period as "
                     "materials.hard_muscle.period (" +
                     format_double(period) + " s; one actuation waveform per scene), got " +
                     format_double(c.palette[develop::kSoftMuscle].period));
  }
  if (c.develop.design_size % 2 == 0) {
    throw InputError(origin_of(ctx, "develop.design_size") +
                     ": develop.design_size: expected an odd integer from 3 to 255, got " +
                     std::to_string(c.develop.design_size));
  }
  named_by_origin(ctx, [&] { develop::validate(c.develop); });
  named_by_origin(ctx, [&] { validate(effective_afp(c), "", "evolution."); });
  named_by_origin(ctx, [&] { evolve::validate(c.algorithm.grid, robot_descriptor_names(), "evolution."); });
  named_by_origin(ctx, [&] { task::validate(c.task, "", "task."); });
  if (ctx.task_used) check_task_geometry(c, ctx);
}

// ---- [environment.NAME] -------------------------------------------------------------------------

// Reads the sections of [environment], each over the environment it starts from: a preset (or
// `base`'s) of its name, else `extends` (default "ground"), which is resolved first when it is
// one of these sections too (chains; a cycle is refused).
class EnvironmentReader {
 public:
  EnvironmentReader(const toml::table& sections, C& c, const Context& ctx) : sections_(sections), c_(c), ctx_(ctx) {}

  void read_all() {
    for (auto&& [name, node] : sections_) resolve(std::string(name.str()));
  }

 private:
  std::string key(const std::string& name, const std::string& k = "") const {
    return "environment." + name + (k.empty() ? "" : "." + k);
  }

  const toml::table& section(const std::string& name) const {
    const toml::node& n = *sections_.get(name);
    const Site at{ctx_.where(key(name), n), key(name)};
    if (!plain_name(name) || name == kBothCondition) {
      fail_key(at, std::string(kPlainName) + ", not \"both\"", toml_string(name));
    }
    if (!n.is_table()) fail_key(at, "a table ([" + key(name) + "])", describe(n));
    return *n.as_table();
  }

  // The environment `name` starts from, resolved.
  std::string base_of(const std::string& name, const toml::table& t) {
    const toml::node* extends = t.get("extends");
    if (!extends) return has_environment(c_, name) ? name : "ground";
    const Site at{ctx_.where(key(name, "extends"), *extends), key(name, "extends")};
    if (!extends->is_string()) fail_key(at, "an environment's name", describe(*extends));
    const std::string base = extends->as_string()->get();
    if (base == name || std::find(stack_.begin(), stack_.end(), base) != stack_.end()) {
      std::vector<std::string> cycle = stack_;
      cycle.insert(cycle.end(), {name, base});
      fail_key(at, "an environment that does not extend " + name + " (a cycle: " + join(cycle, " -> ") + ")",
               toml_string(base));
    }
    if (sections_.get(base)) {
      stack_.push_back(name);
      resolve(base);
      stack_.pop_back();
    }
    if (!has_environment(c_, base)) {
      fail_key(at, "a preset or an environment of this config (" + join_or(names_of(c_.environments)) + ")",
               toml_string(base));
    }
    return base;
  }

  // Every key of the section is an environment key or `extends`.
  void check_known(const std::string& name, const toml::table& t) const {
    std::vector<std::string> names = {key(name, "extends")};
    for (const Key<physics::Environment>& k : task::environment_keys().keys()) names.push_back(key(name, k.name));
    for (auto&& [k, v] : t) {
      const std::string full = key(name, std::string(k.str()));
      if (std::find(names.begin(), names.end(), full) == names.end())
        fail_unknown_key(ctx_.where(full, v), full, names);
    }
  }

  void resolve(const std::string& name) {
    if (std::find(done_.begin(), done_.end(), name) != done_.end()) return;
    const toml::table& t = section(name);
    check_known(name, t);
    physics::Environment env = config_environment(c_, base_of(name, t));
    env.name = name;
    const KeyTable<C> table(environment_section(name));
    store(env);
    table.apply(t, c_, [this](const std::string& k, const toml::node& n) { return ctx_.where(k, n); }, key(name),
                {key(name, "extends")});
    done_.push_back(name);
  }

  void store(const physics::Environment& env) {
    for (physics::Environment& e : c_.environments) {
      if (e.name == env.name) {
        e = env;
        return;
      }
    }
    c_.environments.push_back(env);
  }

  const toml::table& sections_;
  C& c_;
  const Context& ctx_;
  std::vector<std::string> done_, stack_;
};

void read_environments(const toml::node& n, C& c, const Context& ctx) {
  if (!n.is_table())
    fail_key(Site{ctx.where("environment", n), "environment"}, "a table ([environment.NAME])", describe(n));
  EnvironmentReader(*n.as_table(), c, ctx).read_all();
}

// The keys of `root` over `base` (the defaults unless given), every value and the whole checked:
// the environments first, which the conditions name.
ExperimentConfig configure(const toml::table& root, const Context& ctx, const ExperimentConfig& base = {}) {
  ExperimentConfig c = base;
  if (const toml::node* envs = root.get("environment")) read_environments(*envs, c, ctx);
  keys().apply(root, c, [&ctx](const std::string& key, const toml::node& n) { return ctx.where(key, n); }, "",
               {"environment"});
  check_whole(c, ctx);
  c.source = ctx.source;
  return c;
}

}  // namespace

ExperimentConfig parse_experiment(const std::string& text, const std::string& source,
                                  const std::vector<std::string>& overrides, const ExperimentConfig& base,
                                  bool task_used) {
  toml::table root;
  try {
    root = parse_toml(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": not valid TOML: " + std::string(e.description()));
  }
  Context ctx;
  ctx.source = source;
  ctx.task_used = task_used;
  for (const std::string& o : overrides) apply_override(root, o, ctx);
  ExperimentConfig c = configure(root, ctx, base);
  c.overrides = overrides;
  return c;
}

ExperimentConfig experiment_from_toml(const toml::table& root, const std::string& source) {
  Context ctx;
  ctx.source = source;
  return configure(root, ctx);
}

ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides,
                                 const ExperimentConfig& base, bool task_used) {
  return parse_experiment(io::read_text_file(path, "the config file"), path, overrides, base, task_used);
}

// ---- writing ------------------------------------------------------------------------------------

std::string resolved_toml(const ExperimentConfig& c) {
  std::ostringstream o;
  o << kResolvedHeader << ": every key with the value used (docs/evolve.md).\n";
  // The file name only: the same file gives the same results files whichever folder or path named it.
  o << "# config: " << (c.source.empty() ? "(defaults)" : std::filesystem::path(c.source).filename().string()) << "\n";
  for (const std::string& a : c.overrides) o << "# --set " << comment_text(a) << "\n";
  o << "\n" << KeyTable<C>(build_keys(written_environments(c))).toml(c, true);
  return o.str();
}

namespace {

void flatten(const toml::table& t, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (v.is_table()) {
      flatten(*v.as_table(), key, out);
    } else {
      out[key] = node_text(v);
    }
  }
}

}  // namespace

std::vector<std::string> incompatible_keys(const std::string& a, const std::string& b) {
  static const std::set<std::string> kFree = {"experiment.runs", "experiment.conditions", "evolution.generations"};
  // Each read through today's key table first: a key added since `a` was written takes its default
  // in both, as it would in a config that does not name it (so results folders of an older build
  // stay resumable), and a key that is gone is refused with the table's message.
  const auto resolved = [](const std::string& text) {
    return resolved_toml(parse_experiment(text, "(the config a checkpoint was written with)"));
  };
  std::map<std::string, std::string> fa, fb;
  flatten(toml::parse(std::string_view(resolved(a))), "", fa);
  flatten(toml::parse(std::string_view(resolved(b))), "", fb);
  std::set<std::string> keys;
  for (const auto& [k, v] : fa) keys.insert(k);
  for (const auto& [k, v] : fb) keys.insert(k);
  std::vector<std::string> differ;
  for (const std::string& k : keys) {
    if (kFree.count(k)) continue;
    const auto ia = fa.find(k), ib = fb.find(k);
    // An environment only one of them uses (a condition added on resume) is no difference.
    if ((ia == fa.end() || ib == fb.end()) && k.rfind("environment.", 0) == 0) continue;
    if (ia == fa.end() || ib == fb.end() || ia->second != ib->second) differ.push_back(k);
  }
  return differ;
}

std::string key_list(const std::vector<std::string>& keys) {
  std::string text;
  for (std::size_t i = 0; i < keys.size() && i < 8; ++i) text += (i ? ", " : "") + keys[i];
  if (keys.size() > 8) text += ", ...";
  return text;
}

std::vector<KeyInfo> config_keys() {
  const ExperimentConfig defaults;
  std::vector<KeyInfo> out;
  for (const Key<C>& k : keys().keys()) out.push_back({k.name, k.type, k.get(defaults), k.range, k.doc});
  return out;
}

std::vector<KeyInfo> listed_keys() {
  std::vector<KeyInfo> out;
  for (KeyInfo& k : config_keys()) {
    if (k.key.rfind("environment.water.", 0) == 0) continue;
    if (k.key.rfind("environment.ground.", 0) == 0) {
      if (out.back().key.rfind("environment.", 0) != 0) {
        out.push_back({"environment.NAME.extends", "string", "\"ground\"",
                       "a preset's name or another [environment.*] section's",
                       "the environment a new NAME starts from; a preset's section edits the preset. The "
                       "defaults shown for environment.NAME are ground's (the presets': docs/environments.md)"});
      }
      k.key = "environment.NAME." + k.key.substr(std::string("environment.ground.").size());
    }
    out.push_back(std::move(k));
  }
  return out;
}

}  // namespace evovox::experiment
