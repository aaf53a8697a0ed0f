#include "report/frame_render.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "develop/robot.h"
#include "physics/environment.h"
#include "report/cairo_handles.h"
#include "report/render.h"

namespace evovox::report {

namespace {

struct Basis {
  double right[3], up[3], toward[3];
};

Basis basis(const FrameCamera& c) {
  Basis b{};
  const double ca = std::cos(c.azimuth), sa = std::sin(c.azimuth), ce = std::cos(c.elevation),
               se = std::sin(c.elevation);
  b.toward[0] = ce * ca, b.toward[1] = ce * sa, b.toward[2] = se;
  b.right[0] = -sa, b.right[1] = ca, b.right[2] = 0.0;
  // up = toward × right
  b.up[0] = b.toward[1] * b.right[2] - b.toward[2] * b.right[1];
  b.up[1] = b.toward[2] * b.right[0] - b.toward[0] * b.right[2];
  b.up[2] = b.toward[0] * b.right[1] - b.toward[1] * b.right[0];
  return b;
}

double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Columns of the rotation matrix of the unit quaternion (w, x, y, z): the body axes in the world.
void axes(const double* q, double a[3][3]) {
  double w = q[0], x = q[1], y = q[2], z = q[3];
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (!(n > 0) || !std::isfinite(n)) w = 1, x = y = z = 0;
  else w /= n, x /= n, y /= n, z /= n;
  a[0][0] = 1 - 2 * (y * y + z * z), a[0][1] = 2 * (x * y + w * z), a[0][2] = 2 * (x * z - w * y);
  a[1][0] = 2 * (x * y - w * z), a[1][1] = 1 - 2 * (x * x + z * z), a[1][2] = 2 * (y * z + w * x);
  a[2][0] = 2 * (x * z + w * y), a[2][1] = 2 * (y * z - w * x), a[2][2] = 1 - 2 * (x * x + y * y);
}

Rgb voxel_colour(const TrajectoryFile& t, int material) {
  const TrajectoryMaterial& m = t.palette[static_cast<std::size_t>(material)];
  develop::RobotMaterial r;
  r.name = m.box ? std::string() : m.name;  // a box keeps its own colour whatever its name
  r.rgba = {float(m.rgba[0]), float(m.rgba[1]), float(m.rgba[2]), float(m.rgba[3])};
  return material_colour(r);
}

std::array<double, 3> robot_centroid(const TrajectoryFile& t, int frame) {
  std::array<double, 3> c = {0, 0, 0};
  int n = 0;
  const TrajectoryFrame& f = t.frames[static_cast<std::size_t>(frame)];
  for (std::size_t i = 0; i < t.voxels.size(); ++i)
    if (t.voxels[i].part < 0 && std::isfinite(f.p[3 * i]) && std::isfinite(f.p[3 * i + 1])) {
      for (int a = 0; a < 3; ++a) c[a] += f.p[3 * i + a];
      ++n;
    }
  if (n > 0)
    for (double& v : c) v /= n;
  return c;
}

void polygon(cairo_t* cr, const FrameCamera& cam, int width, int height, const double (&pts)[4][3]) {
  for (int k = 0; k < 4; ++k) {
    double u = 0, v = 0, d = 0;
    cam.project(pts[k], width, height, u, v, d);
    if (k == 0) cairo_move_to(cr, u, v);
    else cairo_line_to(cr, u, v);
  }
  cairo_close_path(cr);
}

void draw_floor(cairo_t* cr, const TrajectoryFile& t, const FrameCamera& cam, int width, int height) {
  const double s = t.voxel_size, z = -0.5 * s;
  // Enough tiles to cover the picture: its extent on the floor is stretched by 1 / sin(elevation).
  const double reach = 0.75 * std::max(width, height) / cam.scale / std::max(std::sin(cam.elevation), 0.2);
  const double tile = s * std::max(2.0, std::ceil(reach / s / 25.0));
  const long i0 = std::lround(std::floor((cam.look_at[0] - reach) / tile)),
             i1 = std::lround(std::ceil((cam.look_at[0] + reach) / tile));
  const long j0 = std::lround(std::floor((cam.look_at[1] - reach) / tile)),
             j1 = std::lround(std::ceil((cam.look_at[1] + reach) / tile));
  const bool water = drawn_as_water(t.env, t.fluid_density);
  const Rgb light = water ? Rgb{0.74, 0.84, 0.90} : Rgb{0.86, 0.86, 0.84};
  const Rgb dark = water ? Rgb{0.66, 0.78, 0.86} : Rgb{0.76, 0.76, 0.74};
  // Tiles are aligned with the voxel grid (x = (i - 1/2) s): the robot's cells start on tile edges.
  for (long i = i0; i < i1; ++i)
    for (long j = j0; j < j1; ++j) {
      const double x = i * tile - 0.5 * s, y = j * tile - 0.5 * s;
      const double pts[4][3] = {{x, y, z}, {x + tile, y, z}, {x + tile, y + tile, z}, {x, y + tile, z}};
      polygon(cr, cam, width, height, pts);
      const Rgb c = (i + j) % 2 == 0 ? light : dark;
      cairo_set_source_rgb(cr, c.r, c.g, c.b);
      cairo_fill(cr);
    }
}

FrameOverlay text_overlay(const std::string& text) {
  FrameOverlay o;
  if (!text.empty()) o.lines.push_back(text);
  return o;
}

Surface render(const TrajectoryFile& t, int frame, const FrameCamera& cam, int width, int height,
               const FrameOverlay& overlay) {
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cairo: cannot create an image");
  Context cr(cairo_create(s.get()));
  draw_frame(cr.get(), t, frame, cam, width, height, overlay);
  cairo_surface_flush(s.get());
  return s;
}

// The camera of the given orientation showing every voxel of frames [0, frames) with a margin.
FrameCamera fit_frames(const TrajectoryFile& t, int width, int height, double azimuth, double elevation,
                       std::size_t frames) {
  FrameCamera cam;
  cam.azimuth = azimuth;
  cam.elevation = elevation;
  const Basis b = basis(cam);
  double umin = std::numeric_limits<double>::max(), umax = -umin, vmin = umin, vmax = -umin;
  for (std::size_t k = 0; k < frames; ++k)
    for (std::size_t i = 0; i < t.voxels.size(); ++i) {
      const double* p = &t.frames[k].p[3 * i];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
      const double u = dot(p, b.right), v = dot(p, b.up);
      umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    }
  if (umin > umax) umin = vmin = -t.voxel_size, umax = vmax = t.voxel_size;
  const double pad = 1.5 * t.voxel_size;  // a cube reaches beyond its centre
  umin -= pad, umax += pad, vmin -= pad, vmax += pad;
  cam.scale = std::min(0.85 * width / (umax - umin), 0.85 * height / (vmax - vmin));
  const double mu = 0.5 * (umin + umax), mv = 0.5 * (vmin + vmax);
  for (int a = 0; a < 3; ++a) cam.look_at[a] = mu * b.right[a] + mv * b.up[a];
  return cam;
}

// One line of text on a light backing (readable over the floor and the voxels); `x`, `y` its
// baseline's start.
void backed_text(cairo_t* cr, const std::string& text, double x, double y, double size) {
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.75);
  cairo_rectangle(cr, x - 0.3 * size, y - 1.15 * size, ext.x_advance + 0.6 * size, 1.5 * size);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

// The key: one swatch in the drawn colour and the name per material, stacked up from the bottom left.
void draw_key(cairo_t* cr, const TrajectoryFile& t, int width, int height, double size) {
  const std::vector<std::pair<std::string, Rgb>> key = material_key(t);
  const double x = 0.02 * width, line = 1.5 * size;
  double y = height - 0.02 * width - line * static_cast<double>(key.size() - 1);
  for (const auto& [name, colour] : key) {
    backed_text(cr, "     " + name, x, y, size);
    cairo_rectangle(cr, x, y - 0.85 * size, 0.9 * size, 0.9 * size);
    cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, colour.r * 0.35, colour.g * 0.35, colour.b * 0.35);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    y += line;
  }
}

}  // namespace

