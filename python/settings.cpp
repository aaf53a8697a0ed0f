// Python values as TOML nodes (module.h): the key tables then check them as they check a file.
#include <memory>

#include "base/error.h"
#include "base/nesting.h"
#include "base/keys.h"
#include "module.h"
#include "task/scenario_toml.h"
#include "task/task_keys.h"

namespace evovox::python {

namespace {

// `depth`: the levels of dicts and lists around a value (the settings' own dict is 1); past
// kMaxNesting (base/nesting.h) it is refused, which also ends a dict or list that holds itself.
std::unique_ptr<toml::node> node_of(const py::handle& v, const std::string& source, const std::string& key, int depth);

toml::array array_of(const py::handle& items, const std::string& source, const std::string& key, int depth) {
  toml::array a;
  for (const py::handle& item : items) a.push_back(std::move(*node_of(item, source, key, depth)));
  return a;
}

toml::table table_of(const py::dict& d, const std::string& source, const std::string& prefix, int depth) {
  if (depth > kMaxNesting) fail_nesting(source, prefix);
  toml::table t;
  for (const auto& [k, v] : d) {
    const std::string name = py::str(k);
    t.insert_or_assign(name, std::move(*node_of(v, source, prefix.empty() ? name : prefix + "." + name, depth)));
  }
  return t;
}

// A TOML integer is 64 bits: a larger Python int is refused, not an "Unable to cast" error.
std::unique_ptr<toml::node> integer_of(const py::handle& v, const std::string& source, const std::string& key) {
  const py::int_ i = py::int_(py::reinterpret_borrow<py::object>(v));
  try {
    return std::make_unique<toml::value<int64_t>>(i.cast<int64_t>());
  } catch (const py::cast_error&) {
    throw InputError(source + ": " + key +
                     ": expected an integer from -9223372036854775808 to "
                     "9223372036854775807, got " +
                     std::string(py::repr(i)).substr(0, 40));
  }
}

// bool before int: a Python bool is an int.
std::unique_ptr<toml::node> node_of(const py::handle& v, const std::string& source, const std::string& key, int depth) {
  if (py::isinstance<py::bool_>(v)) return std::make_unique<toml::value<bool>>(v.cast<bool>());
  if (py::isinstance<py::int_>(v)) return integer_of(v, source, key);
  if (py::isinstance<py::float_>(v)) return std::make_unique<toml::value<double>>(v.cast<double>());
  if (py::isinstance<py::str>(v)) return std::make_unique<toml::value<std::string>>(v.cast<std::string>());
  if (py::isinstance<py::dict>(v))
    return std::make_unique<toml::table>(table_of(v.cast<py::dict>(), source, key, depth + 1));
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) || py::isinstance<py::array>(v)) {
    if (depth + 1 > kMaxNesting) fail_nesting(source, key);
    const py::object items = py::isinstance<py::array>(v) ? v.attr("tolist")() : py::reinterpret_borrow<py::object>(v);
    return std::make_unique<toml::array>(array_of(items, source, key, depth + 1));
  }
  // numpy's scalars: integers have __index__, floats __float__.
  if (py::hasattr(v, "__index__")) return integer_of(v, source, key);
  if (py::hasattr(v, "__float__"))
    return std::make_unique<toml::value<double>>(py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>());
  throw InputError(source + ": " + key + ": expected a bool, int, float, str, list or dict, got a " +
                   std::string(py::str(v.get_type().attr("__name__"))));
}

}  // namespace

toml::table settings_table(const py::dict& settings, const std::string& source) {
  return table_of(settings, source, "", 1);
}

std::string settings_text(const py::handle& value, const std::string& source, const std::string& key) {
  return node_text(*node_of(value, source, key, 1));
}

void check_threads(int threads, const std::string& source) {
  if (threads < 0)
    throw InputError(source + ": threads: expected a whole number >= 1 (or 0: every hardware thread), got " +
                     std::to_string(threads));
}

task::TaskConfig task_config(const py::dict& settings, const std::string& scenario, const std::string& source) {
  return task_config(settings, task::load_scenario(scenario), source);
}

task::TaskConfig task_config(const py::dict& settings, const task::TaskConfig& base, const std::string& source) {
  return task::task_config_from_toml(settings_table(settings, source), source, base);
}

physics::Environment environment(const std::string& name, const py::dict& settings, const std::string& source) {
  return environment(physics::environment_preset(name, "env"), settings, source);
}

physics::Environment environment(const physics::Environment& base, const py::dict& settings,
                                 const std::string& source) {
  physics::Environment env = base;
  const std::string where = source + ": environment";  // "evovox.evaluate: environment: gravity: ..."
  task::environment_keys().apply(settings_table(settings, where), env,
                                 [&where](const std::string&, const toml::node&) { return where; });
  return env;
}

}  // namespace evovox::python
