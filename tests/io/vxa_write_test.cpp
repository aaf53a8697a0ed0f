// Writing VXA: round trips through read_vxa, what other programs need, and atomic files.
#include "io/vxa_write.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <pugixml.hpp>

#include "base/error.h"
#include "io/vxa_read.h"
#include "vxa_test_helpers.h"

namespace evovox::io {
namespace {

using testing::expect_same_scene;
using testing::input_error;
using testing::vxa_data;
namespace fs = std::filesystem;

physics::SceneDef round_trip(const physics::SceneDef& scene) {
  return read_vxa_string(write_vxa_string(scene), "written.vxa");
}

// A scene that uses every field a VXA holds, with values that are not defaults.
physics::SceneDef rich_scene() {
  physics::SceneDef scene;
  auto& s = scene.settings;
  s.voxel_size = 0.015;
  s.dt_frac = 0.7;
  s.bond_damping = 0.8;
  s.collision_damping = 0.3;
  s.global_damping = 1.8e-5;
  s.gravity = false;
  s.gravity_acc = -3.7;
  s.floor = false;
  s.collisions = true;
  s.temp_period = 0.125;
  s.expansion = false;
  s.max_speed = 50;
  s.max_strain = 10;
  s.collision_margin = 0.5;
  s.duration = 10;
  s.fluid = {true, 995, 1.3, physics::DragMode::OneSided};
  physics::Material muscle;
  muscle.name = "hard muscle";
  muscle.youngs_modulus = 1e7;
  muscle.density = 1100;
  muscle.cte = 0.02;
  muscle.mu_static = 0.6;
  muscle.mu_kinetic = 0.5;
  muscle.rgba = {0.9f, 0.1f, 0.1f, 1.0f};
  physics::Material bone = muscle;
  bone.name = "bone & <marrow>";
  bone.density = 2000;
  bone.fixed = true;
  bone.rgba = {0.1f, 0.2f, 0.3f, 0.4f};
  scene.materials = {muscle, bone};
  scene.lattice = {4, 3, 2};
  const double phases[] = {0.1, 2.0, -1.0, std::numbers::pi, 0.0, 1e-3};
  int k = 0;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) {
        if ((x + y + z) % 3 == 0) continue;
        physics::VoxelDef v;
        v.cell = {x, y, z};
        v.material = k % 2;
        v.amplitude = 7;
        v.phase = phases[k % 6];
        scene.voxels.push_back(v);
        ++k;
      }
  return scene;
}

TEST(VxaWrite, RoundTripsEveryField) {
  const physics::SceneDef scene = rich_scene();
  expect_same_scene(round_trip(scene), scene);
}

TEST(VxaWrite, RoundTripsTheReferenceRobot) {
  const auto scene = read_vxa(std::string(EVOVOX_TEST_DATA) + "/voxelyze/blob110.vxa");
  expect_same_scene(round_trip(scene), scene);
}

TEST(VxaWrite, RoundTripsEachTestScene) {
  for (const char* name : {"ascii.vxa", "legacy.vxa", "constant_temperature.vxa", "voxcraft.vxa", "fluid.vxa",
                           "evosoro_fluid.vxa", "ascii_many_materials.vxa"}) {
    SCOPED_TRACE(name);
    const auto scene = read_vxa(vxa_data(name));
    expect_same_scene(round_trip(scene), scene);
  }
}

TEST(VxaWrite, ManyPhasesRoundTripExactly) {
  physics::SceneDef scene;
  scene.materials.resize(1);
  scene.lattice = {100, 10, 1};
  for (int i = 0; i < 1000; ++i) {
    physics::VoxelDef v;
    v.cell = {i % 100, i / 100, 0};
    v.amplitude = 1;
    v.phase = std::sin(i * 12.9898) * 43.758;  // arbitrary values, positive and negative
    scene.voxels.push_back(v);
  }
  expect_same_scene(round_trip(scene), scene);
}

TEST(VxaWrite, PhaseRadiansOnlyWhereCyclesCannotBeExact) {
  // Multiples of 1/8 cycle come back exactly from PhaseOffset alone.
  const std::string simple = write_vxa_string(read_vxa(vxa_data("ascii.vxa")));
  EXPECT_NE(simple.find("<PhaseOffset>"), std::string::npos);
  EXPECT_EQ(simple.find("<PhaseRadians>"), std::string::npos);
  // 0.1 rad is not 2*pi times any double: the exact value goes in PhaseRadians.
  physics::SceneDef scene = rich_scene();
  const std::string exact = write_vxa_string(scene);
  EXPECT_NE(exact.find("<PhaseRadians>"), std::string::npos);
}

TEST(VxaWrite, PerVoxelAmplitudesAndAnOffsetRoundTrip) {
  physics::SceneDef scene = rich_scene();
  scene.settings.temp_offset = 2.5;
  scene.voxels[0].amplitude = 0;
  scene.voxels[1].amplitude = -3;
  scene.voxels[2].amplitude = 9;
  const std::string xml = write_vxa_string(scene);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(xml.c_str()));
  // TempAmplitude is the largest amplitude, for programs that know only one.
  EXPECT_STREQ(doc.select_node("/VXA/Environment/Thermal/TempAmplitude").node().text().get(), "9");
  EXPECT_TRUE(doc.select_node("/VXA/VXC/Structure/Amplitude"));
  expect_same_scene(round_trip(scene), scene);
}