void FrameCamera::project(const double p[3], int width, int height, double& u, double& v, double& depth) const {
  const Basis b = basis(*this);
  const double d[3] = {p[0] - look_at[0], p[1] - look_at[1], p[2] - look_at[2]};
  u = 0.5 * width + scale * dot(d, b.right);
  v = 0.5 * height - scale * dot(d, b.up);
  depth = dot(d, b.toward);
}

FrameCamera fit_camera(const TrajectoryFile& t, int width, int height, double azimuth, double elevation) {
  return fit_frames(t, width, height, azimuth, elevation, 1);
}

FrameCamera fit_path_camera(const TrajectoryFile& t, int width, int height, double azimuth, double elevation) {
  return fit_frames(t, width, height, azimuth, elevation, t.frames.size());
}

std::vector<std::pair<std::string, Rgb>> material_key(const TrajectoryFile& t) {
  std::vector<bool> used(t.palette.size(), false);
  for (const TrajectoryVoxel& v : t.voxels) used[static_cast<std::size_t>(v.material)] = true;
  std::vector<std::pair<std::string, Rgb>> key;
  for (std::size_t m = 0; m < t.palette.size(); ++m)
    if (used[m]) key.emplace_back(t.palette[m].box ? "box" : t.palette[m].name, voxel_colour(t, static_cast<int>(m)));
  return key;
}

