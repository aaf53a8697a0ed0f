#include "environment.h"

#include "base/error.h"

namespace evovox::physics {

std::vector<std::string> environment_names() { return {"ground", "water"}; }

Environment environment_preset(const std::string& name, const std::string& source) {
  Environment env;
  env.name = name;
  if (name == "ground") {
    env.fluid_density = 1.2;  // air
    env.global_damping = 1.8e-5;
  } else if (name == "water") {
    env.fluid_density = 995.0;  // [reading] the paper's 9.95e3 is a typo; water at 30 degC
    env.global_damping = 8.9e-4;
  } else {
    throw InputError(source + ": unknown environment '" + name + "' (expected ground or water)");
  }
  return env;
}

const char* global_damper_name(GlobalDamper d) {
  switch (d) {
    case GlobalDamper::Ratio: return "ratio";
    case GlobalDamper::Off: return "off";
    case GlobalDamper::Viscosity: return "viscosity";
  }
  return "unknown";
}

void apply_environment(const Environment& env, Settings& settings) {
  settings.gravity = env.gravity;
  settings.floor = env.floor;
  settings.friction = env.friction;
  settings.global_damping = env.global_damper == GlobalDamper::Ratio ? env.global_damping : 0.0;
  settings.fluid.viscosity = env.global_damper == GlobalDamper::Viscosity ? env.global_damping : 0.0;
  settings.fluid.enabled = env.fluid;
  settings.fluid.density = env.fluid_density;
  settings.fluid.drag_coefficient = env.drag_coefficient;
  settings.fluid.drag_mode = env.drag_mode;
}

}  // namespace evovox::physics
