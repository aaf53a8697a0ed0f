#include "develop/materials.h"

namespace evovox::develop {

const char* material_name(int material) {
  if (material < 0 || material >= kMaterialCount) return "unknown";
  return kPaperMaterials[static_cast<std::size_t>(material)].name;
}

const PaperMaterial* find_paper_material(const std::string& name) {
  for (const PaperMaterial& m : kPaperMaterials) {
    if (name == m.name) return &m;
  }
  return nullptr;
}

std::vector<std::string> material_words() {
  std::vector<std::string> words;
  for (const PaperMaterial& m : kPaperMaterials) words.push_back(m.key);
  return words;
}

std::vector<std::string> body_traits() {
  std::vector<std::string> traits = {"voxels"};
  for (const std::string& m : material_words()) traits.push_back(m);
  return traits;
}

std::vector<develop::RobotMaterial> paper_palette() {
  std::vector<develop::RobotMaterial> palette;
  for (int material = 0; material < kMaterialCount; ++material) {
    const PaperMaterial& paper = kPaperMaterials[static_cast<std::size_t>(material)];
    develop::RobotMaterial m;
    m.name = paper.name;
    m.rgba = paper.rgba;
    m.youngs_modulus = paper.youngs_modulus;
    m.density = paper.density;
    m.poisson_ratio = 0.0;
    m.cte = 0.02;
    m.mu_static = 0.6;
    m.mu_kinetic = 0.5;
    m.actuated = is_muscle(material);
    m.amplitude = m.actuated ? 7.0 : 0.0;
    m.period = m.actuated ? 0.02 : 0.0;
    palette.push_back(m);
  }
  return palette;
}

}  // namespace evovox::develop
