// The paper's four materials (docs/model.md §3) and their palette indices in a robot file.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "develop/robot.h"

namespace evovox::develop {

// Palette index of each material, in the order of docs/model.md §3's table.
enum Material : int { kHardMuscle = 0, kSoftMuscle = 1, kBone = 2, kFat = 3 };
inline constexpr int kMaterialCount = 4;

inline constexpr bool is_muscle(int material) { return material == kHardMuscle || material == kSoftMuscle; }

// Each of the four, spelled once: its name in robot files and figures, its config key and results
// column word, its colour (the paper's) and its stiffness and density (docs/model.md §3).
struct PaperMaterial {
  const char* name;  // "hard muscle"
  const char* key;   // "hard_muscle": [materials.hard_muscle], best_<env>_hard_muscle
  std::array<float, 4> rgba;
  double youngs_modulus, density;
};
inline constexpr std::array<PaperMaterial, kMaterialCount> kPaperMaterials = {{
    {"hard muscle", "hard_muscle", {1.0f, 0.0f, 0.0f, 1.0f}, 1e7, 1100},  // red
    {"soft muscle", "soft_muscle", {1.0f, 0.5f, 0.0f, 1.0f}, 1e6, 1100},  // orange
    {"bone", "bone", {0.0f, 0.0f, 1.0f, 1.0f}, 1e7, 2000},                // blue
    {"fat", "fat", {0.0f, 1.0f, 1.0f, 1.0f}, 1e6, 900},                   // cyan
}};

// Names as written in robot files and printed: "hard muscle", "soft muscle", "bone", "fat".
const char* material_name(int material);
// The paper material of that name, or nullptr.
const PaperMaterial* find_paper_material(const std::string& name);
// The config keys / column words, in palette order: "hard_muscle", "soft_muscle", "bone", "fat".
std::vector<std::string> material_words();
// A body's traits as results columns name them: "voxels", then each material's word.
std::vector<std::string> body_traits();

// The paper's palette: kPaperMaterials with CTE 0.02, friction 0.6/0.5, Poisson 0; muscles actuated
// with amplitude 7 degC and period 0.02 s.
std::vector<develop::RobotMaterial> paper_palette();

}  // namespace evovox::develop
