#include "develop/robot.h"

#include <algorithm>

#include "base/rng.h"

namespace evovox::develop {

int cell_order(const RobotCell& c, const std::array<int, 3>& design_space) {
  return c.x + design_space[0] * (c.y + design_space[1] * c.z);
}

void sort_cells(std::vector<RobotCell>& cells, const std::array<int, 3>& design_space) {
  std::sort(cells.begin(), cells.end(), [&](const RobotCell& a, const RobotCell& b) {
    return cell_order(a, design_space) < cell_order(b, design_space);
  });
}

namespace {

std::uint64_t pack16(int value) { return static_cast<std::uint64_t>(value) & 0xffffULL; }

}  // namespace

std::uint64_t body_hash(const std::vector<RobotCell>& sorted_cells) {
  std::uint64_t h = mix64(0xcbf29ce484222325ULL ^ sorted_cells.size());
  for (const RobotCell& c : sorted_cells) {
    const std::uint64_t word = pack16(c.x) | pack16(c.y) << 16 | pack16(c.z) << 32 | pack16(c.material) << 48;
    h = mix64(h ^ word);
  }
  return h;
}

std::vector<int> material_counts(const Robot& robot) {
  std::vector<int> counts(robot.palette.size(), 0);
  for (const RobotCell& c : robot.cells) {
    if (c.material >= 0 && c.material < static_cast<int>(counts.size())) ++counts[c.material];
  }
  return counts;
}

}  // namespace evovox::develop
