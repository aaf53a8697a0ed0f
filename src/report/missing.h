// What a report cannot show, said on its page and on stdout (docs/report.md, "What is missing"):
// a run with no completed generation (ended in generation 0), an environment in which a run has
// no finite best fitness (every robot diverged or was invalid), the runs and conditions that
// DIR/config.toml asks for and that have not started (or no DIR/config.toml: the comparison with
// the paper has no run scale), and the recorded figures (Figs. 10, 12) whose robots are absent.
// Figures are drawn from what exists.
#pragma once
#include <string>
#include <vector>

#include "report/recordings.h"
#include "report/results_reader.h"

namespace evovox::report {

// One sentence per missing part, e.g. "ground/run-000: no completed generation".
std::vector<std::string> missing_parts(const Results& results);

// The recorded figures that `plan` (plan_recordings) cannot make: Fig. 10 without two recordings
// of one robot of condition both, and, with `multi_target`, Fig. 12 in an environment of the
// results without its test.
std::vector<std::string> missing_recordings(const Results& results, const std::vector<Recording>& plan,
                                            bool multi_target);

}  // namespace evovox::report
