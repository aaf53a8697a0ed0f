// The report's own recordings: which robot is recorded, with which task settings, the multi-target
// schedule, and the top-view paths computed from a recording.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "report/gnuplot.h"
#include "report/paths.h"
#include "report/recordings.h"
#include "report/trajectory_file.h"
#include "report_test_util.h"

namespace evovox::report {
namespace {

namespace fs = std::filesystem;

TEST(Recordings, TheFinalBestRobotComesFromTheRunWithTheHighestFinalFitness) {
  test::ScratchResults dir("best");
  const std::vector<BestRobot> best = final_best_robots(read_results(dir.str()));
  ASSERT_EQ(best.size(), 1u);  // only ground/run-000 has robot files
  EXPECT_EQ(best[0].condition, "ground");
  EXPECT_EQ(best[0].env, "ground");
  EXPECT_EQ(best[0].run, 0);  // final best 0.3 (run-001: 0.25)
  EXPECT_EQ(best[0].generation, 2);
  EXPECT_DOUBLE_EQ(best[0].fitness, 0.3);
  EXPECT_EQ(fs::path(best[0].robot_path).filename(), "gen-0002.json");

  // A run without its robot file is passed over for the next best one that has it.
  fs::create_directories(dir.path / "ground/run-001/best/ground");
  fs::copy_file(dir.path / "ground/run-000/best/ground/gen-0000.json",
                dir.path / "ground/run-001/best/ground/gen-0001.json");
  fs::remove_all(dir.path / "ground/run-000/best");
  const std::vector<BestRobot> other = final_best_robots(read_results(dir.str()));
  ASSERT_EQ(other.size(), 1u);
  EXPECT_EQ(other[0].run, 1);
  EXPECT_EQ(fs::path(other[0].robot_path).filename(), "gen-0001.json");  // the latest file up to generation 2
}

TEST(Recordings, TaskSettingsComeFromTheRunsResolvedConfig) {
  test::ScratchResults dir("task");
  const Results results = read_results(dir.str());
  const RunTask t = run_task(results, (dir.path / "ground/run-000").string(), "ground");
  EXPECT_DOUBLE_EQ(t.task.duration, 0.1);
  EXPECT_EQ(t.env.name, "ground");
  EXPECT_EQ(t.source, (dir.path / "ground/run-000/config.toml").string());
  // No config in the run: the experiment's; none at all: the paper's defaults.
  const RunTask none = run_task(results, (dir.path / "ground/run-001").string(), "water");
  EXPECT_EQ(none.source, "defaults");
  EXPECT_DOUBLE_EQ(none.task.duration, 10.0);
  EXPECT_EQ(none.env.name, "water");
  std::ofstream(dir.path / "config.toml") << "[task]\nduration = 0.5\n";
  EXPECT_DOUBLE_EQ(run_task(results, (dir.path / "ground/run-001").string(), "water").task.duration, 0.5);
  // A bad config names its file.
  std::ofstream(dir.path / "config.toml") << "[task]\nduration = \"long\"\n";
  try {
    run_task(results, (dir.path / "ground/run-001").string(), "water");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find((dir.path / "config.toml").string()), std::string::npos) << e.what();
  }
}

TEST(Recordings, TheMultiTargetScheduleIsScaledToItsLength) {
  task::TaskConfig run;
  run.duration = 2.0;
  run.dt_frac = 0.8;
  EXPECT_DOUBLE_EQ(default_multi_target_duration(run), 18.0);  // 90 s × 2 s / 10 s
  const task::TaskConfig m = multi_target_task(run, 18.0);
  EXPECT_DOUBLE_EQ(m.duration, 18.0);
  ASSERT_EQ(m.boxes.size(), 5u);
  ASSERT_EQ(m.targets.size(), 5u);
  const double starts[] = {0, 2, 6, 10, 14};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(m.targets[k].t_start, starts[k], 1e-12) << k;
    EXPECT_EQ(m.targets[k].box, k);
  }
  EXPECT_DOUBLE_EQ(m.dt_frac, 0.8);  // the run's engine settings
}

