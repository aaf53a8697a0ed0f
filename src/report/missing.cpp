#include "report/missing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "experiment/config.h"
#include "base/error.h"

namespace evovox::report {
namespace {

std::string run_name(const RunData& run) {
  char name[32];
  std::snprintf(name, sizeof name, "run-%03d", run.index);
  return run.condition + "/" + name;
}

bool has_finite_best(const RunData& run, int env) {
  return std::any_of(run.rows.begin(), run.rows.end(),
                     [env](const GenerationRow& row) { return std::isfinite(row.env[env].best); });
}

void missing_in_runs(const Results& results, std::vector<std::string>& out) {
  for (const RunData& run : results.runs) {
    if (run.rows.empty()) {
      out.push_back(run_name(run) + ": no completed generation");
      continue;
    }
    for (std::size_t e = 0; e < run.envs.size(); ++e)
      if (!has_finite_best(run, static_cast<int>(e)))
        out.push_back(run_name(run) + ": no finite best fitness in " + run.envs[e] +
                      " (every robot diverged or was invalid)");
  }
}

// The conditions and runs of DIR/config.toml (evovox evolve's resolved config) that have no run
// folder yet; if that file is absent or unreadable, that.
void missing_in_config(const Results& results, std::vector<std::string>& out) {
  const std::string path = (std::filesystem::path(results.dir) / "config.toml").string();
  const std::string no_scale = "; the comparison with the paper has no run scale";
  if (!std::filesystem::is_regular_file(path)) {
    out.push_back(path + ": no such file" + no_scale);
    return;
  }
  experiment::ExperimentConfig config;
  try {
    config = experiment::load_experiment(path);
  } catch (const InputError& e) {
    out.push_back(std::string(e.what()) + no_scale);
    return;
  }
  for (const experiment::Condition& c : config.conditions) {
    const std::string condition = experiment::to_string(c);
    const auto started = std::count_if(results.runs.begin(), results.runs.end(),
                                       [&](const RunData& r) { return r.condition == condition; });
    if (started == 0) out.push_back("condition " + condition + ": no run started");
    else if (started < config.runs)
      out.push_back("condition " + condition + ": " + std::to_string(started) + " of " + std::to_string(config.runs) +
                    " runs started");
  }
}

}  // namespace

std::vector<std::string> missing_recordings(const Results& results, const std::vector<Recording>& plan,
                                            bool multi_target) {
  std::vector<std::string> out;
  if (same_robot_recordings(plan).empty())
    out.push_back("Fig. 10 (one robot in every environment): no final best robot files of condition " +
                  kMultiObjectiveCondition + " (or another of several environments) in two environments");
  for (const std::string& env : results.environments()) {
    const bool tested =
        std::any_of(plan.begin(), plan.end(), [&](const Recording& r) { return r.multi_target && r.env.name == env; });
    if (multi_target && !tested)
      out.push_back("Fig. 12 (multi-target test) in " + env + ": no final best " + env + " robot file of condition " +
                    env + ", " + kMultiObjectiveCondition + " or another that has " + env);
  }
  return out;
}

std::vector<std::string> missing_parts(const Results& results) {
  std::vector<std::string> out;
  missing_in_config(results, out);
  missing_in_runs(results, out);
  return out;
}

}  // namespace evovox::report
