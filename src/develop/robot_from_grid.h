// A robot from a grid of material codes, for bodies made outside evovox's encodings (Python's
// Robot.from_array, docs/python.md): code -1 is an empty cell, 0..3 the palette index of the
// paper's materials (as in a robot file's cells). The body must be valid (docs/model.md §4.5).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "develop/robot.h"

namespace evovox::develop {

// `codes` in C order of `shape` (X, Y, Z): code of cell (x, y, z) at (x * Y + y) * Z + z. Throws an
// InputError naming `source` for a shape outside 1..255 per side, an unknown code, or a body that
// is empty, has no muscle voxel or is more than one piece.
Robot robot_from_grid(const std::array<int, 3>& shape, const std::vector<int>& codes, const std::string& source,
                      double voxel_size = 0.01);

}  // namespace evovox::develop
