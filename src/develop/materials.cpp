#include "develop/materials.h"

namespace evovox::develop {

const char* material_name(int material) {
  switch (material) {
    case kHardMuscle: return "hard muscle";
    case kSoftMuscle: return "soft muscle";
    case kBone: return "bone";
    case kFat: return "fat";
    default: return "unknown";
  }
}

std::vector<develop::RobotMaterial> paper_palette() {
  const auto make = [](int material, double modulus, double density, std::array<float, 4> rgba) {
    develop::RobotMaterial m;
    m.name = material_name(material);
    m.rgba = rgba;
    m.youngs_modulus = modulus;
    m.density = density;
    m.poisson_ratio = 0.0;
    m.cte = 0.02;
    m.mu_static = 0.6;
    m.mu_kinetic = 0.5;
    m.actuated = is_muscle(material);
    m.amplitude = m.actuated ? 7.0 : 0.0;
    m.period = m.actuated ? 0.02 : 0.0;
    return m;
  };
  return {make(kHardMuscle, 1e7, 1100, {1.0f, 0.0f, 0.0f, 1.0f}),   // red
          make(kSoftMuscle, 1e6, 1100, {1.0f, 0.5f, 0.0f, 1.0f}),   // orange
          make(kBone, 1e7, 2000, {0.0f, 0.0f, 1.0f, 1.0f}),         // blue
          make(kFat, 1e6, 900, {0.0f, 1.0f, 1.0f, 1.0f})};          // cyan
}

}  // namespace evovox::develop
