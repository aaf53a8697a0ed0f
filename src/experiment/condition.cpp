#include "experiment/condition.h"

namespace evovox::experiment {

const std::string& to_string(const Condition& condition) { return condition.name; }

Condition named_condition(const std::string& name) {
  if (name == kBothCondition) return {name, {"ground", "water"}};
  return {name, {name}};
}

bool is_named(const Condition& condition) { return condition == named_condition(condition.name); }

std::vector<Condition> paper_conditions() {
  return {named_condition("ground"), named_condition("water"), named_condition(kBothCondition)};
}

}  // namespace evovox::experiment
