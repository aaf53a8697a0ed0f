#include "report/run_scale.h"

#include <filesystem>

#include "base/error.h"
#include "experiment/config.h"

namespace evovox::report {
namespace {

RunScale scale_of(const experiment::ExperimentConfig& c, const std::string& source) {
  return {true, c.generations, c.afp.population, c.runs, c.task.duration, source};
}

}  // namespace

RunScale run_scale(const Results& results) {
  const std::string path = (std::filesystem::path(results.dir) / "config.toml").string();
  if (!std::filesystem::is_regular_file(path)) return {};
  try {
    return scale_of(experiment::load_experiment(path), path);
  } catch (const InputError&) {
    return {};
  }
}

RunScale paper_scale() { return scale_of(experiment::ExperimentConfig(), "the paper"); }

}  // namespace evovox::report
