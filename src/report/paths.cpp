#include "report/paths.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "io/atomic_file.h"
#include "report/gnuplot.h"

namespace evovox::report {

namespace fs = std::filesystem;

namespace {

// Weighted centre of the voxels of `part` per frame, in voxel lengths; frames with a non-finite
// position are left out (a diverged run ends with its last finite frame anyway).
Path centre_path(const TrajectoryFile& t, int part, const std::vector<double>& density) {
  Path out;
  for (const TrajectoryFrame& f : t.frames) {
    double sx = 0.0, sy = 0.0, w = 0.0;
    for (std::size_t i = 0; i < t.voxels.size(); ++i) {
      if (t.voxels[i].part != part) continue;
      const std::size_t m = static_cast<std::size_t>(t.voxels[i].material);
      const double weight = m < density.size() ? density[m] : 1.0;
      sx += weight * f.p[3 * i];
      sy += weight * f.p[3 * i + 1];
      w += weight;
    }
    if (w > 0 && std::isfinite(sx) && std::isfinite(sy))
      out.push_back({f.t, sx / w / t.voxel_size, sy / w / t.voxel_size});
  }
  return out;
}

std::string box_colour(int k) {
  static const char* kColours[] = {"#c89600", "#d62728", "#2ca02c", "#9467bd", "#17becf", "#8c564b"};
  return kColours[k % 6];
}

std::string short_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void write_block(std::ostringstream& out, const std::string& header, const Path& path) {
  out << "# " << header << "\n# t x y\n";
  for (const PathPoint& p : path)
    out << gnuplot_number(p.t) << ' ' << gnuplot_number(p.x) << ' ' << gnuplot_number(p.y) << "\n";
  if (path.empty()) out << "NaN NaN NaN\n";  // gnuplot needs a non-empty block to keep the indices
  out << "\n\n";
}

// 1, 2 or 5 times a power of ten: the least step with at most `ticks` steps over `span`.
double nice_step(double span, int ticks) {
  double scale = std::pow(10.0, std::floor(std::log10(span / ticks)));
  for (;; scale *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (span / (m * scale) <= ticks) return m * scale;
}

// The extent of every path point and target square of a panel (not the numbers).
std::array<double, 4> points_extent(const PathPanel& p) {
  std::array<double, 4> e = {HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
  const auto add = [&](double x, double y) {
    e = {std::min(e[0], x), std::max(e[1], x), std::min(e[2], y), std::max(e[3], y)};
  };
  for (const PathPoint& q : p.robot) add(q.x, q.y);
  for (const Path& box : p.boxes)
    for (const PathPoint& q : box) add(q.x, q.y);
  for (const TargetMark& m : p.targets) add(m.x, m.y);
  return e;
}

std::array<double, 4> with_labels(std::array<double, 4> e, const PathPanel& p) {
  for (const TargetMark& m : p.targets) {
    const Box2 b = target_label_box(m, p.axes.px_per_voxel);
    e = {std::min(e[0], b.x0), std::max(e[1], b.x1), std::min(e[2], b.y0), std::max(e[3], b.y1)};
  }
  return e;
}

std::array<double, 4> union_extent(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return {std::min(a[0], b[0]), std::max(a[1], b[1]), std::min(a[2], b[2]), std::max(a[3], b[3])};
}

// The plot commands of the schedule's marks: a square at each box's start, its number beside it
// on a thin leader line (the schedule is in the caption).
void target_parts(const std::string& block, std::vector<std::string>& parts) {
  parts.push_back(block +
                  " using 1:2:5:5 with boxxyerror linewidth 1.5 linecolor rgb \"#555555\" "
                  "title \"targets\"");
  parts.push_back(block +
                  " using 1:2:($3-$1):($4-$2) with vectors nohead linewidth 0.5 linecolor rgb \"#888888\" notitle");
  parts.push_back(block + " using 3:4:6 with labels font \"sans,10\" notitle");
}

}  // namespace

Path robot_path(const TrajectoryFile& trajectory, const std::vector<double>& density) {
  return centre_path(trajectory, -1, density);
}

Path box_path(const TrajectoryFile& trajectory, int box) { return centre_path(trajectory, box, {}); }

PathPanel path_panel(const std::string& title, const TrajectoryFile& trajectory, const std::vector<double>& density,
                     bool mark_targets) {
  PathPanel panel;
  panel.title = title;
  panel.robot = robot_path(trajectory, density);
  int boxes = 0;
  for (const TrajectoryVoxel& v : trajectory.voxels) boxes = std::max(boxes, v.part + 1);
  for (int k = 0; k < boxes; ++k) panel.boxes.push_back(box_path(trajectory, k));
  if (mark_targets) {
    int order = 0;
    for (const TrajectoryTarget& e : trajectory.targets) {
      if (e.box < 0 || e.box >= boxes || panel.boxes[e.box].empty()) continue;
      const PathPoint& start = panel.boxes[e.box].front();
      const std::string number = std::to_string(++order);
      panel.targets.push_back({start.x, start.y, number,
                               number + ": box " + std::to_string(e.box) + " from " + short_number(e.t_start) + " s"});
    }
  }
  return panel;
}

PathAxes path_axes(const std::array<double, 4>& e, int width, int height) {
  const bool any = e[0] <= e[1] && e[2] <= e[3];
  const double cx = any ? 0.5 * (e[0] + e[1]) : 0.0, cy = any ? 0.5 * (e[2] + e[3]) : 0.0;
  double sx = std::max(any ? 1.16 * (e[1] - e[0]) : 0.0, kMinPathSpan);
  double sy = std::max(any ? 1.16 * (e[3] - e[2]) : 0.0, kMinPathSpan);
  sx = std::max(sx, sy / kMaxPathAspect);
  sy = std::max(sy, sx / kMaxPathAspect);
  PathAxes a;
  a.x0 = cx - sx / 2, a.x1 = cx + sx / 2, a.y0 = cy - sy / 2, a.y1 = cy + sy / 2;
  a.x_step = nice_step(sx, 5);
  a.y_step = nice_step(sy, 5);
  // The plot area is the panel less its margins (axis labels, title, key): at most these pixels.
  a.px_per_voxel = std::max(1e-6, std::min((width - 130.0) / sx, (height - 170.0) / sy));
  return a;
}

Box2 target_square(const TargetMark& m, double px_per_voxel) {
  const double h = 0.5 * kTargetSquarePx / px_per_voxel;
  return {m.x - h, m.x + h, m.y - h, m.y + h};
}

Box2 target_label_box(const TargetMark& m, double px_per_voxel) {
  const double w = 0.5 * (9.0 * static_cast<double>(m.number.size()) + 6.0) / px_per_voxel, h = 9.0 / px_per_voxel;
  return {m.label_x - w, m.label_x + w, m.label_y - h, m.label_y + h};
}

void place_target_labels(std::vector<TargetMark>& marks, double px_per_voxel) {
  double cx = 0.0, cy = 0.0;
  for (const TargetMark& m : marks) {
    cx += m.x / static_cast<double>(marks.size());
    cy += m.y / static_cast<double>(marks.size());
  }
  std::vector<Box2> taken;
  for (const TargetMark& m : marks) taken.push_back(target_square(m, px_per_voxel));
  const double ring = 20.0 / px_per_voxel;  // a text box's height and a gap
  for (TargetMark& m : marks) {
    const double len = std::hypot(m.x - cx, m.y - cy);
    const double out = len > 1e-9 ? std::atan2(m.y - cy, m.x - cx) : std::acos(0.0);
    bool placed = false;
    for (int r = 1; !placed; ++r)
      for (int k = 0; k < 16 && !placed; ++k) {
        // Outwards first, then alternately either side of it.
        const double angle = out + (k % 2 ? 1 : -1) * ((k + 1) / 2) * (std::acos(-1.0) / 8);
        m.label_x = m.x + r * ring * std::cos(angle);
        m.label_y = m.y + r * ring * std::sin(angle);
        const Box2 box = target_label_box(m, px_per_voxel);
        placed = std::none_of(taken.begin(), taken.end(), [&](const Box2& b) { return b.overlaps(box); });
        if (placed) taken.push_back(box);
      }
  }
}

void lay_out_path_figure(PathFigure& f) {
  const int w = f.width() / std::max<int>(1, static_cast<int>(f.panels.size())), h = f.height();
  std::array<double, 4> shared = {HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
  for (const PathPanel& p : f.panels) shared = union_extent(shared, points_extent(p));
  for (PathPanel& p : f.panels) {
    const std::array<double, 4> points = f.shared_axes ? shared : points_extent(p);
    p.axes = path_axes(points, w, h);
    // The numbers' boxes grow the axes, which shrinks the scale: place again at the smaller scale
    // until the scale they were placed at is no larger than the one they are drawn at.
    for (int pass = 0; pass < 8 && !p.targets.empty(); ++pass) {
      const double scale = p.axes.px_per_voxel;
      place_target_labels(p.targets, scale);
      p.axes = path_axes(with_labels(points, p), w, h);
      if (p.axes.px_per_voxel >= scale) {
        p.axes.px_per_voxel = scale;
        break;
      }
    }
  }
}

int PathFigure::width() const { return std::max(800, 420 * static_cast<int>(panels.size())); }
int PathFigure::height() const { return 480; }

std::string path_dat_text(const PathFigure& figure) {
  std::ostringstream out;
  out << "# " << figure.title << "\n# x, y: voxel lengths from the design-space centre column (task frame); t: s\n";
  for (const PathPanel& p : figure.panels) {
    write_block(out, "panel: " + p.title + "; series: robot (centre of mass)", p.robot);
    for (std::size_t k = 0; k < p.boxes.size(); ++k)
      write_block(out, "panel: " + p.title + "; series: box " + std::to_string(k) + " (centre)", p.boxes[k]);
    if (!p.targets.empty()) {
      out << "# panel: " << p.title << "; series: targets\n# x y label_x label_y half_square number label\n";
      for (const TargetMark& m : p.targets)
        out << gnuplot_number(m.x) << ' ' << gnuplot_number(m.y) << ' ' << gnuplot_number(m.label_x) << ' '
            << gnuplot_number(m.label_y) << ' ' << gnuplot_number(0.5 * kTargetSquarePx / p.axes.px_per_voxel) << ' '
            << gnuplot_quoted(m.number) << ' ' << gnuplot_quoted(m.label) << "\n";
      out << "\n\n";
    }
  }
  return out.str();
}

std::string path_gnuplot_script(const PathFigure& figure) {
  const std::string dat = gnuplot_quoted(figure.name + ".dat");
  const bool multi = figure.panels.size() > 1;
  std::ostringstream body;
  if (multi)
    body << "set multiplot layout 1," << figure.panels.size() << " title " << gnuplot_quoted(figure.title) << "\n";
  int index = 0;
  for (const PathPanel& p : figure.panels) {
    body << "set title " << gnuplot_quoted(multi ? p.title : figure.title + (p.title.empty() ? "" : ": " + p.title))
         << "\n";
    std::vector<std::string> parts;
    const auto path = [&](const Path& path, const std::string& colour, const std::string& title) {
      const std::string i = " index " + std::to_string(index++);
      if (path.empty()) return;
      const std::string last = std::to_string(path.size() - 1);
      parts.push_back(dat + i + " using 2:3 with lines linewidth 2 linecolor rgb " + gnuplot_quoted(colour) +
                      " title " + gnuplot_quoted(title));
      parts.push_back(dat + i + " every ::0::0 using 2:3 with points pointtype 6 pointsize 1.5 linecolor rgb " +
                      gnuplot_quoted(colour) + " notitle");
      parts.push_back(dat + i + " every ::" + last + "::" + last +
                      " using 2:3 with points pointtype 7 pointsize 1.2 linecolor rgb " + gnuplot_quoted(colour) +
                      " notitle");
    };
    path(p.robot, "#000000", "robot");
    for (std::size_t k = 0; k < p.boxes.size(); ++k)
      path(p.boxes[k], box_colour(static_cast<int>(k)), "box " + std::to_string(k));
    if (!p.targets.empty()) target_parts(dat + " index " + std::to_string(index++), parts);
    const PathAxes& a = p.axes;
    body << "set xrange [" << gnuplot_number(a.x0) << ":" << gnuplot_number(a.x1) << "]\nset yrange ["
         << gnuplot_number(a.y0) << ":" << gnuplot_number(a.y1) << "]\nset xtics " << gnuplot_number(a.x_step)
         << "\nset ytics " << gnuplot_number(a.y_step) << "\n";
    // One key for all panels, at the bottom of the image so that it takes no panel's room.
    if (figure.one_key)
      body << (&p == &figure.panels.front() ? "set key at screen 0.5, screen 0.02 center bottom horizontal\n"
                                            : "unset key\n");
    body << gnuplot_plot(parts);
  }
  if (multi) body << "unset multiplot\n";

  std::ostringstream script;
  script << "# gnuplot script written by evovox report; reads " << figure.name << ".dat\n"
         << "# Top view: open circles are the start, filled ones the end of each path.\n"
         << "set datafile missing \"NaN\"\nset key below horizontal\nset bmargin 7\nset grid\nset size ratio -1\n"
         << "set xlabel \"x (voxels)\"\nset ylabel \"y (voxels)\"\n";
  script << gnuplot_outputs(figure.name, figure.width(), figure.height(), body.str());
  return script.str();
}

void draw_path_figure(PathFigure figure, const std::string& dir) {
  lay_out_path_figure(figure);
  draw_gnuplot(dir, figure.name, path_dat_text(figure), path_gnuplot_script(figure));
}

}  // namespace evovox::report
