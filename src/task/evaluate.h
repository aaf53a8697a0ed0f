// One evaluation (docs/model.md §5): a robot in one environment under one task config, simulated for
// the locomotion stage and scored by the paper's fitness f = (1 + D_box) / (1 + D_robot).
//
// evaluate() is a pure function of (robot, environment, config): no global state, clock, thread
// id or random numbers enter the simulation, so the same inputs give bit-identical results in any
// order and on any thread (wall_s, measured around it, is the one field that is not). The
// cache key hashes everything it depends on.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "develop/robot.h"
#include "physics/environment.h"
#include "physics/vec.h"
#include "task/scenario.h"

namespace evovox::task {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct EvaluationResult {
  std::string env = "ground";   // the environment's name
  bool diverged = false;        // then fitness, d_box and d_robot are NaN (no fitness)
  std::string reason;           // why it diverged: step, time and cause; empty otherwise
  double fitness = kNoValue;    // (1 + d_box) / (1 + d_robot); NaN if diverged or no box
  double d_box = kNoValue;      // voxel lengths (or metres, fitness_unit): scored box, initial to final centre
  double d_robot = kNoValue;    // the same unit: robot's final centre to the box's final centre
  std::string unit = "voxels";  // of d_box and d_robot: kFitnessUnitNames of the task config
  int scored_box = -1;          // the box scored (-1: none)
  long steps = 0;
  double dt = 0.0;         // s, the fixed step
  double t_end = 0.0;      // s, simulated time reached (>= duration unless diverged)
  int voxels = 0;          // robot voxels
  int scene_voxels = 0;    // robot and box voxels
  long phase_updates = 0;  // sensing recomputations
  // Mass-weighted centres in the task frame (m): robot, and each box, at the start and the end.
  physics::Vec3 robot_start, robot_end;
  std::vector<physics::Vec3> box_start, box_end;
  double wall_s = 0.0;  // wall time of the evaluation (machine-dependent)
};

// The paper's Eq. 10. f > 0 always; f > 1 iff d_box > d_robot.
inline double fitness_value(double d_box, double d_robot) { return (1.0 + d_box) / (1.0 + d_robot); }

struct Score {
  double d_box = kNoValue, d_robot = kNoValue, fitness = kNoValue;
};
// D_box, D_robot (Euclidean, 3-D, in units of `unit` metres: the voxel size, or 1 for metres) and
// f from the centres (m).
Score score(physics::Vec3 box_start, physics::Vec3 box_end, physics::Vec3 robot_end, double unit);

// Simulates the locomotion stage and scores it. Throws InputError for an invalid config or
// scene (empty robot, overlapping boxes); divergence is a result, not an error.
EvaluationResult evaluate(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config);

// Hash of every environment and task setting (every field, the names included).
std::uint64_t task_hash(const physics::Environment& env, const TaskConfig& config);
// The hash task_hash takes of its text: "KIND\n", then the environment's and the task's keys as
// KeyTable::toml(..., hashed = true) writes them.
std::uint64_t key_text_hash(const std::string& text);
// Hash of what a robot file holds besides its cells: voxel size, design-space size (it places the
// robot) and the palette's physical properties (not names, colours or the genome).
std::uint64_t robot_settings_hash(const develop::Robot& robot);
// The evaluation cache key: the body hash (develop::body_hash of the cells), the robot settings and the
// task hash, mixed. Equal keys mean equal evaluations (up to wall_s).
std::uint64_t cache_key(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config);
// The same key from a body hash alone, for robots made by develop::make_robot (the paper's
// palette, 1 cm voxels, 11^3 design space) — what evolution caches by:
// cache_key(body_hash(body), env, config) == cache_key(make_robot(body, ...), env, config).
std::uint64_t cache_key(std::uint64_t body_hash, const physics::Environment& env, const TaskConfig& config);

// One line of JSON: {"env", "fitness", "d_box", "d_robot", "diverged", "reason", "steps", "dt",
// "voxels", "wall_s", then "scene_voxels", "t_end", "scored_box", "robot_start", "robot_end",
// "box_start", "box_end"}; NaN values are null.
std::string result_json(const EvaluationResult& result);
// One line for people: "ground: fitness 0.0625 (D_box 0.000, D_robot 15.000 voxels), ...".
std::string result_text(const EvaluationResult& result);

}  // namespace evovox::task
