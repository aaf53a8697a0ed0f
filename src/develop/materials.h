// The paper's four materials (docs/model.md §3) and their palette indices in a robot file.
#pragma once
#include <array>
#include <vector>

#include "develop/robot.h"

namespace evovox::develop {

// Palette index of each material, in the order of docs/model.md §3's table.
enum Material : int { kHardMuscle = 0, kSoftMuscle = 1, kBone = 2, kFat = 3 };
inline constexpr int kMaterialCount = 4;

inline constexpr bool is_muscle(int material) {
  return material == kHardMuscle || material == kSoftMuscle;
}

// Names as written in robot files and printed: "hard muscle", "soft muscle", "bone", "fat".
const char* material_name(int material);

// The paper's palette: E, density, colour (red, orange, blue, cyan), CTE 0.02, friction 0.6/0.5,
// Poisson 0; muscles actuated with amplitude 7 degC and period 0.02 s.
std::vector<develop::RobotMaterial> paper_palette();

}  // namespace evovox::develop
