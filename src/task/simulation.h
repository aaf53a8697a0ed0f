// A task simulation that can be advanced piecewise: evaluate() runs it to the end in one go, the
// trajectory recorder stops at every frame, tests inspect it between steps. Where it is stopped
// never changes what it computes: target switches and phase updates happen at the first step at or
// after their time, and the same steps are taken however advance_to() is called.
#pragma once
#include "develop/robot.h"
#include "physics/environment.h"
#include "physics/state.h"
#include "task/evaluate.h"
#include "task/scenario.h"
#include "task/scene.h"

namespace evovox::task {

class TaskSimulation {
 public:
  // Builds, compiles and initialises the scene, with the phases for t = 0 (InputError for a
  // bad config or scene).
  TaskSimulation(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config);

  const TaskConfig& config() const { return config_; }
  const TaskModel& task() const { return task_; }
  const physics::Model& model() const { return task_.model; }
  const physics::State& state() const { return state_; }
  double t() const { return state_.t; }
  bool diverged() const { return state_.divergence.diverged(); }
  bool finished() const { return diverged() || state_.t >= config_.duration; }

  // The target the current phases were computed for (-1: none), and how often they were.
  int target() const { return target_; }
  long phase_updates() const { return phase_updates_; }

  // Steps until t >= t_end (at most to the end of the locomotion stage) or divergence; false if
  // diverged. Due target switches and phase updates are applied before each step.
  bool advance_to(double t_end);
  bool run() { return advance_to(config_.duration); }

  // A voxel's position in the task frame (m).
  physics::Vec3 task_position(int voxel) const;
  // The scores and centres at the current state (wall_s 0).
  EvaluationResult result() const;

 private:
  void sync();  // applies the target switch and phase update due at the current time

  TaskConfig config_;
  std::string env_name_;
  TaskModel task_;
  physics::State state_;
  std::vector<physics::Vec3> box_start_;  // task frame
  physics::Vec3 robot_start_;
  int target_ = -1;
  bool synced_once_ = false;
  int cursor_ = -1;       // the last schedule entry whose t_start has been reached
  long next_update_ = 0;  // the next periodic update is at next_update_ * interval
  long phase_updates_ = 0;
  long last_update_step_ = -1;  // the step count of the state the phases were last computed for
};

}  // namespace evovox::task
