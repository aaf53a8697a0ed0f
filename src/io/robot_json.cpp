#include "io/robot_json.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "base/error.h"
#include "base/keys.h"
#include "base/text.h"
#include "io/json_keys.h"
#include "io/json_text.h"
#include "io/text_file.h"
#include "develop/material_keys.h"

namespace evovox::io {

using develop::Robot;
using develop::RobotCell;
using develop::RobotMaterial;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// A palette entry from the material table (develop/material_keys.h): what names and draws the
// material first (name, rgba), then its physics in the table's order.
ordered_json material_to_json(const RobotMaterial& m) {
  ordered_json entry = ordered_json::object();
  for (const bool appearance : {true, false}) {
    for (const Key<RobotMaterial>& k : develop::robot_material_keys().keys()) {
      if (develop::is_appearance_key(k.name) == appearance) entry[k.name] = json_of_toml_text(k.get(m));
    }
  }
  return entry;
}

}  // namespace

ordered_json robot_to_json(const Robot& robot) {
  ordered_json palette = ordered_json::array();
  for (const RobotMaterial& m : robot.palette) palette.push_back(material_to_json(m));
  std::vector<RobotCell> cells = robot.cells;
  sort_cells(cells, robot.design_space);
  ordered_json cell_rows = ordered_json::array();
  for (const RobotCell& c : cells) cell_rows.push_back({c.x, c.y, c.z, c.material});
  ordered_json counts = ordered_json::object();
  const std::vector<int> per_material = material_counts(robot);
  for (std::size_t i = 0; i < robot.palette.size(); ++i) counts[robot.palette[i].name] = per_material[i];

  ordered_json j = {{"format", kRobotFormat},
                    {"version", kRobotVersion},
                    {"voxel_size", robot.voxel_size},
                    {"design_space", robot.design_space},
                    {"voxel_count", cells.size()},
                    {"counts", counts},
                    {"body_hash", hex64(develop::body_hash(cells))},
                    {"palette", palette},
                    {"cells", cell_rows}};
  if (!robot.genome.empty()) j["genome"] = robot.genome;
  return j;
}

namespace {

// Reads fields of one JSON object, naming the file and the key path in every error.
class Reader {
 public:
  Reader(const std::string& source, std::string path) : source_(source), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_ + ": " + where(key) + ": " + what);
  }
  Site site(const std::string& key) const { return {source_, where(key)}; }
  std::string where(const std::string& key) const {
    if (path_.empty()) return key;
    if (key.empty()) return path_;
    return path_ + "." + key;
  }
  const json& field(const json& object, const std::string& key) const {
    auto it = object.find(key);
    if (it == object.end()) fail(key, "missing");
    return *it;
  }
  double number(const json& object, const std::string& key) const {
    const json& v = field(object, key);
    if (!v.is_number()) fail(key, "expected a number, got " + std::string(v.type_name()));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, "expected a finite number");
    return d;
  }
  double positive(const json& object, const std::string& key) const {
    const double d = number(object, key);
    if (!(d > 0)) fail(key, "expected a positive number, got " + format_double(d));
    return d;
  }
  int integer(const json& v, const std::string& key) const {
    if (!v.is_number_integer()) fail(key, "expected an integer, got " + json_excerpt(v));
    // nlohmann keeps 64 bits, and get<int> would wrap 4294967299 to 3.
    const bool fits = v.is_number_unsigned() ? v.get<std::uint64_t>() <= INT_MAX
                                             : v.get<std::int64_t>() >= INT_MIN && v.get<std::int64_t>() <= INT_MAX;
    if (!fits) fail(key, "expected an integer of at most 32 bits, got " + v.dump());
    return v.get<int>();
  }
  std::string string(const json& object, const std::string& key) const {
    const json& v = field(object, key);
    if (!v.is_string()) fail(key, "expected a string, got " + json_excerpt(v));
    return v.get<std::string>();
  }
  const json& array(const json& object, const std::string& key) const {
    const json& v = field(object, key);
    if (!v.is_array()) fail(key, "expected an array, got " + std::string(v.type_name()));
    return v;
  }

 private:
  const std::string& source_;
  std::string path_;
};

