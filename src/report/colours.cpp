#include "report/colours.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "physics/environment.h"

namespace evovox::report {

namespace {

// The named colours: the paper's three conditions first (as the report has always drawn them).
constexpr std::array<std::pair<const char*, const char*>, 7> kNamed{{
    {"ground", "#a0522d"},
    {"water", "#1f77b4"},
    {"both", "#2ca02c"},
    {"ice", "#17becf"},
    {"slope", "#bcbd22"},
    {"moon", "#7f7f7f"},
    {"river", "#9467bd"},
}};
constexpr std::array<const char*, 5> kSpare{"#e377c2", "#ff7f0e", "#8c564b", "#d62728", "#000080"};

const char* named(const std::string& name) {
  for (const auto& [n, colour] : kNamed)
    if (name == n) return colour;
  return nullptr;
}

}  // namespace

std::string name_colour(const std::string& name, const std::vector<std::string>& names) {
  if (const char* colour = named(name)) return colour;
  std::size_t k = 0;  // the name's place among the unnamed
  for (const std::string& n : names) {
    if (n == name) break;
    if (!named(n)) ++k;
  }
  return kSpare[k % kSpare.size()];
}

// kg/m^3: denser than this is a liquid (water 995), lighter a gas (air 1.2).
constexpr double kLiquidDensity = 100.0;

bool drawn_as_water(const std::string& env, double fluid_density) {
  if (!std::isnan(fluid_density)) return fluid_density > kLiquidDensity;
  const std::vector<physics::Environment>& presets = physics::environment_presets();
  return std::any_of(presets.begin(), presets.end(), [&env](const physics::Environment& e) {
    return e.name == env && e.fluid && e.fluid_density > kLiquidDensity;
  });
}

}  // namespace evovox::report
