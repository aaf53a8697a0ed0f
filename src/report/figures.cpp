#include "report/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "report/colours.h"
#include "io/atomic_file.h"
#include "report/gnuplot.h"
#include "report/statistics.h"

namespace evovox::report {

namespace fs = std::filesystem;

namespace {

// The series of value(row) per generation over the runs of `condition` in `env`, up to the last
// generation every one of those runs has reached: past it the mean would be over fewer runs and
// jump where a run stops, which reads as a change in the robots.
Series curve(std::string title, std::string colour, const Results& results, const std::string& condition,
             const std::string& env, const Value& value) {
  Series s{std::move(title), std::move(colour), {}, {}};
  std::map<int, std::vector<double>> by_gen;
  int shortest = std::numeric_limits<int>::max(), longest = -1;
  for (const RunData& run : results.runs) {
    const int e = run.env_index(env);
    if (run.condition != condition || e < 0 || run.rows.empty()) continue;
    shortest = std::min(shortest, run.rows.back().generation);
    longest = std::max(longest, run.rows.back().generation);
    for (const GenerationRow& row : run.rows) {
      const double v = value(row.env[e]);
      if (std::isfinite(v)) by_gen[row.generation].push_back(v);
    }
  }
  for (const auto& [g, values] : by_gen)
    if (g <= shortest) s.points.push_back(band_of(g, values));
  if (longest > shortest) s.cut = {shortest, longest};
  return s;
}

std::vector<std::string> conditions_with(const Results& results, const std::string& env) {
  std::vector<std::string> out;
  for (const std::string& c : results.conditions)
    for (const RunData& run : results.runs)
      if (run.condition == c && run.env_index(env) >= 0) {
        out.push_back(c);
        break;
      }
  return out;
}

std::string quoted(const std::string& s) { return gnuplot_quoted(s); }
std::string num(double v) { return gnuplot_number(v); }

// Fig. 7 as the paper draws it: per environment, the final share of muscle voxels per condition.
Figure final_share_figure(const Results& results) {
  Figure f;
  f.name = "muscle_share_final";
  f.title = "Share of muscle voxels in the final best robot (mean over runs)";
  f.paper = "Fig. 7";
  f.xlabel = "condition";
  f.ylabel = "muscle voxels (%)";
  f.bars = true;
  f.y_min = 0;
  f.y_max = 100;
  for (const std::string& env : results.environments()) {
    Panel p;
    p.title = "environment: " + env;
    for (const std::string& c : conditions_with(results, env)) {
      const Band b = final_band(results, c, env, muscle_share);
      p.series.push_back(
          {c, name_colour(c, results.conditions), b.runs > 0 ? std::vector<Band>{b} : std::vector<Band>{}, {}});
    }
    f.panels.push_back(p);
  }
  return f;
}

// The plot commands of a panel's series: per generation, every band first, then the lines over
// them in the styles of line_style.
std::vector<std::string> line_parts(const std::string& dat, const Panel& p, int& index) {
  std::vector<std::string> bands, lines;
  const int n = static_cast<int>(p.series.size());
  for (int k = 0; k < n; ++k) {
    const Series& s = p.series[k];
    const std::string block = dat + " index " + std::to_string(index++);
    if (s.points.empty()) continue;
    const std::string colour = quoted(s.colour);
    const LineStyle style = line_style(k, n);
    bands.push_back(block + " using 1:7:8 with filledcurves fillcolor rgb " + colour +
                    " fillstyle transparent solid 0.2 noborder notitle");
    lines.push_back(block + " using 1:2 with linespoints pointtype " + std::to_string(style.point) +
                    " pointsize 0.6 linewidth " + num(style.width) + " dashtype " + std::to_string(style.dash) +
                    " linecolor rgb " + colour + " title " + quoted(s.title));
  }
  bands.insert(bands.end(), lines.begin(), lines.end());
  return bands;
}

// The series of a bar chart's panel that have a value: one bar each, at 1, 2, ...
std::vector<const Series*> bar_series(const Panel& p) {
  std::vector<const Series*> out;
  for (const Series& s : p.series)
    if (!s.points.empty()) out.push_back(&s);
  return out;
}

// The plot commands of a bar chart's panel: a bar per series with a value (none drawn for a
// condition without one) and a line over its band, no marker.
std::vector<std::string> bar_parts(const std::string& dat, const Panel& p, int& index) {
  std::vector<std::string> parts;
  int at = 0;
  for (const Series& s : p.series) {
    const std::string block = dat + " index " + std::to_string(index++);
    if (s.points.empty()) continue;
    const std::string x = "(" + std::to_string(++at) + ")";
    parts.push_back(block + " using " + x + ":2 with boxes fillcolor rgb " + quoted(s.colour) + " notitle");
    // A plain line (gnuplot's error bars leave a white gap at the mean).
    parts.push_back(block + " using " + x +
                    ":7:(0):($8-$7) with vectors nohead linewidth 1.5 linecolor rgb \"#000000\" notitle");
  }
  return parts;
}

// A panel's x axis as a bar chart: its conditions with a value as tics.
std::string bar_axis(const Panel& p) {
  const std::vector<const Series*> series = bar_series(p);
  std::ostringstream out;
  out << "set xtics (";
  for (std::size_t i = 0; i < series.size(); ++i) out << (i ? ", " : "") << quoted(series[i]->title) << ' ' << i + 1;
  out << ")\nset xrange [0.4:" << series.size() + 0.6 << "]\n";
  return out.str();
}

std::string range_end(double v) { return std::isfinite(v) ? num(v) : "*"; }

// The y range of figure_axes, or autoscale.
std::string y_axis(const Axes& axes) {
  if (std::isnan(axes.y_lo) && std::isnan(axes.y_hi)) return "set autoscale y\n";
  return "set yrange [" + range_end(axes.y_lo) + ":" + range_end(axes.y_hi) + "]\n";
}

// The lowest and highest mean or band end of a figure's points; NaN without points.
std::pair<double, double> data_extent(const Figure& f) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const Panel& p : f.panels)
    for (const Series& s : p.series)
      for (const Band& b : s.points)
        for (double v : {b.mean, b.lo, b.hi})
          if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  return lo <= hi ? std::pair{lo, hi} : std::pair{std::nan(""), std::nan("")};
}

