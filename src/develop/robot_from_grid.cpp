#include "develop/robot_from_grid.h"

#include "base/error.h"
#include "develop/body.h"
#include "develop/materials.h"

namespace evovox::develop {

namespace {

std::vector<RobotCell> cells_of(const std::array<int, 3>& shape, const std::vector<int>& codes,
                                const std::string& source) {
  std::vector<RobotCell> cells;
  std::size_t i = 0;
  for (int x = 0; x < shape[0]; ++x) {
    for (int y = 0; y < shape[1]; ++y) {
      for (int z = 0; z < shape[2]; ++z, ++i) {
        const int code = codes[i];
        if (code == -1) continue;
        if (code < 0 || code >= kMaterialCount) {
          throw InputError(source + ": materials[" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                           std::to_string(z) + "]: material " + std::to_string(code) +
                           " is not a palette index (0..3) or -1 (empty)");
        }
        cells.push_back({x, y, z, code});
      }
    }
  }
  return cells;
}

}  // namespace

Robot robot_from_grid(const std::array<int, 3>& shape, const std::vector<int>& codes, const std::string& source,
                      double voxel_size) {
  for (int s : shape) {
    if (s < 1 || s > 255) {
      throw InputError(source + ": materials: expected 1 to 255 cells per side, got " + std::to_string(s));
    }
  }
  if (codes.size() != static_cast<std::size_t>(shape[0]) * shape[1] * shape[2]) {
    throw InputError(source + ": materials: the codes do not fill the shape");
  }
  Robot robot;
  robot.voxel_size = voxel_size;
  robot.design_space = shape;
  robot.palette = paper_palette();
  robot.cells = cells_of(shape, codes, source);
  sort_cells(robot.cells, shape);
  const Validity validity = check_validity(robot);
  if (validity != Validity::Valid) {
    throw InputError(source + ": materials: the body is not valid: " + validity_name(validity) +
                     " (docs/model.md §4.5: one face-connected body with a muscle voxel)");
  }
  return robot;
}

}  // namespace evovox::develop
