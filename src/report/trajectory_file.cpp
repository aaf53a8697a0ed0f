#include "report/trajectory_file.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "io/json_text.h"
#include "io/text_file.h"

namespace evovox::report {

namespace {

// null (how the recorder writes a non-finite value) reads as NaN.
double number(const nlohmann::json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// A member or an element, null (read as NaN) where absent: the const operator[] of nlohmann asserts
// on a missing key and reads past an array's end (found by tests/fuzz).
const nlohmann::json& member(const nlohmann::json& v, const char* key) {
  static const nlohmann::json null;
  if (!v.is_object()) return null;
  const auto it = v.find(key);
  return it == v.end() ? null : *it;
}
const nlohmann::json& element(const nlohmann::json& v, std::size_t i) {
  static const nlohmann::json null;
  return v.is_array() && i < v.size() ? v[i] : null;
}

// An integer field of `object`, `fallback` if absent; anything but an integer of 32 bits is refused
// (get<int> would wrap a larger one, and read a fraction as its floor).
int integer(const nlohmann::json& object, const char* key, int fallback, const std::string& source) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  const bool fits = it->is_number_integer() && (it->is_number_unsigned() ? it->get<std::uint64_t>() <= INT_MAX
                                                                         : it->get<std::int64_t>() >= INT_MIN &&
                                                                               it->get<std::int64_t>() <= INT_MAX);
  if (!fits) throw InputError(source + ": '" + key + "': expected an integer, got " + io::json_excerpt(*it));
  return it->get<int>();
}

}  // namespace

TrajectoryFile parse_trajectory(const std::string& json, const std::string& source) {
  const auto fail = [&](const std::string& what) { throw InputError(source + ": " + what); };
  const nlohmann::json j = io::parse_json(json, source);
  if (!j.is_object() || j.value("format", std::string()) != "evovox-trajectory")
    fail("not a trajectory file (expected \"format\": \"evovox-trajectory\", as `evovox evaluate --record` writes)");
  if (integer(j, "version", 0, source) != 1) fail("unsupported trajectory version (expected 1)");
  for (const char* key : {"voxels", "frames", "palette"})
    if (!j.contains(key) || !j[key].is_array()) fail(std::string("missing array '") + key + "'");
  TrajectoryFile t;
  t.source = source;
  try {
    t.env = j.value("env", std::string("?"));
    if (j.contains("fluid_density")) t.fluid_density = number(j["fluid_density"]);
    t.voxel_size = j.value("voxel_size", 0.01);
    t.duration = j.value("duration", 0.0);
    for (const auto& m : j["palette"]) {
      TrajectoryMaterial out;
      out.name = m.value("name", std::string());
      if (m.contains("rgba") && m["rgba"].is_array() && m["rgba"].size() == 4)
        for (int k = 0; k < 4; ++k) out.rgba[k] = number(m["rgba"][k]);
      out.box = m.value("part", std::string("robot")) == "box";
      t.palette.push_back(out);
    }
    if (j.contains("boxes"))
      for (const auto& b : j["boxes"])
        t.box_centres.push_back({number(element(member(b, "centre"), 0)), number(element(member(b, "centre"), 1))});
    if (j.contains("targets"))
      for (const auto& e : j["targets"])
        t.targets.push_back({number(member(e, "t_start")), integer(e, "box", -1, source)});
    for (const auto& v : j["voxels"]) {
      const TrajectoryVoxel out{integer(v, "part", -1, source), integer(v, "material", 0, source)};
      if (out.material < 0 || out.material >= static_cast<int>(t.palette.size()))
        fail("voxel " + std::to_string(t.voxels.size()) + ": material " + std::to_string(out.material) +
             " is not in the palette");
      t.voxels.push_back(out);
    }
    const std::size_t n = t.voxels.size();
    for (const auto& f : j["frames"]) {
      if (!f.contains("p") || !f.contains("q") || f["p"].size() != 3 * n || f["q"].size() != 4 * n)
        fail("a frame without 3 positions and 4 quaternion values per voxel");
      TrajectoryFrame out;
      out.t = number(member(f, "t"));
      out.target = integer(f, "target", -1, source);
      out.p.reserve(3 * n);
      out.q.reserve(4 * n);
      for (const auto& v : f["p"]) out.p.push_back(number(v));
      for (const auto& v : f["q"]) out.q.push_back(number(v));
      t.frames.push_back(std::move(out));
    }
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("bad trajectory content (") + e.what() + ")");
  }
  if (t.frames.empty()) fail("no frames");
  if (!(t.voxel_size > 0)) fail("voxel_size: expected a positive number");
  return t;
}

TrajectoryFile read_trajectory(const std::string& path) {
  return parse_trajectory(io::read_text_file(path, "the trajectory file"), path);
}

}  // namespace evovox::report
