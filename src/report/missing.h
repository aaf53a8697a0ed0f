// What a report cannot show, said on its page and on stdout (docs/report.md, "What is missing"):
// a run with no completed generation (ended in generation 0), an environment in which a run has
// no finite best fitness (every robot diverged or was invalid), and the runs and conditions that
// DIR/config.toml asks for and that have not started. Figures are drawn from what exists.
#pragma once
#include <string>
#include <vector>

#include "report/results_reader.h"

namespace evovox::report {

// One sentence per missing part, e.g. "ground/run-000: no completed generation".
std::vector<std::string> missing_parts(const Results& results);

}  // namespace evovox::report
