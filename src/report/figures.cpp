#include "report/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include "experiment/condition.h"
#include "physics/environment.h"
#include "io/atomic_file.h"
#include "report/gnuplot.h"
#include "report/statistics.h"

namespace evovox::report {

namespace fs = std::filesystem;

namespace {

// The paper's conditions in experiment/condition.h's order (ground, water, both), then others.
std::string condition_colour(const std::string& condition) {
  static const char* kPaper[] = {"#a0522d", "#1f77b4", "#2ca02c"};
  static const char* kOthers[] = {"#9467bd", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  const std::vector<std::string> names = experiment::condition_names();
  const auto known = std::find(names.begin(), names.end(), condition);
  if (known != names.end()) return kPaper[known - names.begin()];
  return kOthers[std::hash<std::string>{}(condition) % 5];
}

// Statistics per generation of value(row) over the runs of `condition` in `env`.
std::vector<Band> bands(const Results& results, const std::string& condition, const std::string& env,
                        const Value& value) {
  std::map<int, std::vector<double>> by_gen;
  for (const RunData& run : results.runs) {
    if (run.condition != condition) continue;
    const int e = run.env_index(env);
    if (e < 0) continue;
    for (const GenerationRow& row : run.rows) {
      const double v = value(row.env[e]);
      if (std::isfinite(v)) by_gen[row.generation].push_back(v);
    }
  }
  std::vector<Band> out;
  for (const auto& [g, values] : by_gen) out.push_back(band_of(g, values));
  return out;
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
  f.categories = results.conditions;  // each has a run; a bar's place is the same in every panel
  for (const std::string& env : results.environments()) {
    Panel p;
    p.title = "environment: " + env;
    for (const std::string& c : conditions_with(results, env)) {
      const Band b = final_band(results, c, env, muscle_share);
      p.series.push_back({c, condition_colour(c), b.runs > 0 ? std::vector<Band>{b} : std::vector<Band>{}});
    }
    f.panels.push_back(p);
  }
  return f;
}

// The plot commands of a panel's series: per generation, a line and its min-max band.
std::vector<std::string> line_parts(const std::string& dat, const Panel& p, int& index) {
  std::vector<std::string> parts;
  for (const Series& s : p.series) {
    const std::string block = dat + " index " + std::to_string(index++);
    if (s.points.empty()) continue;
    const std::string colour = quoted(s.colour);
    parts.push_back(block + " using 1:7:8 with filledcurves fillcolor rgb " + colour +
                    " fillstyle transparent solid 0.2 noborder notitle");
    parts.push_back(block + " using 1:2 with linespoints pointtype 7 pointsize 0.4 linewidth 2 linecolor rgb " +
                    colour + " title " + quoted(s.title));
  }
  return parts;
}

// The plot commands of a bar chart's panel: a bar per series at its category, a min-max error bar.
std::vector<std::string> bar_parts(const std::string& dat, const Figure& f, const Panel& p, int& index) {
  std::vector<std::string> parts;
  for (const Series& s : p.series) {
    const std::string block = dat + " index " + std::to_string(index++);
    if (s.points.empty()) continue;
    const auto at = std::find(f.categories.begin(), f.categories.end(), s.title) - f.categories.begin();
    const std::string x = "(" + std::to_string(at + 1) + ")";
    parts.push_back(block + " using " + x + ":2 with boxes fillcolor rgb " + quoted(s.colour) + " notitle");
    parts.push_back(block + " using " + x + ":2:7:8 with yerrorbars pointtype 7 pointsize 0.4 linecolor rgb \"#000000\" notitle");
  }
  return parts;
}

// The axis settings of a bar chart: its categories as x tics, shares from 0 to 100 %.
std::string bar_settings(const Figure& f) {
  std::ostringstream out;
  out << "set xtics (";
  for (std::size_t i = 0; i < f.categories.size(); ++i) out << (i ? ", " : "") << quoted(f.categories[i]) << ' ' << i + 1;
  out << ")\nset xrange [0.4:" << f.categories.size() + 0.6 << "]\nset yrange [0:100]\n"
      << "set boxwidth 0.6\nset style fill solid 0.6 border rgb \"#000000\"\nset key off\n";
  return out.str();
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

std::string band_note(const Figure& figure) {
  bool interval = false, range = false;
  for (const Panel& p : figure.panels)
    for (const Series& s : p.series)
      for (const Band& b : s.points) (b.interval ? interval : range) = true;
  const std::string what = figure.categories.empty() ? "Bands" : "Error bars";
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
      p.series.push_back({c, condition_colour(c), bands(results, c, env, [](const EnvGeneration& g) { return g.best; })});
    f.panels.push_back(p);
    if (!p.series.empty()) figures.push_back(f);
  }
  for (const std::string& env : envs) {
    Figure f;
    f.name = "voxels_" + env;
    f.title = "Voxels of the best robot, " + env + " (mean over runs)";
    f.paper = env == physics::to_string(physics::EnvironmentKind::Water) ? "Fig. 6" : "Fig. 5";
    f.xlabel = "generation";
    f.ylabel = "voxels";
    for (const std::string& c : conditions_with(results, env)) {
      Panel p;
      p.title = "condition: " + c;
      p.series.push_back({"total", "#000000", bands(results, c, env, [](const EnvGeneration& g) { return g.counts[0]; })});
      p.series.push_back({"muscle", "#d62728", bands(results, c, env, [](const EnvGeneration& g) { return muscle(g.counts); })});
      p.series.push_back({"passive", "#1f77b4", bands(results, c, env, [](const EnvGeneration& g) { return passive(g.counts); })});
      f.panels.push_back(p);
    }
    if (!f.panels.empty()) figures.push_back(f);
  }
  Figure share;
  share.name = "muscle_share";
  share.title = "Share of muscle voxels in the best robot (mean over runs)";
  share.paper = "Fig. 7";
  share.xlabel = "generation";
  share.ylabel = "muscle voxels (%)";
  for (const std::string& env : envs) {
    Panel p;
    p.title = "environment: " + env;
    for (const std::string& c : conditions_with(results, env))
      p.series.push_back({c, condition_colour(c), bands(results, c, env, muscle_share)});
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
        out << b.generation << ' ' << num(b.mean) << ' ' << num(b.sd) << ' ' << num(b.min) << ' '
            << num(b.max) << ' ' << b.runs << ' ' << num(b.lo) << ' ' << num(b.hi) << "\n";
    }
  return out.str();
}

std::string gnuplot_script(const Figure& figure) {
  std::ostringstream body;
  const std::string dat = quoted(figure.name + ".dat");
  const bool multi = figure.panels.size() > 1;
  if (multi) body << "set multiplot layout 1," << figure.panels.size() << " title " << quoted(figure.title) << "\n";
  int index = 0;
  for (const Panel& p : figure.panels) {
    body << "set title " << quoted(multi ? p.title : figure.title) << "\n";
    body << gnuplot_plot(figure.categories.empty() ? line_parts(dat, p, index) : bar_parts(dat, figure, p, index));
  }
  if (multi) body << "unset multiplot\n";

  std::ostringstream script;
  script << "# gnuplot script written by evovox report; reads " << figure.name << ".dat\n"
         << "set datafile missing \"NaN\"\n"
         << "set key top left\nset grid\n"
         << "set xlabel " << quoted(figure.xlabel) << "\nset ylabel " << quoted(figure.ylabel) << "\n";
  if (!figure.categories.empty()) script << bar_settings(figure);
  script << gnuplot_outputs(figure.name, figure.width(), figure.height(), body.str());
  return script.str();
}

void draw_figure(const Figure& figure, const std::string& dir) {
  draw_gnuplot(dir, figure.name, dat_text(figure), gnuplot_script(figure));
}

}  // namespace evovox::report