TEST(VxaWrite, ConstantTemperatureRoundTrips) {
  physics::SceneDef scene = rich_scene();
  scene.settings.temp_offset = 10;
  for (auto& v : scene.voxels) v.amplitude = 0;
  expect_same_scene(round_trip(scene), scene);
}

TEST(VxaWrite, ManyMaterialsUseBase64) {
  physics::SceneDef scene;
  scene.materials.resize(12);
  scene.lattice = {12, 1, 1};
  for (int i = 0; i < 12; ++i) {
    scene.materials[i].youngs_modulus = 1e6 * (i + 1);
    physics::VoxelDef v;
    v.cell = {i, 0, 0};
    v.material = 11 - i;
    scene.voxels.push_back(v);
  }
  const std::string xml = write_vxa_string(scene);
  EXPECT_NE(xml.find("Compression=\"BASE64\""), std::string::npos);
  expect_same_scene(round_trip(scene), scene);
}

TEST(VxaWrite, LatticeGrowsToHoldTheVoxels) {
  physics::SceneDef scene;
  scene.materials.resize(1);
  scene.lattice = {1, 1, 1};
  physics::VoxelDef v;
  v.cell = {3, 0, 2};
  scene.voxels = {v};
  const auto back = round_trip(scene);
  EXPECT_EQ(back.lattice, (std::array<int, 3>{4, 1, 3}));
  ASSERT_EQ(back.voxels.size(), 1u);
  EXPECT_EQ(back.voxels[0].cell, v.cell);
}

TEST(VxaWrite, GroupsBecomeOneLattice) {
  physics::SceneDef scene = rich_scene();
  scene.voxels[0].group = 1;
  const auto back = round_trip(scene);
  ASSERT_EQ(back.voxels.size(), scene.voxels.size());
  EXPECT_EQ(back.voxels[0].group, 0);
  EXPECT_EQ(back.voxels[0].cell, scene.voxels[0].cell);
}

TEST(VxaWrite, WritesWhatVoxcadAndVoxcraftRead) {
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(write_vxa_string(rich_scene()).c_str()));
  const auto text = [&](const char* xpath) { return std::string(doc.select_node(xpath).node().text().get()); };
  EXPECT_STREQ(doc.document_element().attribute("Version").value(), "1.1");
  EXPECT_STREQ(doc.select_node("/VXA/VXC").node().attribute("Version").value(), "0.94");
  EXPECT_STREQ(doc.select_node("/VXA/VXC/Structure").node().attribute("Compression").value(), "ASCII_READABLE");
  EXPECT_EQ(text("/VXA/Simulator/Collisions/SelfColEnabled"), "1");
  EXPECT_EQ(text("/VXA/Simulator/AttachDetach/EnableCollision"), "1");
  EXPECT_EQ(text("/VXA/Simulator/StopCondition/StopConditionType"), "2");
  EXPECT_EQ(text("/VXA/Simulator/StopCondition/StopConditionValue"), "10");
  EXPECT_EQ(text("/VXA/Simulator/StopCondition/StopConditionFormula/mtSUB/mtCONST"), "10");
  EXPECT_EQ(text("/VXA/Environment/Thermal/TempAmplitude"), "7");
  EXPECT_EQ(text("/VXA/VXC/Palette/Material[2]/Name"), "bone & <marrow>");
  EXPECT_EQ(text("/VXA/VXC/Structure/Data/Layer[1]"), "012012012012");
  // PhaseOffset is in cycles.
  const std::string first_phase = text("/VXA/VXC/Structure/PhaseOffset/Layer[1]");
  EXPECT_EQ(first_phase.substr(0, first_phase.find(',')), "0");
  EXPECT_NEAR(std::stod(first_phase.substr(first_phase.find(',') + 1)), 0.1 / (2 * std::numbers::pi), 1e-15);
  EXPECT_FALSE(doc.select_node("/VXA/VXC/Structure/Amplitude"));  // one amplitude for all
}

