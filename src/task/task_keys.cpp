#include "task/task_keys.h"

#include "develop/material_keys.h"

namespace evovox::task {

namespace {

using T = TaskConfig;

// An array of tables read item by item: `read(item, at, want)` makes one entry (or fails at the
// item, "KEY[i]: expected WANT"), `text(entry)` writes it back as an inline table.
template <class Item>
Key<T> table_list_key(std::string name, std::string type, std::string range, std::string doc,
                      std::vector<Item> T::*field, std::string expected, std::string want,
                      Item (*read)(const toml::node&, const Site&, const std::string&),
                      std::string (*text)(const Item&)) {
  Key<T> k{std::move(name), std::move(type), std::move(range), std::move(doc), {}, {}};
  k.set = [field, expected, want, read](T& c, const toml::node& n, const Site& site) {
    const toml::array* a = n.as_array();
    if (!a) fail_key(site, expected, describe(n));
    std::vector<Item> items;
    for (const toml::node& item : *a) {
      items.push_back(read(item, Site{site.where, site.key + "[" + std::to_string(items.size()) + "]"}, want));
    }
    c.*field = items;
  };
  k.get = [field, text](const T& c) {
    std::vector<std::string> items;
    for (const Item& e : c.*field) items.push_back(text(e));
    return bracketed(items);
  };
  return k;
}

BoxSpec read_box(const toml::node& item, const Site& at, const std::string& want) {
  const toml::table* t = item.as_table();
  const toml::node* centre = t && t->size() == 1 ? t->get("centre") : nullptr;
  const toml::array* xy = centre ? centre->as_array() : nullptr;
  if (!xy || xy->size() != 2) fail_key(at, want, node_text(item));
  BoxSpec box;
  for (int i = 0; i < 2; ++i) {
    box.centre[i] = number_value(*xy->get(i), at, want);
    if (!closed(-1000, 1000).contains(box.centre[i])) fail_key(at, want, node_text(item));
  }
  return box;
}

std::string box_text(const BoxSpec& b) {
  return "{centre = [" + toml_double(b.centre[0]) + ", " + toml_double(b.centre[1]) + "]}";
}

TargetEntry read_target(const toml::node& item, const Site& at, const std::string& want) {
  const toml::table* t = item.as_table();
  const toml::node* start = t && t->size() == 2 ? t->get("t_start") : nullptr;
  const toml::node* box = t && t->size() == 2 ? t->get("box") : nullptr;
  if (!start || !box || !box->is_integer()) fail_key(at, want, node_text(item));
  const double t_start = number_value(*start, at, want);
  const long long index = box->as_integer()->get();
  if (!non_negative().contains(t_start) || index < -1 || index > 1000000) fail_key(at, want, node_text(item));
  return {t_start, static_cast<int>(index)};
}

std::string target_text(const TargetEntry& e) {
  return "{t_start = " + toml_double(e.t_start) + ", box = " + std::to_string(e.box) + "}";
}

// boxes = [{centre = [x, y]}, ...]: footprint centres in voxel lengths (task frame).
Key<T> boxes_key() {
  const std::string range = "each centre within 1000 voxels of the centre column";
  return table_list_key<BoxSpec>("boxes", "array of tables {centre = [x, y]}", range,
                                 "box footprint centres, in voxel lengths from the design-space centre column",
                                 &T::boxes, "an array of tables {centre = [x, y]}, " + range,
                                 "{centre = [x, y]} with x and y in [-1000, 1000]", read_box, box_text);
}

// targets = [{t_start = s, box = i}, ...]: from t_start on, the target is box i (-1: none).
Key<T> targets_key() {
  return table_list_key<TargetEntry>(
      "targets", "array of tables {t_start, box}", "t_start >= 0 and sorted; box an index into boxes or -1",
      "from t_start (s) on, the target is box `box` (-1: none)", &T::targets, "an array of tables {t_start, box}",
      "{t_start = seconds >= 0, box = an index into boxes or -1}", read_target, target_text);
}

// box.size, then the material table's keys (develop/material_keys.h) as the box's.
// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
std::vector<Key<T>> box_material_keys() {
  std::vector<Key<T>> k = {
      numbers_key<T, std::array<int, 3>>("box.size", [](T& c) -> std::array<int, 3>& { return c.box_size; },
                                         closed(1, 100), "voxels of every box along x, y, z", true),
  };
  for (Key<T>& key : develop::record_keys<T, physics::Material>(
           develop::material_keys(), "box", [](T& c) -> physics::Material& { return c.box_material; },
           {"poisson_ratio"},
           {{"name", "the box material's name"}, {"density", "kg/m^3 [reading]"}, {"cte", "1/degC"},
            {"rgba", "the box colour"}}))
    k.push_back(std::move(key));
  return k;
}
// clang-format on

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
std::vector<Key<T>> physics_keys() {
  return {
      num_key<T>("physics.dt_frac", [](T& c) -> double& { return c.dt_frac; }, positive(),
                 "dt = dt_frac x the recommended step"),
      num_key<T>("physics.bond_damping", [](T& c) -> double& { return c.bond_damping; }, non_negative(),
                 "zeta_int [reading]"),
      num_key<T>("physics.collision_damping", [](T& c) -> double& { return c.collision_damping; }, non_negative(),
                 "zeta_c"),
      num_key<T>("physics.max_speed", [](T& c) -> double& { return c.max_speed; }, positive(),
                 "m/s: faster means diverged"),
      num_key<T>("physics.max_strain", [](T& c) -> double& { return c.max_strain; }, positive(),
                 "link strain beyond this (either sign) means diverged"),
  };
}
// clang-format on

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
std::vector<Key<T>> build_task_keys() {
  std::vector<Key<T>> k = {
      num_key<T>("duration", [](T& c) -> double& { return c.duration; }, positive(), "s of locomotion per environment"),
      num_key<T>("phase_update_interval", [](T& c) -> double& { return c.phase_update_interval; }, non_negative(),
                 "s between recomputations of the muscle phases (0: every step)"),
      int_key<T, int>("scored_box", [](T& c) -> int& { return c.scored_box; }, -1, 1000000,
                      "the box whose displacement is scored; -1: the target at the end", "-1 or a box index"),
      enum_key<T>("fitness_unit", kFitnessUnitNames, [](T& c) -> FitnessUnit& { return c.fitness_unit; },
                  "unit of D_box and D_robot in f = (1 + D_box) / (1 + D_robot) [reading]"),
      boxes_key(),
      targets_key(),
  };
  for (auto* part : {box_material_keys, physics_keys}) {
    for (Key<T>& key : part()) k.push_back(std::move(key));
  }
  return k;
}
// clang-format on

using E = physics::Environment;

// A key added after the paper's two environments, at its default value neutral (Key::neutral):
// the default means the physics of before, so today's configs keep their cache keys.
Key<E> neutral_at_default(Key<E> k) {
  const std::string text = k.get(E{});
  return neutral_at(std::move(k), text);
}

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
std::vector<Key<E>> build_environment_keys() {
  const Bounds below_90{0, 90, false, true};
  return {
      num_key<E>("fluid_density", [](E& e) -> double& { return e.fluid_density; }, non_negative(),
                 "kg/m^3 of the medium (buoyancy, drag)"),
      num_key<E>("global_damping", [](E& e) -> double& { return e.global_damping; }, non_negative(),
                 "the paper's global damper: zeta_g, or mu in Pa s (global_damper)"),
      num_key<E>("drag_coefficient", [](E& e) -> double& { return e.drag_coefficient; }, non_negative(),
                 "C_D per exposed face [reading]"),
      enum_key<E>("drag_mode", physics::kDragModeNames, [](E& e) -> physics::DragMode& { return e.drag_mode; },
                  "face drag law (docs/model.md §2.7)"),
      bool_key<E>("fluid", [](E& e) -> bool& { return e.fluid; }, "buoyancy and drag on"),
      enum_key<E>("global_damper", physics::kGlobalDamperNames,
                  [](E& e) -> physics::GlobalDamper& { return e.global_damper; },
                  "global_damping read as a damping ratio, ignored, or a viscosity in Pa s [reading] (docs/readings.md)"),
      bool_key<E>("gravity", [](E& e) -> bool& { return e.gravity; }, "gravity (and with it buoyancy) on [reading]"),
      neutral_at_default(num_key<E>("gravity_acc", [](E& e) -> double& { return e.gravity_acc; }, non_negative(),
                                    "m/s^2, gravity's magnitude when gravity is on")),
      bool_key<E>("floor", [](E& e) -> bool& { return e.floor; }, "the floor (in water the seabed) on [reading]"),
      neutral_at_default(num_key<E>("floor_slope", [](E& e) -> double& { return e.floor_slope; }, below_90,
                                    "degrees: the floor inclined (gravity tilted in its frame)")),
      neutral_at_default(num_key<E>("floor_slope_direction", [](E& e) -> double& { return e.floor_slope_direction; },
                                    closed(-360, 360), "degrees: the uphill azimuth in x-y, 0 = uphill along +x")),
      bool_key<E>("friction", [](E& e) -> bool& { return e.friction; }, "floor friction on [reading]"),
      neutral_at_default(num_key<E>("friction_scale", [](E& e) -> double& { return e.friction_scale; }, non_negative(),
                                    "multiplies every material's floor mu_s and mu_k (robot and box)")),
      neutral_at_default(numbers_key<E, std::array<double, 3>>(
          "current", [](E& e) -> std::array<double, 3>& { return e.current; }, finite(),
          "m/s: the fluid's uniform flow; face drag acts on the velocity relative to it")),
  };
}
// clang-format on

}  // namespace

const KeyTable<TaskConfig>& task_keys() {
  static const KeyTable<TaskConfig> table(build_task_keys());
  return table;
}

const KeyTable<physics::Environment>& environment_keys() {
  static const KeyTable<physics::Environment> table(build_environment_keys());
  return table;
}

}  // namespace evovox::task
