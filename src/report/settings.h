// The settings of the experiment behind a report against the paper's (docs/report.md, "The
// experiment and its settings"): every key of the results folder's config.toml whose value differs
// from its default in the key tables (the defaults are the paper's settings, docs/model.md), in the
// key tables' order, and which of them keep a claim from being compared with the paper.
#pragma once
#include <string>
#include <vector>

#include "report/results_reader.h"

namespace evovox::report {

struct SettingDiff {
  std::string key;    // as in the key tables ("environment.water.gravity")
  std::string value;  // this experiment's, as TOML
  std::string paper;  // the default, as TOML
};

struct Settings {
  bool known = false;               // false: DIR/config.toml absent or unreadable
  std::string source;               // DIR/config.toml
  std::string conditions;           // "ground, water, both"
  std::vector<SettingDiff> differ;  // every key whose value is not the paper's
};
Settings read_settings(const Results& results);

// True for the keys that set the experiment's scale or its outputs (runs, seed, conditions,
// generations, output.*): the claims' "too early" rule, not these, deals with a smaller scale.
bool scale_key(const std::string& key);

// The settings that keep a claim on the environments `envs` from being compared with the paper:
// every differing key but the scale keys and the [environment.E] keys of other environments.
std::vector<SettingDiff> blocking_settings(const Settings& settings, const std::vector<std::string>& envs);

}  // namespace evovox::report
