// `evovox report` records the final best robots itself: trajectory files, the top-view path
// figures (Figs. 10–12) with their numbers, the last-frame renders, and their replays on the page.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "report/paths.h"
#include "report/report.h"
#include "report/trajectory_file.h"
#include "report_test_util.h"

namespace evovox::report {
namespace {

namespace fs = std::filesystem;

// The fixture with robot files for condition "both" too (in both environments), each run with a
// short task so that the recordings are quick.
struct RecordedResults : test::ScratchResults {
  explicit RecordedResults(const std::string& name) : ScratchResults(name) {
    const fs::path robot = path / "ground/run-000/best/ground/gen-0002.json";
    for (const char* env : {"ground", "water"}) {
      fs::create_directories(path / "both/run-000/best" / env);
      fs::copy_file(robot, path / "both/run-000/best" / env / "gen-0002.json");
    }
    std::ofstream(path / "both/run-000/config.toml") << "[task]\nduration = 0.1\n";
  }
};

ReportOptions quick() {
  ReportOptions o;
  o.three = std::string(EVOVOX_TEST_DATA) + "/report/fake_three.js";
  o.multi_target_duration = 0.3;
  return o;
}

// The PNG has its size and is not blank.
void expect_image(const std::string& path, int width, int height) {
  const test::Pixels px = test::read_png(path);
  EXPECT_EQ(px.width, width) << path;
  EXPECT_EQ(px.height, height) << path;
  EXPECT_GT(px.distinct(), 20u) << path;
  EXPECT_GT(px.not_background(), std::size_t(width * height / 100)) << path;  // axes, grid, text and paths
}

TEST(ReportRecordings, RecordsTheBestRobotsDrawsTheirPathsAndEmbedsTheReplays) {
  RecordedResults dir("recorded");
  ReportOptions options = quick();
  options.replays = {std::string(EVOVOX_TEST_DATA) + "/report/trajectory.json"};
  const ReportFiles files = make_report(dir.str(), options);
  const char* const recordings[] = {"ground_ground",        "both_ground",         "both_water",
                                    "both_ground_in_water", "multi_target_ground", "multi_target_water"};
  for (const char* name : recordings)
    EXPECT_TRUE(fs::is_regular_file(dir.report(std::string("trajectories/") + name + ".json"))) << name;

  // Fig. 10: the best ground robot of condition both in ground and in water; Fig. 11: ground, a
  // panel per condition, and water, condition both only; Fig. 12: a panel per environment.
  expect_image(dir.report("same_robot.png"), 840, 480);
  expect_image(dir.report("trajectories_ground.png"), 840, 480);
  expect_image(dir.report("trajectories_water.png"), 800, 480);
  expect_image(dir.report("multi_target.png"), 840, 480);
  for (const char* name : {"same_robot", "trajectories_ground", "trajectories_water", "multi_target"}) {
    EXPECT_TRUE(fs::exists(dir.report(std::string(name) + ".svg"))) << name;
    EXPECT_TRUE(fs::exists(dir.report(std::string(name) + ".gp"))) << name;
  }
  // The .dat numbers: the robot's path starts and ends where the recording's result says (in
  // voxel lengths); the box starts at its centre (15, 0).
  const TrajectoryFile t = read_trajectory(dir.report("trajectories/ground_ground.json"));
  const auto blocks = test::dat_blocks(test::read_file(dir.report("trajectories_ground.dat")));
  ASSERT_EQ(blocks.size(), 4u);  // ground: robot, box 0; both: robot, box 0
  ASSERT_EQ(blocks[0].size(), t.frames.size());
  const std::string json = test::read_file(dir.report("trajectories/ground_ground.json"));
  const auto field = [&](const std::string& key) {  // the first number after "key": [ in the result
    const std::size_t at = json.find("\"" + key + "\":[", json.find("\"result\":"));
    return std::stod(json.substr(json.find('[', at) + 1));
  };
  EXPECT_NEAR(blocks[0].front()[1], field("robot_start") / t.voxel_size, 2e-4);
  EXPECT_NEAR(blocks[0].back()[1], field("robot_end") / t.voxel_size, 2e-4);
  EXPECT_DOUBLE_EQ(blocks[0].front()[0], 0.0);
  EXPECT_NEAR(blocks[0].back()[0], 0.1, 1e-3);
  EXPECT_NEAR(blocks[1].front()[1], 15.0, 1e-4);
  EXPECT_NEAR(blocks[1].front()[2], 0.0, 1e-4);
  const auto multi = test::dat_blocks(test::read_file(dir.report("multi_target.dat")));
  ASSERT_EQ(multi.size(), 14u);  // per environment: robot, 5 boxes, the targets
  EXPECT_NEAR(multi[0].back()[0], 0.3, 1e-3);
  EXPECT_NEAR(multi[7].back()[0], 0.3, 1e-3);
  for (int targets : {6, 13}) {
    ASSERT_EQ(multi[targets].size(), 5u);
    EXPECT_NEAR(multi[targets][2][0], -12.0, 1e-4);  // box 2 at (-12, 9)
    EXPECT_NEAR(multi[targets][2][1], 9.0, 1e-4);
  }
  // Fig. 12's numbers (columns 3, 4) overlap no number and no target's square (column 5: its half
  // width) at the scale they were placed at.
  for (int targets : {6, 13}) {
    std::vector<TargetMark> marks;
    for (const auto& row : multi[targets]) marks.push_back({row[0], row[1], "1", "", row[2], row[3]});
    EXPECT_TRUE(test::labels_clear(marks, 0.5 * kTargetSquarePx / multi[targets][0][4])) << targets;
  }

  // Fig. 10: the ground panel is the recording both_ground (the same numbers as its panel in
  // Fig. 11), the water panel the same robot in water: the same voxels, another path.
  const auto same = test::dat_blocks(test::read_file(dir.report("same_robot.dat")));
  ASSERT_EQ(same.size(), 4u);  // ground: robot, box 0; water: robot, box 0
  EXPECT_EQ(same[0], blocks[2]);
  const TrajectoryFile in_ground = read_trajectory(dir.report("trajectories/both_ground.json"));
  const TrajectoryFile in_water = read_trajectory(dir.report("trajectories/both_ground_in_water.json"));
  EXPECT_EQ(in_ground.env, "ground");
  EXPECT_EQ(in_water.env, "water");
  EXPECT_EQ(in_water.voxels.size(), in_ground.voxels.size());
  ASSERT_EQ(same[2].size(), in_water.frames.size());
  EXPECT_NEAR(same[2].front()[1], same[0].front()[1], 1e-3);  // the same start
  EXPECT_NE(same[2].back(), same[0].back());

  // The last frame of each recording, rendered in its pose.
  for (const char* name : recordings) expect_image(dir.report(std::string("frame_") + name + ".png"), 640, 480);

  // The page: the recordings' table, the path figures and frames, and every replay embedded.
  const std::string html = test::read_file(dir.report("report.html"));
  EXPECT_NE(html.find("<table id=\"recordings\">"), std::string::npos);
  // Its long cells wrap (the table fits the page): paths relative to the results folder, breakable.
  EXPECT_NE(html.find("td code{overflow-wrap:anywhere}"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"l\"><code>ground/run-000/best/ground/gen-0002.json</code></td>"), std::string::npos);
  EXPECT_EQ(html.find("<code>" + dir.str() + "/ground/run-000/best"), std::string::npos);
  for (const char* id : {"same_robot.png", "trajectories_ground.png", "trajectories_water.png", "multi_target.png",
                         "frame_ground_ground.png", "frame_both_water.png", "frame_both_ground_in_water.png"})
    EXPECT_NE(html.find(std::string("<figure id=\"") + id + "\"><img"), std::string::npos) << id;
  EXPECT_NE(html.find("<option value=\"0\">ground_ground.json (ground, 7 frames)</option>"), std::string::npos);
  EXPECT_NE(html.find("both_water.json (water, 7 frames)"), std::string::npos);
  EXPECT_NE(html.find("<option value=\"3\">both_ground_in_water.json (water, 7 frames)</option>"), std::string::npos);
  EXPECT_NE(html.find("<option value=\"4\">multi_target_ground.json (ground, "), std::string::npos);
  EXPECT_NE(html.find("<option value=\"5\">multi_target_water.json (water, "), std::string::npos);
  EXPECT_NE(html.find("<option value=\"6\">trajectory.json (ground, 4 frames)</option>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"l\">water (the best ground robot)</td>"), std::string::npos);
  for (const std::string& m : files.missing) EXPECT_EQ(m.rfind("Fig. ", 0), std::string::npos) << m;  // all recorded
  for (int i = 0; i < 7; ++i)
    EXPECT_NE(html.find("<script type=\"application/json\" class=\"replay-data\" id=\"replay-data-" +
                        std::to_string(i) + "\">{\"format\":\"evovox-trajectory\""),
              std::string::npos)
        << i;
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_TRUE(files.warnings.empty());
}

TEST(ReportRecordings, BadRobotOrConfigFilesFailBeforeAnythingIsWritten) {
  test::ScratchResults dir("recorded-errors");
  std::ofstream(dir.path / "ground/run-000/config.toml") << "[task]\nduration = -1\n";
  try {
    make_report(dir.str(), quick());
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find((dir.path / "ground/run-000/config.toml").string()), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path / "report"));
  for (const fs::directory_entry& e : fs::directory_iterator(dir.path))
    EXPECT_EQ(e.path().filename().string().rfind(".report", 0), std::string::npos) << e.path();
}

TEST(ReportRecordings, WithoutThreeJsTheRecordingsAreMadeAndThePageSaysWhy) {
  test::ScratchResults dir("no-three");
  // A copy of the program outside the source tree finds no viewer/node_modules.
  const fs::path bin = dir.path / "bin";
  fs::create_directories(bin);
  fs::copy_file(EVOVOX_BINARY, bin / "evovox");
  const test::Command r =
      test::run("cd '" + bin.string() + "' && ./evovox report '" + dir.str() + "' --multi-target-duration 0.2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("evovox: warning: no 3D replay in report.html: "), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir.report("trajectories/ground_ground.json")));
  EXPECT_TRUE(fs::exists(dir.report("trajectories_ground.png")));
  const std::string html = test::read_file(dir.report("report.html"));
  EXPECT_NE(html.find("<p>No 3D replay: "), std::string::npos);
  EXPECT_EQ(html.find("replay-canvas"), std::string::npos);
  // Asked for explicitly, a missing three.js is an error.
  const test::Command given = test::run("cd '" + bin.string() + "' && ./evovox report '" + dir.str() +
                                        "' --multi-target-duration 0 --three /nonexistent/three.js");
  EXPECT_EQ(given.exit_code, 1);
  EXPECT_NE(given.output.find("/nonexistent/three.js: three.js module not found"), std::string::npos) << given.output;
}

}  // namespace
}  // namespace evovox::report
