#include "report/render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "io/atomic_file.h"
#include "base/error.h"
#include "develop/materials.h"
#include "io/robot_json.h"
#include "report/cairo_handles.h"

#if defined(__SANITIZE_ADDRESS__)
// The labels use cairo's text API, which loads fonts through fontconfig; fontconfig keeps its
// caches until the process ends, which LeakSanitizer reports as leaks. They are not ours.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
#endif

namespace evovox::report {

namespace {

constexpr double kCos30 = 0.86602540378443864676;

Surface white_surface(int width, int height, Context& cr) {
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cairo: cannot create an image");
  cr.reset(cairo_create(s.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  return s;
}

void face(cairo_t* cr, const IsoView& view, const double (&p)[4][3], Rgb c, double shade, double line) {
  double u = 0, v = 0;
  view.project(p[0][0], p[0][1], p[0][2], u, v);
  cairo_move_to(cr, u, v);
  for (int i = 1; i < 4; ++i) {
    view.project(p[i][0], p[i][1], p[i][2], u, v);
    cairo_line_to(cr, u, v);
  }
  cairo_close_path(cr);
  cairo_set_source_rgb(cr, c.r * shade, c.g * shade, c.b * shade);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, c.r * 0.35, c.g * 0.35, c.b * 0.35);
  cairo_set_line_width(cr, line);
  cairo_stroke(cr);
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void label(cairo_t* cr, const std::string& text, double x, double y, double size, bool centred) {
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_move_to(cr, centred ? x - ext.width / 2 - ext.x_bearing : x, y);
  cairo_show_text(cr, text.c_str());
}

}  // namespace

Rgb material_colour(const develop::RobotMaterial& m) {
  const develop::PaperMaterial* paper = develop::find_paper_material(m.name);
  const std::array<float, 4>& rgba = paper ? paper->rgba : m.rgba;
  return {rgba[0], rgba[1], rgba[2]};
}

void IsoView::project(double x, double y, double z, double& u, double& v) const {
  u = ox + scale * (x - y) * kCos30;
  v = oy + scale * ((x + y) * 0.5 - z);
}

IsoView fit_view(const double lo[3], const double hi[3], double x, double y, double w, double h) {
  IsoView unit{1.0, 0.0, 0.0};
  double umin = std::numeric_limits<double>::max(), umax = -umin, vmin = umin, vmax = -umin;
  for (int i = 0; i < 8; ++i) {
    double u = 0, v = 0;
    unit.project(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2], u, v);
    umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  }
  const double s = std::min(w / std::max(umax - umin, 1e-9), h / std::max(vmax - vmin, 1e-9));
  IsoView view;
  view.scale = s;
  view.ox = x + w / 2 - s * (umin + umax) / 2;
  view.oy = y + h / 2 - s * (vmin + vmax) / 2;
  return view;
}

IsoView fit_cells(const std::vector<develop::RobotCell>& cells, double x, double y, double w, double h) {
  double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  if (!cells.empty()) {
    lo[0] = lo[1] = lo[2] = std::numeric_limits<double>::max();
    hi[0] = hi[1] = hi[2] = -std::numeric_limits<double>::max();
    for (const develop::RobotCell& c : cells) {
      const int p[3] = {c.x, c.y, c.z};
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], double(p[a])), hi[a] = std::max(hi[a], double(p[a] + 1));
    }
  }
  return fit_view(lo, hi, x, y, w, h);
}

IsoView centre_cells(const std::vector<develop::RobotCell>& cells, double scale, double x, double y, double w,
                     double h) {
  IsoView view = fit_cells(cells, x, y, w, h);
  // fit_cells centres the box at its own scale; the same centre at `scale`.
  const double cu = x + w / 2, cv = y + h / 2;
  view.ox = cu - (cu - view.ox) * scale / view.scale;
  view.oy = cv - (cv - view.oy) * scale / view.scale;
  view.scale = scale;
  return view;
}

double shared_scale(const std::vector<develop::Robot>& robots, double w, double h) {
  double scale = HUGE_VAL;
  for (const develop::Robot& r : robots) scale = std::min(scale, fit_cells(r.cells, 0, 0, w, h).scale);
  return std::isfinite(scale) ? scale : 1.0;
}

IsoView fit_design_space(const develop::Robot& robot, double x, double y, double w, double h) {
  const double lo[3] = {0, 0, 0};
  const double hi[3] = {double(robot.design_space[0]), double(robot.design_space[1]), double(robot.design_space[2])};
  return fit_view(lo, hi, x, y, w, h);
}

void draw_body(cairo_t* cr, const develop::Robot& robot, const IsoView& view) {
  std::set<std::tuple<int, int, int>> occupied;
  for (const develop::RobotCell& c : robot.cells) occupied.emplace(c.x, c.y, c.z);
  std::vector<develop::RobotCell> order = robot.cells;
  // Far to near: the viewer is at (+x, +y, +z), so larger x + y + z is nearer.
  std::stable_sort(order.begin(), order.end(), [](const develop::RobotCell& a, const develop::RobotCell& b) {
    return std::make_tuple(a.x + a.y + a.z, a.z, a.x) < std::make_tuple(b.x + b.y + b.z, b.z, b.x);
  });
  const double line = std::clamp(view.scale * 0.04, 0.3, 1.5);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const develop::RobotCell& c : order) {
    const Rgb colour = c.material >= 0 && c.material < static_cast<int>(robot.palette.size())
                           ? material_colour(robot.palette[c.material])
                           : Rgb{};
    const double x = c.x, y = c.y, z = c.z;
    if (!occupied.count({c.x, c.y, c.z + 1})) {
      const double top[4][3] = {{x, y, z + 1}, {x + 1, y, z + 1}, {x + 1, y + 1, z + 1}, {x, y + 1, z + 1}};
      face(cr, view, top, colour, 1.0, line);
    }
    if (!occupied.count({c.x + 1, c.y, c.z})) {
      const double px[4][3] = {{x + 1, y, z}, {x + 1, y + 1, z}, {x + 1, y + 1, z + 1}, {x + 1, y, z + 1}};
      face(cr, view, px, colour, 0.75, line);
    }
    if (!occupied.count({c.x, c.y + 1, c.z})) {
      const double py[4][3] = {{x, y + 1, z}, {x + 1, y + 1, z}, {x + 1, y + 1, z + 1}, {x, y + 1, z + 1}};
      face(cr, view, py, colour, 0.55, line);
    }
  }
}

