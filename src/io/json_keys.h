// Key tables (base/keys.h) over JSON records: a JSON value as the TOML value a key reads, and a
// key's TOML text as JSON, so that one table reads and writes a record in a TOML config and in a
// JSON file (a robot's palette, io/robot_json.cpp) with the same checks and messages.
#pragma once
#include <string>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

namespace evovox::io {

// A JSON value (a number, boolean, string or array of them) as the TOML value a key's `set` reads.
class TomlOfJson {
 public:
  explicit TomlOfJson(const nlohmann::json& value);
  const toml::node& node() const { return *holder_.get("v"); }

 private:
  toml::table holder_;
};

// A key's value as its `get` writes it (one line of TOML text) as JSON.
nlohmann::ordered_json json_of_toml_text(const std::string& text);

}  // namespace evovox::io
