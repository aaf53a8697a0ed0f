// Videos: frame count and duration (ffprobe), `evovox evaluate --video`, and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "base/error.h"
#include "io/robot_json.h"
#include "physics/environment.h"
#include "report/trajectory_file.h"
#include "report/video.h"
#include "report_test_util.h"
#include "task/evaluate.h"
#include "task/scene.h"
#include "task/trajectory.h"

namespace evovox::report {
namespace {

namespace fs = std::filesystem;

const std::string kRobot =
    std::string(EVOVOX_TEST_DATA) + "/report/experiment/ground/run-000/best/ground/gen-0002.json";

// ffprobe's frame count and duration (s) of the video stream; {-1, -1} if it cannot read it.
std::pair<int, double> probe(const std::string& path) {
  const test::Command r = test::run(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,duration -of csv=p=0 '" +
      path + "'");
  double duration = -1;
  int frames = -1;
  // "duration,nb_read_frames", e.g. "0.500000,15"
  if (std::sscanf(r.output.c_str(), "%lf,%d", &duration, &frames) != 2) return {-1, -1.0};
  return {frames, duration};
}

TEST(Video, FrameCountFollowsTheDurationAndRate) {
  EXPECT_EQ(video_frame_count(0.5, 30), 15);
  EXPECT_EQ(video_frame_count(2.0, 30), 60);
  EXPECT_EQ(video_frame_count(0.37, 30), 11);  // a run that diverged at 0.37 s
  EXPECT_EQ(video_frame_count(0.0, 30), 1);
}

// A robot (hard muscle, bone) moving 0.2 m along x between two frames, next to a box that stays.
TrajectoryFile moving_robot() {
  TrajectoryFile t;
  t.source = "test";
  t.env = "ground";
  t.duration = 1.0;
  t.palette = {{"hard muscle", {1, 0, 0, 1}, false},
               {"soft muscle", {1, 0.5, 0, 1}, false},
               {"bone", {0, 0, 1, 1}, false},
               {"box", {1, 0.85, 0, 1}, true}};
  t.voxels = {{-1, 0}, {-1, 2}, {0, 3}};
  for (double x : {0.0, 0.2}) {
    TrajectoryFrame f;
    f.t = x * 5;  // 0 and 1 s
    f.target = 0;
    f.p = {x, 0, 0, x + 0.01, 0, 0, 0.15, 0, 0};
    f.q = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    t.frames.push_back(f);
  }
  return t;
}

TEST(Video, TheFixedCameraStandsStillAndFramesTheWholePath) {
  const TrajectoryFile t = moving_robot();
  VideoOptions o;
  const FrameCamera start = video_start_camera(t, o);
  for (int frame = 0; frame < 2; ++frame) {
    const FrameCamera cam = video_camera_at(start, t, frame, o);
    EXPECT_EQ(cam.look_at, start.look_at);
    EXPECT_EQ(cam.scale, start.scale);
    for (std::size_t i = 0; i < t.voxels.size(); ++i) {  // every voxel of every frame in the picture
      double u = 0, v = 0, d = 0;
      cam.project(&t.frames[static_cast<std::size_t>(frame)].p[3 * i], o.width, o.height, u, v, d);
      EXPECT_TRUE(u > 0 && u < o.width && v > 0 && v < o.height) << frame << " " << i << ": " << u << ", " << v;
    }
  }
  o.camera = VideoCamera::Follow;
  const FrameCamera follow = video_start_camera(t, o);
  EXPECT_NEAR(video_camera_at(follow, t, 1, o).look_at[0] - follow.look_at[0], 0.2, 1e-12);
  EXPECT_GT(follow.scale, start.scale);  // framing frame 0 only: closer
}

TEST(Video, TheOverlayHoldsTheEnvironmentTimeFitnessAndMaterialKey) {
  const TrajectoryFile t = moving_robot();
  VideoOptions o;
  FrameOverlay overlay = video_overlay(t, 1, 0.5, o);
  ASSERT_EQ(overlay.lines.size(), 1u);  // no masses: no fitness
  EXPECT_EQ(overlay.lines[0], "ground, t = 0.500 s of 1.000 s");
  EXPECT_TRUE(overlay.material_key);
  o.fitness.voxel_mass = {1.0, 1.0, 1.0};
  o.fitness.unit = 0.01;
  overlay = video_overlay(t, 1, 0.5, o);
  ASSERT_EQ(overlay.lines.size(), 2u);
  // The box did not move (D_box 0); the robot's centre (0.205, 0, 0) is 0.055 m = 5.5 voxels from it.
  EXPECT_EQ(overlay.lines[1], "fitness so far 0.1538");
  std::vector<std::string> names;
  for (const auto& [name, colour] : material_key(t)) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"hard muscle", "bone", "box"}));  // the materials in the scene
}

TEST(Video, TheFitnessSoFarEndsAtTheEvaluationsFitness) {
  test::ScratchResults dir("video-fitness");
  task::TaskConfig config;
  config.duration = 0.5;
  const develop::Robot robot = io::read_robot(kRobot);
  const physics::Environment env = physics::environment_preset("ground");
  const std::string traj = (dir.path / "t.json").string();
  const task::EvaluationResult r = task::evaluate_and_record(robot, env, config, traj, 30);
  const TrajectoryFile t = read_trajectory(traj);
  VideoFitness f;
  f.voxel_mass = task::compile_task(task::build_scene(robot, env, config)).model.mass;
  f.unit = robot.voxel_size;
  // Positions are recorded to 1 µm, a ten-thousandth of a voxel.
  EXPECT_NEAR(fitness_so_far(t, static_cast<int>(t.frames.size()) - 1, f), r.fitness, 1e-5);
  const double start_distance = physics::length(r.box_start[0] - r.robot_start) / robot.voxel_size;
  EXPECT_NEAR(fitness_so_far(t, 0, f), task::fitness_value(0.0, start_distance), 1e-5);  // the box not yet moved
  EXPECT_TRUE(std::isnan(fitness_so_far(t, 0, VideoFitness{})));
}