// Ticks every 1, 2 or 5 times a power of ten generations, at most 10 steps up to `last`.
int generation_step(int last) {
  int scale = 1;
  for (; scale < 100000000; scale *= 10)
    for (int m : {1, 2, 5})
      if (last <= 10 * m * scale) return m * scale;
  return scale;
}

int last_generation(const Figure& f) {
  int last = 0;
  for (const Panel& p : f.panels)
    for (const Series& s : p.series)
      for (const Band& b : s.points) last = std::max(last, b.generation);
  return last;
}

}  // namespace

Band band_of(int generation, const std::vector<double>& values) {
  const MeanInterval ci = mean_interval(values);
  Band b;
  b.generation = generation;
  b.runs = ci.n;
  b.mean = ci.mean;
  double sq = 0.0;
  for (double v : values) sq += (v - b.mean) * (v - b.mean);
  b.sd = b.runs > 1 ? std::sqrt(sq / (b.runs - 1)) : 0.0;
  b.min = *std::min_element(values.begin(), values.end());
  b.max = *std::max_element(values.begin(), values.end());
  b.interval = b.runs >= kMinRunsForInterval;
  b.lo = b.interval ? ci.lo : b.min;
  b.hi = b.interval ? ci.hi : b.max;
  return b;
}

LineStyle line_style(int k, int n) {
  static const int kPoints[] = {7, 5, 9, 13, 11};
  return {1.5 + 1.5 * (n - 1 - k), k % 5 + 1, kPoints[k % 5]};
}

