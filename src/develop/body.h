// A developed body: occupied design-space cells and their materials (palette indices of
// materials.h), and what is derived from it: counts, validity (docs/model.md §4.5), hash, robot file.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "develop/genome.h"
#include "develop/materials.h"
#include "develop/robot.h"

namespace evovox::develop {

struct Body {
  int design_size = 11;
  std::vector<develop::RobotCell> cells;  // sorted by x + D*y + D*D*z
  friend bool operator==(const Body&, const Body&) = default;
};

std::array<int, 4> material_counts(const Body& body);  // indexed by Material

enum class Validity { Valid, NoMuscle, Disconnected, Empty };
const char* validity_name(Validity v);  // "valid", "no muscle voxel", "more than one body", "empty"

// Invalid if it has no voxel, no muscle voxel, or more than one face-connected body.
Validity check_validity(const Body& body);

// The same rules for a robot of any design-space shape and palette: a muscle voxel is one of an
// actuated material.
Validity check_validity(const develop::Robot& robot);

// develop::body_hash of the cells: the evaluation cache key.
std::uint64_t body_hash(const Body& body);

// The robot file of a body grown from `genome` (nullptr: none), with `palette` (the paper's).
develop::Robot make_robot(const Body& body, const Genome* genome, double voxel_size = 0.01,
                          std::vector<RobotMaterial> palette = paper_palette());
// The same with the genes of either encoding (develop/encoding.h) as the robot's genome.
develop::Robot make_robot(const Body& body, const std::vector<double>& genes, double voxel_size,
                          std::vector<RobotMaterial> palette);
// The body of a robot file (design space must be a cube; materials must be 0..3).
Body body_of(const develop::Robot& robot);

}  // namespace evovox::develop
