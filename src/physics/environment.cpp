#include "environment.h"

#include "base/error.h"
#include "base/text.h"

namespace evovox::physics {

namespace {

Environment ground() {
  Environment env;
  env.name = "ground";
  env.fluid_density = 1.2;  // air
  env.global_damping = 1.8e-5;
  return env;
}

Environment water() {
  Environment env;
  env.name = "water";
  env.fluid_density = 995.0;  // [reading] the paper's 9.95e3 is a typo; water at 30 degC
  env.global_damping = 8.9e-4;
  return env;
}

// `base` renamed and changed by `edit`: a preset that extends another.
template <class Edit>
Environment derived(Environment base, const char* name, Edit edit) {
  base.name = name;
  edit(base);
  return base;
}

// The presets, each one entry (docs/environments.md, "Presets", says why each value).
std::vector<Environment> build_presets() {
  return {
      ground(),
      water(),
      // The paper's materials' mu 0.6 / 0.5 become 0.06 / 0.05, rubber on wet ice.
      derived(ground(), "ice", [](Environment& e) { e.friction_scale = 0.1; }),
      // 10 degrees, uphill along +x: the robot pushes the box uphill.
      derived(ground(), "slope", [](Environment& e) { e.floor_slope = 10.0; }),
      // The moon's surface gravity; no air, so no fluid.
      derived(ground(), "moon", [](Environment& e) { e.gravity_acc = 1.62, e.fluid = false; }),
      // A slow river flowing along -x, against the push: the box must be pushed upstream.
      derived(water(), "river",
              [](Environment& e) {
                e.current = {-0.05, 0.0, 0.0};
              }),
  };
}

}  // namespace

const std::vector<Environment>& environment_presets() {
  static const std::vector<Environment> presets = build_presets();
  return presets;
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const Environment& e : environment_presets()) names.push_back(e.name);
  return names;
}

const Environment& find_environment(const std::vector<Environment>& envs, std::string_view name,
                                    const std::string& source) {
  for (const Environment& e : envs) {
    if (e.name == name) return e;
  }
  std::vector<std::string> names;
  for (const Environment& e : envs) names.push_back(e.name);
  throw InputError(source + ": unknown environment '" + std::string(name) + "' (expected " + join_or(names) + ")");
}

Environment environment_preset(std::string_view name, const std::string& source) {
  return find_environment(environment_presets(), name, source);
}

void apply_environment(const Environment& env, Settings& settings) {
  settings.gravity = env.gravity;
  settings.gravity_acc = -env.gravity_acc;  // Settings: along z, negative down
  settings.floor_slope = env.floor_slope;
  settings.floor_slope_direction = env.floor_slope_direction;
  settings.floor = env.floor;
  settings.friction = env.friction;
  settings.friction_scale = env.friction_scale;
  settings.fluid.current = env.current;
  settings.global_damping = env.global_damper == GlobalDamper::Ratio ? env.global_damping : 0.0;
  settings.fluid.viscosity = env.global_damper == GlobalDamper::Viscosity ? env.global_damping : 0.0;
  settings.fluid.enabled = env.fluid;
  settings.fluid.density = env.fluid_density;
  settings.fluid.drag_coefficient = env.drag_coefficient;
  settings.fluid.drag_mode = env.drag_mode;
}

}  // namespace evovox::physics
