#include "task/scenario.h"

#include <cmath>
#include <cstddef>
#include <numbers>

#include "base/error.h"
#include "task/task_keys.h"
#include "base/text.h"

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
  throw InputError("unknown scenario '" + name + "' (expected paper, multi-target or a .toml file)");
}

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw InputError((source.empty() ? "" : source + ": ") + key + ": " + what);
}

// What no single key can check: the schedule's order, indices into the boxes, and the box
// material's fields that are not keys.
void check_across_keys(const TaskConfig& c, const std::string& source, const std::string& prefix) {
  const int n = static_cast<int>(c.boxes.size());
  const std::string boxes = "a box index 0.." + std::to_string(n - 1);
  for (std::size_t i = 0; i < c.targets.size(); ++i) {
    const std::string key = prefix + "targets[" + std::to_string(i) + "]";
    if (i > 0 && c.targets[i].t_start < c.targets[i - 1].t_start)
      fail(source, key + ".t_start", "must not be earlier than the entry before it (sorted by time)");
    if (c.targets[i].box >= n)
      fail(source, key + ".box", "expected " + boxes + " or -1 (no target), got " + std::to_string(c.targets[i].box));
  }
  if (c.scored_box >= n)
    fail(source, prefix + "scored_box",
         "expected -1 (the final target) or " + boxes + ", got " + std::to_string(c.scored_box));
  if (c.box_material.poisson_ratio != 0.0)
    fail(source, prefix + "box.poisson_ratio", "must be 0 (volume effects are not modelled)");
  if (c.box_material.fixed) fail(source, prefix + "box.fixed", "must be false (a box is free)");
}

}  // namespace

void validate(const TaskConfig& c, const std::string& source, const std::string& prefix) {
  task_keys().check(c, source, prefix);
  check_across_keys(c, source, prefix);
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
