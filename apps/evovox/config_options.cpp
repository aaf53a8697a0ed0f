#include "config_options.h"

#include <cstdio>

#include "base/error.h"

namespace evovox::app {

void add_config_options(CLI::App* cmd, ConfigOptions& options, const std::string& config_help) {
  cmd->add_option("--config", options.config, config_help);
  cmd->add_option("--set", options.sets, "override a config key: KEY=VALUE (repeatable), e.g. --set task.duration=1")
      ->allow_extra_args(false);
}

experiment::ExperimentConfig load_config(const ConfigOptions& options, const std::vector<std::string>& extra,
                                         const experiment::ExperimentConfig& base, bool task_used) {
  std::vector<std::string> overrides = options.sets;
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  if (options.config.empty()) return experiment::parse_experiment("", "(defaults)", overrides, base, task_used);
  return experiment::load_experiment(options.config, overrides, base, task_used);
}

void check_sets_used(const ConfigOptions& options, const std::vector<std::string>& used, const std::string& command,
                     const std::string& why) {
  for (const std::string& set : options.sets) {
    bool ok = false;
    for (const std::string& prefix : used) ok = ok || set.rfind(prefix, 0) == 0;
    if (ok) continue;
    std::string sections;
    for (const std::string& prefix : used) sections += (sections.empty() ? "" : ", ") + prefix + "*";
    throw InputError("--set " + set + ": " + command + " uses only the keys " + sections + " (" + why + ")");
  }
}

void print_config_keys() {
  for (const experiment::KeyInfo& k : experiment::listed_keys()) {
    std::printf("%s = %s\n    %s; %s. %s\n", k.key.c_str(), k.fallback.c_str(), k.type.c_str(), k.range.c_str(),
                k.doc.c_str());
  }
}

}  // namespace evovox::app
