// A condition (docs/evolve.md): a named set of environments a run's robots are scored in, each
// environment's fitness an objective (in the set's order), age the last. Its name is the results
// folder's condition folder. The paper's three are the strings "ground", "water" and "both"
// (ground, then water); `{name = "all", environments = ["ground", "water", "ice"]}` is any set.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace evovox::experiment {

struct Condition {
  std::string name;
  std::vector<std::string> environments;  // environment names, in objective order
  bool operator==(const Condition&) const = default;
};

// The paper's "both": ground and water.
inline constexpr const char* kBothCondition = "both";

const std::string& to_string(const Condition& condition);
// The condition a string names: an environment alone, or "both" (ground, then water).
Condition named_condition(const std::string& name);
// Whether `condition` is what its name alone would say (then written back as the bare string).
bool is_named(const Condition& condition);
// The paper's three conditions: ground, water, both.
std::vector<Condition> paper_conditions();

}  // namespace evovox::experiment
