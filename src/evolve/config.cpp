#include "evolve/config.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "develop/materials.h"
#include "evolve/text.h"
#include "io/error.h"
#include "io/text_file.h"
#include "task/box_layout.h"
#include "task/scenario_toml.h"

namespace evovox::evolve {

const char* best_robots_name(BestRobots b) {
  switch (b) {
    case BestRobots::Every: return "every";
    case BestRobots::Changed: return "changed";
    case BestRobots::None: return "none";
  }
  return "unknown";
}

ExperimentConfig::ExperimentConfig() : palette(develop::paper_palette()) { afp.offspring = 0; }

AfpConfig effective_afp(const ExperimentConfig& c) {
  AfpConfig afp = c.afp;
  if (afp.offspring == 0) afp.offspring = afp.population;
  return afp;
}

std::vector<std::string> condition_names() { return {"ground", "water", "both"}; }

std::vector<physics::Environment> condition_environments(const ExperimentConfig& c,
                                                         const std::string& condition) {
  if (condition == "ground") return {c.ground};
  if (condition == "water") return {c.water};
  if (condition == "both") return {c.ground, c.water};
  throw io::InputError("unknown condition '" + condition + "' (expected ground, water or both)");
}

namespace {

// ---- messages -----------------------------------------------------------------------------------

std::string describe(const toml::node& n) {
  if (n.is_integer()) return "the integer " + std::to_string(n.as_integer()->get());
  if (n.is_floating_point()) return "the number " + format_double(n.as_floating_point()->get());
  if (n.is_boolean()) return std::string("the boolean ") + (n.as_boolean()->get() ? "true" : "false");
  if (n.is_string()) return "the string " + toml_string(n.as_string()->get());
  if (n.is_array()) return "an array";
  if (n.is_table()) return "a table";
  return "a date or time";
}

[[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& expected,
                       const std::string& got) {
  throw io::InputError(where + ": " + key + ": expected " + expected + ", got " + got);
}

std::string join(const std::vector<std::string>& items, const std::string& sep = ", ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

std::string quoted_list(const std::vector<std::string>& items) {
  std::vector<std::string> q;
  for (const auto& s : items) q.push_back(toml_string(s));
  return join(q);
}

std::string list_text(const std::vector<std::string>& items) { return "[" + quoted_list(items) + "]"; }

// ---- the key registry ---------------------------------------------------------------------------

using Setter = std::function<void(ExperimentConfig&, const toml::node&, const std::string& where)>;
using Getter = std::function<std::string(const ExperimentConfig&)>;

struct Spec {
  std::string key, type, range, doc;
  Setter set;
  Getter get;
  bool string_list = false;  // a bare --set value is split at commas
};

ExperimentConfig& mut(const ExperimentConfig& c) { return const_cast<ExperimentConfig&>(c); }

template <class T>
Spec int_key(std::string key, std::function<T&(ExperimentConfig&)> ref, long long lo, long long hi,
             std::string doc, std::string range = "") {
  Spec s;
  s.type = "integer";
  s.range = range.empty() ? "from " + std::to_string(lo) + " to " + std::to_string(hi) : range;
  s.key = std::move(key);
  s.doc = std::move(doc);
  const std::string expected = "an integer " + s.range;
  s.set = [k = s.key, ref, lo, hi, expected](ExperimentConfig& c, const toml::node& n, const std::string& where) {
    if (!n.is_integer()) fail(where, k, expected, describe(n));
    const long long v = n.as_integer()->get();
    if (v < lo || v > hi) fail(where, k, expected, std::to_string(v));
    ref(c) = static_cast<T>(v);
  };
  s.get = [ref](const ExperimentConfig& c) { return std::to_string(ref(mut(c))); };
  return s;
}

struct Bounds {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  std::string text() const {
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi) {
      return std::string("in ") + (lo_open ? "(" : "[") + format_double(lo) + ", " + format_double(hi) +
             (hi_open ? ")" : "]");
    }
    if (has_lo) return std::string(lo_open ? "> " : ">= ") + format_double(lo);
    if (has_hi) return std::string(hi_open ? "< " : "<= ") + format_double(hi);
    return "finite";
  }
  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
};
Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
Bounds non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
Bounds finite() { return {}; }

Spec num_key(std::string key, std::function<double&(ExperimentConfig&)> ref, Bounds b, std::string doc) {
  Spec s;
  s.key = std::move(key);
  s.type = "number";
  s.range = b.text();
  s.doc = std::move(doc);
  const std::string expected = "a number " + s.range;
  s.set = [k = s.key, ref, b, expected](ExperimentConfig& c, const toml::node& n, const std::string& where) {
    double v;
    if (n.is_floating_point()) {
      v = n.as_floating_point()->get();
    } else if (n.is_integer()) {
      v = static_cast<double>(n.as_integer()->get());
    } else {
      fail(where, k, expected, describe(n));
    }
    if (!b.contains(v)) fail(where, k, expected, format_double(v));
    ref(c) = v;
  };
  s.get = [ref](const ExperimentConfig& c) { return toml_double(ref(mut(c))); };
  return s;
}

Spec bool_key(std::string key, std::function<bool&(ExperimentConfig&)> ref, std::string doc) {
  Spec s;
  s.key = std::move(key);
  s.type = "boolean";
  s.range = "true or false";
  s.doc = std::move(doc);
  s.set = [k = s.key, ref](ExperimentConfig& c, const toml::node& n, const std::string& where) {
    if (!n.is_boolean()) fail(where, k, "true or false", describe(n));
    ref(c) = n.as_boolean()->get();
  };
  s.get = [ref](const ExperimentConfig& c) { return std::string(ref(mut(c)) ? "true" : "false"); };
  return s;
}

Spec choice_key(std::string key, std::vector<std::string> choices,
                std::function<void(ExperimentConfig&, const std::string&)> assign,
                std::function<std::string(const ExperimentConfig&)> read, std::string doc) {
  Spec s;
  s.key = std::move(key);
  s.type = "string";
  s.range = "one of " + quoted_list(choices);
  s.doc = std::move(doc);
  s.set = [k = s.key, choices, assign, range = s.range](ExperimentConfig& c, const toml::node& n,
                                                        const std::string& where) {
    if (!n.is_string()) fail(where, k, range, describe(n));
    const std::string v = n.as_string()->get();
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) fail(where, k, range, toml_string(v));
    assign(c, v);
  };
  s.get = [read](const ExperimentConfig& c) { return toml_string(read(c)); };
  return s;
}

// A list of strings from `choices`; `size` > 0 asks for exactly that many (repeats allowed), 0 for
// a non-empty list without repeats.
Spec list_key(std::string key, std::vector<std::string> choices, std::size_t size,
              std::function<void(ExperimentConfig&, const std::vector<std::string>&)> assign,
              std::function<std::vector<std::string>(const ExperimentConfig&)> read, std::string doc) {
  Spec s;
  s.key = std::move(key);
  s.type = "list of strings";
  s.range = (size ? "exactly " + std::to_string(size) + " of " : "one or more distinct of ") + quoted_list(choices);
  s.doc = std::move(doc);
  s.string_list = true;
  s.set = [k = s.key, choices, size, assign, range = s.range](ExperimentConfig& c, const toml::node& n,
                                                              const std::string& where) {
    const std::string expected = "a list of " + range;
    if (!n.is_array()) fail(where, k, expected, describe(n));
    std::vector<std::string> items;
    for (const toml::node& e : *n.as_array()) {
      if (!e.is_string()) fail(where, k, expected, "an item that is " + describe(e));
      const std::string v = e.as_string()->get();
      if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
        fail(where, k, expected, "the item " + toml_string(v));
      }
      if (!size && std::find(items.begin(), items.end(), v) != items.end()) {
        fail(where, k, expected, toml_string(v) + " twice");
      }
      items.push_back(v);
    }
    if (size ? items.size() != size : items.empty()) {
      fail(where, k, expected, std::to_string(items.size()) + " items");
    }
    assign(c, items);
  };
  s.get = [read](const ExperimentConfig& c) { return list_text(read(c)); };
  return s;
}

const std::vector<std::string> kMaterialKeys = {"hard_muscle", "soft_muscle", "bone", "fat"};

std::vector<std::string> action_names() {
  std::vector<std::string> names;
  for (int a = 0; a <= static_cast<int>(develop::Action::AddNegZ); ++a) {
    names.push_back(develop::action_name(static_cast<develop::Action>(a)));
  }
  return names;
}

std::vector<std::string> material_names() {
  std::vector<std::string> names;
  for (int m = 0; m < develop::kMaterialCount; ++m) names.push_back(develop::material_name(m));
  return names;
}

int index_of(const std::vector<std::string>& names, const std::string& v) {
  return static_cast<int>(std::find(names.begin(), names.end(), v) - names.begin());
}

std::vector<Spec> environment_specs(const std::string& env, physics::Environment ExperimentConfig::*member) {
  const std::string p = "environment." + env + ".";
  return {
      num_key(p + "fluid_density", [member](ExperimentConfig& c) -> double& { return (c.*member).fluid_density; },
              non_negative(), "kg/m^3 of the medium (buoyancy, drag)"),
      num_key(p + "global_damping", [member](ExperimentConfig& c) -> double& { return (c.*member).global_damping; },
              non_negative(), "zeta_g, the environment's global damper"),
      num_key(p + "drag_coefficient",
              [member](ExperimentConfig& c) -> double& { return (c.*member).drag_coefficient; }, non_negative(),
              "C_D per exposed face [reading]"),
      choice_key(
          p + "drag_mode", {"two-sided", "one-sided"},
          [member](ExperimentConfig& c, const std::string& v) {
            (c.*member).drag_mode = v == "two-sided" ? physics::DragMode::TwoSided : physics::DragMode::OneSided;
          },
          [member](const ExperimentConfig& c) {
            return std::string((c.*member).drag_mode == physics::DragMode::TwoSided ? "two-sided" : "one-sided");
          },
          "face drag law (docs/model.md §2.7)"),
      bool_key(p + "fluid", [member](ExperimentConfig& c) -> bool& { return (c.*member).fluid; },
               "buoyancy and drag on"),
  };
}

std::vector<Spec> build_specs() {
  std::vector<Spec> s;
  using C = ExperimentConfig;
  // [experiment]
  s.push_back(list_key(
      "experiment.conditions", condition_names(), 0,
      [](C& c, const std::vector<std::string>& v) { c.conditions = v; }, [](const C& c) { return c.conditions; },
      "conditions to run: ground only, water only, both (objectives: fitness per environment and age)"));
  s.push_back(int_key<int>("experiment.runs", [](C& c) -> int& { return c.runs; }, 1, 100000,
                           "independent runs per condition"));
  s.push_back(int_key<std::int64_t>("experiment.seed", [](C& c) -> std::int64_t& { return c.seed; }, 0,
                                    std::numeric_limits<std::int64_t>::max(),
                                    "experiment seed; run r's seed is derived from it and r",
                                    "from 0 to 2^63-1"));
  // [evolution]
  s.push_back(int_key<int>("evolution.population", [](C& c) -> int& { return c.afp.population; }, 2, 100000,
                           "N: individuals kept after each selection"));
  s.push_back(int_key<int>("evolution.generations", [](C& c) -> int& { return c.generations; }, 0, 1000000,
                           "generations after the initial population (generation 0)"));
  s.push_back(int_key<int>("evolution.offspring", [](C& c) -> int& { return c.afp.offspring; }, 0, 100000,
                           "children per generation; 0: as many as the population (docs/model.md §6: N)"));
  s.push_back(int_key<int>("evolution.newcomers", [](C& c) -> int& { return c.afp.newcomers; }, 0, 100000,
                           "random individuals of age 0 per generation"));
  s.push_back(num_key("evolution.crossover_rate", [](C& c) -> double& { return c.afp.crossover_rate; },
                      closed(0, 1), "probability that a child is a crossover rather than a copy of parent 1"));
  s.push_back(num_key("evolution.blx_alpha", [](C& c) -> double& { return c.afp.blx_alpha; }, closed(0, 10),
                      "alpha of BLX-alpha"));
  s.push_back(choice_key(
      "evolution.crossover_units", unit_set_names(),
      [](C& c, const std::string& v) { c.crossover_units = unit_set_from_name(v); },
      [](const C& c) { return std::string(unit_set_name(c.crossover_units)); },
      "units whose incoming weights a crossover blends (one, drawn uniformly) [reading]"));
  s.push_back(int_key<int>("evolution.tournament_size", [](C& c) -> int& { return c.afp.tournament_size; }, 2,
                           1000, "individuals drawn per Pareto tournament"));
  s.push_back(bool_key("evolution.distinct_parents", [](C& c) -> bool& { return c.afp.distinct_parents; },
                       "the two parents of a child are different individuals [reading]"));
  // [develop]
  s.push_back(int_key<int>("develop.design_size", [](C& c) -> int& { return c.develop.design_size; }, 3, 255,
                           "cells per side of the design space", "odd, from 3 to 255"));
  s.push_back(int_key<int>("develop.steps", [](C& c) -> int& { return c.develop.steps; }, 0, 100000,
                           "N_dev: development steps"));
  s.push_back(int_key<int>("develop.max_voxels", [](C& c) -> int& { return c.develop.max_voxels; }, 1,
                           16581375, "voxel cap of a body"));
  s.push_back(num_key("develop.threshold", [](C& c) -> double& { return c.develop.threshold; }, finite(),
                      "an output's bit is 1 above this [reading]"));
  s.push_back(choice_key(
      "develop.neighbourhood", {"moore26", "face6"},
      [](C& c, const std::string& v) {
        c.develop.neighbourhood = v == "moore26" ? develop::Neighbourhood::Moore26 : develop::Neighbourhood::Face6;
      },
      [](const C& c) { return std::string(develop::neighbourhood_name(c.develop.neighbourhood)); },
      "cells the morphogen inputs count [reading]"));
  s.push_back(choice_key(
      "develop.position_input", {"centred", "unit"},
      [](C& c, const std::string& v) {
        c.develop.position_input = v == "centred" ? develop::PositionInput::Centred : develop::PositionInput::Unit;
      },
      [](const C& c) { return std::string(develop::position_input_name(c.develop.position_input)); },
      "x, y, z inputs: centred in [-1, 1] or unit in [0, 1] [reading]"));
  s.push_back(list_key(
      "develop.actions", action_names(), 8,
      [](C& c, const std::vector<std::string>& v) {
        for (int i = 0; i < 8; ++i) c.develop.actions[i] = static_cast<develop::Action>(index_of(action_names(), v[i]));
      },
      [](const C& c) {
        std::vector<std::string> v;
        for (develop::Action a : c.develop.actions) v.push_back(develop::action_name(a));
        return v;
      },
      "action of bits (xadd, yadd, zadd) = 000, 001, ..., 111 [reading]"));
  s.push_back(list_key(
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
  s.push_back(int_key<int>("develop.max_attempts", [](C& c) -> int& { return c.develop.max_attempts; }, 1,
                           100000000, "genomes tried for one valid body before the run fails (docs/model.md §4.5)"));
  // [materials]
  s.push_back(num_key("materials.voxel_size", [](C& c) -> double& { return c.voxel_size; }, positive(),
                      "m, voxel edge"));
  for (int m = 0; m < develop::kMaterialCount; ++m) {
    const std::string p = "materials." + kMaterialKeys[m] + ".";
    const auto field = [m](double io::RobotMaterial::*f) {
      return [m, f](C& c) -> double& { return c.palette[static_cast<std::size_t>(m)].*f; };
    };
    s.push_back(num_key(p + "youngs_modulus", field(&io::RobotMaterial::youngs_modulus), positive(), "Pa"));
    s.push_back(num_key(p + "density", field(&io::RobotMaterial::density), positive(), "kg/m^3"));
    s.push_back(num_key(p + "cte", field(&io::RobotMaterial::cte), finite(), "1/degC, thermal expansion"));
    s.push_back(num_key(p + "mu_static", field(&io::RobotMaterial::mu_static), non_negative(), "static friction"));
    s.push_back(num_key(p + "mu_kinetic", field(&io::RobotMaterial::mu_kinetic), non_negative(), "kinetic friction"));
    if (develop::is_muscle(m)) {
      s.push_back(num_key(p + "amplitude", field(&io::RobotMaterial::amplitude), non_negative(),
                          "degC, actuation amplitude"));
      s.push_back(num_key(p + "period", field(&io::RobotMaterial::period), positive(),
                          "s, actuation period (the same for every muscle)"));
    }
  }
  // [environment.*]
  for (Spec& e : environment_specs("ground", &C::ground)) s.push_back(std::move(e));
  for (Spec& e : environment_specs("water", &C::water)) s.push_back(std::move(e));
  // [output]
  s.push_back(choice_key(
      "output.best_robots", {"every", "changed", "none"},
      [](C& c, const std::string& v) {
        c.best_robots = v == "every" ? BestRobots::Every : v == "changed" ? BestRobots::Changed : BestRobots::None;
      },
      [](const C& c) { return std::string(best_robots_name(c.best_robots)); },
      "best robot file per environment: every generation, only when the best changes, or none"));
  s.push_back(bool_key("output.population", [](C& c) -> bool& { return c.population_csv; },
                       "write population.csv (every generation's population and its non-dominated set)"));
  return s;
}

const std::vector<Spec>& specs() {
  static const std::vector<Spec> all = build_specs();
  return all;
}

const Spec* find_spec(const std::string& key) {
  for (const Spec& s : specs()) {
    if (s.key == key) return &s;
  }
  return nullptr;
}

std::string section_of(const std::string& key) { return key.substr(0, key.rfind('.')); }

const std::vector<std::string>& sections() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v;
    for (const Spec& s : specs()) {
      const std::string sec = section_of(s.key);
      if (std::find(v.begin(), v.end(), sec) == v.end()) v.push_back(sec);
    }
    v.push_back("environment");
    return v;
  }();
  return all;
}

bool is_section(const std::string& key) {
  const auto& s = sections();
  return std::find(s.begin(), s.end(), key) != s.end();
}

// ---- reading ------------------------------------------------------------------------------------

struct Context {
  std::string source;
  std::set<std::string> overridden;  // keys set by --set
  std::map<std::string, std::string> assignments;  // key -> "KEY=VALUE" as given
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

// The same for a message that begins with its key ("develop.steps: expected ...").
std::string origin_of_message(const Context& ctx, const std::string& message) {
  return origin_of(ctx, message.substr(0, message.find(':')));
}

[[noreturn]] void unknown(const Context& ctx, const std::string& key, const toml::node& n) {
  const std::string sec = key.find('.') == std::string::npos ? "" : section_of(key);
  std::vector<std::string> known;
  if (sec.empty() || !is_section(sec)) {
    for (const std::string& s : sections()) {
      if (s.find('.') == std::string::npos) known.push_back("[" + s + "]");
    }
    known.push_back("[task]");
    throw io::InputError(ctx.where(key, n) + ": unknown key '" + key + "' (the sections are " + join(known) + ")");
  }
  for (const Spec& s : specs()) {
    if (section_of(s.key) == sec) known.push_back(s.key.substr(sec.size() + 1));
  }
  for (const std::string& s : sections()) {
    if (s.size() > sec.size() && s.compare(0, sec.size() + 1, sec + ".") == 0 &&
        s.find('.', sec.size() + 1) == std::string::npos) {
      known.push_back("[" + s + "]");
    }
  }
  throw io::InputError(ctx.where(key, n) + ": unknown key '" + key + "' (the keys of [" + sec + "] are " +
                       join(known) + ")");
}

void apply_table(const toml::table& table, const std::string& prefix, ExperimentConfig& c, const Context& ctx) {
  for (auto&& [k, node] : table) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (key == "task") {
      if (!node.is_table()) fail(ctx.where(key, node), key, "a table ([task])", describe(node));
      // The task's parser names keys within [task] as "SOURCE: 'key' what"; the message is
      // rewritten to name the full key, and the --set that gave it if one did.
      const std::string marker = "\x01task";
      try {
        c.task = task::task_config_from_toml(*node.as_table(), marker);
      } catch (const io::InputError& e) {
        const std::string m = e.what(), head = marker + ": '";
        const std::size_t end = m.rfind(head, 0) == 0 ? m.find('\'', head.size()) : std::string::npos;
        if (end == std::string::npos) throw io::InputError(ctx.source + " [task]: " + m);
        std::string full = "task.";
        full += m.substr(head.size(), end - head.size());
        throw io::InputError(origin_of(ctx, full) + ": " + full + m.substr(end + 1));
      }
      continue;
    }
    if (is_section(key)) {
      if (!node.is_table()) fail(ctx.where(key, node), key, "a table ([" + key + "])", describe(node));
      apply_table(*node.as_table(), key, c, ctx);
      continue;
    }
    const Spec* spec = find_spec(key);
    if (!spec) unknown(ctx, key, node);
    spec->set(c, node, ctx.where(key, node));
  }
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

void apply_override(toml::table& root, const std::string& assignment, Context& ctx) {
  const auto eq = assignment.find('=');
  const std::string key = eq == std::string::npos ? "" : trim(assignment.substr(0, eq));
  if (key.empty()) throw io::InputError("--set " + assignment + ": expected KEY=VALUE, e.g. evolution.population=10");
  const std::string value = trim(assignment.substr(eq + 1));
  std::vector<std::string> parts;
  for (std::size_t b = 0;;) {
    const auto d = key.find('.', b);
    parts.push_back(key.substr(b, d == std::string::npos ? std::string::npos : d - b));
    if (parts.back().empty()) throw io::InputError("--set " + assignment + ": '" + key + "' is not a key");
    if (d == std::string::npos) break;
    b = d + 1;
  }

  toml::table parsed;
  const toml::node* node = nullptr;
  try {
    parsed = toml::parse(std::string_view("v = " + value), std::string_view("--set"));
    node = parsed.get("v");
  } catch (const toml::parse_error&) {
    node = nullptr;
  }
  toml::array words;
  toml::value<std::string> word(value);
  const Spec* spec = find_spec(key);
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
      throw io::InputError("--set " + assignment + ": '" + parts[i] + "' in '" + key +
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
    throw io::InputError(origin_of(ctx, "materials.soft_muscle.period") +
                         ": materials.soft_muscle.period: expected the same period as "
                         "materials.hard_muscle.period (" + format_double(period) +
                         " s; one actuation waveform per scene), got " +
                         format_double(c.palette[develop::kSoftMuscle].period));
  }
  if (c.develop.design_size % 2 == 0) {
    throw io::InputError(origin_of(ctx, "develop.design_size") +
                         ": develop.design_size: expected an odd integer from 3 to 255, got " +
                         std::to_string(c.develop.design_size));
  }
  try {
    develop::validate(c.develop);
  } catch (const io::InputError& e) {
    throw io::InputError(origin_of_message(ctx, e.what()) + ": " + e.what());
  }
  try {
    validate(effective_afp(c));
  } catch (const std::invalid_argument& e) {
    throw io::InputError(origin_of_message(ctx, std::string("evolution.") + e.what()) + ": evolution." + e.what());
  }
  check_task_geometry(c, ctx);
}

}  // namespace

ExperimentConfig parse_experiment(const std::string& text, const std::string& source,
                                  const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(source));
  } catch (const toml::parse_error& e) {
    throw io::InputError(source + ":" + std::to_string(e.source().begin.line) + ":" +
                         std::to_string(e.source().begin.column) + ": not valid TOML: " +
                         std::string(e.description()));
  }
  Context ctx;
  ctx.source = source;
  for (const std::string& o : overrides) apply_override(root, o, ctx);
  ExperimentConfig c;
  apply_table(root, "", c, ctx);
  check_whole(c, ctx);
  c.source = source;
  c.overrides = overrides;
  return c;
}

ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_experiment(io::read_text_file(path, "the config file"), path, overrides);
}

