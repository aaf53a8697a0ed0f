// The paper's plots (docs/model.md §7, Figs. 4–7) from a results folder: the numbers (mean, sd,
// min and max over runs per generation, or of the runs' final values), their .dat files and
// gnuplot scripts, and the PNG + SVG that gnuplot draws from them.
#pragma once
#include <cmath>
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
  // Where the runs of a curve stop at different generations: it ends at the first (`at`), the
  // longest reached `longest`; {-1, -1}: all end together.
  struct Cut {
    int at = -1, longest = -1;
  } cut;
};

struct Panel {
  std::string title;
  std::vector<Series> series;
};

struct Figure {
  std::string name;  // file stem: NAME.png, NAME.svg, NAME.dat, NAME.gp
  std::string title, xlabel, ylabel;
  std::string paper;          // the paper's figure ("Fig. 4"), for the caption
  std::vector<Panel> panels;  // side by side
  // True: a bar chart of final values (Fig. 7 as the paper draws it), each series with a point one
  // bar, at x = 1, 2, ... in the panel, with an error bar over its band.
  bool bars = false;
  // Fixed ends of the y axis (NaN: from the data, figure_axes): 0 and 100 for shares, 0 below counts.
  double y_min = std::nan(""), y_max = std::nan("");
  int width() const;  // pixels of the PNG
  int height() const;
};

// What the figure's bands (or error bars) are, from its points: the confidence interval, the runs'
// range, or which where.
std::string band_note(const Figure& figure);

// The axes of a figure, computed from its points: generation ticks on whole numbers (1, 2 or 5
// times a power of ten, at most 10 steps), and the y range: the figure's fixed ends where it has
// them; for nearly constant data (a span under 1 % of its size) a range from 0 to 1.5 times the
// value, so that a constant does not fill the axis with digits; else NaN (gnuplot's autoscale).
struct Axes {
  int x_step = 1;
  double y_lo = std::nan(""), y_hi = std::nan("");
};
Axes figure_axes(const Figure& figure);

// The line style of series k of n in a panel: drawn in order with widths falling (the first the
// widest) and distinct dash patterns and point types, so that series with equal values stay visible.
struct LineStyle {
  double width = 2.0;
  int dash = 1, point = 7;
};
LineStyle line_style(int k, int n);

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
