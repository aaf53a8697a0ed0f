#include "task/scenario_toml.h"

#include <filesystem>
#include <sstream>

#include "base/error.h"
#include "base/toml_read.h"
#include "io/text_file.h"
#include "task/task_keys.h"

namespace evovox::task {

namespace {

// "FILE:LINE" of a value, for messages.
WhereFn lines_of(const std::string& source) {
  return [source](const std::string&, const toml::node& n) {
    const auto line = n.source().begin.line;
    return line ? source + ":" + std::to_string(line) : source;
  };
}

// The defaults a scenario file's `base` key names ("paper" when it has none).
TaskConfig base_of(const toml::table& table, const std::string& path) {
  const toml::node* b = table.get("base");
  if (!b) return TaskConfig{};
  const Site site{lines_of(path)("base", *b), "base"};
  const std::string expected = "one of " + quoted_list(scenario_names());
  if (!b->is_string()) fail_key(site, expected, describe(*b));
  const std::string name = b->as_string()->get();
  for (const std::string& known : scenario_names()) {
    if (name == known) return named_scenario(name);
  }
  fail_key(site, expected, toml_string(name));
}

}  // namespace

TaskConfig task_config_from_toml(const toml::table& table, const std::string& source, const TaskConfig& base) {
  TaskConfig c = base;
  task_keys().apply(table, c, lines_of(source));
  validate(c, source);
  return c;
}

TaskConfig read_scenario(const std::string& path) {
  toml::table table;
  try {
    table = parse_toml(io::read_text_file(path, "the scenario file"), path);
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << e.source().begin;
    throw InputError(path + ": " + std::string(e.description()) + " (at " + where.str() + ")");
  }
  const TaskConfig base = base_of(table, path);
  table.erase("base");
  return task_config_from_toml(table, path, base);
}

TaskConfig load_scenario(const std::string& name_or_path) {
  for (const std::string& name : scenario_names())
    if (name_or_path == name) return named_scenario(name);
  if (!std::filesystem::exists(name_or_path))
    throw InputError(name_or_path + ": no such scenario file (or built-in scenario: paper, multi-target)");
  return read_scenario(name_or_path);
}

}  // namespace evovox::task
