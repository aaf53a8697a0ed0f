#include "report/replay.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/base64.h"
#include "base/error.h"
#include "io/text_file.h"
#include "report/html.h"
#include "report/trajectory_file.h"

namespace evovox::report {

// viewer/replay.mjs, embedded at build time (CMakeLists.txt: generated/replay_player.cpp).
extern const char* const kPlayerScript;

namespace fs = std::filesystem;

namespace {

constexpr const char* kThreeInViewer = "viewer/node_modules/three/build/three.module.min.js";

// JSON inside <script type="application/json">: "</" only occurs inside strings, where "<\/" means the same.
std::string script_safe_json(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
  }
  return out;
}

// "#rrggbb" of a recorded colour.
std::string hex_colour(const std::array<double, 4>& rgba) {
  char buf[8];
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(rgba[0]), byte(rgba[1]), byte(rgba[2]));
  return buf;
}

// Each material the replays draw, once, by name in the order first met: a swatch of its recorded
// colour and its name (a box material as "box"), so a config's own colours are told right.
std::string colour_legend(const std::vector<Replay>& replays) {
  std::vector<std::string> seen;
  std::string out;
  for (const Replay& r : replays)
    for (const TrajectoryMaterial& m : r.palette) {
      const std::string name = m.box ? "box" : m.name;
      if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
      seen.push_back(name);
      out += std::string(out.empty() ? "" : ", ") + "<span class=\"swatch\" style=\"background:" + hex_colour(m.rgba) +
             "\">&nbsp;&nbsp;&nbsp;</span> " + html_escape(name);
    }
  return out;
}

}  // namespace

Replay read_replay(const std::string& path) {
  Replay r;
  r.name = fs::path(path).filename().string();
  r.json = io::read_text_file(path, "the trajectory file");
  const TrajectoryFile checked = parse_trajectory(r.json, path);  // one reader checks every field
  r.env = checked.env;
  r.frames = static_cast<int>(checked.frames.size());
  r.palette = checked.palette;
  return r;
}

std::string find_three(const std::string& given) {
  std::error_code ec;
  if (!given.empty()) {
    if (!fs::is_regular_file(given, ec))
      throw InputError(given + ": three.js module not found (run `npm ci` in viewer/)");
    return given;
  }
  std::vector<fs::path> tried = {fs::current_path(ec) / kThreeInViewer};
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path())
      tried.push_back(dir / kThreeInViewer);
  for (const fs::path& p : tried)
    if (fs::is_regular_file(p, ec)) return p.string();
  throw InputError(tried.front().string() +
                   ": three.js module not found (run `npm ci` in viewer/, or give --three FILE)");
}

std::string replay_section(const std::vector<Replay>& replays, const std::string& three_module_source) {
  std::ostringstream h;
  h << "<h2>Replay</h2>\n<div id=\"replay\">\n<select id=\"replay-pick\">";
  for (std::size_t i = 0; i < replays.size(); ++i)
    h << "<option value=\"" << i << "\">" << html_escape(replays[i].name) << " (" << html_escape(replays[i].env) << ", "
      << replays[i].frames << " frames)</option>";
  h << "</select> <button id=\"replay-play\">pause</button> speed <select id=\"replay-speed\">"
       "<option>0.05</option><option selected>0.25</option><option>1</option></select>\n"
       "<input id=\"replay-time\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" style=\"width:480px\"> "
       "<span id=\"replay-label\"></span><br>\n"
       "<canvas id=\"replay-canvas\" width=\"960\" height=\"540\" style=\"border:1px solid "
       "#ccc;cursor:grab\"></canvas>\n"
       "<p>Drag to orbit, scroll to zoom. Colours: "
    << colour_legend(replays) << ".</p>\n</div>\n";
  for (std::size_t i = 0; i < replays.size(); ++i)
    h << "<script type=\"application/json\" class=\"replay-data\" id=\"replay-data-" << i << "\">"
      << script_safe_json(replays[i].json) << "</script>\n";
  h << "<script type=\"text/plain\" id=\"three-module\">"
    << io::base64_encode(
           {reinterpret_cast<const unsigned char*>(three_module_source.data()), three_module_source.size()})
    << "</script>\n<script type=\"module\">" << kPlayerScript << "</script>\n";
  return h.str();
}

}  // namespace evovox::report
