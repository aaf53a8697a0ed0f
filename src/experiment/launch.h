// What `evovox evolve` does before run_experiment, shared with the Python module's evolve()
// (docs/python.md): which config it reads, the results folder it defaults to, and the work check
// of one evaluation (docs/reliability.md, "Limits").
#pragma once
#include <string>
#include <vector>

#include "experiment/config.h"
#include "task/work_limits.h"

namespace evovox::experiment {

struct NamedConfig {
  ExperimentConfig config;
  std::string name;  // the config file's stem ("quick" for the default): results/<name>
};

// The config file `path` with `overrides` (--set); with no path, configs/quick.toml when that file
// is in the working folder, else the built-in quick config (quick_config.h). Throws InputError.
NamedConfig load_config_or_quick(const std::string& path, const std::vector<std::string>& overrides);

// Refuses (InputError) an experiment whose one evaluation of the largest body the design space
// holds, in the stiffest and lightest of its materials, times the `threads` evaluations that run at
// once (0: every hardware thread), is past `limits` (task/work_limits.h).
// The seconds of a --stop-after value (base/duration.h: "2h30m", "90m", "600s"); `what` names the
// option or argument in the InputError of a bad one ("--stop-after", "evovox.evolve: stop_after").
double stop_after_seconds(const std::string& text, const std::string& what);
// A number of seconds (Python's stop_after=90.0), checked as a text's total is; `shown` quotes it.
double stop_after_seconds(double seconds, const std::string& shown, const std::string& what);

void check_evaluation_work(const ExperimentConfig& config, int threads, const task::WorkLimits& limits);

}  // namespace evovox::experiment