// A palette entry read key by key through the material table, with its checks and messages
// ("FILE: palette[2].density: expected a number > 0, got -1.0"). The colour may be left out.
RobotMaterial material_from_json(const json& j, const Reader& r) {
  if (!j.is_object()) r.fail("", "expected an object");
  RobotMaterial m;
  for (const Key<RobotMaterial>& k : develop::robot_material_keys().keys()) {
    const auto it = j.find(k.name);
    if (it == j.end() && k.name == "rgba") continue;
    const json& v = r.field(j, k.name);
    if (v.is_null() || v.is_object()) r.fail(k.name, "expected a " + k.type + ", got " + json_excerpt(v));
    k.set(m, TomlOfJson(v).node(), r.site(k.name));
  }
  if (m.name.empty()) r.fail("name", "expected a non-empty name");
  return m;
}

}  // namespace

Robot robot_from_json(const json& j, const std::string& source) {
  const Reader top(source, "");
  if (!j.is_object()) throw InputError(source + ": expected a JSON object (an evovox robot file)");
  if (top.string(j, "format") != kRobotFormat) {
    top.fail("format", std::string("expected \"") + kRobotFormat + "\", got " + json_excerpt(j["format"]));
  }
  const int version = top.integer(top.field(j, "version"), "version");
  if (version != kRobotVersion) {
    top.fail("version",
             "this program reads version " + std::to_string(kRobotVersion) + ", got " + std::to_string(version));
  }
  Robot robot;
  robot.voxel_size = top.positive(j, "voxel_size");
  const json& space = top.array(j, "design_space");
  if (space.size() != 3) top.fail("design_space", "expected 3 positive integers [X, Y, Z]");
  for (int a = 0; a < 3; ++a) {
    robot.design_space[a] = top.integer(space[a], "design_space");
    if (robot.design_space[a] < 1 || robot.design_space[a] > 1000) {
      top.fail("design_space", "expected 3 integers from 1 to 1000");
    }
  }

  const json& palette = top.array(j, "palette");
  if (palette.empty()) top.fail("palette", "expected at least one material");
  std::set<std::string> names;
  for (std::size_t i = 0; i < palette.size(); ++i) {
    const Reader r(source, "palette[" + std::to_string(i) + "]");
    robot.palette.push_back(material_from_json(palette[i], r));
    if (!names.insert(robot.palette.back().name).second) {
      r.fail("name", "\"" + robot.palette.back().name + "\" is used by an earlier material");
    }
  }

  const json& cells = top.array(j, "cells");
  std::set<int> seen;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string key = "cells[" + std::to_string(i) + "]";
    const json& row = cells[i];
    if (!row.is_array() || row.size() != 4) top.fail(key, "expected [x, y, z, material]");
    RobotCell c{top.integer(row[0], key), top.integer(row[1], key), top.integer(row[2], key), top.integer(row[3], key)};
    const int xyz[3] = {c.x, c.y, c.z};
    for (int a = 0; a < 3; ++a) {
      if (xyz[a] < 0 || xyz[a] >= robot.design_space[a]) {
        top.fail(key, "cell " + json_excerpt(row) + " lies outside the design space");
      }
    }
    if (c.material < 0 || c.material >= static_cast<int>(robot.palette.size())) {
      top.fail(key, "material " + std::to_string(c.material) + " is not a palette index (0.." +
                        std::to_string(robot.palette.size() - 1) + ")");
    }
    if (!seen.insert(cell_order(c, robot.design_space)).second) {
      top.fail(key, "cell " + json_excerpt(row) + " is listed twice");
    }
    robot.cells.push_back(c);
  }
  sort_cells(robot.cells, robot.design_space);

  if (j.contains("genome")) {
    const json& genome = top.array(j, "genome");
    for (const json& w : genome) {
      if (!w.is_number() || !std::isfinite(w.get<double>())) top.fail("genome", "expected numbers");
      robot.genome.push_back(w.get<double>());
    }
  }
  return robot;
}

std::string robot_text(const Robot& robot) {
  // One palette entry or cell per line, so that files are readable and diff well.
  const ordered_json j = robot_to_json(robot);
  std::ostringstream out;
  out << "{";
  bool first = true;
  for (const auto& [key, value] : j.items()) {
    out << (first ? "\n" : ",\n") << "  " << ordered_json(key).dump() << ": ";
    first = false;
    if (value.is_array() && !value.empty() && value.front().is_structured()) {
      out << "[";
      for (std::size_t i = 0; i < value.size(); ++i) {
        out << (i ? ",\n    " : "\n    ") << value[i].dump();
      }
      out << "\n  ]";
    } else {
      out << value.dump();
    }
  }
  out << "\n}\n";
  return out.str();
}

void write_robot(const Robot& robot, const std::string& path) { write_file_atomic(path, robot_text(robot)); }

Robot read_robot(const std::string& path) {
  return robot_from_json(parse_json(read_text_file(path, "the robot file"), path), path);
}

}  // namespace evovox::io
