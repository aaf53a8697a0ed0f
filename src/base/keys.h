// Config keys declared once (docs/evolve.md, "Config keys"): each key of a config struct is one
// entry of a table, with its name, type, range and doc, and how to read it from TOML and write it
// back. Everything else is driven from the table: reading a file and --set, the resolved TOML,
// --list-keys, validating a config built in code, and the evaluation cache hash (which hashes the
// resolved values, so a key added to the table is hashed without anyone remembering to).
//
// A value that does not fit is an InputError "WHERE: KEY: expected RANGE, got VALUE".
#pragma once
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <type_traits>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "base/error.h"
#include "base/name_table.h"
#include "base/text.h"

namespace evovox {

// ---- values and messages ------------------------------------------------------------------------

// "the integer 3", "the string \"x\"", "an array": what a TOML value is, for messages.
std::string describe(const toml::node& n);
// A TOML value as one line of TOML text (arrays and tables inline).
std::string node_text(const toml::node& n);
// Where a value came from ("FILE:LINE", "--set KEY=VALUE") and the key's full name.
struct Site {
  std::string where, key;
};
[[noreturn]] void fail_key(const Site& site, const std::string& expected, const std::string& got);
std::string join(const std::vector<std::string>& items, const std::string& sep = ", ");
std::string quoted_list(const std::vector<std::string>& items);  // "a", "b"
std::string list_text(const std::vector<std::string>& items);    // ["a", "b"]
std::string bracketed(const std::vector<std::string>& items);    // [a, b]

// The numbers a key accepts: finite, within [lo, hi] (either end open or absent).
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  std::string text() const;  // "> 0", "in [0, 1]", "finite"
  bool contains(double v) const;
};
Bounds positive();
Bounds non_negative();
Bounds closed(double lo, double hi);
Bounds finite();

// A TOML number (integer or float) as a double, or fail_key.
double number_value(const toml::node& n, const Site& site, const std::string& expected);

// ---- one key ------------------------------------------------------------------------------------

template <class Config>
struct Key {
  std::string name, type, range, doc;
  std::function<void(Config&, const toml::node&, const Site&)> set;
  std::function<std::string(const Config&)> get;  // the value as TOML text
  bool string_list = false;                       // a bare --set value is split at commas
  // The value (as `get` writes it) at which the key changes nothing against the keys of before;
  // empty: none. A key at its neutral value is left out of the cache hash's text (KeyTable::toml),
  // so that adding a key does not change the cache key of configs that do not use it.
  std::string neutral = {};
};

// `k`, declared neutral at the value `text` (Key::neutral).
template <class Config>
Key<Config> neutral_at(Key<Config> k, std::string text) {
  k.neutral = std::move(text);
  return k;
}

// The builders below take an accessor `ref(config) -> field&`; getters call it on a const config
// through this cast, which never writes.
template <class Config>
Config& unconst(const Config& c) {
  return const_cast<Config&>(c);
}

template <class Config, class T>
Key<Config> int_key(std::string name, std::function<T&(Config&)> ref, long long lo, long long hi, std::string doc,
                    std::string range = "") {
  Key<Config> k{
      std::move(name), "integer", range.empty() ? "from " + std::to_string(lo) + " to " + std::to_string(hi) : range,
      std::move(doc),  {},        {}};
  const std::string expected = "an integer " + k.range;
  k.set = [ref, lo, hi, expected](Config& c, const toml::node& n, const Site& site) {
    if (!n.is_integer()) fail_key(site, expected, describe(n));
    const long long v = n.as_integer()->get();
    if (v < lo || v > hi) fail_key(site, expected, std::to_string(v));
    ref(c) = static_cast<T>(v);
  };
  k.get = [ref](const Config& c) { return std::to_string(ref(unconst(c))); };
  return k;
}

template <class Config>
Key<Config> num_key(std::string name, std::function<double&(Config&)> ref, Bounds b, std::string doc) {
  Key<Config> k{std::move(name), "number", b.text(), std::move(doc), {}, {}};
  const std::string expected = "a number " + k.range;
  k.set = [ref, b, expected](Config& c, const toml::node& n, const Site& site) {
    const double v = number_value(n, site, expected);
    if (!b.contains(v)) fail_key(site, expected, format_double(v));
    ref(c) = v;
  };
  k.get = [ref](const Config& c) { return toml_double(ref(unconst(c))); };
  return k;
}

