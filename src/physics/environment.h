// The two environments of the paper (docs/model.md §3) as named presets that fill a scene's Settings.
// Both have gravity and a floor (under water it is the seabed); they differ in the medium.
#pragma once
#include <string>
#include <vector>

#include "scene.h"

namespace evovox::physics {

struct Environment {
  std::string name;
  double fluid_density = 0.0;      // kg/m^3 of the medium
  double drag_coefficient = 1.0;   // per face [reading]
  DragMode drag_mode = DragMode::TwoSided;
  double global_damping = 0.0;     // zeta_g
  bool fluid = true;               // buoyancy and drag on (negligible in air)
};

// "ground" (air: 1.2 kg/m^3, zeta_g 1.8e-5) or "water" (995 kg/m^3, zeta_g 8.9e-4).
// Throws InputError for any other name, naming `source` and listing the known ones.
Environment environment_preset(const std::string& name, const std::string& source = "environment");
std::vector<std::string> environment_names();

// Sets the medium, the global damping, gravity and the floor of `settings`.
void apply_environment(const Environment& env, Settings& settings);

}  // namespace evovox::physics
