#include "io/json_keys.h"

#include <cstdint>

#include "base/error.h"
#include "base/text.h"

namespace evovox::io {

namespace {

// The value as one line of TOML text; each number keeps its kind (integer or float) and its bits.
std::string toml_text(const nlohmann::json& value) {
  using nlohmann::json;
  switch (value.type()) {
    case json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    case json::value_t::number_integer: return std::to_string(value.get<std::int64_t>());
    case json::value_t::number_unsigned:
      if (value.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT64_MAX))
        return std::to_string(value.get<std::uint64_t>());
      return toml_double(value.get<double>());  // beyond a TOML integer: the number, for the key to judge
    case json::value_t::number_float: return toml_double(value.get<double>());
    case json::value_t::string: return toml_string(value.get<std::string>());
    case json::value_t::array: {
      std::string out = "[";
      for (const json& item : value) out += (out.size() > 1 ? ", " : "") + toml_text(item);
      return out + "]";
    }
    default: throw InputError("a JSON " + std::string(value.type_name()) + " has no TOML value");
  }
}

nlohmann::ordered_json json_of_toml(const toml::node& n) {
  if (const auto* b = n.as_boolean()) return b->get();
  if (const auto* i = n.as_integer()) return i->get();
  if (const auto* d = n.as_floating_point()) return d->get();
  if (const auto* s = n.as_string()) return s->get();
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  if (const auto* a = n.as_array()) {
    for (const toml::node& item : *a) out.push_back(json_of_toml(item));
  }
  return out;
}

}  // namespace

TomlOfJson::TomlOfJson(const nlohmann::json& value) : holder_(toml::parse("v = " + toml_text(value))) {}

nlohmann::ordered_json json_of_toml_text(const std::string& text) {
  const toml::table t = toml::parse("v = " + text);
  return json_of_toml(*t.get("v"));
}

}  // namespace evovox::io
