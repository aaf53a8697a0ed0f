// The frame renderer: a known posed body (positions and quaternions) drawn with the expected
// colours at the expected pixels, and the default camera's picture of a recording.
#include <gtest/gtest.h>

#include <cmath>

#include "report/colours.h"
#include "report/frame_render.h"
#include "report/trajectory_file.h"
#include "report_test_util.h"

namespace evovox::report {
namespace {

constexpr double kS = 0.01;

// A trajectory of one frame: voxels (material, position) all with orientation q (w, x, y, z).
TrajectoryFile posed(const std::vector<std::pair<int, std::array<double, 3>>>& voxels, std::array<double, 4> q) {
  TrajectoryFile t;
  t.source = "test";
  t.env = "ground";
  t.voxel_size = kS;
  t.palette = {{"hard muscle", {1, 0, 0, 1}, false},
               {"soft muscle", {1, 0.5, 0, 1}, false},
               {"bone", {0, 0, 1, 1}, false},
               {"fat", {0, 1, 1, 1}, false},
               {"box", {1, 0.85, 0, 1}, true}};
  TrajectoryFrame f;
  for (const auto& [material, p] : voxels) {
    t.voxels.push_back({material == 4 ? 0 : -1, material});
    f.p.insert(f.p.end(), p.begin(), p.end());
    f.q.insert(f.q.end(), q.begin(), q.end());
  }
  t.frames.push_back(f);
  return t;
}

// Looking straight down: screen right is +x, screen up is +y; `scale` px per metre (2000: 20 per voxel).
FrameCamera top_down(double scale = 2000) {
  FrameCamera c;
  c.azimuth = -kPi / 2;
  c.elevation = kPi / 2;
  c.scale = scale;
  c.look_at = {0, 0, 0};
  return c;
}

std::uint32_t pixel_at(const test::Pixels& px, const FrameCamera& cam, double x, double y, double z) {
  const double p[3] = {x, y, z};
  double u = 0, v = 0, d = 0;
  cam.project(p, px.width, px.height, u, v, d);
  return px.at(static_cast<int>(u), static_cast<int>(v));
}

TEST(FrameRender, FaceShadeIsFullForTopFaces) {
  const double up[3] = {0, 0, 1}, down[3] = {0, 0, -1}, east[3] = {1, 0, 0}, north[3] = {0, 1, 0};
  EXPECT_DOUBLE_EQ(face_shade(up), 1.0);
  EXPECT_LT(face_shade(down), face_shade(north));
  EXPECT_GT(face_shade(east), face_shade(north));  // lit from the front right
}

TEST(FrameRender, ARotatedTwoVoxelBodyIsDrawnInItsPose) {
  test::ScratchResults dir("frame");
  // Muscle at the origin and bone one voxel along x, turned 90° about z: the bone is now at +y.
  const double c = std::sqrt(0.5);
  const TrajectoryFile t = posed({{0, {0, 0, 0}}, {2, {0, kS, 0}}}, {c, 0, 0, c});
  const FrameCamera cam = top_down();
  const std::string path = (dir.path / "two.png").string();
  write_frame_png(t, 0, cam, 200, 160, "", path);
  const test::Pixels px = test::read_png(path);
  ASSERT_EQ(px.width, 200);
  ASSERT_EQ(px.height, 160);
  const double top = 0.5 * kS;
  EXPECT_TRUE(test::near(pixel_at(px, cam, 0, 0, top), 255, 0, 0)) << std::hex << pixel_at(px, cam, 0, 0, top);
  EXPECT_TRUE(test::near(pixel_at(px, cam, 0, kS, top), 0, 0, 255)) << std::hex << pixel_at(px, cam, 0, kS, top);
  // Where the unturned body had its bone there is floor now (light grey, not blue).
  const std::uint32_t floor = pixel_at(px, cam, kS, 0, top);
  EXPECT_GT(test::channel(floor, 0), 150) << std::hex << floor;
  EXPECT_NEAR(test::channel(floor, 16), test::channel(floor, 0), 20) << std::hex << floor;
  // The top view shows the bone on screen above the muscle (+y is up).
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0, d = 0;
  const double p0[3] = {0, 0, top}, p1[3] = {0, kS, top};
  cam.project(p0, 200, 160, u0, v0, d);
  cam.project(p1, 200, 160, u1, v1, d);
  EXPECT_NEAR(u0, u1, 1e-9);
  EXPECT_NEAR(v0 - v1, 20.0, 1e-9);
}

TEST(FrameRender, TheOrientationTurnsTheCube) {
  // One voxel turned 45° about z: its top is a diamond reaching 0.707 voxel along x, and the
  // corner region of the unturned square is empty.
  const double a = kPi / 8;
  const TrajectoryFile t = posed({{2, {0, 0, 0}}}, {std::cos(a), 0, 0, std::sin(a)});
  const FrameCamera cam = top_down(6000);  // 60 px per voxel
  test::ScratchResults dir("frame45");
  const std::string path = (dir.path / "diamond.png").string();
  write_frame_png(t, 0, cam, 200, 160, "", path);
  const test::Pixels px = test::read_png(path);
  const double top = 0.5 * kS;
  EXPECT_TRUE(test::near(pixel_at(px, cam, 0.62 * kS, 0, top), 0, 0, 255))
      << std::hex << pixel_at(px, cam, 0.62 * kS, 0, top);
  EXPECT_TRUE(test::near(pixel_at(px, cam, 0, -0.62 * kS, top), 0, 0, 255));
  EXPECT_FALSE(test::near(pixel_at(px, cam, 0.45 * kS, 0.45 * kS, top), 0, 0, 255, 60));
  EXPECT_FALSE(test::near(pixel_at(px, cam, -0.45 * kS, -0.45 * kS, top), 0, 0, 255, 60));
}

// The floor's colour at a pixel of bare floor, as (r, g, b).
std::array<int, 3> floor_colour(const TrajectoryFile& t) {
  const FrameCamera cam = top_down();
  const std::string rgb = frame_rgb(t, 0, cam, 200, 200, "");
  double u = 0, v = 0, d = 0;
  const double p[3] = {0.03, 0.03, -0.5 * kS};  // away from the voxel at the origin
  cam.project(p, 200, 200, u, v, d);
  const std::size_t i = 3 * (static_cast<std::size_t>(v) * 200 + static_cast<std::size_t>(u));
  return {static_cast<unsigned char>(rgb[i]), static_cast<unsigned char>(rgb[i + 1]),
          static_cast<unsigned char>(rgb[i + 2])};
}

// A liquid is drawn as water (a bluish floor) by the medium the recording names, whatever the
// environment is called; an older recording without it falls back to the presets' names.
TEST(FrameRender, ALiquidIsDrawnAsWaterByItsDensityNotItsName) {
  TrajectoryFile murky = posed({{0, {0, 0, 0}}}, {1, 0, 0, 0});
  murky.env = "murky";
  murky.fluid_density = 1100.0;
  const std::array<int, 3> liquid = floor_colour(murky);
  EXPECT_GT(liquid[2], liquid[0] + 20) << "bluish";
  TrajectoryFile foggy = murky;
  foggy.fluid_density = 1.2;
  const std::array<int, 3> gas = floor_colour(foggy);
  EXPECT_LT(std::abs(gas[2] - gas[0]), 10) << "grey";
  TrajectoryFile old_water = murky;  // no fluid_density: the name decides
  old_water.env = "water";
  old_water.fluid_density = std::nan("");
  EXPECT_EQ(floor_colour(old_water), liquid);
  old_water.env = "murky";
  EXPECT_EQ(floor_colour(old_water), gas);
  EXPECT_TRUE(drawn_as_water("ground", 995.0));
  EXPECT_FALSE(drawn_as_water("water", 0.0));
}

TEST(FrameRender, TheDefaultCameraShowsRobotBoxAndFloorAndTheText) {
  std::vector<std::pair<int, std::array<double, 3>>> voxels = {{0, {0, 0, 0}}, {2, {kS, 0, 0}}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) voxels.push_back({4, {(14 + i) * kS, (j - 1) * kS, k * kS}});
  const TrajectoryFile t = posed(voxels, {1, 0, 0, 0});
  const FrameCamera cam = fit_camera(t, 320, 240);
  const std::string rgb = frame_rgb(t, 0, cam, 320, 240, "t = 0.000 s");
  ASSERT_EQ(rgb.size(), 320u * 240 * 3);
  int red = 0, blue = 0, yellow = 0, dark = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    const int r = static_cast<unsigned char>(rgb[i]), g = static_cast<unsigned char>(rgb[i + 1]),
              b = static_cast<unsigned char>(rgb[i + 2]);
    red += r > 200 && g < 40 && b < 40;
    blue += b > 200 && r < 40 && g < 40;
    yellow += r > 200 && g > 170 && b < 40;
    dark += r < 60 && g < 60 && b < 60;  // the text
  }
  EXPECT_GT(red, 20);
  EXPECT_GT(blue, 20);
  EXPECT_GT(yellow, 300);
  EXPECT_GT(dark, 30);
  // The camera follows the robot: moved by the robot's displacement.
  TrajectoryFile moved = t;
  TrajectoryFrame f = t.frames[0];
  for (std::size_t i = 0; i < 2; ++i) f.p[3 * i] += 0.05;
  moved.frames.push_back(f);
  const FrameCamera follow = follow_camera(cam, moved, 1);
  EXPECT_NEAR(follow.look_at[0] - cam.look_at[0], 0.05, 1e-12);
  EXPECT_NEAR(follow.look_at[1], cam.look_at[1], 1e-12);
  EXPECT_NEAR(follow.look_at[2], cam.look_at[2], 1e-12);
}

}  // namespace
}  // namespace evovox::report