Axes figure_axes(const Figure& f) {
  Axes a;
  a.x_step = generation_step(last_generation(f));
  a.y_lo = f.y_min;
  a.y_hi = f.y_max;
  const auto [lo, hi] = data_extent(f);
  const double size = std::max(std::abs(lo), std::abs(hi));
  if (!std::isnan(f.y_max) || std::isnan(lo) || hi - lo > 0.01 * size) return a;
  // Nearly constant: from 0 to 1.5 times the value (0 to 1 for 0), or from the fixed lower end.
  a.y_lo = std::isnan(f.y_min) ? (size == 0 ? 0.0 : std::min(0.0, 1.5 * lo)) : f.y_min;
  a.y_hi = size == 0 ? 1.0 : std::max(0.0, 1.5 * hi);
  return a;
}

namespace {

// What the bands (or error bars) are: the confidence interval, the runs' range, or which where.
std::string interval_note(const Figure& figure) {
  bool interval = false, range = false;
  for (const Panel& p : figure.panels)
    for (const Series& s : p.series)
      for (const Band& b : s.points) (b.interval ? interval : range) = true;
  const std::string what = figure.bars ? "Bars: the mean over the runs of each condition with a value in the "
                                         "environment; lines on the bars"
                                       : "Bands";
  const std::string ci = "the 95 % confidence interval of the mean (Student t)";
  const std::string few = "the range (min–max) of the runs";
  if (interval && range)
    return what + ": " + ci + " where " + std::to_string(kMinRunsForInterval) + " or more runs have a value, else " +
           few + ".";
  if (range)
    return what + ": " + few + " (fewer than " + std::to_string(kMinRunsForInterval) +
           " runs: no confidence interval).";
  return interval ? what + ": " + ci + " over the runs." : "";
}

// Where curves end before their longest run: "Curves end at generation 8, the last all of their
// runs reached (the longest reached 9)." ("" when all runs of every curve end together).
std::string cut_note(const Figure& figure) {
  int first = std::numeric_limits<int>::max(), last = -1, longest = -1;
  for (const Panel& p : figure.panels)
    for (const Series& s : p.series)
      if (s.cut.at >= 0) {
        first = std::min(first, s.cut.at);
        last = std::max(last, s.cut.at);
        longest = std::max(longest, s.cut.longest);
      }
  if (longest < 0) return "";
  const std::string at = first == last ? "generation " + std::to_string(first)
                                       : "generations " + std::to_string(first) + "–" + std::to_string(last);
  return "Curves end at " + at + ", the last all of their runs reached (the longest reached " +
         std::to_string(longest) + ").";
}

}  // namespace

std::string band_note(const Figure& figure) {
  const std::string a = interval_note(figure), b = cut_note(figure);
  return a.empty() || b.empty() ? a + b : a + " " + b;
}

double muscle_share(const EnvGeneration& g) {
  return g.counts[0] > 0 ? 100.0 * muscle(g.counts) / g.counts[0] : std::nan("");
}

Band final_band(const Results& results, const std::string& condition, const std::string& env, const Value& value) {
  std::vector<double> values;
  int generation = 0;
  for (const RunData& run : results.runs) {
    const int e = run.env_index(env);
    if (run.condition != condition || e < 0 || run.rows.empty()) continue;
    const double v = value(run.rows.back().env[e]);
    if (!std::isfinite(v)) continue;
    values.push_back(v);
    generation = std::max(generation, run.rows.back().generation);
  }
  return values.empty() ? Band{} : band_of(generation, values);
}

int Figure::width() const { return std::max(800, 420 * static_cast<int>(panels.size())); }
int Figure::height() const { return 480; }

