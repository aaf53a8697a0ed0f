#include "task/scenario_toml.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/error.h"
#include "io/text_file.h"

namespace evovox::task {

namespace {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw io::InputError(source_ + ": '" + key + "' " + what);
  }

  double number(const toml::node& node, const std::string& key) const {
    if (const auto v = node.as_floating_point()) return v->get();
    if (const auto v = node.as_integer()) return static_cast<double>(v->get());
    fail(key, "must be a number");
  }

  int integer(const toml::node& node, const std::string& key) const {
    const auto v = node.as_integer();
    if (!v) fail(key, "must be an integer");
    const std::int64_t i = v->get();
    if (i < -1000000 || i > 1000000) fail(key, "is out of range");
    return static_cast<int>(i);
  }

  std::string string(const toml::node& node, const std::string& key) const {
    const auto v = node.as_string();
    if (!v) fail(key, "must be a string");
    return v->get();
  }

  const toml::table& table(const toml::node& node, const std::string& key) const {
    const auto t = node.as_table();
    if (!t) fail(key, "must be a table");
    return *t;
  }

  template <size_t N>
  std::array<double, N> numbers(const toml::node& node, const std::string& key) const {
    const auto a = node.as_array();
    if (!a || a->size() != N) fail(key, "must be an array of " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (size_t i = 0; i < N; ++i) out[i] = number(*a->get(i), key);
    return out;
  }

  // Each element of an array of tables (`[[name]]`).
  template <typename F>
  void each_table(const toml::node& node, const std::string& key, F&& f) const {
    const auto a = node.as_array();
    if (!a) fail(key, "must be an array of tables ([[" + key + "]])");
    for (size_t i = 0; i < a->size(); ++i) {
      const std::string item = key + "[" + std::to_string(i) + "]";
      f(table(*a->get(i), item), item);
    }
  }

  [[noreturn]] void unknown(const std::string& key, const char* expected) const {
    fail(key, std::string("is not a known key (expected one of: ") + expected + ")");
  }

 private:
  std::string source_;
};

std::string qualified(const std::string& prefix, const toml::key& key) {
  return prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
}

void read_box(const Reader& r, const toml::table& t, TaskConfig& c) {
  physics::Material& m = c.box_material;
  for (auto&& [k, node] : t) {
    const std::string key = qualified("box", k);
    const std::string_view name = k.str();
    if (name == "size") {
      const auto size = r.numbers<3>(node, key);
      for (int a = 0; a < 3; ++a) {
        if (size[a] != std::floor(size[a]) || size[a] < 1 || size[a] > 100)
          r.fail(key, "must be three integers in 1..100");
        c.box_size[a] = static_cast<int>(size[a]);
      }
    } else if (name == "name") {
      m.name = r.string(node, key);
    } else if (name == "youngs_modulus") {
      m.youngs_modulus = r.number(node, key);
    } else if (name == "density") {
      m.density = r.number(node, key);
    } else if (name == "cte") {
      m.cte = r.number(node, key);
    } else if (name == "mu_static") {
      m.mu_static = r.number(node, key);
    } else if (name == "mu_kinetic") {
      m.mu_kinetic = r.number(node, key);
    } else if (name == "rgba") {
      const auto rgba = r.numbers<4>(node, key);
      for (int i = 0; i < 4; ++i) {
        if (!(rgba[i] >= 0 && rgba[i] <= 1)) r.fail(key, "must be four numbers in [0, 1]");
        m.rgba[i] = static_cast<float>(rgba[i]);
      }
    } else {
      r.unknown(key, "size, name, youngs_modulus, density, cte, mu_static, mu_kinetic, rgba");
    }
  }
}

void read_physics(const Reader& r, const toml::table& t, TaskConfig& c) {
  for (auto&& [k, node] : t) {
    const std::string key = qualified("physics", k);
    const std::string_view name = k.str();
    if (name == "dt_frac") c.dt_frac = r.number(node, key);
    else if (name == "bond_damping") c.bond_damping = r.number(node, key);
    else if (name == "collision_damping") c.collision_damping = r.number(node, key);
    else if (name == "max_speed") c.max_speed = r.number(node, key);
    else if (name == "max_strain") c.max_strain = r.number(node, key);
    else r.unknown(key, "dt_frac, bond_damping, collision_damping, max_speed, max_strain");
  }
}

TaskConfig apply(const toml::table& table, const std::string& source, const TaskConfig& base, bool allow_base) {
  const Reader r(source);
  TaskConfig c = base;
  for (auto&& [k, node] : table) {
    const std::string key(k.str());
    if (key == "base") {
      if (!allow_base) r.fail(key, "is only allowed at the top of a scenario file");
      continue;  // handled by read_scenario
    } else if (key == "duration") {
      c.duration = r.number(node, key);
    } else if (key == "phase_update_interval") {
      c.phase_update_interval = r.number(node, key);
    } else if (key == "scored_box") {
      c.scored_box = r.integer(node, key);
    } else if (key == "box") {
      read_box(r, r.table(node, key), c);
    } else if (key == "boxes") {
      c.boxes.clear();
      r.each_table(node, key, [&](const toml::table& t, const std::string& item) {
        BoxSpec box;
        bool has_centre = false;
        for (auto&& [bk, bn] : t) {
          const std::string bkey = item + "." + std::string(bk.str());
          if (bk.str() == "centre") {
            box.centre = r.numbers<2>(bn, bkey);
            has_centre = true;
          } else {
            r.unknown(bkey, "centre");
          }
        }
        if (!has_centre) r.fail(item, "needs centre = [x, y] (voxel lengths)");
        c.boxes.push_back(box);
      });
    } else if (key == "targets") {
      c.targets.clear();
      r.each_table(node, key, [&](const toml::table& t, const std::string& item) {
        TargetEntry e;
        bool has_t = false, has_box = false;
        for (auto&& [tk, tn] : t) {
          const std::string tkey = item + "." + std::string(tk.str());
          if (tk.str() == "t_start") {
            e.t_start = r.number(tn, tkey);
            has_t = true;
          } else if (tk.str() == "box") {
            e.box = r.integer(tn, tkey);
            has_box = true;
          } else {
            r.unknown(tkey, "t_start, box");
          }
        }
        if (!has_t || !has_box) r.fail(item, "needs t_start (s) and box (an index into boxes, or -1)");
        c.targets.push_back(e);
      });
    } else if (key == "physics") {
      read_physics(r, r.table(node, key), c);
    } else {
      r.unknown(key, "base, duration, phase_update_interval, scored_box, box, boxes, targets, physics");
    }
  }
  validate(c, source);
  return c;
}

}  // namespace

TaskConfig task_config_from_toml(const toml::table& table, const std::string& source, const TaskConfig& base) {
  return apply(table, source, base, false);
}

TaskConfig read_scenario(const std::string& path) {
  toml::table table;
  try {
    table = toml::parse(io::read_text_file(path, "the scenario file"), path);
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << e.source().begin;
    throw io::InputError(path + ": " + std::string(e.description()) + " (at " + where.str() + ")");
  }
  TaskConfig base;
  if (const toml::node* b = table.get("base")) {
    const auto name = b->as_string();
    if (!name) throw io::InputError(path + ": 'base' must be a string (paper or multi-target)");
    try {
      base = named_scenario(name->get());
    } catch (const io::InputError& e) {
      throw io::InputError(path + ": 'base': " + e.what());
    }
  }
  return apply(table, path, base, true);
}

TaskConfig load_scenario(const std::string& name_or_path) {
  for (const std::string& name : scenario_names())
    if (name_or_path == name) return named_scenario(name);
  if (!std::filesystem::exists(name_or_path))
    throw io::InputError(name_or_path + ": no such scenario file (or built-in scenario: paper, multi-target)");
  return read_scenario(name_or_path);
}

}  // namespace evovox::task
