// Reading VXA scenes: the reference robot, each encoding, and the meaning of each element.
#include "io/vxa_read.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <numbers>
#include <sstream>

#include "vxa_test_helpers.h"

namespace evovox::io {
namespace {

using testing::vxa_data;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

bool has_warning(const std::vector<std::string>& warnings, const std::string& part) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& line : lines) out += line + "\n";
  return out;
}

TEST(VxaRead, Blob110MatchesTheReferenceCells) {
  std::vector<std::string> warnings;
  const auto scene = read_vxa(std::string(EVOVOX_TEST_DATA) + "/voxelyze/blob110.vxa", {}, &warnings);
  EXPECT_TRUE(warnings.empty()) << joined(warnings);

  EXPECT_EQ(scene.voxels.size(), 110u);
  EXPECT_EQ(scene.materials.size(), 3u);
  EXPECT_EQ(scene.lattice, (std::array<int, 3>{11, 11, 11}));
  const auto& s = scene.settings;
  EXPECT_TRUE(s.collisions);
  EXPECT_EQ(s.dt_frac, 1.0);
  EXPECT_EQ(s.temp_period, 0.02);
  EXPECT_EQ(s.duration, 1.0);
  EXPECT_EQ(s.voxel_size, 0.01);
  EXPECT_EQ(s.bond_damping, 1.0);
  EXPECT_EQ(s.collision_damping, 0.8);
  EXPECT_EQ(s.global_damping, 0.01);
  EXPECT_TRUE(s.gravity);
  EXPECT_EQ(s.gravity_acc, -9.80665);
  EXPECT_TRUE(s.floor);
  EXPECT_TRUE(s.expansion);
  EXPECT_EQ(s.temp_offset, 0.0);
  EXPECT_FALSE(s.fluid.enabled);
  for (const auto& voxel : scene.voxels) {
    EXPECT_EQ(voxel.amplitude, 7.0);
    EXPECT_EQ(voxel.phase, 0.0);
  }
  EXPECT_EQ(scene.materials[0].name, "Active");
  EXPECT_EQ(scene.materials[0].youngs_modulus, 1e6);
  EXPECT_EQ(scene.materials[0].density, 1100);
  EXPECT_EQ(scene.materials[0].cte, 0.01);
  EXPECT_EQ(scene.materials[1].youngs_modulus, 1e7);
  EXPECT_EQ(scene.materials[1].density, 2000);
  EXPECT_EQ(scene.materials[2].density, 900);
  EXPECT_EQ(scene.materials[2].mu_static, 0.6);
  EXPECT_EQ(scene.materials[2].mu_kinetic, 0.5);

  // blob110.csv lists the same cells (x,y,z,material 0-based), in its own order.
  std::ifstream csv(std::string(EVOVOX_TEST_DATA) + "/voxelyze/blob110.csv");
  ASSERT_TRUE(csv);
  std::string line;
  std::getline(csv, line);  // header
  std::vector<std::array<int, 4>> expected, got;
  while (std::getline(csv, line)) {
    std::array<int, 4> row{};
    char comma;
    std::istringstream in(line);
    in >> row[0] >> comma >> row[1] >> comma >> row[2] >> comma >> row[3];
    expected.push_back(row);
  }
  for (const auto& v : scene.voxels) got.push_back({v.cell[0], v.cell[1], v.cell[2], v.material});
  std::sort(expected.begin(), expected.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, expected);
}

TEST(VxaRead, VoxelsComeInAscendingGlobalIndex) {
  const auto scene = read_vxa(std::string(EVOVOX_TEST_DATA) + "/voxelyze/blob110.vxa");
  const auto index = [&](const physics::VoxelDef& v) { return v.cell[0] + 11 * (v.cell[1] + 11 * v.cell[2]); };
  EXPECT_TRUE(std::is_sorted(scene.voxels.begin(), scene.voxels.end(),
                             [&](const auto& a, const auto& b) { return index(a) < index(b); }));
}

