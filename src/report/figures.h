// The paper's plots (docs/model.md §7, Figs. 4–7) from a results folder: the numbers (mean, sd,
// min and max over runs per generation, or of the runs' final values), their .dat files and
// gnuplot scripts, and the PNG + SVG that gnuplot draws from them.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "report/results_reader.h"

namespace evovox::report {

// One generation's statistics over the runs that have a value there. The band drawn around the
// mean, [lo, hi], is the 95 % confidence interval of the mean (statistics.h) when there are at
// least kMinRunsForInterval runs (interval true), else the runs' range [min, max].
struct Band {
  int generation = 0;
  double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0;
  int runs = 0;
  double lo = 0.0, hi = 0.0;
  bool interval = false;
};
// The statistics of `values` (not empty) at `generation`.
Band band_of(int generation, const std::vector<double>& values);

struct Series {
  std::string title;
  std::string colour;  // "#rrggbb"
  std::vector<Band> points;
};

struct Panel {
  std::string title;
  std::vector<Series> series;
};

struct Figure {
  std::string name;   // file stem: NAME.png, NAME.svg, NAME.dat, NAME.gp
  std::string title, xlabel, ylabel;
  std::string paper;  // the paper's figure ("Fig. 4"), for the caption
  std::vector<Panel> panels;  // side by side
  // Non-empty: a bar chart of final values (Fig. 7 as the paper draws it), each series one bar
  // at x = 1 + the index of its title here, with a min-max error bar.
  std::vector<std::string> categories;
  int width() const;          // pixels of the PNG
  int height() const;
};

// What the figure's bands (or error bars) are, from its points: the confidence interval, the runs'
// range, or which where.
std::string band_note(const Figure& figure);

// A number of one environment's columns of a generations.csv row.
using Value = std::function<double(const EnvGeneration&)>;
// Muscle voxels / voxels of the best robot, in %; NaN without a count.
double muscle_share(const EnvGeneration& g);
// The statistics of value(each run's last row) over the runs of `condition` in `env` that have a
// finite one (runs 0: none); generation is the latest of those last generations.
Band final_band(const Results& results, const std::string& condition, const std::string& env, const Value& value);

// Fig. 4: fitness_<env>; Figs. 5–6: voxels_<env>; Fig. 7: muscle_share (per generation) and
// muscle_share_final (the final rates per condition, as the paper draws it). Only figures with data.
std::vector<Figure> build_figures(const Results& results);

// The .dat file: one gnuplot data block (index) per series, panel by panel, with columns
// generation, mean, sd, min, max, runs, band_lo, band_hi.
std::string dat_text(const Figure& figure);
// A gnuplot script that reads NAME.dat in its folder and writes NAME.png (pngcairo) and NAME.svg.
std::string gnuplot_script(const Figure& figure);

// Writes NAME.dat and NAME.gp into `dir` and runs gnuplot there; throws std::runtime_error
// (with gnuplot's message) if gnuplot cannot be run or fails.
void draw_figure(const Figure& figure, const std::string& dir);

}  // namespace evovox::report
