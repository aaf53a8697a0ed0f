// evovox simulate: the summary, the exact CSV formats of --record and --record-voxels, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "run_command.h"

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
  const CommandResult r = run_evovox("simulate " + source_file("bench/blob110.vxa") + " --duration 0.05 --record " +
                                     dir.file("com.csv") + " --record-every 0.01 --record-voxels " + dir.file("vox.csv"));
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

TEST(Bench, PrintsVoxelStepsPerSecondAndTheRatio) {
  const CommandResult r = run_evovox("bench --seconds 0.01 --repeats 1 --paper-seconds 0.01");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("blob110"), std::string::npos);
  EXPECT_NE(r.output.find("cube10"), std::string::npos);
  EXPECT_NE(r.output.find("x Voxelyze"), std::string::npos);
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