TEST(Recordings, PlansTheBestRobotsAndTheMultiTargetTest) {
  test::ScratchResults dir("plan");
  const Results results = read_results(dir.str());
  const std::vector<Recording> plan = plan_recordings(results);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0].name, "ground_ground");
  EXPECT_DOUBLE_EQ(plan[0].task.duration, 0.1);
  EXPECT_EQ(plan[1].name, "multi_target_ground");
  EXPECT_TRUE(plan[1].multi_target);
  EXPECT_NEAR(plan[1].task.duration, 0.9, 1e-12);
  RecordingOptions none;
  none.multi_target_duration = 0;
  EXPECT_EQ(plan_recordings(results, none).size(), 1u);
}

TEST(Recordings, PlansFig10sRobotInBothEnvironmentsAndFig12InEach) {
  test::ScratchResults dir("plan-both");
  // Condition both: robot files in both environments (those of ground/run-000), and one run config.
  for (const char* env : {"ground", "water"}) {
    fs::create_directories(dir.path / "both/run-000/best" / env);
    fs::copy_file(dir.path / "ground/run-000/best/ground/gen-0002.json",
                  dir.path / "both/run-000/best" / env / "gen-0002.json");
  }
  std::ofstream(dir.path / "both/run-000/config.toml") << "[task]\nduration = 0.2\n";
  const std::vector<Recording> plan = plan_recordings(read_results(dir.str()));
  std::vector<std::string> names;
  for (const Recording& r : plan) names.push_back(r.name);
  EXPECT_EQ(names, (std::vector<std::string>{"ground_ground", "both_ground", "both_water", "both_ground_in_water",
                                             "multi_target_ground", "multi_target_water"}));
  ASSERT_EQ(plan.size(), 6u);
  // Fig. 10: the final best ground robot of condition both, recorded in water with its run's settings.
  const Recording& in_water = plan[3];
  EXPECT_TRUE(in_water.same_robot);
  EXPECT_EQ(in_water.best.env, "ground");
  EXPECT_EQ(in_water.env.name, "water");
  EXPECT_EQ(in_water.best.robot_path, plan[1].best.robot_path);
  EXPECT_DOUBLE_EQ(in_water.task.duration, 0.2);
  EXPECT_EQ(same_robot_recordings(plan), (std::vector<std::size_t>{1, 3}));
  // Fig. 12: in ground the robot of condition ground, in water (no condition water) that of both.
  EXPECT_EQ(plan[4].best.condition, "ground");
  EXPECT_EQ(plan[4].env.name, "ground");
  EXPECT_EQ(plan[5].best.condition, "both");
  EXPECT_EQ(plan[5].best.env, "water");
  EXPECT_EQ(plan[5].env.name, "water");
  EXPECT_NEAR(plan[5].task.duration, 1.8, 1e-12);  // 90 s × 0.2 s / 10 s
  EXPECT_EQ(plan[5].task.targets.size(), 5u);
}

TEST(Paths, TargetNumbersOverlapNoNumberAndNoSquare) {
  // Two marks at one place, a third 1 voxel away, at a coarse scale (2 px per voxel length) and a
  // fine one: no box overlaps another.
  for (double scale : {2.0, 20.0}) {
    std::vector<TargetMark> marks = {{0, 0, "1", "", 0, 0}, {0, 0, "2", "", 0, 0}, {1, 0, "3", "", 0, 0}};
    place_target_labels(marks, scale);
    EXPECT_TRUE(test::labels_clear(marks, scale)) << scale;
  }
  // The multi-target layout: box 0 at (15, 0), boxes 1-4 around the origin.
  std::vector<TargetMark> five = {{15, 0, "1", "", 0, 0},
                                  {5, 14, "2", "", 0, 0},
                                  {-14, 5, "3", "", 0, 0},
                                  {-14, -5, "4", "", 0, 0},
                                  {5, -14, "5", "", 0, 0}};
  place_target_labels(five, 1.5);
  EXPECT_TRUE(test::labels_clear(five, 1.5));
  // Far apart, each number sits just outside its square, away from the others.
  std::vector<TargetMark> apart = {{10, 0, "1", "", 0, 0}, {-10, 0, "2", "", 0, 0}};
  place_target_labels(apart, 10);
  EXPECT_GT(apart[0].label_x, 10.0);
  EXPECT_LT(apart[0].label_x, 13.0);
  EXPECT_LT(apart[1].label_x, -10.0);
  EXPECT_NEAR(apart[0].label_y, 0.0, 1e-12);
  EXPECT_TRUE(test::labels_clear(apart, 10));
}

