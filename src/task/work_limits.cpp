#include "task/work_limits.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "base/error.h"
#include "task/scene.h"

namespace evovox::task {
namespace {

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

double WorkEstimate::bytes() const { return voxels * kBytesPerVoxel; }

double smallest_dt(double max_youngs_modulus, double min_density, double voxel_size, double dt_frac) {
  // A voxel's mass is density s^3 and a link's stiffness E s: omega^2 = E / (density s^2).
  const double omega2 = max_youngs_modulus / (min_density * voxel_size * voxel_size);
  return dt_frac / (2.0 * std::numbers::pi * std::sqrt(omega2));
}

void check_steps(const WorkEstimate& e, const WorkLimits& limits, const std::string& what) {
  const double steps = e.steps();
  if (!(steps <= limits.max_steps)) {
    throw InputError(what + ": would take " + short_number(steps) + " steps (dt " + short_number(e.dt) + " s for " +
                     short_number(e.duration) + " simulated s), beyond the limit of " + short_number(limits.max_steps) +
                     " steps (--max-steps)");
  }
}

void check_step_count(double steps, const WorkLimits& limits, const std::string& what) {
  if (!(steps <= limits.max_steps)) {
    throw InputError(what + ": would take " + short_number(steps) + " steps, beyond the limit of " +
                     short_number(limits.max_steps) + " steps (--max-steps)");
  }
}

void check_memory(const WorkEstimate& e, const WorkLimits& limits, const std::string& what, int concurrent) {
  const double gib = e.bytes() * concurrent / double(1 << 30);
  if (!(gib <= limits.max_gib)) {
    throw InputError(what + ": would need about " + short_number(gib) + " GiB (" + short_number(e.voxels) + " voxels" +
                     (concurrent > 1 ? " x " + std::to_string(concurrent) + " at once" : std::string()) + ", about " +
                     short_number(kBytesPerVoxel) + " bytes each), beyond the limit of " +
                     short_number(limits.max_gib) + " GiB (--max-memory)");
  }
}

void check_work(const WorkEstimate& e, const WorkLimits& limits, const std::string& what, int concurrent) {
  check_steps(e, limits, what);
  check_memory(e, limits, what, concurrent);
}

void check_samples(double duration, double per_second, const WorkLimits& limits, const std::string& what) {
  const double samples = duration * per_second;
  if (!(samples <= limits.max_steps)) {
    throw InputError(what + ": would record " + short_number(samples) + " samples (" + short_number(per_second) +
                     " per second for " + short_number(duration) + " simulated s), beyond the limit of " +
                     short_number(limits.max_steps) + " steps (--max-steps; a sample is taken at a step)");
  }
}

void check_evaluation(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config,
                      const WorkLimits& limits, const std::string& what) {
  const TaskScene scene = build_scene(robot, env, config);
  WorkEstimate e;
  e.voxels = static_cast<double>(scene.def.voxels.size());
  e.duration = config.duration;
  check_memory(e, limits, what);
  e.dt = compile_task(scene).model.dt;
  check_steps(e, limits, what);
}

}  // namespace evovox::task
