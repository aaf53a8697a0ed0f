#include "experiment/launch.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "base/duration.h"
#include "base/error.h"

#include "exec/thread_pool.h"
#include "experiment/quick_config.h"

namespace evovox::experiment {

NamedConfig load_config_or_quick(const std::string& path, const std::vector<std::string>& overrides) {
  if (!path.empty()) return {load_experiment(path, overrides), std::filesystem::path(path).stem().string()};
  if (std::filesystem::exists(kQuickConfigPath)) return {load_experiment(kQuickConfigPath, overrides), "quick"};
  return {parse_experiment(kQuickConfig, "(built-in quick.toml)", overrides), "quick"};
}

double stop_after_seconds(const std::string& text, const std::string& what) {
  try {
    return parse_duration(text);
  } catch (const std::invalid_argument& e) {
    throw InputError(what + ": " + e.what());
  }
}

double stop_after_seconds(double seconds, const std::string& shown, const std::string& what) {
  try {
    return duration_seconds(seconds, shown);
  } catch (const std::invalid_argument& e) {
    throw InputError(what + ": " + e.what());
  }
}

void check_evaluation_work(const ExperimentConfig& c, int threads, const task::WorkLimits& limits) {
  double stiffest = c.task.box_material.youngs_modulus, lightest = c.task.box_material.density;
  for (const develop::RobotMaterial& m : c.palette) {
    stiffest = std::max(stiffest, m.youngs_modulus);
    lightest = std::min(lightest, m.density);
  }
  task::WorkEstimate e;
  e.dt = task::smallest_dt(stiffest, lightest, c.voxel_size, c.task.dt_frac);
  e.duration = c.task.duration;
  const double d = c.develop.design_size;
  const auto& box = c.task.box_size;
  e.voxels = d * d * d + static_cast<double>(c.task.boxes.size()) * box[0] * box[1] * box[2];
  task::check_work(e, limits, "evolve: one evaluation (a robot filling the design space)",
                   threads > 0 ? threads : exec::hardware_threads());
}

}  // namespace evovox::experiment
