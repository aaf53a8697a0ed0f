// Recording an evaluation for the viewer: the position and orientation of every voxel (robot and
// boxes) at a fixed frame rate, with the palette and which voxel is which. Format: docs/task.md.
#pragma once
#include <functional>
#include <string>

#include "develop/robot.h"
#include "physics/environment.h"
#include "task/evaluate.h"
#include "task/scenario.h"
#include "task/simulation.h"

namespace evovox::task {

inline constexpr double kDefaultFrameRate = 60.0;  // frames per simulated second

// Runs the evaluation exactly as evaluate() does (the result is bit-identical, wall_s aside) and
// writes its trajectory to `path` atomically (InputError if it cannot be written). Frames are
// taken at t = 0, at the first step at or after each k / frame_rate before the end, and at the
// final state; a diverged run is recorded up to its last step.
EvaluationResult evaluate_and_record(const develop::Robot& robot, const physics::Environment& env,
                                     const TaskConfig& config, const std::string& path,
                                     double frame_rate = kDefaultFrameRate);

// The same run with the frames handed to `frame` (the simulation stopped at the frame's state)
// instead of written: what evaluate_and_record writes, and the Python module's recorded arrays
// (docs/python.md). Throws InputError for a frame rate that is not a positive number.
EvaluationResult evaluate_frames(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config,
                                 double frame_rate, const std::function<void(const TaskSimulation&)>& frame);

}  // namespace evovox::task
