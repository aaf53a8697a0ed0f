// The voxel renderer: colours, shading and positions of a known body; the morphology panel.
#include <gtest/gtest.h>

#include <cstdint>

#include <filesystem>

#include "develop/materials.h"
#include "report/render.h"
#include "report_test_util.h"

namespace evovox::report {
namespace {

develop::Robot two_voxels() {
  develop::Robot robot;
  robot.palette = develop::paper_palette();
  robot.cells = {{0, 0, 0, develop::kHardMuscle}, {1, 0, 0, develop::kBone}};
  return robot;
}

TEST(Render, PaperColoursByMaterialName) {
  const std::vector<develop::RobotMaterial> palette = develop::paper_palette();
  const Rgb red = material_colour(palette[develop::kHardMuscle]);
  EXPECT_DOUBLE_EQ(red.r, 1.0);
  EXPECT_DOUBLE_EQ(red.g, 0.0);
  const Rgb orange = material_colour(palette[develop::kSoftMuscle]);
  EXPECT_DOUBLE_EQ(orange.g, 0.5);
  const Rgb cyan = material_colour(palette[develop::kFat]);
  EXPECT_DOUBLE_EQ(cyan.g, 1.0);
  EXPECT_DOUBLE_EQ(cyan.b, 1.0);
  develop::RobotMaterial bone;  // no rgba in the file: still the paper's blue
  bone.name = "bone";
  EXPECT_DOUBLE_EQ(material_colour(bone).b, 1.0);
  develop::RobotMaterial other;
  other.name = "box";
  other.rgba = {0.2f, 0.4f, 0.6f, 1.0f};
  EXPECT_NEAR(material_colour(other).g, 0.4, 1e-6);
}

TEST(Render, TwoVoxelBodyHasTheExpectedColoursAtTheExpectedPixels) {
  const test::ScratchResults dir("render");
  const std::string path = (dir.path / "two.png").string();
  write_body_png(two_voxels(), path, 200, 160);
  const test::Pixels px = test::read_png(path);
  ASSERT_EQ(px.width, 200);
  ASSERT_EQ(px.height, 160);
  const IsoView view = fit_cells(two_voxels().cells, 8, 8, 184, 144);  // margin 5 % of 160
  const auto at = [&](double x, double y, double z) {
    double u = 0, v = 0;
    view.project(x, y, z, u, v);
    return px.at(static_cast<int>(u), static_cast<int>(v));
  };
  EXPECT_TRUE(test::near(at(0.5, 0.5, 1.0), 255, 0, 0)) << std::hex << at(0.5, 0.5, 1.0);  // muscle top: red
  EXPECT_TRUE(test::near(at(1.5, 0.5, 1.0), 0, 0, 255)) << std::hex << at(1.5, 0.5, 1.0);  // bone top: blue
  EXPECT_TRUE(test::near(at(2.0, 0.5, 0.5), 0, 0, 191)) << std::hex << at(2.0, 0.5, 0.5);  // bone +x: 75 %
  EXPECT_TRUE(test::near(at(0.5, 1.0, 0.5), 140, 0, 0)) << std::hex << at(0.5, 1.0, 0.5);  // muscle +y: 55 %
  EXPECT_TRUE(test::near(at(1.5, 1.0, 0.5), 0, 0, 140)) << std::hex << at(1.5, 1.0, 0.5);  // bone +y: 55 %
  EXPECT_EQ(px.at(2, 2), 0xffffffu);                                                       // background
  EXPECT_EQ(px.at(197, 157), 0xffffffu);
  // The picture fills the image: the body spans most of its width.
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  view.project(0, 1, 0, u0, v0);
  view.project(2, 0, 1, u1, v1);
  EXPECT_GT(u1 - u0, 140);
}

TEST(Render, PanelGenerationsAreEvenlySpaced) {
  EXPECT_EQ(panel_generations(200, 6), (std::vector<int>{0, 40, 80, 120, 160, 200}));
  EXPECT_EQ(panel_generations(2, 6), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(panel_generations(0, 6), (std::vector<int>{0}));
  EXPECT_EQ(panel_generations(10, 3), (std::vector<int>{0, 5, 10}));
}

TEST(Render, RobotsOfAPanelShareTheScaleOfTheLargest) {
  develop::Robot small, large;
  small.cells = {{0, 0, 0, 0}};
  large.cells = {{0, 0, 0, 0}, {1, 0, 0, 0}, {2, 0, 0, 0}};
  const double scale = shared_scale({small, large}, 150, 140);
  EXPECT_DOUBLE_EQ(scale, fit_cells(large.cells, 0, 0, 150, 140).scale);
  EXPECT_LT(scale, fit_cells(small.cells, 0, 0, 150, 140).scale);
  // Drawn at that scale, centred in its rectangle.
  const IsoView v = centre_cells(small.cells, scale, 10, 20, 150, 140);
  EXPECT_DOUBLE_EQ(v.scale, scale);
  const IsoView fitted = fit_cells(small.cells, 10, 20, 150, 140);
  double u = 0, w = 0, uf = 0, wf = 0;
  v.project(0.5, 0.5, 0.5, u, w);
  fitted.project(0.5, 0.5, 0.5, uf, wf);
  EXPECT_NEAR(u, uf, 1e-9);  // the cell's centre stays at the rectangle's centre
  EXPECT_NEAR(w, wf, 1e-9);
}

TEST(Render, MorphologyPanelShowsTheBestRobotsOfEachRun) {
  const test::ScratchResults dir("panel");
  const Results results = read_results(dir.str());
  const std::string path = (dir.path / "panel.png").string();
  ASSERT_TRUE(write_morphology_panel(results, "ground", "ground", path));
  const test::Pixels px = test::read_png(path);
  EXPECT_EQ(px.width, 80 + 170 * 3 + 10);   // generations 0, 1, 2
  EXPECT_EQ(px.height, 84 + 170 * 2 + 10);  // the key, runs 000, 001
  // The robots fill their cells (2- and 3-voxel bodies at the scale of the largest, not of the
  // 11³ design space): hundreds of pixels of each top colour.
  EXPECT_GT(px.count(0xff0000), 1000u);  // hard muscle tops
  EXPECT_GT(px.count(0x0000ff), 1000u);  // bone tops
  // The key's swatches (14 × 14 px each) in the four colours, above the cells.
  for (std::uint32_t colour : {0xff0000u, 0xff8000u, 0x0000ffu, 0x00ffffu}) {
    std::size_t in_key = 0;
    for (int y = 30; y < 50; ++y)
      for (int x = 0; x < px.width; ++x) in_key += px.at(x, y) == colour;
    EXPECT_GE(in_key, 14u * 14u) << std::hex << colour;
  }
  EXPECT_GT(px.count(0xff8000) + px.count(0xff7f00), 10u);  // the soft muscle of generation 2
  // No robot files in "both": no panel, nothing written.
  const std::string none = (dir.path / "none.png").string();
  EXPECT_FALSE(write_morphology_panel(results, "both", "water", none));
  EXPECT_FALSE(std::filesystem::exists(none));
}

}  // namespace
}  // namespace evovox::report
