#include "io/json_text.h"

#include "base/error.h"
#include "base/nesting.h"

namespace evovox::io {

void check_json_depth(const std::string& text, const std::string& source) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting) fail_nesting(source, "byte " + std::to_string(i));
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

nlohmann::json parse_json(const std::string& text, const std::string& source) {
  check_json_depth(text, source);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e400
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
}

namespace {

// A value small enough to quote: a primitive, or a short row of primitives.
bool quotable(const nlohmann::json& value) {
  if (!value.is_structured()) return true;
  if (value.size() > 16) return false;
  for (const nlohmann::json& item : value)
    if (item.is_structured()) return false;
  return true;
}

}  // namespace

std::string json_excerpt(const nlohmann::json& value, std::size_t max_chars) {
  if (!quotable(value)) {
    return std::string(value.is_array() ? "an array of " : "an object of ") + std::to_string(value.size()) +
           (value.is_array() ? " items" : " keys");
  }
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > max_chars) text = text.substr(0, max_chars) + "...";
  return text;
}

}  // namespace evovox::io
