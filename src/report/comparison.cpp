#include "report/comparison.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "base/error.h"
#include "experiment/config.h"
#include "report/figures.h"

namespace evovox::report {
namespace {

RunScale scale_of(const experiment::ExperimentConfig& c, const std::string& source) {
  return {true, c.generations, c.afp.population, c.runs, c.task.duration, source};
}

std::string number(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// A number the paper states (docs/report.md, "Comparison with the paper"): the final mean of
// value() over the runs of `condition` in `env` matches when within `tolerance` of `stated`
// (relative, or in points for a share).
struct Stated {
  const char* quantity;
  const char* paper;
  std::string condition;
  std::string env;
  Value value;
  double stated, tolerance;
  bool relative;
};

ComparisonRow stated_row(const Results& results, const Stated& s) {
  const Band b = final_band(results, s.condition, s.env, s.value);
  ComparisonRow row{s.quantity, s.paper, "no data", "no data", ""};
  const double allowed = s.relative ? s.tolerance * s.stated : s.tolerance;
  row.rule = "within " + number(s.relative ? 100 * s.tolerance : s.tolerance, 0) + (s.relative ? " %" : " points") +
             " of " + number(s.stated, 0);
  if (b.runs == 0) return row;
  row.report = number(b.mean, 1) + " (" + std::to_string(b.runs) + " run" + (b.runs == 1 ? "" : "s") + ")";
  row.verdict = std::abs(b.mean - s.stated) <= allowed ? "matches" : "does not";
  return row;
}

// The paper's claim: the multi-objective condition's final best fitness in `env` is at least the
// single-objective one's.
ComparisonRow at_least_row(const Results& results, const std::string& multi, const std::string& single,
                           const std::string& env) {
  const auto best = [](const EnvGeneration& g) { return g.best; };
  const Band m = final_band(results, multi, env, best), s = final_band(results, single, env, best);
  ComparisonRow row{"final best fitness in " + env + ": condition " + multi + " vs " + single,
                    multi + " \u2265 " + single, "no data", "no data", multi + " \u2265 " + single};
  if (m.runs == 0 || s.runs == 0) return row;
  row.report = multi + " " + number(m.mean, 3) + ", " + single + " " + number(s.mean, 3);
  row.verdict = m.mean >= s.mean ? "matches" : "does not";
  return row;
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

bool smaller_than_paper(const RunScale& s) {
  const RunScale p = paper_scale();
  return s.generations < p.generations || s.population < p.population || s.runs < p.runs || s.duration < p.duration;
}

std::vector<ComparisonRow> compare_with_paper(const Results& results) {
  const std::string ground = physics::to_string(physics::EnvironmentKind::Ground);
  const std::string water = physics::to_string(physics::EnvironmentKind::Water);
  const std::string both = experiment::to_string(experiment::Condition::Both);
  const auto voxels = [](const EnvGeneration& g) { return g.counts[0]; };
  const auto muscles = [](const EnvGeneration& g) { return muscle(g.counts); };
  const Stated stated[] = {
      {"voxels of the best ground robot (condition ground)", "\u2248 110", ground, ground, voxels, 110, 0.2, true},
      {"muscle voxels of the best ground robot", "\u2248 75", ground, ground, muscles, 75, 0.2, true},
      {"muscle share of the best ground robot (%)", "\u2248 70 %", ground, ground, muscle_share, 70, 10, false},
      {"voxels of the best water robot (condition water)", "\u2248 60", water, water, voxels, 60, 0.2, true},
  };
  std::vector<ComparisonRow> rows;
  for (const Stated& s : stated) rows.push_back(stated_row(results, s));
  for (const std::string& env : {ground, water}) rows.push_back(at_least_row(results, both, env, env));
  return rows;
}

}  // namespace evovox::report