FrameCamera follow_camera(const FrameCamera& start, const TrajectoryFile& t, int frame) {
  FrameCamera cam = start;
  const std::array<double, 3> c0 = robot_centroid(t, 0), c = robot_centroid(t, frame);
  cam.look_at[0] += c[0] - c0[0];
  cam.look_at[1] += c[1] - c0[1];
  return cam;
}

double face_shade(const double n[3]) {
  // A light from above, and from the front right for the vertical faces.
  const double side = n[0] * 0.8660254037844386 - n[1] * 0.5;
  return std::clamp(0.62 + 0.38 * n[2] + 0.2 * side, 0.15, 1.0);
}

void draw_frame(cairo_t* cr, const TrajectoryFile& t, int frame, const FrameCamera& cam, int width, int height,
                const FrameOverlay& overlay) {
  if (frame < 0 || frame >= static_cast<int>(t.frames.size()))
    throw std::out_of_range(t.source + ": no frame " + std::to_string(frame));
  const TrajectoryFrame& f = t.frames[static_cast<std::size_t>(frame)];
  const Rgb sky = drawn_as_water(t.env, t.fluid_density) ? Rgb{0.84, 0.91, 0.96} : Rgb{0.97, 0.97, 0.97};
  cairo_set_source_rgb(cr, sky.r, sky.g, sky.b);
  cairo_paint(cr);
  draw_floor(cr, t, cam, width, height);

  const Basis b = basis(cam);
  std::vector<std::size_t> order;
  std::vector<double> depth(t.voxels.size(), 0.0);
  for (std::size_t i = 0; i < t.voxels.size(); ++i) {
    const double* p = &f.p[3 * i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
    depth[i] = dot(p, b.toward);
    order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return depth[a] < depth[c]; });

  const double h = 0.5 * t.voxel_size;
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_width(cr, std::clamp(cam.scale * t.voxel_size * 0.04, 0.3, 1.2));
  for (std::size_t i : order) {
    const double* p = &f.p[3 * i];
    double a[3][3];
    axes(&f.q[4 * i], a);
    const Rgb colour = voxel_colour(t, t.voxels[i].material);
    for (int axis = 0; axis < 3; ++axis)
      for (int sign = -1; sign <= 1; sign += 2) {
        const double n[3] = {sign * a[axis][0], sign * a[axis][1], sign * a[axis][2]};
        if (dot(n, b.toward) <= 1e-9) continue;  // turned away: hidden behind the cube's other faces
        const double* e1 = a[(axis + 1) % 3];
        const double* e2 = a[(axis + 2) % 3];
        double pts[4][3];
        const int corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (int k = 0; k < 4; ++k)
          for (int c = 0; c < 3; ++c) pts[k][c] = p[c] + h * (n[c] + corner[k][0] * e1[c] + corner[k][1] * e2[c]);
        polygon(cr, cam, width, height, pts);
        const double shade = face_shade(n);
        cairo_set_source_rgb(cr, colour.r * shade, colour.g * shade, colour.b * shade);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, colour.r * 0.35, colour.g * 0.35, colour.b * 0.35);
        cairo_stroke(cr);
      }
  }

  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double size = std::max(10.0, height / 28.0), x = 0.02 * width;
  cairo_set_font_size(cr, size);
  for (std::size_t k = 0; k < overlay.lines.size(); ++k)
    backed_text(cr, overlay.lines[k], x, 0.02 * width + size + 1.5 * size * static_cast<double>(k), size);
  if (overlay.material_key) draw_key(cr, t, width, height, size);
}

void write_frame_png(const TrajectoryFile& t, int frame, const FrameCamera& cam, int width, int height,
                     const std::string& text, const std::string& path) {
  Surface s = render(t, frame, cam, width, height, text_overlay(text));
  write_png(s.get(), path);
}

std::string frame_rgb(const TrajectoryFile& t, int frame, const FrameCamera& cam, int width, int height,
                      const std::string& text) {
  return frame_rgb(t, frame, cam, width, height, text_overlay(text));
}

std::string frame_rgb(const TrajectoryFile& t, int frame, const FrameCamera& cam, int width, int height,
                      const FrameOverlay& overlay) {
  Surface s = render(t, frame, cam, width, height, overlay);
  const int stride = cairo_image_surface_get_stride(s.get());
  const unsigned char* data = cairo_image_surface_get_data(s.get());
  std::string out(static_cast<std::size_t>(width) * height * 3, '\0');
  std::size_t k = 0;
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < width; ++x) {
      const std::uint32_t px = row[x];  // 0x00RRGGBB in native byte order
      out[k++] = static_cast<char>((px >> 16) & 0xff);
      out[k++] = static_cast<char>((px >> 8) & 0xff);
      out[k++] = static_cast<char>(px & 0xff);
    }
  }
  return out;
}

std::string frame_label(const TrajectoryFile& t, int frame) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s, t = %.3f s", t.env.c_str(), t.frames[static_cast<std::size_t>(frame)].t);
  return buf;
}

}  // namespace evovox::report
