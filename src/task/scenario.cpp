#include "task/scenario.h"

#include <cmath>
#include <numbers>

#include "io/error.h"
#include "io/number_text.h"

namespace evovox::task {

physics::Material default_box_material() {
  physics::Material m;
  m.name = "box";
  m.youngs_modulus = 1e7;
  m.density = 1100.0;  // [reading: not given]
  m.poisson_ratio = 0.0;
  m.cte = 0.0;
  m.mu_static = 0.6;
  m.mu_kinetic = 0.5;
  m.fixed = false;
  m.rgba = {1.0f, 0.85f, 0.0f, 1.0f};  // yellow
  return m;
}

TaskConfig multi_target_config() {
  TaskConfig c;
  constexpr double kRadius = 15.0;  // voxels, as the paper's box
  constexpr int kBoxes = 5;
  c.boxes.clear();
  c.targets.clear();
  for (int k = 0; k < kBoxes; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / kBoxes;  // counter-clockwise from +x
    BoxSpec box;
    // Rounded here so that the config states the lattice positions it gets.
    box.centre = {std::round(kRadius * std::cos(angle)), std::round(kRadius * std::sin(angle))};
    c.boxes.push_back(box);
    c.targets.push_back({k == 0 ? 0.0 : 10.0 + 20.0 * (k - 1), k});
  }
  c.duration = 10.0 + 20.0 * (kBoxes - 1);
  return c;
}

std::vector<std::string> scenario_names() { return {"paper", "multi-target"}; }

TaskConfig named_scenario(const std::string& name) {
  if (name == "paper") return TaskConfig{};
  if (name == "multi-target") return multi_target_config();
  throw io::InputError("unknown scenario '" + name + "' (expected paper, multi-target or a .toml file)");
}

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw io::InputError(source + ": '" + key + "' " + what);
}

void require_finite(const std::string& source, const std::string& key, double v) {
  if (!std::isfinite(v)) fail(source, key, "must be a finite number");
}

}  // namespace

void validate(const TaskConfig& c, const std::string& source) {
  require_finite(source, "duration", c.duration);
  if (!(c.duration > 0)) fail(source, "duration", "must be > 0 s, got " + io::number_text(c.duration));
  require_finite(source, "phase_update_interval", c.phase_update_interval);
  if (c.phase_update_interval < 0)
    fail(source, "phase_update_interval", "must be >= 0 s (0: every step)");
  for (int a = 0; a < 3; ++a)
    if (c.box_size[a] < 1 || c.box_size[a] > 100)
      fail(source, "box.size", "must be three integers in 1..100");
  const physics::Material& m = c.box_material;
  require_finite(source, "box.youngs_modulus", m.youngs_modulus);
  if (!(m.youngs_modulus > 0)) fail(source, "box.youngs_modulus", "must be > 0 Pa");
  require_finite(source, "box.density", m.density);
  if (!(m.density > 0)) fail(source, "box.density", "must be > 0 kg/m^3");
  require_finite(source, "box.cte", m.cte);
  require_finite(source, "box.mu_static", m.mu_static);
  require_finite(source, "box.mu_kinetic", m.mu_kinetic);
  if (m.mu_static < 0 || m.mu_kinetic < 0) fail(source, "box.mu_static/mu_kinetic", "must be >= 0");
  if (m.poisson_ratio != 0.0) fail(source, "box.poisson_ratio", "must be 0 (volume effects are not modelled)");
  if (m.fixed) fail(source, "box.fixed", "must be false (a box is free)");
  const int n = static_cast<int>(c.boxes.size());
  for (int k = 0; k < n; ++k) {
    const std::string key = "boxes[" + std::to_string(k) + "].centre";
    require_finite(source, key, c.boxes[k].centre[0]);
    require_finite(source, key, c.boxes[k].centre[1]);
    if (std::abs(c.boxes[k].centre[0]) > 1000 || std::abs(c.boxes[k].centre[1]) > 1000)
      fail(source, key, "must be within 1000 voxels of the centre column");
  }
  for (size_t i = 0; i < c.targets.size(); ++i) {
    const std::string key = "targets[" + std::to_string(i) + "]";
    require_finite(source, key + ".t_start", c.targets[i].t_start);
    if (c.targets[i].t_start < 0) fail(source, key + ".t_start", "must be >= 0 s");
    if (i > 0 && c.targets[i].t_start < c.targets[i - 1].t_start)
      fail(source, key + ".t_start", "must not be earlier than the entry before it (sorted by time)");
    if (c.targets[i].box < -1 || c.targets[i].box >= n)
      fail(source, key + ".box",
           "must be a box index 0.." + std::to_string(n - 1) + " or -1 (no target), got " +
               std::to_string(c.targets[i].box));
  }
  if (c.scored_box < -1 || c.scored_box >= n)
    fail(source, "scored_box",
         "must be -1 (the final target) or a box index 0.." + std::to_string(n - 1) + ", got " +
             std::to_string(c.scored_box));
  require_finite(source, "physics.dt_frac", c.dt_frac);
  if (!(c.dt_frac > 0)) fail(source, "physics.dt_frac", "must be > 0");
  for (auto [key, v] : {std::pair{"physics.bond_damping", c.bond_damping},
                        std::pair{"physics.collision_damping", c.collision_damping}}) {
    require_finite(source, key, v);
    if (v < 0) fail(source, key, "must be >= 0");
  }
  for (auto [key, v] : {std::pair{"physics.max_speed", c.max_speed},
                        std::pair{"physics.max_strain", c.max_strain}}) {
    if (!(v > 0)) fail(source, key, "must be > 0");
  }
}

int target_at(const TaskConfig& c, double t) {
  int target = -1;
  for (const TargetEntry& e : c.targets) {
    if (e.t_start > t) break;
    target = e.box;
  }
  return target;
}

}  // namespace evovox::task
