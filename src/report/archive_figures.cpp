#include "report/archive_figures.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "base/error.h"
#include "experiment/config.h"
#include "io/text_file.h"
#include "report/colours.h"
#include "report/gnuplot.h"

namespace evovox::report {

namespace fs = std::filesystem;

std::optional<evolve::MapElitesGrid> map_elites_grid(const Results& results) {
  const std::string path = (fs::path(results.dir) / "config.toml").string();
  if (!fs::is_regular_file(path)) return std::nullopt;
  try {
    const experiment::ExperimentConfig c = experiment::load_experiment(path);
    if (c.algorithm.kind != evolve::AlgorithmKind::MapElites) return std::nullopt;
    return c.algorithm.grid;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

Figure coverage_figure(const Results& results, int cells) {
  Figure f;
  f.name = "map_elites_coverage";
  f.title = "MAP-Elites: cells of the archive filled (mean over runs)";
  f.paper = "none (MAP-Elites)";
  f.xlabel = "generation";
  f.ylabel = "coverage (% of " + std::to_string(cells) + " cells)";
  f.y_min = 0;
  f.y_max = 100;
  Panel p;
  for (const std::string& c : results.conditions) {
    std::map<int, std::vector<double>> by_generation;
    for (const RunData& run : results.runs) {
      if (run.condition != c) continue;
      for (const GenerationRow& row : run.rows) {
        if (std::isfinite(row.population)) by_generation[row.generation].push_back(100.0 * row.population / cells);
      }
    }
    Series s{c, name_colour(c, results.conditions), {}, {}};
    for (const auto& [g, values] : by_generation) s.points.push_back(band_of(g, values));
    p.series.push_back(s);
  }
  f.panels.push_back(p);
  return f;
}

namespace {

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream cells(line);
  for (std::string f; std::getline(cells, f, ',');) out.push_back(f);
  return out;
}

// Every (cell, elite fitness) of one archive.csv.
std::vector<std::pair<int, double>> archive_cells(const std::string& file) {
  std::stringstream lines(io::read_text_file(file, "the archive"));
  std::string line;
  std::getline(lines, line);
  const std::vector<std::string> header = fields_of(line);
  if (header.size() < 8 || header[0] != "cell" || header[7] != "elite_fitness") {
    throw InputError(file + ": expected the columns cell, ..., elite_fitness of an evovox archive");
  }
  std::vector<std::pair<int, double>> out;
  for (int n = 2; std::getline(lines, line); ++n) {
    const std::vector<std::string> f = fields_of(line);
    try {
      out.emplace_back(std::stoi(f.at(0)), f.at(7).empty() ? std::nan("") : std::stod(f.at(7)));
    } catch (const std::exception&) {
      throw InputError(file + ":" + std::to_string(n) + ": expected a cell number and an elite fitness");
    }
  }
  return out;
}

}  // namespace

std::vector<double> best_per_cell(const Results& results, const std::string& condition, int cells) {
  std::vector<double> best(static_cast<std::size_t>(cells), std::nan(""));
  for (const RunData& run : results.runs) {
    const fs::path file = fs::path(run.path) / "archive.csv";
    if (run.condition != condition || !fs::is_regular_file(file)) continue;
    for (const auto& [cell, fitness] : archive_cells(file.string())) {
      if (cell < 0 || cell >= cells || !std::isfinite(fitness)) continue;
      double& b = best[static_cast<std::size_t>(cell)];
      if (std::isnan(b) || fitness > b) b = fitness;
    }
  }
  return best;
}

std::string heat_map_dat(const std::vector<double>& best, const evolve::MapElitesGrid& grid) {
  std::ostringstream out;
  out << "# " << grid.descriptors[0] << "_bin " << grid.descriptors[1] << "_bin best_elite_fitness\n";
  for (int b0 = 0; b0 < grid.bins[0]; ++b0) {
    for (int b1 = 0; b1 < grid.bins[1]; ++b1) {
      const double v = best[static_cast<std::size_t>(b0 * grid.bins[1] + b1)];
      if (std::isfinite(v)) out << b0 << ' ' << b1 << ' ' << gnuplot_number(v) << '\n';
    }
  }
  return out.str();
}

std::string heat_map_script(const std::string& name, const std::string& title, const evolve::MapElitesGrid& grid,
                            bool filled) {
  const auto axis = [&](std::size_t d) {
    return grid.descriptors[d] + " (bins of " + gnuplot_number((grid.max[d] - grid.min[d]) / grid.bins[d]) + " from " +
           gnuplot_number(grid.min[d]) + ")";
  };
  std::ostringstream body;
  body << "set title " << gnuplot_quoted(title) << "\nset xlabel " << gnuplot_quoted(axis(0)) << "\nset ylabel "
       << gnuplot_quoted(axis(1)) << "\nset xrange [-0.5:" << grid.bins[0] - 0.5
       << "]\nset yrange [-0.5:" << grid.bins[1] - 0.5
       << "]\nset cblabel \"best elite fitness\"\nset palette rgb 33,13,10\n"
       << "set style fill solid 1.0 noborder\n"
       << gnuplot_plot(filled ? std::vector<std::string>{gnuplot_quoted(name + ".dat") +
                                                         " using 1:2:(0.5):(0.5):3 with boxxyerror lc palette notitle"}
                              : std::vector<std::string>{});
  return "# gnuplot script written by evovox report; reads " + name + ".dat\n" +
         gnuplot_outputs(name, 640, 520, body.str());
}

}  // namespace evovox::report
