#include "task/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "physics/step.h"

namespace evovox::task {

using physics::Vec3;

TaskSimulation::TaskSimulation(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config)
    : config_(config), env_name_(env.name), task_(compile_task(build_scene(robot, env, config))) {
  state_ = physics::make_state(task_.model);
  for (const auto& box : task_.box_voxels) box_start_.push_back(centre_of(task_.model, state_, box) - task_.origin);
  robot_start_ = centre_of(task_.model, state_, task_.robot_voxels) - task_.origin;
  sync();  // the phases and target at t = 0
}

void TaskSimulation::sync() {
  const double t = state_.t;
  const int n = static_cast<int>(config_.targets.size());
  while (cursor_ + 1 < n && config_.targets[cursor_ + 1].t_start <= t) ++cursor_;
  const int target = cursor_ >= 0 ? config_.targets[cursor_].box : -1;
  const double interval = config_.phase_update_interval;
  const bool periodic_due =
      interval <= 0.0 ? state_.step != last_update_step_ : t >= static_cast<double>(next_update_) * interval;
  if (!periodic_due && synced_once_ && target == target_) return;
  if (target >= 0) {
    const Vec3 centre = centre_of(task_.model, state_, task_.box_voxels[target]);
    update_phases(task_.sensing, &centre, state_);
  } else {
    update_phases(task_.sensing, nullptr, state_);
  }
  target_ = target;
  synced_once_ = true;
  ++phase_updates_;
  last_update_step_ = state_.step;
  if (interval > 0.0) {
    next_update_ = std::max(next_update_, static_cast<long>(std::floor(t / interval)));
    while (static_cast<double>(next_update_) * interval <= t) ++next_update_;
  }
}

bool TaskSimulation::advance_to(double t_end) {
  t_end = std::min(t_end, config_.duration);
  const physics::Model& m = task_.model;
  const double interval = config_.phase_update_interval;
  const int n = static_cast<int>(config_.targets.size());
  while (!state_.divergence.diverged() && state_.t < t_end) {
    sync();
    // Run to the next event: the end, the next periodic update, or the next target switch; each
    // run stops at the first step at or after it, where sync() applies it.
    double next = t_end;
    if (interval > 0.0) next = std::min(next, static_cast<double>(next_update_) * interval);
    else next = std::nextafter(state_.t, std::numeric_limits<double>::infinity());  // one step
    if (cursor_ + 1 < n) next = std::min(next, config_.targets[cursor_ + 1].t_start);
    physics::run_until(m, state_, next);
  }
  return !state_.divergence.diverged();
}

Vec3 TaskSimulation::task_position(int voxel) const { return state_.position[voxel] - task_.origin; }

EvaluationResult TaskSimulation::result() const {
  const physics::Model& m = task_.model;
  EvaluationResult r;
  r.env = env_name_;
  r.unit = kFitnessUnitNames.name(config_.fitness_unit);
  r.steps = state_.step;
  r.dt = m.dt;
  r.t_end = state_.t;
  r.voxels = static_cast<int>(task_.robot_voxels.size());
  r.scene_voxels = m.n_voxels;
  r.phase_updates = phase_updates_;
  r.robot_start = robot_start_;
  r.box_start = box_start_;
  r.robot_end = centre_of(m, state_, task_.robot_voxels) - task_.origin;
  for (const auto& box : task_.box_voxels) r.box_end.push_back(centre_of(m, state_, box) - task_.origin);
  const int n_boxes = static_cast<int>(task_.box_voxels.size());
  if (config_.scored_box >= 0) {
    r.scored_box = config_.scored_box;
  } else if (n_boxes > 0) {
    const int final_target = target_at(config_, state_.t);
    r.scored_box = final_target >= 0 ? final_target : 0;
  }
  if (state_.divergence.diverged()) {
    const physics::Divergence& d = state_.divergence;
    r.diverged = true;
    char buf[256];
    std::snprintf(buf, sizeof buf, "step %ld, t = %.6f s: %s", d.step, d.t, physics::to_string(d).c_str());
    r.reason = buf;
    return r;  // no fitness
  }
  if (r.scored_box >= 0) {
    const double unit = config_.fitness_unit == FitnessUnit::Voxels ? m.s : 1.0;
    const Score sc = score(r.box_start[r.scored_box], r.box_end[r.scored_box], r.robot_end, unit);
    r.d_box = sc.d_box;
    r.d_robot = sc.d_robot;
    r.fitness = sc.fitness;
  }
  return r;
}

}  // namespace evovox::task