TEST(VxaRead, AsciiScene) {
  std::vector<std::string> warnings;
  const auto scene = read_vxa(vxa_data("ascii.vxa"), {}, &warnings);
  EXPECT_TRUE(warnings.empty()) << joined(warnings);
  const auto& s = scene.settings;
  EXPECT_EQ(s.dt_frac, 0.5);
  EXPECT_EQ(s.bond_damping, 0.9);
  EXPECT_EQ(s.collision_damping, 0.7);
  EXPECT_EQ(s.global_damping, 0.002);
  EXPECT_TRUE(s.collisions);
  EXPECT_EQ(s.duration, 0.75);
  EXPECT_TRUE(s.gravity);
  EXPECT_EQ(s.gravity_acc, -9.81);
  EXPECT_FALSE(s.floor);
  EXPECT_EQ(s.temp_period, 0.05);
  EXPECT_EQ(s.temp_offset, 0.0);
  EXPECT_EQ(s.voxel_size, 0.02);
  EXPECT_EQ(scene.lattice, (std::array<int, 3>{3, 2, 2}));

  ASSERT_EQ(scene.materials.size(), 2u);
  const auto& muscle = scene.materials[0];
  EXPECT_EQ(muscle.name, "Muscle");
  EXPECT_EQ(muscle.rgba, (std::array<float, 4>{1, 0, 0, 1}));
  EXPECT_EQ(muscle.youngs_modulus, 1e6);
  EXPECT_EQ(muscle.density, 1100);
  EXPECT_EQ(muscle.cte, 0.02);
  EXPECT_FALSE(muscle.fixed);
  const auto& bone = scene.materials[1];
  EXPECT_EQ(bone.name, "Bone");
  EXPECT_EQ(bone.rgba, (std::array<float, 4>{0, 0, 1, 0.5f}));
  EXPECT_EQ(bone.youngs_modulus, 1e7);
  EXPECT_TRUE(bone.fixed);

  // Layers "120011" and "100002" of a 3x2 lattice, with PhaseOffset in cycles.
  struct Expected {
    std::array<int, 3> cell;
    int material;
    double cycles;
  };
  const Expected expected[] = {{{0, 0, 0}, 0, 0.0},    {{1, 0, 0}, 1, 0.25}, {{1, 1, 0}, 0, 0.5},
                               {{2, 1, 0}, 0, -0.125}, {{0, 0, 1}, 0, 0.75}, {{2, 1, 1}, 1, 1.0}};
  ASSERT_EQ(scene.voxels.size(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(scene.voxels[i].cell, expected[i].cell);
    EXPECT_EQ(scene.voxels[i].material, expected[i].material);
    EXPECT_EQ(scene.voxels[i].phase, kTwoPi * expected[i].cycles);
    EXPECT_EQ(scene.voxels[i].amplitude, 5.0);
    EXPECT_EQ(scene.voxels[i].group, 0);
  }
}

TEST(VxaRead, Base64AndZlibGiveTheAsciiScene) {
  const auto ascii = read_vxa(vxa_data("ascii.vxa"));
  testing::expect_same_scene(read_vxa(vxa_data("base64.vxa")), ascii);
  testing::expect_same_scene(read_vxa(vxa_data("zlib.vxa")), ascii);
}

TEST(VxaRead, AsciiBeyondNineMaterials) {
  const auto scene = read_vxa(vxa_data("ascii_many_materials.vxa"));
  ASSERT_EQ(scene.materials.size(), 11u);
  ASSERT_EQ(scene.voxels.size(), 3u);
  EXPECT_EQ(scene.voxels[0].material, 10);  // ';'
  EXPECT_EQ(scene.voxels[1].material, 9);   // ':'
  EXPECT_EQ(scene.voxels[2].material, 8);   // '9'
  EXPECT_EQ(scene.materials[10].youngs_modulus, 11e6);
  // Absent material fields keep the Material defaults.
  const physics::Material defaults;
  EXPECT_EQ(scene.materials[0].density, defaults.density);
  EXPECT_EQ(scene.materials[0].rgba, defaults.rgba);
  EXPECT_EQ(scene.materials[0].cte, defaults.cte);
}

TEST(VxaRead, LegacyTempAmpSelfCollisionsAndTrailingCommas) {
  const auto scene = read_vxa(vxa_data("legacy.vxa"));
  EXPECT_TRUE(scene.settings.collisions);  // Collisions/SelfColEnabled
  ASSERT_FALSE(scene.voxels.empty());
  EXPECT_EQ(scene.voxels[0].amplitude, 39.0 - 25.0);  // TempAmp is TempBase + amplitude
  testing::expect_same_scene(
      [&] {
        auto expected = read_vxa(vxa_data("ascii.vxa"));
        expected.settings.collisions = true;
        for (auto& v : expected.voxels) v.amplitude = 14.0;
        return expected;
      }(),
      scene);
}

TEST(VxaRead, ConstantTemperatureIsAnOffset) {
  const auto scene = read_vxa(vxa_data("constant_temperature.vxa"));
  EXPECT_EQ(scene.settings.temp_offset, -3.0);
  EXPECT_FALSE(scene.settings.expansion);  // EnableExpansion = 0 given explicitly
  for (const auto& v : scene.voxels) EXPECT_EQ(v.amplitude, 0.0);
}

TEST(VxaRead, ExpansionStaysOnUnlessZeroIsGiven) {
  EXPECT_TRUE(read_vxa(vxa_data("ascii.vxa")).settings.expansion);     // absent
  EXPECT_TRUE(read_vxa(vxa_data("voxcraft.vxa")).settings.expansion);  // 1
}

TEST(VxaRead, NoThermalMeansNoTemperature) {
  std::string xml =
      R"(<VXA><Environment><Thermal><TempEnabled>0</TempEnabled><VaryTempEnabled>1</VaryTempEnabled>
    <TempAmplitude>9</TempAmplitude></Thermal></Environment>
    <VXC><Palette><Material/></Palette><Structure><X_Voxels>1</X_Voxels><Y_Voxels>1</Y_Voxels>
    <Z_Voxels>1</Z_Voxels><Data><Layer>1</Layer></Data></Structure></VXC></VXA>)";
  const auto scene = read_vxa_string(xml, "mem.vxa");
  ASSERT_EQ(scene.voxels.size(), 1u);
  EXPECT_EQ(scene.voxels[0].amplitude, 0.0);
  EXPECT_EQ(scene.settings.temp_offset, 0.0);
  // Settings that the file does not give keep the model's defaults.
  const physics::Settings defaults;
  EXPECT_EQ(scene.settings.dt_frac, defaults.dt_frac);
  EXPECT_EQ(scene.settings.duration, defaults.duration);
  EXPECT_EQ(scene.settings.voxel_size, defaults.voxel_size);
  EXPECT_EQ(scene.settings.collisions, defaults.collisions);
}

