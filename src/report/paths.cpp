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

// The extent of every point of a panel, paths and numbers: x min, x max, y min, y max.
std::array<double, 4> panel_extent(const PathPanel& p) {
  std::array<double, 4> e = {HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
  const auto add = [&](double x, double y) {
    e = {std::min(e[0], x), std::max(e[1], x), std::min(e[2], y), std::max(e[3], y)};
  };
  for (const PathPoint& q : p.robot) add(q.x, q.y);
  for (const Path& box : p.boxes)
    for (const PathPoint& q : box) add(q.x, q.y);
  for (const TargetMark& m : p.targets) add(m.label_x, m.label_y);
  return e;
}

// `set Xrange` over kMinPathSpan around the centre for an axis of smaller span, else autoscaled.
std::string axis_range(const std::string& axis, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi - lo < kMinPathSpan)) return "set autoscale " + axis + "\n";
  const double c = 0.5 * (lo + hi);
  return "set " + axis + "range [" + gnuplot_number(c - kMinPathSpan / 2) + ":" + gnuplot_number(c + kMinPathSpan / 2) +
         "]\n";
}

// The plot commands of the schedule's marks: a square at each box's start, its number beside it
// on a thin leader line, and the schedule in the key.
void target_parts(const std::string& block, const std::vector<TargetMark>& marks, std::vector<std::string>& parts) {
  parts.push_back(block + " using 1:2 with points pointtype 4 pointsize 3 linewidth 1.5 linecolor rgb \"#555555\" "
                          "title \"targets, in order:\"");
  parts.push_back(block + " using 1:2:($3-$1):($4-$2) with vectors nohead linewidth 0.5 linecolor rgb \"#888888\" notitle");
  parts.push_back(block + " using 3:4:5 with labels font \"sans,10\" notitle");
  for (const TargetMark& m : marks) parts.push_back("keyentry title " + gnuplot_quoted(m.label));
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
    place_target_labels(panel.targets);
  }
  return panel;
}

void place_target_labels(std::vector<TargetMark>& marks) {
  double cx = 0.0, cy = 0.0;
  for (const TargetMark& m : marks) {
    cx += m.x / static_cast<double>(marks.size());
    cy += m.y / static_cast<double>(marks.size());
  }
  for (std::size_t i = 0; i < marks.size(); ++i) {
    TargetMark& m = marks[i];
    const double len = std::hypot(m.x - cx, m.y - cy);
    const double ux = len > 1e-9 ? (m.x - cx) / len : 0.0, uy = len > 1e-9 ? (m.y - cy) / len : 1.0;
    const auto too_close = [&](double d) {
      for (std::size_t j = 0; j < i; ++j)
        if (std::hypot(marks[j].label_x - (m.x + d * ux), marks[j].label_y - (m.y + d * uy)) < kTargetLabelSeparation)
          return true;
      return false;
    };
    double d = kTargetLabelOffset;
    while (too_close(d)) d += kTargetLabelSeparation / 2;
    m.label_x = m.x + d * ux;
    m.label_y = m.y + d * uy;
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
      out << "# panel: " << p.title << "; series: targets\n# x y label\n";
      for (const TargetMark& m : p.targets)
        out << gnuplot_number(m.x) << ' ' << gnuplot_number(m.y) << ' ' << gnuplot_number(m.label_x) << ' '
            << gnuplot_number(m.label_y) << ' ' << gnuplot_quoted(m.number) << ' ' << gnuplot_quoted(m.label) << "\n";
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
    for (std::size_t k = 0; k < p.boxes.size(); ++k) path(p.boxes[k], box_colour(static_cast<int>(k)), "box " + std::to_string(k));
    if (!p.targets.empty()) target_parts(dat + " index " + std::to_string(index++), p.targets, parts);
    const std::array<double, 4> e = panel_extent(p);
    body << axis_range("x", e[0], e[1]) << axis_range("y", e[2], e[3]) << gnuplot_plot(parts);
  }
  if (multi) body << "unset multiplot\n";

  std::ostringstream script;
  script << "# gnuplot script written by evovox report; reads " << figure.name << ".dat\n"
         << "# Top view: open circles are the start, filled ones the end of each path.\n"
         << "set datafile missing \"NaN\"\nset key below horizontal\nset grid\nset size ratio -1\n"
         << "set offsets graph 0.08, graph 0.08, graph 0.08, graph 0.08\n"
         << "set xlabel \"x (voxels)\"\nset ylabel \"y (voxels)\"\n";
  script << gnuplot_outputs(figure.name, figure.width(), figure.height(), body.str());
  return script.str();
}

void draw_path_figure(const PathFigure& figure, const std::string& dir) {
  draw_gnuplot(dir, figure.name, path_dat_text(figure), path_gnuplot_script(figure));
}

}  // namespace evovox::report
