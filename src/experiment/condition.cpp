#include "experiment/condition.h"

#include <array>

#include "base/error.h"
#include "base/text.h"

namespace evovox::experiment {

namespace {
// The one place a condition's name is spelled, in Condition order.
constexpr std::array<const char*, 3> kNames = {"ground", "water", "both"};
}  // namespace

const char* to_string(Condition condition) { return kNames.at(static_cast<std::size_t>(condition)); }

std::vector<std::string> condition_names() { return {kNames.begin(), kNames.end()}; }

Condition parse_condition(std::string_view name, const std::string& source) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<Condition>(i);
  throw InputError(source + ": unknown condition '" + std::string(name) + "' (expected " +
                   join_or(condition_names()) + ")");
}

}  // namespace evovox::experiment
