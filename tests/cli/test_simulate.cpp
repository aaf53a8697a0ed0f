// evovox simulate: the summary, the exact CSV formats of --record and --record-voxels, errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "support/run_command.h"

namespace evovox::test {
namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

TEST(Simulate, PrintsTheSummaryAndRecordsBodiesAndVoxels) {
  ScratchDir dir("simulate");
  const CommandResult r =
      run_evovox("simulate " + source_file("bench/blob110.vxa") + " --duration 0.05 --record " + dir.file("com.csv") +
                 " --record-every 0.01 --record-voxels " + dir.file("vox.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"steps", "dt", "simulated", "wall", "voxel-steps/s"})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << " missing in\n" << r.output;
  EXPECT_NE(r.output.find("2.250791e-05"), std::string::npos);  // blob110's dt at DtFrac 1

  const auto com = csv_rows(read_text(dir.file("com.csv")));
  ASSERT_GE(com.size(), 2u);
  EXPECT_EQ(com[0], (std::vector<std::string>{"t", "body", "com_x", "com_y", "com_z"}));
  // One body (numbered by its lowest global voxel index), rows at t = 0 and the first step at or
  // after each 0.01 s: 6 rows for 0.05 s.
  ASSERT_EQ(com.size(), 1u + 6u);
  const double dt = 2.250791e-05;
  for (size_t k = 1; k < com.size(); ++k) {
    const double t = std::stod(com[k][0]);
    const double due = 0.01 * static_cast<double>(k - 1);
    EXPECT_GE(t, due - 1e-12);
    EXPECT_LT(t, due + dt + 1e-9);
    EXPECT_EQ(com[k][1], "17");  // blob110's first voxel: (6,1,0) -> 6 + 11*1
    EXPECT_EQ(com[k].size(), 5u);
  }
  const auto vox = csv_rows(read_text(dir.file("vox.csv")));
  EXPECT_EQ(vox[0], (std::vector<std::string>{"t", "voxel", "x", "y", "z"}));
  EXPECT_EQ(vox.size(), 1u + 6u * 110u);
  EXPECT_EQ(vox[1][1], "17");
}

// --stages: one row per stage of the step, in its order, each with a median and a mean wall time
// (us) and the median's share, the shares adding up to 100 %; then the sum of the medians.
TEST(Simulate, StagesSaysWhereTheTimeGoes) {
  const CommandResult r = run_evovox("simulate " + source_file("bench/blob110.vxa") + " --duration 0.02 --stages");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::stringstream out(r.output.substr(r.output.find("stages ")));
  std::string line;
  std::getline(out, line);
  double share_sum = 0, largest = 0;
  for (const char* stage : {"actuation", "links", "fluid", "collisions", "voxels"}) {
    ASSERT_TRUE(std::getline(out, line)) << r.output;
    std::stringstream row(line);
    std::string name, percent;
    double median = -1, mean = -1, share = -1;
    row >> name >> median >> mean >> share >> percent;
    EXPECT_EQ(name, stage) << line;
    EXPECT_GT(median, 0) << line;
    EXPECT_GT(mean, 0) << line;
    EXPECT_EQ(percent, "%") << line;
    share_sum += share;
    largest = std::max(largest, median);
  }
  EXPECT_NEAR(share_sum, 100, 0.5);  // six shares rounded to 0.1 %
  ASSERT_TRUE(std::getline(out, line)) << r.output;
  std::stringstream all(line);
  std::string name;
  double median_sum = 0;
  all >> name >> median_sum;
  EXPECT_EQ(name, "all");
  EXPECT_GT(median_sum, largest);
}

// The issue-15 scene: a block whose halves pulse in antiphase. `simulate` must apply the
// PhaseOffset layer: its last centre of mass is Voxelyze's within the gait tests' tolerance
// (tests/io/voxelyze_gaits_test.cpp), and the same file without the layer ends elsewhere.
std::vector<double> last_com(const std::string& csv) {
  const auto rows = csv_rows(csv);
  const auto& r = rows.back();
  return {std::stod(r[2]), std::stod(r[3]), std::stod(r[4])};
}

TEST(Simulate, AppliesThePhaseOffsetLayer) {
  ScratchDir dir("simulate-phase");
  const std::string scene = source_file("tests/data/voxelyze/gaits/antiphase_block.vxa");
  std::string text = read_text(scene);
  const size_t a = text.find("<PhaseOffset>"), b = text.find("</PhaseOffset>");
  ASSERT_NE(b, std::string::npos);
  std::ofstream(dir.file("no_phase.vxa")) << text.erase(a, b + 14 - a);
  const CommandResult with = run_evovox("simulate " + scene + " --record " + dir.file("with.csv"));
  const CommandResult without =
      run_evovox("simulate " + dir.file("no_phase.vxa") + " --record " + dir.file("without.csv"));
  ASSERT_EQ(with.exit_code, 0) << with.output;
  ASSERT_EQ(without.exit_code, 0) << without.output;
  // Voxelyze's last row of antiphase_block.csv; tolerance 2 x its spread + 2e-5 m, as there.
  const std::vector<double> got = last_com(read_text(dir.file("with.csv")));
  const std::vector<double> unphased = last_com(read_text(dir.file("without.csv")));
  const auto ref = csv_rows(read_text(source_file("tests/data/voxelyze/gaits/antiphase_block.csv"))).back();
  for (int k = 0; k < 3; ++k) {
    const double tol = 2 * std::stod(ref[5 + k]) + 2e-5;
    EXPECT_NEAR(got[k], std::stod(ref[2 + k]), tol) << "axis " << k;
  }
  EXPECT_GT(std::abs(unphased[1] - std::stod(ref[3])), 5e-4);  // unphased, it does not drift sideways
}

TEST(Simulate, DtFracAndDurationFlags) {
  const CommandResult r = run_evovox("simulate " + source_file("bench/blob110.vxa") + " --duration 0.01 --dt-frac 0.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1.125395e-05"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("889"), std::string::npos) << r.output;  // ceil(0.01 / 1.125396e-5) steps
}

TEST(Simulate, BadSceneFailsClearlyAndWritesNothing) {
  ScratchDir dir("simulate-bad");
  const std::string bad = dir.file("bad.vxa");
  {
    std::ofstream out(bad);
    out << "<VXA><VXC><Structure><X_Voxels>2</X_Voxels></Structure></VXC></VXA>";
  }
  const CommandResult r = run_evovox("simulate " + bad + " --record " + dir.file("out.csv"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.vxa"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Structure"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.csv")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.csv.tmp")));
}

TEST(Simulate, MissingFileAndBadFlag) {
  EXPECT_NE(run_evovox("simulate /nonexistent/scene.vxa").exit_code, 0);
  const CommandResult r = run_evovox("simulate " + source_file("bench/blob110.vxa") + " --dt-frac -1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("dt-frac"), std::string::npos) << r.output;
}

TEST(Bench, PrintsVoxelStepsPerSecondAndNoStoredFigure) {
  const CommandResult r = run_evovox("bench --seconds 0.01 --repeats 1 --paper-seconds 0.01");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("blob110"), std::string::npos);
  EXPECT_NE(r.output.find("cube10"), std::string::npos);
  // No other program's figure is quoted: Voxelyze is measured side by side (bench/results.md).
  EXPECT_EQ(r.output.find("x Voxelyze"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Voxelyze for"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("measure side by side"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("one paper evaluation: seed-77 robot (114 voxels)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ground"), std::string::npos);
  EXPECT_NE(r.output.find("water"), std::string::npos);
  // The engine's memory for 1331 voxels: both parts measured, of a plausible size (each is at
  // least its per-voxel and per-link arrays, and far below a megabyte per voxel). AddressSanitizer
  // replaces the allocator that mallinfo2 reports on, and the command says so instead.
#if defined(__SANITIZE_ADDRESS__)
  EXPECT_NE(r.output.find("engine memory: not measurable in this build"), std::string::npos) << r.output;
#else
  const std::size_t at = r.output.find("engine memory, a 11^3 cube (1331 voxels, 3630 links): ");
  ASSERT_NE(at, std::string::npos) << r.output;
  double model_kib = 0, state_kib = 0;
  ASSERT_EQ(std::sscanf(r.output.c_str() + r.output.find("Model ", at), "Model %lf KiB, State %lf KiB", &model_kib,
                        &state_kib),
            2);
  EXPECT_GT(model_kib, 100);
  EXPECT_GT(state_kib, 100);
  EXPECT_LT(model_kib + state_kib, 100e3);
#endif
}

}  // namespace
}  // namespace evovox::test

namespace evovox::test {
namespace {

// A directory where a file is expected is refused by every command, naming it (it used to read as
// an empty file: `evolve --config DIR` started the paper experiment).
TEST(InputFiles, ADirectoryIsRefusedByEveryCommand) {
  ScratchDir dir("input-dir");
  const std::string d = dir.path.string();
  const std::string robot = source_file("tests/data/task/pusher.json");
  for (const std::string& args : {"simulate " + d, "evaluate " + d + " --env ground", "develop --genome " + d,
                                  "evaluate " + robot + " --env ground --duration 0.01 --scenario " + d,
                                  "evolve --config " + d + " --out " + dir.file("out")}) {
    const CommandResult r = run_evovox(args);
    EXPECT_NE(r.exit_code, 0) << args;
    // "DIR: is a directory, not the ... file" (io::read_text_file), or CLI11's check of an
    // existing file for a positional scene: "File is actually a directory: DIR".
    EXPECT_NE(r.output.find(d), std::string::npos) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("directory"), std::string::npos) << args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace evovox::test
