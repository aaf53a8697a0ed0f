// Where the boxes lie relative to the robot's design space (docs/task.md): the one computation
// that the scene builder and the up-front config checks share, so that a box a robot could grow
// into is refused when the config is read, not generations later when some robot reaches it.
#pragma once
#include <array>
#include <string>

#include "task/scenario.h"

namespace evovox::task {

// The lowest x, y cell of box k, in the lattice of the design space (its cells 0..D-1, the centre
// column at (D - 1) / 2): round(centre - (size - 1) / 2 + (D - 1) / 2).
std::array<int, 2> box_corner_cell(const TaskConfig& config, int k, const std::array<int, 3>& design_space);

// Throws InputError when a box's footprint overlaps the design space's (the box rests on the
// floor, where a robot's lowest layer is): "`where`boxes[K].centre = [X, Y]: ... overlaps the
// design space (`space`, ...)". `where` names the source and key prefix ("FILE: task."), `space`
// where the design space comes from ("develop.design_size = 11").
void check_boxes_clear(const TaskConfig& config, const std::array<int, 3>& design_space, const std::string& where,
                       const std::string& space);

}  // namespace evovox::task
