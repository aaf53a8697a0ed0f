#include "base/keys.h"

#include <cmath>

namespace evovox {

namespace {

// open + text + close, appended in place: GCC 12 warns falsely (-Wrestrict) on the temporaries
// of "[" + s + "]".
std::string enclosed(const char* open, const std::string& text, const char* close) {
  std::string out = open;
  out += text;
  out += close;
  return out;
}

}  // namespace

std::string describe(const toml::node& n) {
  if (n.is_integer()) return "the integer " + std::to_string(n.as_integer()->get());
  if (n.is_floating_point()) return "the number " + format_double(n.as_floating_point()->get());
  if (n.is_boolean()) return std::string("the boolean ") + (n.as_boolean()->get() ? "true" : "false");
  if (n.is_string()) return "the string " + toml_string(n.as_string()->get());
  if (n.is_array()) return "an array";
  if (n.is_table()) return "a table";
  return "a date or time";
}

std::string node_text(const toml::node& n) {
  if (n.is_integer()) return std::to_string(n.as_integer()->get());
  if (n.is_floating_point()) return toml_double(n.as_floating_point()->get());
  if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
  if (n.is_string()) return toml_string(n.as_string()->get());
  std::vector<std::string> items;
  if (const toml::array* a = n.as_array()) {
    for (const toml::node& e : *a) items.push_back(node_text(e));
    return bracketed(items);
  }
  if (const toml::table* t = n.as_table()) {
    for (auto&& [k, v] : *t) items.push_back(std::string(k.str()) + " = " + node_text(v));
    return enclosed("{", join(items), "}");
  }
  return "?";
}

void fail_key(const Site& site, const std::string& expected, const std::string& got) {
  throw InputError((site.where.empty() ? "" : site.where + ": ") + site.key + ": expected " + expected + ", got " +
                   got);
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

std::string quoted_list(const std::vector<std::string>& items) {
  std::vector<std::string> q;
  for (const auto& s : items) q.push_back(toml_string(s));
  return join(q);
}

std::string list_text(const std::vector<std::string>& items) { return enclosed("[", quoted_list(items), "]"); }

std::string bracketed(const std::vector<std::string>& items) { return enclosed("[", join(items), "]"); }

std::string Bounds::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi && lo == hi && !lo_open && !hi_open) return "equal to " + format_double(lo);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + format_double(lo) + ", " + format_double(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + format_double(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + format_double(hi);
  return "finite";
}

bool Bounds::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  return hi_open ? v < hi : v <= hi;
}

Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
Bounds non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
Bounds finite() { return {}; }

double number_value(const toml::node& n, const Site& site, const std::string& expected) {
  if (n.is_floating_point()) return n.as_floating_point()->get();
  if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
  fail_key(site, expected, describe(n));
}

std::vector<std::string> read_string_list(const toml::node& n, const std::vector<std::string>& choices,
                                          std::size_t size, const Site& site, const std::string& expected) {
  if (!n.is_array()) fail_key(site, expected, describe(n));
  std::vector<std::string> items;
  for (const toml::node& e : *n.as_array()) {
    if (!e.is_string()) fail_key(site, expected, "an item that is " + describe(e));
    const std::string v = e.as_string()->get();
    if (std::find(choices.begin(), choices.end(), v) == choices.end())
      fail_key(site, expected, "the item " + toml_string(v));
    if (!size && std::find(items.begin(), items.end(), v) != items.end())
      fail_key(site, expected, toml_string(v) + " twice");
    items.push_back(v);
  }
  if (size ? items.size() != size : items.empty()) fail_key(site, expected, std::to_string(items.size()) + " items");
  return items;
}

std::string section_of(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

bool has_section(const std::vector<std::string>& names, const std::string& section) {
  for (const std::string& n : names) {
    if (n.size() > section.size() && n.compare(0, section.size(), section) == 0 && n[section.size()] == '.')
      return true;
  }
  return false;
}

namespace {

// The direct children of `section` among the key names: its keys and, as [a.b], its subsections.
std::vector<std::string> children(const std::vector<std::string>& names, const std::string& section) {
  std::vector<std::string> out;
  const std::size_t skip = section.empty() ? 0 : section.size() + 1;
  for (const std::string& n : names) {
    if (!section.empty() && !(has_section({n}, section))) continue;
    const std::size_t dot = n.find('.', skip);
    const std::string child = dot == std::string::npos ? n.substr(skip) : enclosed("[", n.substr(0, dot), "]");
    if (std::find(out.begin(), out.end(), child) == out.end()) out.push_back(child);
  }
  return out;
}

}  // namespace

void fail_unknown_key(const std::string& where, const std::string& key, const std::vector<std::string>& names) {
  std::string section = section_of(key);
  while (!section.empty() && !has_section(names, section)) section = section_of(section);
  const std::vector<std::string> known = children(names, section);
  const bool only_sections = std::all_of(known.begin(), known.end(), [](const std::string& c) { return c[0] == '['; });
  const std::string listing = section.empty() ? (only_sections ? "the sections are " : "the top-level keys are ")
                                              : "the keys of [" + section + "] are ";
  throw InputError(where + ": unknown key '" + key + "' (" + listing + join(known) + ")");
}

}  // namespace evovox
