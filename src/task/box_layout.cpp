#include "task/box_layout.h"

#include <cmath>

#include "base/error.h"
#include "base/text.h"

namespace evovox::task {

std::array<int, 2> box_corner_cell(const TaskConfig& config, int k, const std::array<int, 3>& design_space) {
  std::array<int, 2> corner{};
  for (int a = 0; a < 2; ++a) {
    const double low = config.boxes[k].centre[a] - 0.5 * (config.box_size[a] - 1) + 0.5 * (design_space[a] - 1);
    corner[a] = static_cast<int>(std::lround(low));
  }
  return corner;
}

namespace {

std::string cells(int from, int to) { return std::to_string(from) + ".." + std::to_string(to); }

// The distance from the centre column beyond which a box of this size clears the design space.
int clear_distance(const TaskConfig& config, const std::array<int, 3>& design_space, int axis) {
  return static_cast<int>(std::ceil(0.5 * (design_space[axis] + config.box_size[axis])));
}

}  // namespace

void check_boxes_clear(const TaskConfig& config, const std::array<int, 3>& design_space, const std::string& where,
                       const std::string& space) {
  for (int k = 0; k < static_cast<int>(config.boxes.size()); ++k) {
    const std::array<int, 2> lo = box_corner_cell(config, k, design_space);
    bool overlaps = true;
    for (int a = 0; a < 2; ++a)
      overlaps = overlaps && lo[a] <= design_space[a] - 1 && lo[a] + config.box_size[a] - 1 >= 0;
    if (!overlaps) continue;
    const auto& c = config.boxes[k].centre;
    throw InputError(where + "boxes[" + std::to_string(k) + "].centre = [" + format_double(c[0]) + ", " +
                     format_double(c[1]) + "]: the box (cells x " + cells(lo[0], lo[0] + config.box_size[0] - 1) +
                     ", y " + cells(lo[1], lo[1] + config.box_size[1] - 1) + ") overlaps the design space (" + space +
                     ", cells x " + cells(0, design_space[0] - 1) + ", y " + cells(0, design_space[1] - 1) +
                     "), where a robot may grow; expected a centre at least " +
                     std::to_string(clear_distance(config, design_space, 0)) +
                     " voxel lengths from the centre column along x, or " +
                     std::to_string(clear_distance(config, design_space, 1)) + " along y");
  }
}

}  // namespace evovox::task
