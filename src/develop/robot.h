// The robot: a developed body (occupied design-space cells and their materials) with its palette
// and the genome that grew it. What the rest of the system passes around; its file is
// io/robot_json.h (docs/develop.md, "The robot file").
#pragma once
#include <array>
#include <compare>
#include <cstdint>
#include <string>
#include <vector>

#include "physics/scene.h"

namespace evovox::develop {

// One occupied design-space cell and the palette index of its material.
struct RobotCell {
  int x = 0, y = 0, z = 0;
  int material = 0;
  friend bool operator==(const RobotCell&, const RobotCell&) = default;
};

// A palette material: the engine's material record (name, colour, E, density, ...; physics/scene.h)
// plus how the robot actuates it. Its fields' keys are one table (develop/material_keys.h).
struct RobotMaterial : physics::Material {
  bool actuated = false;
  double amplitude = 0.0;  // degC, actuation amplitude (actuated materials)
  double period = 0.0;     // s, actuation period (actuated materials)
  friend bool operator==(const RobotMaterial&, const RobotMaterial&) = default;
};

struct Robot {
  double voxel_size = 0.01;  // m
  std::array<int, 3> design_space = {11, 11, 11};
  std::vector<RobotMaterial> palette;
  std::vector<RobotCell> cells;  // sorted by cell_order()
  std::vector<double> genome;    // empty when the robot was not grown
  friend bool operator==(const Robot&, const Robot&) = default;
};

// The sort key of a cell: x + X*y + X*Y*z with (X, Y) the design-space size.
int cell_order(const RobotCell& c, const std::array<int, 3>& design_space);
void sort_cells(std::vector<RobotCell>& cells, const std::array<int, 3>& design_space);

// Stable 64-bit hash of the sorted cells and their material indices only (not the palette, voxel
// size or genome): the evaluation cache key. Definition in docs/develop.md; portable.
std::uint64_t body_hash(const std::vector<RobotCell>& sorted_cells);

// Voxels of each palette material, in palette order.
std::vector<int> material_counts(const Robot& robot);

}  // namespace evovox::develop
