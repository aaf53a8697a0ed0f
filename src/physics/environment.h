// Environments as data (docs/environments.md): a named record of the medium, gravity, the floor and
// its friction, which fills a scene's Settings. The built-in presets are spelled in one table
// (environment.cpp): the paper's two (docs/model.md §3), ground and water, and four more worlds.
// A config defines others by name ([environment.NAME], experiment/config.h).
#pragma once
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "scene.h"

namespace evovox::physics {

// How the paper's "global damper" number (Table 1) is read (docs/readings.md).
enum class GlobalDamper : int {
  Ratio,      // a damping ratio zeta_g, Voxelyze's global damping (default) [reading]
  Off,        // no global damper
  Viscosity,  // the medium's dynamic viscosity in Pa s: a linear viscous drag (docs/fluid.md)
};
inline constexpr NameTable<GlobalDamper, 3> kGlobalDamperNames{"global damper", {"ratio", "off", "viscosity"}};

struct Environment {
  std::string name = "ground";    // what results, messages and the cache key call it
  double fluid_density = 0.0;     // kg/m^3 of the medium
  double drag_coefficient = 1.0;  // per face [reading]
  DragMode drag_mode = DragMode::TwoSided;
  double global_damping = 0.0;  // the paper's global damper, read as `global_damper` says
  GlobalDamper global_damper = GlobalDamper::Ratio;
  bool fluid = true;                   // buoyancy and drag on (negligible in air)
  bool gravity = true;                 // [reading] the paper's water has gravity and a seabed
  double gravity_acc = 9.80665;        // m/s^2, gravity's magnitude (docs/model.md §1), used when `gravity`
  double floor_slope = 0.0;            // degrees, an inclined floor (gravity tilted in its frame)
  double floor_slope_direction = 0.0;  // degrees, the uphill azimuth in x-y (0: uphill along +x)
  bool floor = true;
  bool friction = true;                       // floor friction (the materials' mu_s, mu_k)
  double friction_scale = 1.0;                // multiplies every material's mu_s and mu_k on the floor
  std::array<double, 3> current = {0, 0, 0};  // m/s, the fluid's uniform flow
  bool operator==(const Environment&) const = default;
};

// The built-in presets in table order: ground (air: 1.2 kg/m^3, zeta_g 1.8e-5), water (995 kg/m^3,
// zeta_g 8.9e-4), ice, slope, moon and river (docs/environments.md, "Presets").
const std::vector<Environment>& environment_presets();
// Their names, in the same order.
std::vector<std::string> preset_names();
// The preset named `name`; throws InputError naming `source`, the name and the known names.
Environment environment_preset(std::string_view name, const std::string& source = "environment");
// The environment named `name` among `envs`, or InputError as environment_preset's.
const Environment& find_environment(const std::vector<Environment>& envs, std::string_view name,
                                    const std::string& source);

// Sets the medium and its current, the global damper (as a ratio or a viscosity), gravity, the
// floor, its slope and its friction of `settings`.
void apply_environment(const Environment& env, Settings& settings);

}  // namespace evovox::physics
