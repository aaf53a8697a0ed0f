// The scale of the runs behind a report (generations, population, runs, simulated seconds per
// evaluation) and the paper's, which are the experiment config's defaults (docs/model.md).
#pragma once
#include <string>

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

}  // namespace evovox::report