TEST(VxaWrite, WritesNoWarningsForItsOwnElements) {
  std::vector<std::string> warnings;
  read_vxa_string(write_vxa_string(rich_scene()), "written.vxa", {}, &warnings);
  EXPECT_TRUE(warnings.empty());
}

TEST(VxaWrite, RefusesScenesVxaCannotHold) {
  physics::SceneDef scene = rich_scene();
  scene.voxels[1].cell = scene.voxels[0].cell;
  EXPECT_EQ(input_error([&] { write_vxa_string(scene, "out.vxa"); }), "out.vxa: voxels 0 and 1 share a cell");
  scene = rich_scene();
  scene.voxels[2].material = 2;
  EXPECT_EQ(input_error([&] { write_vxa_string(scene, "out.vxa"); }),
            "out.vxa: voxel 2 has material 2 but the scene has 2 materials");
  scene = rich_scene();
  scene.voxels[0].cell[1] = -1;
  EXPECT_EQ(input_error([&] { write_vxa_string(scene, "out.vxa"); }),
            "out.vxa: voxel 0 has cell coordinate -1 out of range");
  scene = rich_scene();
  scene.materials.resize(256);
  EXPECT_EQ(input_error([&] { write_vxa_string(scene, "out.vxa"); }), "out.vxa: 256 materials; VXA holds at most 255");
}

class VxaWriteFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("evovox_vxa_write_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

TEST_F(VxaWriteFile, WritesAFileThatReadsBack) {
  const std::string path = dir_ / "robot.vxa";
  write_vxa(rich_scene(), path);
  EXPECT_EQ(files(), std::vector<std::string>{"robot.vxa"});
  expect_same_scene(read_vxa(path), rich_scene());
}

TEST_F(VxaWriteFile, ReplacesAnExistingFile) {
  const std::string path = dir_ / "robot.vxa";
  std::ofstream(path) << "old";
  write_vxa(rich_scene(), path);
  expect_same_scene(read_vxa(path), rich_scene());
}

TEST_F(VxaWriteFile, LeavesNothingOnFailure) {
  physics::SceneDef bad = rich_scene();
  bad.voxels[0].material = 7;
  const std::string path = dir_ / "robot.vxa";
  EXPECT_FALSE(input_error([&] { write_vxa(bad, path); }).empty());
  EXPECT_TRUE(files().empty());

  const std::string unwritable = dir_ / "missing_folder" / "robot.vxa";
  try {
    write_vxa(rich_scene(), unwritable);
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {  // an output failure, not bad input (docs/reliability.md)
    EXPECT_EQ(std::string(e.what()).rfind(unwritable + ": ", 0), 0u) << e.what();
  }
  EXPECT_TRUE(files().empty());
}

TEST_F(VxaWriteFile, KeepsTheOldFileOnFailure) {
  const std::string path = dir_ / "robot.vxa";
  std::ofstream(path) << "old";
  physics::SceneDef bad = rich_scene();
  bad.voxels[0].material = -1;
  EXPECT_FALSE(input_error([&] { write_vxa(bad, path); }).empty());
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "old");
  EXPECT_EQ(files(), std::vector<std::string>{"robot.vxa"});
}

}  // namespace
}  // namespace evovox::io