// ---- writing ------------------------------------------------------------------------------------

namespace {

std::string material_line(const physics::Material& m) {
  std::ostringstream o;
  o << "name = " << toml_string(m.name) << "\n";
  o << "youngs_modulus = " << toml_double(m.youngs_modulus) << "\n";
  o << "density = " << toml_double(m.density) << "\n";
  o << "cte = " << toml_double(m.cte) << "\n";
  o << "mu_static = " << toml_double(m.mu_static) << "\n";
  o << "mu_kinetic = " << toml_double(m.mu_kinetic) << "\n";
  o << "rgba = [" << toml_double(m.rgba[0]) << ", " << toml_double(m.rgba[1]) << ", " << toml_double(m.rgba[2])
    << ", " << toml_double(m.rgba[3]) << "]\n";
  return o.str();
}

std::string task_toml(const task::TaskConfig& t) {
  std::ostringstream o;
  o << "[task]  # the task's keys, as in a scenario file (docs/task.md)\n";
  o << "duration = " << toml_double(t.duration) << "  # s of locomotion per environment\n";
  o << "phase_update_interval = " << toml_double(t.phase_update_interval)
    << "  # s between recomputations of the phases (0: every step)\n";
  o << "scored_box = " << t.scored_box << "  # -1: the target at the end\n";
  o << "\n[task.box]\n";
  o << "size = [" << t.box_size[0] << ", " << t.box_size[1] << ", " << t.box_size[2] << "]\n";
  o << material_line(t.box_material);
  for (const task::BoxSpec& b : t.boxes) {
    o << "\n[[task.boxes]]\ncentre = [" << toml_double(b.centre[0]) << ", " << toml_double(b.centre[1]) << "]\n";
  }
  for (const task::TargetEntry& e : t.targets) {
    o << "\n[[task.targets]]\nt_start = " << toml_double(e.t_start) << "\nbox = " << e.box << "\n";
  }
  o << "\n[task.physics]\n";
  o << "dt_frac = " << toml_double(t.dt_frac) << "\n";
  o << "bond_damping = " << toml_double(t.bond_damping) << "\n";
  o << "collision_damping = " << toml_double(t.collision_damping) << "\n";
  o << "max_speed = " << toml_double(t.max_speed) << "\n";
  o << "max_strain = " << toml_double(t.max_strain) << "\n";
  return o.str();
}

}  // namespace

