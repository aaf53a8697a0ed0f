// The report's final numbers next to the ones the paper states (docs/model.md §7; the table:
// docs/report.md, "Comparison with the paper"): the size and muscle share of the best ground
// robot, the size of the best water robot, and whether the multi-objective condition ends at least
// as high as the single-objective one in each environment; with the scale of the runs behind them.
#pragma once
#include <string>
#include <vector>

#include "report/results_reader.h"

namespace evovox::report {

struct RunScale {
  bool known = false;  // false: no readable config
  int generations = 0, population = 0, runs = 0;
  double duration = 0.0;  // simulated s per evaluation
  std::string source;     // the config file, or "the paper"
};
// From DIR/config.toml (the resolved config of `evovox evolve`); known = false without it.
RunScale run_scale(const Results& results);
// The paper's experiment: the defaults of the experiment config (docs/model.md).
RunScale paper_scale();
// True when `scale` is smaller than the paper's in generations, population, runs or duration.
bool smaller_than_paper(const RunScale& scale);

struct ComparisonRow {
  std::string quantity;
  std::string paper;    // what the paper states
  std::string report;   // this report's number, or "no data"
  std::string verdict;  // "matches", "does not" or "no data"
  std::string rule;     // what "matches" means for this row
};
// Each number is the mean over a condition's runs of their final generation's best robot.
std::vector<ComparisonRow> compare_with_paper(const Results& results);

}  // namespace evovox::report
