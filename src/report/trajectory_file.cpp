#include "report/trajectory_file.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "io/text_file.h"

namespace evovox::report {

namespace {

// null (how the recorder writes a non-finite value) reads as NaN.
double number(const nlohmann::json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

TrajectoryFile parse_trajectory(const std::string& json, const std::string& source) {
  const auto fail = [&](const std::string& what) { throw InputError(source + ": " + what); };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    fail("not a trajectory file (invalid JSON: " + std::string(e.what()) + ")");
  }
  if (!j.is_object() || j.value("format", std::string()) != "evovox-trajectory")
    fail("not a trajectory file (expected \"format\": \"evovox-trajectory\", as `evovox evaluate --record` writes)");
  if (j.value("version", 0) != 1) fail("unsupported trajectory version (expected 1)");
  for (const char* key : {"voxels", "frames", "palette"})
    if (!j.contains(key) || !j[key].is_array()) fail(std::string("missing array '") + key + "'");
  TrajectoryFile t;
  t.source = source;
  try {
    t.env = j.value("env", std::string("?"));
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
      for (const auto& b : j["boxes"]) t.box_centres.push_back({number(b["centre"][0]), number(b["centre"][1])});
    if (j.contains("targets"))
      for (const auto& e : j["targets"]) t.targets.push_back({number(e["t_start"]), e.value("box", -1)});
    for (const auto& v : j["voxels"]) {
      const TrajectoryVoxel out{v.value("part", -1), v.value("material", 0)};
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
      out.t = number(f["t"]);
      out.target = f.value("target", -1);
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
