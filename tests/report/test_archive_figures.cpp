// The MAP-Elites figures of the report (report/archive_figures.h): the best elite per cell over the
// runs' archive.csv, the heat map's data, the coverage per generation, and the grid read from the
// experiment's config.toml only when it is a MAP-Elites one.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "experiment/config.h"
#include "report/archive_figures.h"
#include "support/temp_dir.h"

namespace evovox::report {
namespace {

namespace fs = std::filesystem;

const char* const kHeader =
    "cell,bin_voxels,bin_muscle_share,voxels,muscle_share,id,birth,elite_fitness,fitness_ground\n";

RunData archive_run(const fs::path& dir, const std::string& condition, int index, const std::string& rows) {
  RunData run;
  run.condition = condition;
  run.index = index;
  run.path = (dir / condition / ("run-00" + std::to_string(index))).string();
  fs::create_directories(run.path);
  std::ofstream(fs::path(run.path) / "archive.csv") << kHeader << rows;
  return run;
}

TEST(ArchiveFigures, EachCellShowsTheBestEliteOverTheRunsOfItsCondition) {
  const test::TempDir dir;
  Results results;
  results.dir = dir.file("");
  results.conditions = {"ground"};
  results.runs.push_back(
      archive_run(dir.file(""), "ground", 0, "0,0,0,10,0.5,3,1,0.25,0.25\n5,1,1,150,0.5,4,2,0.5,0.5\n"));
  results.runs.push_back(archive_run(dir.file(""), "ground", 1, "5,1,1,160,0.5,9,3,0.75,0.75\n"));
  results.runs.push_back(archive_run(dir.file(""), "water", 0, "1,0,1,10,0.5,3,1,9.0,9.0\n"));
  const std::vector<double> best = best_per_cell(results, "ground", 6);
  EXPECT_EQ(best[0], 0.25);
  EXPECT_EQ(best[5], 0.75);
  EXPECT_TRUE(std::isnan(best[1]));  // only the water run filled it

  evolve::MapElitesGrid grid;
  grid.bins = {2, 3};
  EXPECT_EQ(heat_map_dat(best, grid), "# voxels_bin muscle_share_bin best_elite_fitness\n0 0 0.25\n1 2 0.75\n");
  EXPECT_NE(heat_map_script("archive_ground", "t", grid, true).find("with boxxyerror"), std::string::npos);
  EXPECT_NE(heat_map_script("archive_ground", "t", grid, false).find("no data"), std::string::npos);
}

TEST(ArchiveFigures, AnArchiveThatDoesNotReadIsAnInputErrorNamingTheFile) {
  const test::TempDir dir;
  Results results;
  results.runs.push_back(archive_run(dir.file(""), "ground", 0, "x,0,0,10,0.5,3,1,0.25,0.25\n"));
  try {
    best_per_cell(results, "ground", 4);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("archive.csv:2: expected a cell number"), std::string::npos) << e.what();
  }
}

TEST(ArchiveFigures, CoverageIsTheShareOfCellsFilledPerGeneration) {
  Results results;
  results.conditions = {"ground"};
  for (const double filled : {10.0, 30.0}) {
    RunData run;
    run.condition = "ground";
    run.rows.push_back({0, {}, filled});
    results.runs.push_back(run);
  }
  const Figure f = coverage_figure(results, 100);
  ASSERT_EQ(f.panels.size(), 1u);
  ASSERT_EQ(f.panels[0].series.size(), 1u);
  ASSERT_EQ(f.panels[0].series[0].points.size(), 1u);
  EXPECT_DOUBLE_EQ(f.panels[0].series[0].points[0].mean, 20.0);  // % of 100 cells, mean of two runs
}

TEST(ArchiveFigures, OnlyAMapElitesExperimentHasAGrid) {
  const test::TempDir dir;
  Results results;
  results.dir = dir.file("");
  EXPECT_FALSE(map_elites_grid(results));  // no config.toml
  experiment::ExperimentConfig c;
  std::ofstream(dir.file("config.toml")) << experiment::resolved_toml(c);
  EXPECT_FALSE(map_elites_grid(results));  // AFP
  c.algorithm.kind = evolve::AlgorithmKind::MapElites;
  c.algorithm.grid.bins = {4, 5};
  std::ofstream(dir.file("config.toml")) << experiment::resolved_toml(c);
  ASSERT_TRUE(map_elites_grid(results));
  EXPECT_EQ(map_elites_grid(results)->bins, (std::array<int, 2>{4, 5}));
}

}  // namespace
}  // namespace evovox::report