TEST(Paths, LaidOutNumbersStayClearAtTheScaleTheyAreDrawnAt) {
  PathFigure f;
  f.name = "targets";
  PathPanel p;
  for (int k = 0; k <= 10; ++k) p.robot.push_back({0.1 * k, -25.0 * k, 0});  // a long path: a coarse scale
  p.targets = {{15, 0, "1", "", 0, 0}, {5, 14, "2", "", 0, 0}, {-14, 5, "3", "", 0, 0}, {-14, -5, "4", "", 0, 0}};
  f.panels = {p, p};
  lay_out_path_figure(f);
  for (const PathPanel& q : f.panels) {
    EXPECT_TRUE(test::labels_clear(q.targets, q.axes.px_per_voxel));
    // The axes hold every number, and their scale is no coarser than the one the numbers were placed at.
    for (const TargetMark& m : q.targets) {
      const Box2 b = target_label_box(m, q.axes.px_per_voxel);
      EXPECT_GE(b.x0, q.axes.x0);
      EXPECT_LE(b.x1, q.axes.x1);
      EXPECT_GE(b.y0, q.axes.y0);
      EXPECT_LE(b.y1, q.axes.y1);
    }
    const PathAxes drawn = path_axes({q.axes.x0, q.axes.x1, q.axes.y0, q.axes.y1}, 420, 480);
    EXPECT_GE(drawn.px_per_voxel * 1.17, q.axes.px_per_voxel);  // path_axes pads 16 %
  }
}

TEST(Paths, PanelsAreNeverThinStripsAndTheirTicksAreFew) {
  // A path 250 voxel lengths along x and 3 across: y is drawn over at least half of x's span.
  const PathAxes a = path_axes({-250, 0, -1.5, 1.5}, 420, 480);
  EXPECT_LE((a.x1 - a.x0) / (a.y1 - a.y0), kMaxPathAspect + 1e-12);
  EXPECT_LE((a.x1 - a.x0) / a.x_step, 5.0);  // not "-250-200-150-100-50" crowded together
  EXPECT_LE((a.y1 - a.y0) / a.y_step, 5.0);
  EXPECT_GE(a.x0, -300.0);
  EXPECT_LE(a.x1, 50.0);
}

TEST(Paths, SharedAxesGiveEveryPanelTheSameRangesAndScale) {
  PathFigure f;
  f.name = "same";
  f.shared_axes = true;
  PathPanel small, large;
  small.robot = {{0, 0, 0}, {1, 1, 0}};
  large.robot = {{0, 0, 0}, {1, 40, 10}};
  f.panels = {small, large};
  lay_out_path_figure(f);
  EXPECT_EQ(f.panels[0].axes.x0, f.panels[1].axes.x0);
  EXPECT_EQ(f.panels[0].axes.x1, f.panels[1].axes.x1);
  EXPECT_EQ(f.panels[0].axes.y0, f.panels[1].axes.y0);
  EXPECT_EQ(f.panels[0].axes.y1, f.panels[1].axes.y1);
  EXPECT_EQ(f.panels[0].axes.px_per_voxel, f.panels[1].axes.px_per_voxel);
  const std::string script = path_gnuplot_script(f);
  const std::string range = "set xrange [" + gnuplot_number(f.panels[0].axes.x0);
  EXPECT_NE(script.find(range), script.rfind(range)) << script;
}

TEST(Paths, AnAxisOfAlmostNoSpanGetsASensibleRange) {
  PathFigure f;
  f.name = "flat";
  f.title = "a robot moving along x only";
  PathPanel p;
  for (int k = 0; k <= 10; ++k) p.robot.push_back({0.1 * k, 0.5 * k, 1e-12 * (k % 2)});
  f.panels.push_back(p);
  lay_out_path_figure(f);
  const std::string script = path_gnuplot_script(f);
  // y over max(kMinPathSpan, x's padded span 5.8 / kMaxPathAspect) around y = 0.
  EXPECT_NE(script.find("set yrange [-2:2]\n"), std::string::npos) << script;
  EXPECT_NE(script.find("set xrange [-0.4:5.4]\n"), std::string::npos) << script;
  test::ScratchResults dir("flat");
  draw_path_figure(f, dir.str());
  const std::string svg = test::read_file((dir.path / "flat.svg").string());
  EXPECT_EQ(svg.find("e-1"), std::string::npos);  // no tick label like 1e-12
}

