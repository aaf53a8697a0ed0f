#include "environment.h"

#include "base/name_table.h"

namespace evovox::physics {

namespace {
constexpr NameTable<EnvironmentKind, kEnvironmentCount> kNames{"environment", {"ground", "water"}};
}  // namespace

const char* to_string(EnvironmentKind kind) { return kNames.name(kind); }
std::vector<std::string> environment_names() { return kNames.list(); }
EnvironmentKind parse_environment(std::string_view name, const std::string& source) {
  return kNames.parse(name, source);
}

Environment environment_preset(EnvironmentKind kind) {
  Environment env;
  env.kind = kind;
  if (kind == EnvironmentKind::Ground) {
    env.fluid_density = 1.2;  // air
    env.global_damping = 1.8e-5;
  } else {
    env.fluid_density = 995.0;  // [reading] the paper's 9.95e3 is a typo; water at 30 degC
    env.global_damping = 8.9e-4;
  }
  return env;
}

Environment environment_preset(std::string_view name, const std::string& source) {
  return environment_preset(parse_environment(name, source));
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
