// The two environments of the paper (docs/model.md §3) as named presets that fill a scene's Settings.
// Both have gravity and a floor (under water it is the seabed); they differ in the medium.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "scene.h"

namespace evovox::physics {

// The environments, named by one table (environment.cpp): "ground" and "water".
enum class EnvironmentKind : int { Ground, Water };
inline constexpr int kEnvironmentCount = 2;

const char* to_string(EnvironmentKind kind);
// The kind named `name`; throws InputError naming `source`, the name and the known names.
EnvironmentKind parse_environment(std::string_view name, const std::string& source = "environment");
// The names in kind order: {"ground", "water"}.
std::vector<std::string> environment_names();

struct Environment {
  EnvironmentKind kind = EnvironmentKind::Ground;
  double fluid_density = 0.0;      // kg/m^3 of the medium
  double drag_coefficient = 1.0;   // per face [reading]
  DragMode drag_mode = DragMode::TwoSided;
  double global_damping = 0.0;     // zeta_g
  bool fluid = true;               // buoyancy and drag on (negligible in air)
};

// Ground (air: 1.2 kg/m^3, zeta_g 1.8e-5) or water (995 kg/m^3, zeta_g 8.9e-4).
Environment environment_preset(EnvironmentKind kind);
// The preset named `name` (parse_environment, then the preset).
Environment environment_preset(std::string_view name, const std::string& source = "environment");

// Sets the medium, the global damping, gravity and the floor of `settings`.
void apply_environment(const Environment& env, Settings& settings);

}  // namespace evovox::physics
