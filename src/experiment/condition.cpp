#include "experiment/condition.h"

#include "base/name_table.h"

namespace evovox::experiment {

namespace {
constexpr NameTable<Condition, 3> kNames{"condition", {"ground", "water", "both"}};
}  // namespace

const char* to_string(Condition condition) { return kNames.name(condition); }
std::vector<std::string> condition_names() { return kNames.list(); }
Condition parse_condition(std::string_view name, const std::string& source) { return kNames.parse(name, source); }

}  // namespace evovox::experiment
