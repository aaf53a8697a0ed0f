// Shared pieces of the task tests: hand-made robots and small configs.
#pragma once
#include <array>
#include <cmath>
#include <cstring>

#include "develop/body.h"
#include "develop/grow.h"
#include "develop/materials.h"
#include "develop/random_robot.h"
#include "io/robot_json.h"
#include "physics/environment.h"
#include "task/evaluate.h"
#include "task/scenario.h"

namespace evovox::task::testing {

// A block of one material over design cells lo..hi (inclusive), the paper's palette.
inline develop::Robot block_robot(int material, std::array<int, 3> lo, std::array<int, 3> hi) {
  develop::Body body;
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) body.cells.push_back({x, y, z, material});
  develop::sort_cells(body.cells, {11, 11, 11});
  return develop::make_robot(body, nullptr);
}

// The 3x3x3 block around the design-space centre column, on the floor: task x, y in -1..1.
inline develop::Robot centre_cube(int material) { return block_robot(material, {4, 4, 0}, {6, 6, 2}); }

// The robot of the first valid genome of `seed` (as `evovox develop --seed`).
inline develop::Robot seed_robot(std::uint64_t seed) {
  Rng rng(seed);
  develop::Grower grower;
  const develop::RandomRobot r = develop::grow_random_valid(rng, grower);
  return develop::make_robot(r.growth.body, &r.genome);
}

inline TaskConfig short_config(double duration) {
  TaskConfig c;
  c.duration = duration;
  return c;
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool same_bits(physics::Vec3 a, physics::Vec3 b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

// Every deterministic field of two results, bit for bit (wall_s excluded).
inline bool identical(const EvaluationResult& a, const EvaluationResult& b) {
  if (a.env != b.env || a.diverged != b.diverged || a.reason != b.reason || a.steps != b.steps ||
      a.voxels != b.voxels || a.scene_voxels != b.scene_voxels || a.scored_box != b.scored_box ||
      a.phase_updates != b.phase_updates || a.box_end.size() != b.box_end.size())
    return false;
  if (!same_bits(a.fitness, b.fitness) || !same_bits(a.d_box, b.d_box) || !same_bits(a.d_robot, b.d_robot) ||
      !same_bits(a.dt, b.dt) || !same_bits(a.t_end, b.t_end) || !same_bits(a.robot_start, b.robot_start) ||
      !same_bits(a.robot_end, b.robot_end))
    return false;
  for (size_t k = 0; k < a.box_end.size(); ++k)
    if (!same_bits(a.box_start[k], b.box_start[k]) || !same_bits(a.box_end[k], b.box_end[k])) return false;
  return true;
}

}  // namespace evovox::task::testing
