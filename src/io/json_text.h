// Reading untrusted JSON (robot, genome, trajectory and checkpoint files; docs/reliability.md,
// "Input"): nesting is bounded before parsing, because nlohmann's parser and dump() recurse once
// per level and a file of 100,000 '[' would overflow the stack; every parse failure (bad syntax,
// a number beyond a double) is an InputError naming the source; and a value quoted in a
// message is a short excerpt, never a whole untrusted value.
#pragma once
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace evovox::io {

// Throws InputError "SOURCE: nested deeper than 64 levels (at byte N)" if `text` nests deeper
// than kMaxNesting (base/nesting.h).
void check_json_depth(const std::string& text, const std::string& source);

// check_json_depth, then nlohmann::json::parse; throws InputError "SOURCE: not valid JSON (...)".
nlohmann::json parse_json(const std::string& text, const std::string& source);

// The value as JSON text if short (a number, a short string, a small row), else what it is
// ("an array of 5000 items"), cut to about `max_chars`.
std::string json_excerpt(const nlohmann::json& value, std::size_t max_chars = 60);

}  // namespace evovox::io
