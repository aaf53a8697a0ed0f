// The paper's three conditions (docs/evolve.md): which environments a run's robots are scored in,
// each environment's fitness an objective. Spelled in one table (condition.cpp); the names are the
// config's `experiment.conditions` values and the results folder's condition folders.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace evovox::experiment {

enum class Condition : int { Ground, Water, Both };

const char* to_string(Condition condition);
// The condition named `name`; throws InputError naming `source`, the name and the known names.
Condition parse_condition(std::string_view name, const std::string& source = "condition");
// The names in Condition order: {"ground", "water", "both"}.
std::vector<std::string> condition_names();

}  // namespace evovox::experiment
