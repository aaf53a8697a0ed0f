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

#include "develop/materials.h"
#include "base/text.h"
#include "base/error.h"
#include "base/toml_read.h"
#include "io/text_file.h"
#include "base/keys.h"
#include "task/box_layout.h"
#include "task/task_keys.h"

namespace evovox::experiment {

ExperimentConfig::ExperimentConfig() : palette(develop::paper_palette()) { afp.offspring = 0; }

evolve::AfpConfig effective_afp(const ExperimentConfig& c) {
  evolve::AfpConfig afp = c.afp;
  if (afp.offspring == 0) afp.offspring = afp.population;
  return afp;
}

const physics::Environment& config_environment(const ExperimentConfig& c, physics::EnvironmentKind kind) {
  return kind == physics::EnvironmentKind::Ground ? c.ground : c.water;
}

std::vector<physics::Environment> condition_environments(const ExperimentConfig& c, Condition condition) {
  switch (condition) {
    case Condition::Ground: return {c.ground};
    case Condition::Water: return {c.water};
    case Condition::Both: return {c.ground, c.water};
  }
  throw std::logic_error("condition_environments: not a condition");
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

const std::vector<std::string> kMaterialKeys = {"hard_muscle", "soft_muscle", "bone", "fat"};

std::vector<std::string> material_names() {
  std::vector<std::string> names;
  for (int m = 0; m < develop::kMaterialCount; ++m) names.push_back(develop::material_name(m));
  return names;
}

int index_of(const std::vector<std::string>& names, const std::string& v) {
  return static_cast<int>(std::find(names.begin(), names.end(), v) - names.begin());
}

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
std::vector<Key<C>> build_keys() {
  std::vector<Key<C>> s;
  // [experiment]
  s.push_back(list_key<C>(
      "experiment.conditions", condition_names(), 0,
      [](C& c, const std::vector<std::string>& names) {
        c.conditions.clear();
        for (const std::string& n : names) c.conditions.push_back(parse_condition(n));
      },
      [](const C& c) {
        std::vector<std::string> names;
        for (Condition k : c.conditions) names.push_back(to_string(k));
        return names;
      },
      "conditions to run: ground only, water only, both (objectives: fitness per environment and age)"));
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
  // [develop]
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
  for (int m = 0; m < develop::kMaterialCount; ++m) {
    const std::string p = "materials." + kMaterialKeys[m] + ".";
    const auto field = [m](double develop::RobotMaterial::*f) {
      return [m, f](C& c) -> double& { return c.palette[static_cast<std::size_t>(m)].*f; };
    };
    s.push_back(num_key<C>(p + "youngs_modulus", field(&develop::RobotMaterial::youngs_modulus), positive(), "Pa"));
    s.push_back(num_key<C>(p + "density", field(&develop::RobotMaterial::density), positive(), "kg/m^3"));
    s.push_back(num_key<C>(p + "cte", field(&develop::RobotMaterial::cte), finite(), "1/degC, thermal expansion"));
    s.push_back(num_key<C>(p + "mu_static", field(&develop::RobotMaterial::mu_static), non_negative(), "static friction"));
    s.push_back(num_key<C>(p + "mu_kinetic", field(&develop::RobotMaterial::mu_kinetic), non_negative(), "kinetic friction"));
    if (develop::is_muscle(m)) {
      s.push_back(num_key<C>(p + "amplitude", field(&develop::RobotMaterial::amplitude), non_negative(),
                          "degC, actuation amplitude"));
      s.push_back(num_key<C>(p + "period", field(&develop::RobotMaterial::period), positive(),
                          "s, actuation period (the same for every muscle)"));
    }
  }
  // [environment.*]
  const auto append = [&s](std::vector<Key<C>> keys) {
    for (Key<C>& k : keys) s.push_back(std::move(k));
  };
  append(nested_keys<C, physics::Environment>(task::environment_keys().keys(), "environment.ground",
                                              [](C& c) -> physics::Environment& { return c.ground; }));
  append(nested_keys<C, physics::Environment>(task::environment_keys().keys(), "environment.water",
                                              [](C& c) -> physics::Environment& { return c.water; }));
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

const KeyTable<C>& keys() {
  static const KeyTable<C> table(build_keys());
  return table;
}

// ---- reading ------------------------------------------------------------------------------------

struct Context {
  std::string source;
  std::set<std::string> overridden;  // keys set by --set
  std::map<std::string, std::string> assignments;  // key -> "KEY=VALUE" as given
  bool task_used = true;  // false: the boxes are not checked against the design space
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
  const std::string from = origin_of(ctx, "task.boxes") != ctx.source ? origin_of(ctx, "task.boxes")
                                                                      : origin_of(ctx, "develop.design_size");
  task::check_boxes_clear(c.task, {d, d, d}, from + ": task.", "develop.design_size = " + std::to_string(d));
}

void check_whole(const ExperimentConfig& c, const Context& ctx) {
  // One actuation waveform per scene (develop/robot_scene.h).
  const double period = c.palette[develop::kHardMuscle].period;
  if (c.palette[develop::kSoftMuscle].period != period) {
    throw InputError(origin_of(ctx, "materials.soft_muscle.period") +
                     ": materials.soft_muscle.period: expected the same period as "
                     "materials.hard_muscle.period (" + format_double(period) +
                     " s; one actuation waveform per scene), got " +
                     format_double(c.palette[develop::kSoftMuscle].period));
  }
  if (c.develop.design_size % 2 == 0) {
    throw InputError(origin_of(ctx, "develop.design_size") +
                     ": develop.design_size: expected an odd integer from 3 to 255, got " +
                     std::to_string(c.develop.design_size));
  }
  named_by_origin(ctx, [&] { develop::validate(c.develop); });
  named_by_origin(ctx, [&] { validate(effective_afp(c), "", "evolution."); });
  named_by_origin(ctx, [&] { task::validate(c.task, "", "task."); });
  if (ctx.task_used) check_task_geometry(c, ctx);
}

// The keys of `root` over `base` (the defaults unless given), every value and the whole checked.
ExperimentConfig configure(const toml::table& root, const Context& ctx, const ExperimentConfig& base = {}) {
  ExperimentConfig c = base;
  keys().apply(root, c, [&ctx](const std::string& key, const toml::node& n) { return ctx.where(key, n); });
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
                         std::to_string(e.source().begin.column) + ": not valid TOML: " +
                         std::string(e.description()));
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
  o << "\n" << keys().toml(c, true);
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

}  // namespace evovox::experiment
