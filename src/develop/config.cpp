#include "develop/config.h"

#include <cmath>
#include <string>

#include "base/error.h"

namespace evovox::develop {

namespace {
[[noreturn]] void bad(const std::string& key, const std::string& expected, const std::string& got) {
  throw InputError("develop." + key + ": expected " + expected + ", got " + got);
}
}  // namespace

void validate(const DevelopConfig& c) {
  if (c.design_size < 3 || c.design_size > 255 || c.design_size % 2 == 0) {
    bad("design_size", "an odd number from 3 to 255", std::to_string(c.design_size));
  }
  if (c.steps < 0) bad("steps", "a number >= 0", std::to_string(c.steps));
  if (c.max_voxels < 1) bad("max_voxels", "a number >= 1", std::to_string(c.max_voxels));
  if (!std::isfinite(c.threshold)) bad("threshold", "a finite number", std::to_string(c.threshold));
  if (c.max_attempts < 1) bad("max_attempts", "a number >= 1", std::to_string(c.max_attempts));
  for (int i = 0; i < 8; ++i) {
    const int a = static_cast<int>(c.actions[i]);
    if (a < 0 || a > static_cast<int>(Action::AddNegZ)) {
      bad("actions[" + std::to_string(i) + "]", "an action", std::to_string(a));
    }
  }
  for (int i = 0; i < 4; ++i) {
    if (c.material_bits[i] < 0 || c.material_bits[i] >= kMaterialCount) {
      bad("material_bits[" + std::to_string(i) + "]", "a material 0..3", std::to_string(c.material_bits[i]));
    }
  }
}

}  // namespace evovox::develop