std::vector<Figure> build_figures(const Results& results) {
  std::vector<Figure> figures;
  const std::vector<std::string> envs = results.environments();
  for (const std::string& env : envs) {
    Figure f;
    f.name = "fitness_" + env;
    f.title = "Best fitness per generation, " + env + " (mean over runs)";
    f.paper = "Fig. 4";
    f.xlabel = "generation";
    f.ylabel = "best fitness";
    Panel p;
    for (const std::string& c : conditions_with(results, env))
      p.series.push_back(
          curve(c, name_colour(c, results.conditions), results, c, env, [](const EnvGeneration& g) { return g.best; }));
    f.panels.push_back(p);
    if (!p.series.empty()) figures.push_back(f);
  }
  for (const std::string& env : envs) {
    Figure f;
    f.name = "voxels_" + env;
    f.title = "Voxels of the best robot, " + env + " (mean over runs)";
    f.paper = env == "water" ? "Fig. 6" : env == "ground" ? "Fig. 5" : "Figs. 5-6";
    f.y_min = 0;  // counts
    f.xlabel = "generation";
    f.ylabel = "voxels";
    for (const std::string& c : conditions_with(results, env)) {
      Panel p;
      p.title = "condition: " + c;
      p.series.push_back(
          curve("total", "#000000", results, c, env, [](const EnvGeneration& g) { return g.counts[0]; }));
      p.series.push_back(
          curve("muscle", "#d62728", results, c, env, [](const EnvGeneration& g) { return muscle(g.counts); }));
      p.series.push_back(
          curve("passive", "#1f77b4", results, c, env, [](const EnvGeneration& g) { return passive(g.counts); }));
      f.panels.push_back(p);
    }
    if (!f.panels.empty()) figures.push_back(f);
  }
  Figure share;
  share.name = "muscle_share";
  share.title = "Share of muscle voxels in the best robot (mean over runs)";
  share.paper = "Fig. 7";
  share.y_min = 0;
  share.y_max = 100;
  share.xlabel = "generation";
  share.ylabel = "muscle voxels (%)";
  for (const std::string& env : envs) {
    Panel p;
    p.title = "environment: " + env;
    for (const std::string& c : conditions_with(results, env))
      p.series.push_back(curve(c, name_colour(c, results.conditions), results, c, env, muscle_share));
    share.panels.push_back(p);
  }
  if (!share.panels.empty()) {
    figures.push_back(share);
    figures.push_back(final_share_figure(results));
  }
  return figures;
}

std::string dat_text(const Figure& figure) {
  std::ostringstream out;
  out << "# " << figure.title << "\n";
  bool first = true;
  for (const Panel& p : figure.panels)
    for (const Series& s : p.series) {
      if (!first) out << "\n\n";
      first = false;
      out << "# panel: " << p.title << "; series: " << s.title << "\n";
      out << "# generation mean sd min max runs band_lo band_hi\n";
      for (const Band& b : s.points)
        out << b.generation << ' ' << num(b.mean) << ' ' << num(b.sd) << ' ' << num(b.min) << ' ' << num(b.max) << ' '
            << b.runs << ' ' << num(b.lo) << ' ' << num(b.hi) << "\n";
    }
  return out.str();
}

std::string gnuplot_script(const Figure& figure) {
  std::ostringstream body;
  const std::string dat = quoted(figure.name + ".dat");
  const bool multi = figure.panels.size() > 1;
  const Axes axes = figure_axes(figure);
  if (multi) body << "set multiplot layout 1," << figure.panels.size() << " title " << quoted(figure.title) << "\n";
  int index = 0;
  for (const Panel& p : figure.panels) {
    // Each panel sets its axes: an empty one's "no data" resets them (gnuplot_plot).
    body << "set title " << quoted(multi ? p.title : figure.title) << "\n" << y_axis(axes);
    body << (figure.bars ? bar_axis(p) : "set xtics " + std::to_string(axes.x_step) + "\nset autoscale x\n");
    body << gnuplot_plot(figure.bars ? bar_parts(dat, p, index) : line_parts(dat, p, index));
  }
  if (multi) body << "unset multiplot\n";

  std::ostringstream script;
  script << "# gnuplot script written by evovox report; reads " << figure.name << ".dat\n"
         << "set datafile missing \"NaN\"\n"
         << "set key below horizontal\nset bmargin 6\nset grid\n"  // the margin keeps the key off the x label
         << "set xlabel " << quoted(figure.xlabel) << "\nset ylabel " << quoted(figure.ylabel) << "\n";
  if (figure.bars) script << "set boxwidth 0.6\nset style fill solid 0.6 border rgb \"#000000\"\nset key off\n";
  script << gnuplot_outputs(figure.name, figure.width(), figure.height(), body.str());
  return script.str();
}

void draw_figure(const Figure& figure, const std::string& dir) {
  draw_gnuplot(dir, figure.name, dat_text(figure), gnuplot_script(figure));
}

}  // namespace evovox::report
