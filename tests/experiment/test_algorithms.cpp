// evolution.algorithm as a user runs it (docs/algorithms.md): NSGA-II and MAP-Elites on the real
// evaluation at tiny settings resume to the uninterrupted files after --stop-after and after a
// kill -9, MAP-Elites' archive.csv matches its checkpoint, and bad values are refused before any work.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "experiment/checkpoint.h"
#include "support/results_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "support/text.h"

namespace evovox::experiment {
namespace {

namespace fs = std::filesystem;
using test::contains;

// Ground and both, one run of population 4, 0.05 s simulations, one thread: a few seconds for 30
// generations, so a 1 s limit falls inside them.
std::string algorithm_tiny(const std::string& algorithm, int generations) {
  return "evolve --config " + std::string(EVOVOX_SOURCE_DIR) + "/configs/quick.toml --set task.duration=0.05 " +
         "--set evolution.population=4 --set experiment.conditions=ground,both --runs 1 --threads 1 " +
         "--set evolution.mutation_rate=0.1 --set evolution.algorithm=" + algorithm +
         " --set evolution.generations=" + std::to_string(generations) + " ";
}

class Algorithms : public ::testing::TestWithParam<std::string> {};

TEST_P(Algorithms, StopAfterAndResumeGiveTheUninterruptedFiles) {
  const test::TempDir dir;
  test::run_whole_and_stopped_at_generation_1(algorithm_tiny(GetParam(), 30), algorithm_tiny(GetParam(), 1),
                                              dir.file("whole"), dir.file("cut"));
}

TEST_P(Algorithms, AKilledRunResumesToTheSameFiles) {
  const test::TempDir dir;
  const std::string args = algorithm_tiny(GetParam(), 8) + "--set experiment.conditions=ground ";
  const test::CommandResult whole = test::run_evovox(args + "--out " + dir.file("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const fs::path cp = fs::path(dir.file("killed")) / "ground" / "run-000" / "checkpoint.json";
  ASSERT_TRUE(test::run_evovox_until_then_kill(args + "--out " + dir.file("killed"), cp).reached);
  const test::CommandResult resumed = test::run_evovox(args + "--resume --out " + dir.file("killed"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  test::expect_same_results(dir.file("whole"), dir.file("killed"));
}

INSTANTIATE_TEST_SUITE_P(NewAlgorithms, Algorithms, ::testing::Values("nsga2", "map-elites"),
                         [](const auto& info) { return info.param == "nsga2" ? "Nsga2" : "MapElites"; });

std::vector<std::string> archive_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(MapElitesRun, ArchiveFileHoldsTheCheckpointsEliteOfEachCell) {
  const test::TempDir dir;
  const test::CommandResult r = test::run_evovox(algorithm_tiny("map-elites", 4) + "--out " + dir.file("r"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path run = fs::path(dir.file("r")) / "both" / "run-000";
  const std::vector<std::string> rows = archive_lines(test::read_file(run / "archive.csv"));
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows[0],
            "cell,bin_voxels,bin_muscle_share,voxels,muscle_share,id,birth,elite_fitness,fitness_ground,"
            "fitness_water");
  const Checkpoint cp = read_checkpoint((run / "checkpoint.json").string());
  ASSERT_EQ(rows.size() - 1, cp.population.size());
  std::set<std::string> cells;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string cell = rows[i].substr(0, rows[i].find(','));
    EXPECT_TRUE(cells.insert(cell).second) << "cell " << cell << " twice";
    std::string id = ",";
    id += std::to_string(cp.population[i - 1].id);
    id += ',';
    EXPECT_TRUE(contains(rows[i], id)) << rows[i];
  }
  // generations.csv's population is the archive's size: its coverage.
  const std::vector<std::string> gens = archive_lines(test::read_file(run / "generations.csv"));
  std::string last = "4,";
  last += std::to_string(cp.population.size());
  EXPECT_EQ(gens.back().substr(0, gens.back().find(',', 2)), last);
  // The report draws each condition's archive and the coverage.
  const test::CommandResult report = test::run_evovox("report " + dir.file("r") + " --no-replays");
  ASSERT_EQ(report.exit_code, 0) << report.output;
  for (const char* figure : {"archive_ground.png", "archive_both.png", "map_elites_coverage.png"}) {
    EXPECT_TRUE(fs::exists(fs::path(dir.file("r")) / "report" / figure)) << figure;
  }
}

TEST(Nsga2Run, TheReportDrawsNoArchive) {
  const test::TempDir dir;
  ASSERT_EQ(test::run_evovox(algorithm_tiny("nsga2", 2) + "--out " + dir.file("r")).exit_code, 0);
  const test::CommandResult report = test::run_evovox("report " + dir.file("r") + " --no-replays");
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_TRUE(fs::exists(fs::path(dir.file("r")) / "report" / "fitness_ground.png"));
  EXPECT_FALSE(fs::exists(fs::path(dir.file("r")) / "report" / "map_elites_coverage.png"));
}

TEST(MapElitesRun, AfpWritesNoArchive) {
  const test::TempDir dir;
  ASSERT_EQ(test::run_evovox(algorithm_tiny("afp", 1) + "--out " + dir.file("r")).exit_code, 0);
  EXPECT_FALSE(fs::exists(fs::path(dir.file("r")) / "ground" / "run-000" / "archive.csv"));
}

TEST(AlgorithmKeys, BadValuesAreRefusedBeforeAnyWorkNamingTheKey) {
  const test::TempDir dir;
  const auto refused = [&](const std::string& set, const std::string& part) {
    const test::CommandResult r = test::run_evovox(algorithm_tiny("afp", 1) + set + " --out " + dir.file("r"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(contains(r.output, part)) << r.output;
    EXPECT_FALSE(fs::exists(dir.file("r")));
  };
  refused("--set evolution.algorithm=cmaes", "evolution.algorithm");
  refused("--set evolution.map_elites_descriptors=voxels,height", "evolution.map_elites_descriptors");
  refused("--set evolution.map_elites_descriptors=bone,bone", "two different descriptors");
  refused("--set evolution.map_elites_min=[0,2] --set evolution.map_elites_max=[10,1]",
          "--set evolution.map_elites_min=[0,2]: evolution.map_elites_min: expected each below map_elites_max");
  refused("--set evolution.mutation_sigma=0", "evolution.mutation_sigma");
}

TEST(AlgorithmKeys, ARunIsNotResumedWithAnotherAlgorithm) {
  const test::TempDir dir;
  ASSERT_EQ(test::run_evovox(algorithm_tiny("afp", 1) + "--out " + dir.file("r")).exit_code, 0);
  const test::CommandResult r = test::run_evovox(algorithm_tiny("map-elites", 2) + "--resume --out " + dir.file("r"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "was written with a different config (evolution.algorithm)")) << r.output;
}

}  // namespace
}  // namespace evovox::experiment
