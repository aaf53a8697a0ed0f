// Reading a results folder: conditions, runs, environments, rows, best robot files, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "report/results_reader.h"
#include "report_test_util.h"

namespace evovox::report {
namespace {

namespace fs = std::filesystem;
using test::ScratchResults;

TEST(ResultsReader, ReadsConditionsRunsAndRows) {
  const Results r = read_results(std::string(EVOVOX_TEST_DATA) + "/report/experiment");
  EXPECT_EQ(r.conditions, (std::vector<std::string>{"ground", "both"}));
  EXPECT_EQ(r.environments(), (std::vector<std::string>{"ground", "water"}));
  ASSERT_EQ(r.runs.size(), 4u);
  EXPECT_EQ(r.runs[0].condition, "ground");
  EXPECT_EQ(r.runs[1].index, 1);
  EXPECT_EQ(r.runs[2].envs, (std::vector<std::string>{"ground", "water"}));
  ASSERT_EQ(r.runs[0].rows.size(), 3u);
  const EnvGeneration& g2 = r.runs[0].rows[2].env[0];
  EXPECT_DOUBLE_EQ(g2.best, 0.3);
  EXPECT_DOUBLE_EQ(g2.mean, 0.2);
  EXPECT_EQ(g2.counts, (Counts{3, 1, 1, 1, 0}));
  EXPECT_DOUBLE_EQ(muscle(g2.counts), 2);
  EXPECT_DOUBLE_EQ(passive(g2.counts), 1);
  EXPECT_DOUBLE_EQ(r.runs[3].rows[1].env[1].best, 0.3);
}

TEST(ResultsReader, BestRobotFileFallsBackToTheLastWritten) {
  const Results r = read_results(std::string(EVOVOX_TEST_DATA) + "/report/experiment");
  EXPECT_EQ(fs::path(best_robot_path(r.runs[0], "ground", 0)).filename(), "gen-0000.json");
  EXPECT_EQ(fs::path(best_robot_path(r.runs[0], "ground", 1)).filename(), "gen-0000.json");
  EXPECT_EQ(fs::path(best_robot_path(r.runs[0], "ground", 2)).filename(), "gen-0002.json");
  EXPECT_EQ(best_robot_path(r.runs[1], "ground", 2), "");
}

TEST(ResultsReader, IgnoresAnIncompleteLastLineAndReadsEmptyFieldsAsNaN) {
  ScratchResults dir("partial");
  const std::string file = (dir.path / "ground/run-001/generations.csv").string();
  std::string text = test::read_file(file);
  text.pop_back();  // the last row loses its newline: a run killed while writing it
  // An empty fitness (no value) in generation 1.
  const auto p = text.find("\n1,4,5,4,0,0,0,2,0.1,");
  ASSERT_NE(p, std::string::npos);
  text.replace(p, 21, "\n1,4,5,4,0,0,0,2,,");
  std::ofstream(file, std::ios::binary) << text;
  const RunData run = read_run((dir.path / "ground/run-001").string(), "ground", 1);
  ASSERT_EQ(run.rows.size(), 2u);
  EXPECT_TRUE(std::isnan(run.rows[1].env[0].best));
}

TEST(ResultsReader, ErrorsNameThePath) {
  try {
    read_results("/nonexistent/evovox-results");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/evovox-results: no such results folder"), std::string::npos)
        << e.what();
  }
  const fs::path empty = fs::temp_directory_path() / ("evovox-report-empty-" + std::to_string(getpid()));
  fs::create_directories(empty / "ground");
  try {
    read_results(empty.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(empty.string() + ": no runs found"), std::string::npos) << e.what();
  }
  fs::remove_all(empty);

  ScratchResults dir("badcsv");
  const std::string file = (dir.path / "both/run-000/generations.csv").string();
  std::string text = test::read_file(file);
  text.replace(text.find("\n1,4,5,8,0,0,0,2,0.3,"), 21, "\n1,4,5,8,0,0,0,2,abc,");
  std::ofstream(file, std::ios::binary) << text;
  try {
    read_results(dir.str());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find(file + ":3: column 'best_ground': expected a finite number or nothing, got 'abc'"),
        std::string::npos)
        << e.what();
  }

  std::ofstream(file, std::ios::binary) << "generation,population\n0,4\n";
  EXPECT_THROW(read_results(dir.str()), InputError);
}

}  // namespace
}  // namespace evovox::report
