// The evaluation scene (docs/model.md §5): the robot with its lowest layer on the floor and its
// design-space centre column at x = y = 0, and the boxes on the floor, in one environment.
//
// The engine's lattice needs cells >= 0 and puts cell c at c * s, so the whole scene is laid out at
// non-negative cells and the task frame's origin sits at `origin` in physics coordinates: a task
// position is a physics position minus the origin. Everything the task reports (centres, distances,
// recorded trajectories) is in the task frame; directions (sensing) do not depend on the origin.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "develop/robot.h"
#include "physics/environment.h"
#include "physics/model.h"
#include "physics/scene.h"
#include "physics/state.h"
#include "task/scenario.h"
#include "task/sensing.h"

namespace evovox::task {

inline constexpr int kRobotPart = -1;  // the part of a robot voxel; box voxels have their box index

struct TaskScene {
  // The robot's voxels first (group 0, the robot's palette), then each box's (group k + 1, the box
  // material, palette index robot_materials). Collisions on; the environment applied.
  physics::SceneDef def;
  std::vector<int> part;                       // per def.voxels entry: kRobotPart or the box index
  std::array<double, 3> origin_cells;          // lattice coordinates of the task frame's origin (z = 0)
  int robot_materials = 0;                     // palette entries of the robot
  std::vector<std::array<int, 3>> box_corner;  // lowest lattice cell of each box
};

// Throws InputError for an empty robot, a bad config, or a box that overlaps the robot or
// another box.
TaskScene build_scene(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config);

struct TaskModel {
  physics::Model model;
  physics::Vec3 origin;                          // m: the task frame's origin, physics frame
  std::vector<int> part;                         // per model voxel
  std::vector<int32_t> robot_voxels;             // model voxel indices, ascending
  std::vector<std::vector<int32_t>> box_voxels;  // per box
  SensingFaces sensing;
};

TaskModel compile_task(const TaskScene& scene);

// Mass-weighted centre of the given voxels, physics frame (m).
physics::Vec3 centre_of(const physics::Model& model, const physics::State& state, const std::vector<int32_t>& voxels);

}  // namespace evovox::task