TEST(VxaRead, VoxcraftFormulaAndIgnoredTagsAreSilent) {
  std::vector<std::string> warnings;
  const auto scene = read_vxa(vxa_data("voxcraft.vxa"), {}, &warnings);
  EXPECT_TRUE(warnings.empty()) << joined(warnings);
  EXPECT_EQ(scene.settings.duration, 2.5);
  EXPECT_FALSE(scene.settings.collisions);
  EXPECT_EQ(scene.settings.dt_frac, 0.9);
}

TEST(VxaRead, StopValueWinsOverADifferentFormula) {
  std::vector<std::string> warnings;
  const auto scene = read_vxa(std::string(EVOVOX_TEST_DATA) + "/voxelyze/blob110.vxa", {}, &warnings);
  EXPECT_EQ(scene.settings.duration, 1.0);
  std::string xml = R"(<VXA><Simulator><StopCondition><StopConditionType>2</StopConditionType>
    <StopConditionValue>4</StopConditionValue><StopConditionFormula><mtSUB><mtVAR>t</mtVAR>
    <mtCONST>5</mtCONST></mtSUB></StopConditionFormula></StopCondition></Simulator>
    <VXC><Structure><X_Voxels>1</X_Voxels><Y_Voxels>1</Y_Voxels><Z_Voxels>1</Z_Voxels>
    <Data><Layer>0</Layer></Data></Structure></VXC></VXA>)";
  const auto other = read_vxa_string(xml, "mem.vxa", {}, &warnings);
  EXPECT_EQ(other.settings.duration, 4.0);
  EXPECT_TRUE(has_warning(warnings, "mem.vxa: VXA/Simulator/StopCondition/StopConditionFormula:")) << joined(warnings);
}

