#include "develop/body.h"

#include <algorithm>
#include <utility>

#include "develop/lattice.h"
#include "develop/materials.h"
#include "base/error.h"

namespace evovox::develop {

std::array<int, 4> material_counts(const Body& body) {
  std::array<int, 4> counts = {0, 0, 0, 0};
  for (const develop::RobotCell& c : body.cells) ++counts[c.material];
  return counts;
}

const char* validity_name(Validity v) {
  switch (v) {
    case Validity::Valid: return "valid";
    case Validity::NoMuscle: return "no muscle voxel";
    case Validity::Disconnected: return "more than one body";
    case Validity::Empty: return "empty";
  }
  return "unknown";
}

Validity check_validity(const Body& body) {
  if (body.cells.empty()) return Validity::Empty;
  // Growth keeps the body connected unless develop.removals = together (docs/model.md §4.3), whose
  // split bodies are reported as such before the muscle check.
  Lattice lattice(body.design_size);
  for (const develop::RobotCell& c : body.cells) lattice.set(lattice.index(c.x, c.y, c.z), c.material);
  if (lattice.component_count() != 1) return Validity::Disconnected;
  bool muscle = false;
  for (const develop::RobotCell& c : body.cells) muscle = muscle || is_muscle(c.material);
  return muscle ? Validity::Valid : Validity::NoMuscle;
}

Validity check_validity(const develop::Robot& robot) {
  // The smallest cube that holds the design space has the same pieces; materials become a muscle
  // (hard muscle) or not (fat) by the palette.
  Body body{std::max({robot.design_space[0], robot.design_space[1], robot.design_space[2]}), {}};
  for (RobotCell c : robot.cells) {
    const std::size_t m = static_cast<std::size_t>(c.material);
    c.material = m < robot.palette.size() && robot.palette[m].actuated ? kHardMuscle : kFat;
    body.cells.push_back(c);
  }
  return check_validity(body);
}

std::uint64_t body_hash(const Body& body) { return develop::body_hash(body.cells); }

develop::Robot make_robot(const Body& body, const std::vector<double>& genes, double voxel_size,
                          std::vector<RobotMaterial> palette) {
  develop::Robot robot;
  robot.voxel_size = voxel_size;
  robot.design_space = {body.design_size, body.design_size, body.design_size};
  robot.palette = std::move(palette);
  robot.cells = body.cells;
  robot.genome = genes;
  return robot;
}

develop::Robot make_robot(const Body& body, const Genome* genome, double voxel_size,
                          std::vector<RobotMaterial> palette) {
  const std::vector<double> genes =
      genome ? std::vector<double>(genome->begin(), genome->end()) : std::vector<double>{};
  return make_robot(body, genes, voxel_size, std::move(palette));
}

Body body_of(const develop::Robot& robot) {
  const auto& d = robot.design_space;
  if (d[0] != d[1] || d[1] != d[2]) {
    throw InputError("robot: \"design_space\" must be a cube for development, got [" + std::to_string(d[0]) + ", " +
                     std::to_string(d[1]) + ", " + std::to_string(d[2]) + "]");
  }
  Body body{d[0], robot.cells};
  for (const develop::RobotCell& c : body.cells) {
    if (c.material < 0 || c.material >= kMaterialCount) {
      throw InputError("robot: material " + std::to_string(c.material) +
                       " is not one of the four development materials (0..3)");
    }
  }
  develop::sort_cells(body.cells, robot.design_space);
  return body;
}

}  // namespace evovox::develop
