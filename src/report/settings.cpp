#include "report/settings.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <toml++/toml.h>

#include "base/error.h"
#include "base/keys.h"
#include "experiment/condition.h"
#include "experiment/config.h"
#include "physics/environment.h"

namespace evovox::report {

namespace {

// Every key of a resolved config with its value as TOML text.
void flatten_toml(const toml::table& t, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (v.is_table()) flatten_toml(*v.as_table(), key, out);
    else out[key] = node_text(v);
  }
}

std::map<std::string, std::string> key_values(const experiment::ExperimentConfig& config) {
  std::map<std::string, std::string> out;
  flatten_toml(toml::parse(std::string_view(experiment::resolved_toml(config))), "", out);
  return out;
}

std::string condition_list(const experiment::ExperimentConfig& config) {
  std::string out;
  for (const experiment::Condition& c : config.conditions)
    out += (out.empty() ? "" : ", ") + std::string(experiment::to_string(c));
  return out;
}

bool is_preset(const std::string& env) {
  const std::vector<std::string> names = physics::preset_names();
  return std::find(names.begin(), names.end(), env) != names.end();
}

// The paper's settings over the environments `config` writes: a preset as evovox defines it, and an
// environment the config defines as itself (listed once as new, not key by key).
experiment::ExperimentConfig reference_for(const experiment::ExperimentConfig& config) {
  experiment::ExperimentConfig reference;
  reference.conditions = config.conditions;
  for (const physics::Environment& e : config.environments)
    if (!is_preset(e.name)) reference.environments.push_back(e);
  return reference;
}

}  // namespace

Settings read_settings(const Results& results) {
  Settings s;
  s.source = (std::filesystem::path(results.dir) / "config.toml").string();
  if (!std::filesystem::is_regular_file(s.source)) return s;
  experiment::ExperimentConfig config;
  try {
    config = experiment::load_experiment(s.source);
  } catch (const InputError&) {
    return s;
  }
  s.known = true;
  s.conditions = condition_list(config);
  const experiment::ExperimentConfig reference = reference_for(config);
  const std::map<std::string, std::string> ours = key_values(config);
  std::map<std::string, std::string> paper = key_values(reference);
  // The reference borrows the conditions only to write the same environments; they are the paper's.
  paper["experiment.conditions"] = key_values(experiment::ExperimentConfig()).at("experiment.conditions");
  for (const std::string& env : experiment::written_environments(config)) {
    if (!is_preset(env)) s.differ.push_back({"environment." + env, "defined by this config", "no such environment"});
  }
  // The default table's keys in its order, then the others (the environments beyond ground and
  // water) in the resolved file's sorted order.
  std::set<std::string> listed;
  const auto compare = [&](const std::string& key) {
    if (!listed.insert(key).second) return;
    const std::string value = ours.count(key) ? ours.at(key) : "", fallback = paper.count(key) ? paper.at(key) : "";
    if (value != fallback) s.differ.push_back({key, value, fallback});
  };
  for (const experiment::KeyInfo& k : experiment::config_keys()) compare(k.key);
  for (const auto& [key, value] : ours) compare(key);
  return s;
}

bool scale_key(const std::string& key) {
  return key == "experiment.runs" || key == "experiment.seed" || key == "experiment.conditions" ||
         key == "evolution.generations" || key.rfind("output.", 0) == 0;
}

std::vector<SettingDiff> blocking_settings(const Settings& settings, const std::vector<std::string>& envs) {
  std::vector<SettingDiff> out;
  for (const SettingDiff& d : settings.differ) {
    if (scale_key(d.key)) continue;
    bool other_env = d.key.rfind("environment.", 0) == 0;
    for (const std::string& e : envs) other_env = other_env && d.key.rfind("environment." + e + ".", 0) != 0;
    if (!other_env) out.push_back(d);
  }
  return out;
}

}  // namespace evovox::report
