// The figures of a MAP-Elites experiment (docs/algorithms.md), only when its config.toml says
// evolution.algorithm = "map-elites": per condition, a heat map of the best elite fitness per
// cell over the runs' archive.csv files, and the archive's coverage (filled cells, % of the grid)
// per generation, from generations.csv's population column.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "evolve/map_elites.h"
#include "report/figures.h"
#include "report/results_reader.h"

namespace evovox::report {

// The grid of the experiment in `results`, or nothing when it is not a MAP-Elites one (or its
// config.toml does not read).
std::optional<evolve::MapElitesGrid> map_elites_grid(const Results& results);

// Coverage (% of the cells filled) per generation, one series per condition, over its runs.
Figure coverage_figure(const Results& results, int cells);

// The best elite fitness of each cell (cell order) over the archive.csv of the runs of `condition`;
// NaN for a cell no run filled. Throws InputError naming a file whose columns do not read.
std::vector<double> best_per_cell(const Results& results, const std::string& condition, int cells);

// archive_<condition>.dat: "bin0 bin1 fitness" per filled cell, and a gnuplot script that draws it
// as a heat map (a square per filled cell, coloured by its fitness; empty cells stay white).
std::string heat_map_dat(const std::vector<double>& best, const evolve::MapElitesGrid& grid);
// `filled`: whether any cell is (else the figure says "no data").
std::string heat_map_script(const std::string& name, const std::string& title, const evolve::MapElitesGrid& grid,
                            bool filled);

}  // namespace evovox::report