// N numbers within `b`, read into and written from any array-like field of N elements.
template <class Config, class Array>
Key<Config> numbers_key(std::string name, std::function<Array&(Config&)> ref, Bounds b, std::string doc,
                        bool integers = false) {
  const std::size_t size = std::tuple_size_v<Array>;
  Key<Config> k{std::move(name),
                std::to_string(size) + (integers ? " integers" : " numbers"),
                "each " + b.text(),
                std::move(doc),
                {},
                {}};
  const std::string expected = "an array of " + k.type + ", " + k.range;
  k.set = [ref, b, expected, integers](Config& c, const toml::node& n, const Site& site) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != std::tuple_size_v<Array>) fail_key(site, expected, describe(n));
    Array out{};
    for (std::size_t i = 0; i < out.size(); ++i) {
      const double v = number_value(*a->get(i), site, expected);
      if (!b.contains(v) || (integers && !a->get(i)->is_integer())) fail_key(site, expected, node_text(n));
      out[i] = static_cast<typename Array::value_type>(v);
    }
    ref(c) = out;
  };
  k.get = [ref, integers](const Config& c) {
    std::vector<std::string> items;
    for (auto v : ref(unconst(c)))
      items.push_back(integers ? std::to_string(static_cast<long long>(v)) : toml_double(v));
    return bracketed(items);
  };
  return k;
}

template <class Config>
Key<Config> bool_key(std::string name, std::function<bool&(Config&)> ref, std::string doc) {
  Key<Config> k{std::move(name), "boolean", "true or false", std::move(doc), {}, {}};
  k.set = [ref](Config& c, const toml::node& n, const Site& site) {
    if (!n.is_boolean()) fail_key(site, "true or false", describe(n));
    ref(c) = n.as_boolean()->get();
  };
  k.get = [ref](const Config& c) { return std::string(ref(unconst(c)) ? "true" : "false"); };
  return k;
}

template <class Config>
Key<Config> string_key(std::string name, std::function<std::string&(Config&)> ref, std::string doc) {
  Key<Config> k{std::move(name), "string", "any", std::move(doc), {}, {}};
  k.set = [ref](Config& c, const toml::node& n, const Site& site) {
    if (!n.is_string()) fail_key(site, "a string", describe(n));
    ref(c) = n.as_string()->get();
  };
  k.get = [ref](const Config& c) { return toml_string(ref(unconst(c))); };
  return k;
}

template <class Config>
Key<Config> choice_key(std::string name, std::vector<std::string> choices,
                       std::function<void(Config&, const std::string&)> assign,
                       std::function<std::string(const Config&)> read, std::string doc) {
  Key<Config> k{std::move(name), "string", "one of " + quoted_list(choices), std::move(doc), {}, {}};
  k.set = [choices, assign, range = k.range](Config& c, const toml::node& n, const Site& site) {
    if (!n.is_string()) fail_key(site, range, describe(n));
    const std::string v = n.as_string()->get();
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) fail_key(site, range, toml_string(v));
    assign(c, v);
  };
  k.get = [read](const Config& c) { return toml_string(read(c)); };
  return k;
}

// One of an enum's names (base/name_table.h): the table reads, writes and lists them.
template <class Config, class Enum, std::size_t N>
Key<Config> enum_key(std::string name, const NameTable<Enum, N>& table,
                     std::type_identity_t<std::function<Enum&(Config&)>> ref, std::string doc) {
  return choice_key<Config>(
      std::move(name), table.list(),
      [table, ref](Config& c, const std::string& v) { ref(c) = table.parse(v, table.what); },
      [table, ref](const Config& c) { return std::string(table.name(ref(unconst(c)))); }, std::move(doc));
}

// A list of strings from `choices`; `size` > 0 asks for exactly that many (repeats allowed), 0 for
// a non-empty list without repeats.
std::vector<std::string> read_string_list(const toml::node& n, const std::vector<std::string>& choices,
                                          std::size_t size, const Site& site, const std::string& expected);

template <class Config>
Key<Config> list_key(std::string name, std::vector<std::string> choices, std::size_t size,
                     std::function<void(Config&, const std::vector<std::string>&)> assign,
                     std::function<std::vector<std::string>(const Config&)> read, std::string doc) {
  Key<Config> k{std::move(name),
                "list of strings",
                (size ? "exactly " + std::to_string(size) + " of " : "one or more distinct of ") + quoted_list(choices),
                std::move(doc),
                {},
                {},
                true};
  k.set = [choices, size, assign, expected = "a list of " + k.range](Config& c, const toml::node& n, const Site& site) {
    assign(c, read_string_list(n, choices, size, site, expected));
  };
  k.get = [read](const Config& c) { return list_text(read(c)); };
  return k;
}

