// --config F.toml and --set KEY=VALUE, the same for evolve, develop and evaluate (docs/evolve.md,
// "Config keys"): one key table, one reader, one set of messages. `--list-keys` prints the table.
#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "experiment/config.h"

namespace evovox::app {

struct ConfigOptions {
  std::string config;             // --config; "" for none
  std::vector<std::string> sets;  // --set, in order
};

// Adds --config (described by `config_help`) and --set to `cmd`.
void add_config_options(CLI::App* cmd, ConfigOptions& options, const std::string& config_help);

// The config of --config (or, without one, the defaults of docs/model.md) with the --set overrides
// and then `extra` ("KEY=VALUE" each) applied; `base` holds the values before the file is read.
// Errors name the file or the --set (InputError). `task_used`: as experiment::load_experiment.
experiment::ExperimentConfig load_config(const ConfigOptions& options, const std::vector<std::string>& extra = {},
                                         const experiment::ExperimentConfig& base = {}, bool task_used = true);

// Refuses a --set whose key lies outside the sections `used` ("develop.", "task.", ...), which the
// command would ignore; `why` says what the command does instead.
void check_sets_used(const ConfigOptions& options, const std::vector<std::string>& used, const std::string& command,
                     const std::string& why);

// Every config key with its default, type, range and meaning, as docs/evolve.md lists them.
void print_config_keys();

}  // namespace evovox::app