TEST(VxaRead, OurFluid) {
  const auto fluid = read_vxa(vxa_data("fluid.vxa")).settings.fluid;
  EXPECT_TRUE(fluid.enabled);
  EXPECT_EQ(fluid.density, 995.0);
  EXPECT_EQ(fluid.drag_coefficient, 1.2);
  EXPECT_EQ(fluid.drag_mode, physics::DragMode::OneSided);
}

TEST(VxaRead, EvosoroFluidEnvironment) {
  std::vector<std::string> warnings;
  const auto fluid = read_vxa(vxa_data("evosoro_fluid.vxa"), {}, &warnings).settings.fluid;
  EXPECT_TRUE(fluid.enabled);
  EXPECT_EQ(fluid.density, 1000.0);
  EXPECT_EQ(fluid.drag_mode, physics::DragMode::TwoSided);
  // The aggregate (whole-body) drag is not modelled; NumFixed = 0 is silent.
  ASSERT_EQ(warnings.size(), 1u) << joined(warnings);
  EXPECT_TRUE(has_warning(warnings, "VXA/Environment/AggregateDragCoefficient: not modelled"));
}

TEST(VxaRead, EvosoroFluidContainerWithDensity) {
  std::string xml = R"(<VXA><Environment><FluidEnvironment><FluidDensity>1025</FluidDensity>
    <DragMode>1</DragMode></FluidEnvironment></Environment><VXC><Structure><X_Voxels>1</X_Voxels>
    <Y_Voxels>1</Y_Voxels><Z_Voxels>1</Z_Voxels><Data><Layer>0</Layer></Data></Structure></VXC></VXA>)";
  const auto fluid = read_vxa_string(xml, "mem.vxa").settings.fluid;
  EXPECT_TRUE(fluid.enabled);
  EXPECT_EQ(fluid.density, 1025.0);
  EXPECT_EQ(fluid.drag_mode, physics::DragMode::OneSided);
}

TEST(VxaRead, UnknownTagsWarnOncePerPath) {
  std::vector<std::string> warnings;
  const auto scene = read_vxa(vxa_data("unknown_tags.vxa"), {}, &warnings);
  EXPECT_EQ(scene.voxels.size(), 6u);
  const std::string file = vxa_data("unknown_tags.vxa");
  const std::vector<std::string> expected = {
      file + ": VXA/Bar: unknown element, ignored",
      file + ": VXA/Simulator/Foo: unknown element, ignored",
      file +
          ": VXA/VXC/Palette/Material/Mechanical/Sticky: not modelled, ignored (value '1'; only 0 "
          "has no effect)",
      file + ": VXA/VXC/Palette/Material/Mechanical/Colour: unknown element, ignored",
      file + ": VXA/VXC/Structure/Stiffness: unknown element, ignored",
  };
  EXPECT_EQ(warnings, expected);
}

TEST(VxaRead, WarningsAreOptional) { EXPECT_NO_THROW(read_vxa(vxa_data("unknown_tags.vxa"))); }

}  // namespace
}  // namespace evovox::io