// The keys of a part of a config (the [task] of an experiment) as keys of the whole: names under
// `prefix`, values reached through `part`.
template <class Outer, class Inner>
std::vector<Key<Outer>> nested_keys(const std::vector<Key<Inner>>& keys, const std::string& prefix,
                                    std::function<Inner&(Outer&)> part) {
  std::vector<Key<Outer>> out;
  for (const Key<Inner>& k : keys) {
    Key<Outer> o{prefix + "." + k.name, k.type, k.range, k.doc, {}, {}, k.string_list, k.neutral};
    o.set = [set = k.set, part](Outer& c, const toml::node& n, const Site& site) { set(part(c), n, site); };
    o.get = [get = k.get, part](const Outer& c) { return get(part(unconst(c))); };
    out.push_back(std::move(o));
  }
  return out;
}

// ---- a table of keys ----------------------------------------------------------------------------

// Names the source of a value in messages: "FILE:LINE", or "--set KEY=VALUE" for an override.
using WhereFn = std::function<std::string(const std::string& key, const toml::node& value)>;

// Messages for a key that is not in a table: the known keys of its section, or the sections.
[[noreturn]] void fail_unknown_key(const std::string& where, const std::string& key,
                                   const std::vector<std::string>& names);
std::string section_of(const std::string& key);  // "a.b.c" -> "a.b"; "a" -> ""
bool has_section(const std::vector<std::string>& names, const std::string& section);

template <class Config>
class KeyTable {
 public:
  explicit KeyTable(std::vector<Key<Config>> keys) : keys_(std::move(keys)) {
    for (const Key<Config>& k : keys_) names_.push_back(k.name);
  }
  const std::vector<Key<Config>>& keys() const { return keys_; }

  const Key<Config>* find(const std::string& name) const {
    for (const Key<Config>& k : keys_) {
      if (k.name == name) return &k;
    }
    return nullptr;
  }

  // Sets every key of `table` (a section's table under `prefix`) in `c`, but those named in `skip`
  // (full names: keys or sections the caller reads itself).
  void apply(const toml::table& table, Config& c, const WhereFn& where, const std::string& prefix = "",
             const std::vector<std::string>& skip = {}) const {
    for (auto&& [k, node] : table) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
      if (const Key<Config>* spec = find(key)) {
        spec->set(c, node, Site{where(key, node), key});
      } else if (has_section(names_, key) && node.is_table()) {
        apply(*node.as_table(), c, where, key);
      } else if (has_section(names_, key)) {
        fail_key(Site{where(key, node), key}, "a table ([" + key + "])", describe(node));
      } else {
        fail_unknown_key(where(key, node), key, names_);
      }
    }
  }

  // Every key as TOML, a [section] header before each section's keys; `docs`: each key's doc as a
  // comment. Keys of a section are contiguous in the table, so no header repeats. `hashed`: the
  // text the cache key hashes, without the keys at their neutral value (Key::neutral).
  std::string toml(const Config& c, bool docs, bool hashed = false) const {
    std::string out, section = "\x01";
    for (const Key<Config>& k : keys_) {
      if (hashed && !k.neutral.empty() && k.get(c) == k.neutral) continue;
      const std::string sec = section_of(k.name);
      if (sec != section && !sec.empty()) out += (out.empty() ? "[" : "\n[") + sec + "]\n";
      section = sec;
      out += k.name.substr(sec.empty() ? 0 : sec.size() + 1) + " = " + k.get(c);
      out += docs ? "  # " + k.doc + "\n" : "\n";
    }
    return out;
  }

  // Reads every value of `c` back through its key: a config built in code gets the checks a file
  // gets, with the same messages (`source` names it).
  // `prefix` goes before each key's name in messages ("task.").
  void check(const Config& c, const std::string& source, const std::string& prefix = "") const {
    Config scratch = c;
    for (const Key<Config>& k : keys_) {
      const toml::table t = toml::parse("v = " + k.get(c));
      k.set(scratch, *t.get("v"), Site{source, prefix + k.name});
    }
  }

 private:
  std::vector<Key<Config>> keys_;
  std::vector<std::string> names_;
};

}  // namespace evovox
