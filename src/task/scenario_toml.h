// Scenario files (TOML, toml++): a TaskConfig written as keys over the defaults of a base config.
// Keys (all optional; docs/task.md has an example):
//   duration, phase_update_interval, scored_box, base ("paper" or "multi-target", the defaults the
//   other keys override; only in a file)
//   [box]      size = [3, 3, 3], name, youngs_modulus, density, cte, mu_static, mu_kinetic, rgba
//   [[boxes]]  centre = [x, y]                 (replaces the base's boxes)
//   [[targets]] t_start, box                   (replaces the base's schedule)
//   [physics]  dt_frac, bond_damping, collision_damping, max_speed, max_strain
// Unknown keys and wrong types are errors naming the file and the key.
#pragma once
#include <string>

#include <toml++/toml.h>

#include "task/scenario.h"

namespace evovox::task {

// Applies the keys of `table` over `base`; `source` names the file (or file and table) in errors.
// The result is validated. Throws InputError.
TaskConfig task_config_from_toml(const toml::table& table, const std::string& source, const TaskConfig& base = {});

// Reads a scenario file (its `base` key picks the defaults; "paper" if absent).
TaskConfig read_scenario(const std::string& path);

// A built-in name ("paper", "multi-target") or a file path.
TaskConfig load_scenario(const std::string& name_or_path);

}  // namespace evovox::task