TEST(Paths, TheRobotPathIsItsCentreOfMassAsTheTaskComputesIt) {
  test::ScratchResults dir("paths");
  const Results results = read_results(dir.str());
  RecordingOptions o;
  o.multi_target_duration = 0.2;
  const std::vector<Recording> plan = plan_recordings(results, o);
  ASSERT_EQ(plan.size(), 2u);
  const std::vector<task::EvaluationResult> r = record(plan, dir.str());
  const TrajectoryFile t = read_trajectory((dir.path / "ground_ground.json").string());
  const double s = t.voxel_size;
  const Path robot = robot_path(t, plan[0].density());
  ASSERT_EQ(robot.size(), t.frames.size());
  // Positions are written to 1 µm = 1e-4 voxel lengths.
  EXPECT_NEAR(robot.front().x, r[0].robot_start.x / s, 2e-4);
  EXPECT_NEAR(robot.front().y, r[0].robot_start.y / s, 2e-4);
  EXPECT_NEAR(robot.back().x, r[0].robot_end.x / s, 2e-4);
  EXPECT_NEAR(robot.back().y, r[0].robot_end.y / s, 2e-4);
  EXPECT_DOUBLE_EQ(robot.front().t, 0.0);
  const Path box = box_path(t, 0);
  EXPECT_NEAR(box.front().x, 15.0, 1e-4);
  EXPECT_NEAR(box.back().x, r[0].box_end[0].x / s, 2e-4);

  const TrajectoryFile m = read_trajectory((dir.path / "multi_target_ground.json").string());
  const PathPanel panel = path_panel("", m, plan[1].density(), true);
  ASSERT_EQ(panel.boxes.size(), 5u);
  ASSERT_EQ(panel.targets.size(), 5u);
  EXPECT_NEAR(panel.targets[1].x, 5.0, 1e-4);  // box 1 at (5, 14)
  EXPECT_NEAR(panel.targets[1].y, 14.0, 1e-4);
  EXPECT_EQ(panel.targets[0].label, "1: box 0 from 0 s");
  EXPECT_EQ(panel.targets[0].number, "1");
  // The numbers outwards from the marks' centre: box 0 at (15, 0) has its number to its right.
  std::vector<TargetMark> marks = panel.targets;
  place_target_labels(marks, 2.0);
  EXPECT_GT(marks[0].label_x, 15.0);
}

TEST(Recordings, FrameHeadingsTellEveryRecordingOfAnEnvironmentApart) {
  Recording best_water, ground_robot_in_water, multi;
  best_water.best.condition = ground_robot_in_water.best.condition = "both";
  best_water.best.env = "water";
  ground_robot_in_water.best.env = "ground";
  ground_robot_in_water.same_robot = true;
  multi.best.condition = "water";
  multi.best.env = "water";
  multi.multi_target = true;
  EXPECT_EQ(frame_heading(best_water), "both");
  EXPECT_EQ(frame_heading(ground_robot_in_water), "both, the best ground robot");
  EXPECT_EQ(frame_heading(multi), "multi-target, best water robot of water");
}

TEST(Paths, AFigureWithOneKeyDrawsItOnceBelowEveryPanel) {
  PathFigure f;
  f.name = "keys";
  f.one_key = true;
  PathPanel p;
  p.robot = {{0, 0, 0}, {1, 1, 0}};
  f.panels = {p, p};
  lay_out_path_figure(f);
  const std::string script = path_gnuplot_script(f);
  const std::string key = "set key at screen 0.5, screen 0.02 center bottom horizontal\n";
  EXPECT_NE(script.find(key), std::string::npos);
  EXPECT_LT(script.find(key), script.find("unset key\n"));
  // Once per terminal (PNG, SVG): two keys and two panels without.
  EXPECT_EQ(script.find(key, script.find(key) + 1), script.rfind(key));
}

}  // namespace
}  // namespace evovox::report