std::string png_bytes(cairo_surface_t* surface) {
  std::string bytes;
  if (cairo_surface_write_to_png_stream(surface, append_bytes, &bytes) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo: cannot encode a PNG");
  return bytes;
}

void write_png(cairo_surface_t* surface, const std::string& path) { io::write_file_atomic(path, png_bytes(surface)); }

void write_body_png(const develop::Robot& robot, const std::string& path, int width, int height) {
  Context cr;
  Surface s = white_surface(width, height, cr);
  const double margin = 0.05 * std::min(width, height);
  draw_body(cr.get(), robot, fit_cells(robot.cells, margin, margin, width - 2 * margin, height - 2 * margin));
  cairo_surface_flush(s.get());
  write_png(s.get(), path);
}

std::vector<int> panel_generations(int last, int columns) {
  std::vector<int> out;
  last = std::max(last, 0);
  columns = std::max(1, std::min(columns, last + 1));
  for (int i = 0; i < columns; ++i)
    out.push_back(columns == 1 ? last : static_cast<int>(std::lround(double(i) * last / (columns - 1))));
  return out;
}

namespace {

// The key of the materials' colours in a row from (x, y).
void material_key(cairo_t* cr, double x, double y) {
  for (const develop::PaperMaterial& m : develop::kPaperMaterials) {
    cairo_rectangle(cr, x, y - 11, 14, 14);
    cairo_set_source_rgb(cr, m.rgba[0], m.rgba[1], m.rgba[2]);
    cairo_fill(cr);
    label(cr, m.name, x + 20, y, 13, false);
    x += 130;
  }
}

// The best robot file of each run (rows) at each generation (columns); "" where there is none.
std::vector<std::vector<std::string>> panel_files(const std::vector<const RunData*>& runs, const std::string& env,
                                                  const std::vector<int>& gens) {
  std::vector<std::vector<std::string>> files;
  for (const RunData* run : runs) {
    files.emplace_back();
    for (int g : gens) files.back().push_back(best_robot_path(*run, env, g));
  }
  return files;
}

}  // namespace

bool write_morphology_panel(const Results& results, const std::string& condition, const std::string& env,
                            const std::string& path, int max_runs, int columns) {
  std::vector<const RunData*> runs;
  int last = 0;
  for (const RunData& r : results.runs)
    if (r.condition == condition && r.env_index(env) >= 0 && !r.rows.empty() &&
        static_cast<int>(runs.size()) < max_runs) {
      runs.push_back(&r);
      last = std::max(last, r.rows.back().generation);
    }
  if (runs.empty()) return false;
  const std::vector<int> gens = panel_generations(last, columns);
  const std::vector<std::vector<std::string>> files = panel_files(runs, env, gens);
  std::vector<develop::Robot> robots;
  for (const auto& row : files)
    for (const std::string& f : row)
      if (!f.empty()) robots.push_back(io::read_robot(f));
  if (robots.empty()) return false;

  const int cell = 170, left = 80, top = 84, pad = 8, caption = 22;
  const int width = std::max(left + cell * static_cast<int>(gens.size()) + 10, 560);
  const int height = top + cell * static_cast<int>(runs.size()) + 10;
  const double scale = shared_scale(robots, cell - 2 * pad, cell - pad - caption);
  Context cr;
  Surface s = white_surface(width, height, cr);
  label(cr.get(), "Best robot in " + env + ", condition " + condition, width / 2.0, 20, 15, true);
  material_key(cr.get(), left, 44);
  for (std::size_t c = 0; c < gens.size(); ++c)
    label(cr.get(), "gen " + std::to_string(gens[c]), left + cell * (c + 0.5), top - 8, 13, true);
  std::size_t next = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    char name[32];
    std::snprintf(name, sizeof name, "run %03d", runs[r]->index);
    label(cr.get(), name, 8, top + cell * (r + 0.5), 13, false);
    for (std::size_t c = 0; c < gens.size(); ++c) {
      const double x = left + cell * double(c), y = top + cell * double(r);
      cairo_set_source_rgb(cr.get(), 0.85, 0.85, 0.85);
      cairo_set_line_width(cr.get(), 1);
      cairo_rectangle(cr.get(), x + 0.5, y + 0.5, cell - 1, cell - 1);
      cairo_stroke(cr.get());
      if (files[r][c].empty()) {
        label(cr.get(), "no robot file", x + cell / 2.0, y + cell / 2.0, 12, true);
        continue;
      }
      const develop::Robot& robot = robots[next++];
      draw_body(cr.get(), robot,
                centre_cells(robot.cells, scale, x + pad, y + pad, cell - 2 * pad, cell - pad - caption));
      label(cr.get(), std::to_string(robot.cells.size()) + " voxels", x + cell / 2.0, y + cell - 7, 13, true);
    }
  }
  cairo_surface_flush(s.get());
  write_png(s.get(), path);
  return true;
}

}  // namespace evovox::report