TEST(Video, HalfASecondAt30FpsIs15Frames) {
  test::ScratchResults dir("video");
  task::TaskConfig config;
  config.duration = 0.5;
  const std::string traj = (dir.path / "t.json").string();
  task::evaluate_and_record(io::read_robot(kRobot), physics::environment_preset("ground"), config, traj, 30);
  const TrajectoryFile t = read_trajectory(traj);
  EXPECT_EQ(recorded_frame_at(t, 0.0), 0);
  EXPECT_EQ(recorded_frame_at(t, 10.0 / 30), 10);
  const std::string out = (dir.path / "v.mp4").string();
  VideoOptions o;
  o.width = 160, o.height = 120;
  EXPECT_EQ(write_video(t, out, o), 15);
  const auto [frames, duration] = probe(out);
  EXPECT_EQ(frames, 15);
  EXPECT_NEAR(duration, 0.5, 0.02);
  for (const fs::directory_entry& e : fs::directory_iterator(dir.path))  // no temporary files left
    EXPECT_EQ(e.path().filename().string().rfind(".v.tmp", 0), std::string::npos) << e.path();
  o.width = 161;
  EXPECT_THROW(write_video(t, out, o), InputError);
}

TEST(VideoCommand, EvaluateWritesAVideo) {
  test::ScratchResults dir("video-cli");
  const std::string out = (dir.path / "run.mp4").string();
  const test::Command r = test::run(std::string(EVOVOX_BINARY) + " evaluate " + kRobot +
                                    " --env ground --duration 0.5 --video " + out + " --video-size 160x120");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + out + " (15 frames, 160x120, 30 fps)"), std::string::npos) << r.output;
  EXPECT_EQ(probe(out).first, 15);
  // From a --record file at another rate: the video keeps its own rate.
  const std::string traj = (dir.path / "t.json").string();
  const test::Command both =
      test::run(std::string(EVOVOX_BINARY) + " evaluate " + kRobot + " --env water --duration 0.5 --record " + traj +
                " --video " + out + " --video-fps 10 --video-size 160x120");
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_TRUE(fs::exists(traj));
  const auto [frames, duration] = probe(out);
  EXPECT_EQ(frames, 5);
  EXPECT_NEAR(duration, 0.5, 0.02);
  const test::Command follow =
      test::run(std::string(EVOVOX_BINARY) + " evaluate " + kRobot + " --env ground --duration 0.2 --video " + out +
                " --video-size 160x120 --camera follow");
  EXPECT_EQ(follow.exit_code, 0) << follow.output;
  const test::Command bad = test::run(std::string(EVOVOX_BINARY) + " evaluate " + kRobot +
                                      " --env ground --duration 0.2 --video " + out + " --camera orbit");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("--camera"), std::string::npos) << bad.output;
}

TEST(VideoCommand, ErrorsAreClearAndLeaveNoFile) {
  test::ScratchResults dir("video-errors");
  const std::string out = (dir.path / "x.mp4").string();
  const std::string base = std::string(EVOVOX_BINARY) + " evaluate " + kRobot + " --duration 0.1 --video " + out;
  const test::Command no_ffmpeg = test::run("PATH=/nonexistent " + base + " --env ground");
  EXPECT_EQ(no_ffmpeg.exit_code, 1);
  EXPECT_NE(no_ffmpeg.output.find("ffmpeg not found"), std::string::npos) << no_ffmpeg.output;
  const test::Command size = test::run(base + " --env ground --video-size 641x480");
  EXPECT_EQ(size.exit_code, 1);
  EXPECT_NE(size.output.find("--video-size"), std::string::npos) << size.output;
  const test::Command word = test::run(base + " --env ground --video-size big");
  EXPECT_EQ(word.exit_code, 1);
  EXPECT_NE(word.output.find("--video-size: expected WIDTHxHEIGHT"), std::string::npos) << word.output;
  const test::Command two = test::run(base + " --env ground,water");
  EXPECT_EQ(two.exit_code, 1);
  EXPECT_NE(two.output.find("--video: give exactly one --env"), std::string::npos) << two.output;
  const test::Command folder = test::run(std::string(EVOVOX_BINARY) + " evaluate " + kRobot +
                                         " --duration 0.1 --env ground --video /nonexistent/dir/x.mp4");
  EXPECT_EQ(folder.exit_code, 3);  // an output that cannot be written (README.md, "Exit codes")
  EXPECT_NE(folder.output.find("/nonexistent/dir/x.mp4"), std::string::npos) << folder.output;
  // ffmpeg itself fails (no container for the extension): its message, and nothing left behind.
  const std::string odd = (dir.path / "x.nosuchformat").string();
  const test::Command failed =
      test::run(std::string(EVOVOX_BINARY) + " evaluate " + kRobot + " --duration 0.1 --env ground --video " + odd);
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_NE(failed.output.find(odd + ": ffmpeg failed"), std::string::npos) << failed.output;
  EXPECT_FALSE(fs::exists(odd));
  EXPECT_FALSE(fs::exists(out));
  for (const fs::directory_entry& e : fs::directory_iterator(dir.path))  // no temporary video or log
    EXPECT_EQ(e.path().filename().string().rfind(".x.tmp", 0), std::string::npos) << e.path();
}

}  // namespace
}  // namespace evovox::report