std::string resolved_toml(const ExperimentConfig& c) {
  std::ostringstream o;
  o << kResolvedHeader << ": every key with the value used (docs/evolve.md).\n";
  o << "# config: " << (c.source.empty() ? "(defaults)" : c.source) << "\n";
  for (const std::string& a : c.overrides) o << "# --set " << a << "\n";
  std::string section;
  for (const Spec& s : specs()) {
    const std::string sec = section_of(s.key);
    if (sec != section) {
      o << "\n[" << sec << "]\n";
      section = sec;
    }
    o << s.key.substr(sec.size() + 1) << " = " << s.get(c) << "  # " << s.doc << "\n";
  }
  o << "\n" << task_toml(c.task);
  return o.str();
}

namespace {

std::string node_text(const toml::node& n) {
  if (n.is_integer()) return std::to_string(n.as_integer()->get());
  if (n.is_floating_point()) return toml_double(n.as_floating_point()->get());
  if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
  if (n.is_string()) return toml_string(n.as_string()->get());
  if (n.is_array()) {
    std::string out = "[";
    bool first = true;
    for (const toml::node& e : *n.as_array()) {
      out += (first ? "" : ", ") + node_text(e);
      first = false;
    }
    return out + "]";
  }
  if (n.is_table()) {
    std::string out = "{";
    bool first = true;
    for (auto&& [k, v] : *n.as_table()) {
      out += (first ? "" : ", ") + std::string(k.str()) + " = " + node_text(v);
      first = false;
    }
    return out + "}";
  }
  return "?";
}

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
  std::map<std::string, std::string> fa, fb;
  flatten(toml::parse(std::string_view(a)), "", fa);
  flatten(toml::parse(std::string_view(b)), "", fb);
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

std::vector<KeyInfo> config_keys() {
  const ExperimentConfig defaults;
  std::vector<KeyInfo> keys;
  for (const Spec& s : specs()) keys.push_back({s.key, s.type, s.get(defaults), s.range, s.doc});
  const task::TaskConfig t;
  const auto add = [&](std::string key, std::string type, std::string fallback, std::string range, std::string doc) {
    keys.push_back({std::move(key), std::move(type), std::move(fallback), std::move(range), std::move(doc)});
  };
  const std::string rgba = "[" + toml_double(t.box_material.rgba[0]) + ", " + toml_double(t.box_material.rgba[1]) +
                           ", " + toml_double(t.box_material.rgba[2]) + ", " + toml_double(t.box_material.rgba[3]) + "]";
  add("task.duration", "number", toml_double(t.duration), "> 0", "s of locomotion per environment");
  add("task.phase_update_interval", "number", toml_double(t.phase_update_interval), ">= 0",
      "s between recomputations of the muscle phases (0: every step)");
  add("task.scored_box", "integer", std::to_string(t.scored_box), "-1 or a box index",
      "the box whose displacement is scored; -1: the target at the end");
  add("task.box.size", "3 integers", "[3, 3, 3]", "each from 1 to 100", "voxels of every box along x, y, z");
  add("task.box.name", "string", toml_string(t.box_material.name), "any", "the box material's name");
  add("task.box.youngs_modulus", "number", toml_double(t.box_material.youngs_modulus), "> 0", "Pa");
  add("task.box.density", "number", toml_double(t.box_material.density), "> 0", "kg/m^3 [reading]");
  add("task.box.cte", "number", toml_double(t.box_material.cte), "finite", "1/degC");
  add("task.box.mu_static", "number", toml_double(t.box_material.mu_static), ">= 0", "static friction");
  add("task.box.mu_kinetic", "number", toml_double(t.box_material.mu_kinetic), ">= 0", "kinetic friction");
  add("task.box.rgba", "4 numbers", rgba, "each in [0, 1]", "the box colour");
  add("task.boxes", "array of tables {centre = [x, y]}", "[{centre = [15.0, 0.0]}]",
      "within 1000 voxels of the centre column", "box footprint centres, in voxel lengths from the design-space centre column");
  add("task.targets", "array of tables {t_start, box}", "[{t_start = 0.0, box = 0}]",
      "t_start >= 0 and sorted; box an index or -1", "from t_start (s) on, the target is box `box` (-1: none)");
  add("task.physics.dt_frac", "number", toml_double(t.dt_frac), "see docs/task.md", "dt = dt_frac x the recommended step");
  add("task.physics.bond_damping", "number", toml_double(t.bond_damping), "see docs/task.md", "zeta_int [reading]");
  add("task.physics.collision_damping", "number", toml_double(t.collision_damping), "see docs/task.md", "zeta_c");
  add("task.physics.max_speed", "number", toml_double(t.max_speed), "see docs/task.md", "m/s: faster means diverged");
  add("task.physics.max_strain", "number", toml_double(t.max_strain), "see docs/task.md",
      "link strain beyond this (either sign) means diverged");
  return keys;
}

}  // namespace evovox::evolve
