// VXA water scenes (docs/fluid.md, docs/vxa.md): read from a file, a voxel sinks at the terminal
// speed of the closed form, and `evovox simulate` runs the same scene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "io/vxa_read.h"
#include "physics/model.h"
#include "physics/state.h"
#include "physics/step.h"

namespace evovox::test {
namespace {

constexpr double kG = 9.80665;
constexpr double kS = 0.01;
constexpr double kWater = 995.0;

double vz(const physics::Model& m, const physics::State& st, int i = 0) { return st.lin_mom[i].z * m.inv_mass[i]; }

constexpr const char* kWaterVxa = R"(<VXA Version="1.1">
  <Simulator><Integration><DtFrac>0.9</DtFrac></Integration>
    <Damping><BondDampingZ>1</BondDampingZ><ColDampingZ>0.5</ColDampingZ><SlowDampingZ>8.9e-4</SlowDampingZ></Damping>
    <StopCondition><StopConditionType>2</StopConditionType><StopConditionValue>0.5</StopConditionValue></StopCondition>
  </Simulator>
  <Environment>
    <Gravity><GravEnabled>1</GravEnabled><GravAcc>-9.80665</GravAcc><FloorEnabled>0</FloorEnabled></Gravity>
    <Fluid><Enabled>1</Enabled><Density>995</Density><DragCoefficient>1</DragCoefficient><DragMode>two-sided</DragMode></Fluid>
  </Environment>
  <VXC><Lattice><Lattice_Dim>0.01</Lattice_Dim></Lattice>
    <Palette><Material><Name>Bone</Name><Mechanical><Elastic_Mod>1e7</Elastic_Mod><Density>2000</Density>
      <Poissons_Ratio>0</Poissons_Ratio><CTE>0</CTE></Mechanical></Material></Palette>
    <Structure Compression="ASCII_READABLE"><X_Voxels>1</X_Voxels><Y_Voxels>1</Y_Voxels><Z_Voxels>1</Z_Voxels>
      <Data><Layer>1</Layer></Data></Structure></VXC>
</VXA>)";

TEST(VxaWater, AVoxelSinksAtTheTerminalSpeed) {
  physics::SceneDef scene = io::read_vxa_string(kWaterVxa, "water.vxa");
  EXPECT_TRUE(scene.settings.fluid.enabled);
  EXPECT_EQ(scene.settings.fluid.density, 995.0);
  scene.settings.global_damping = 0.0;  // drag alone, to compare with the closed form
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  ASSERT_TRUE(physics::run_until(m, st, 0.5));
  const double expected = std::sqrt((2000.0 - kWater) * kS * kG / kWater);
  EXPECT_NEAR(-vz(m, st), expected, 1e-3 * expected);
}

TEST(VxaWater, EvovoxSimulateRunsAWaterScene) {
  const auto dir = std::filesystem::temp_directory_path() / ("evovox-fluid-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto vxa = dir / "water.vxa", csv = dir / "com.csv", log = dir / "log.txt";
  std::ofstream(vxa) << kWaterVxa;
  const std::string cmd = std::string(EVOVOX_BINARY) + " simulate " + vxa.string() + " --record " + csv.string() +
                          " --record-every 0.1 > " + log.string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  // The last row: t = 0.5 s; the voxel sank (global damping on, so slower than the drag alone).
  std::ifstream in(csv);
  std::string line, last;
  while (std::getline(in, line)) last = line;
  double t = 0, z = 0;
  int body = -1;
  ASSERT_EQ(std::sscanf(last.c_str(), "%lf,%d,%*f,%*f,%lf", &t, &body, &z), 3) << last;
  EXPECT_NEAR(t, 0.5, 1e-3);
  EXPECT_LT(z, -0.01);
  EXPECT_GT(z, -0.5 * std::sqrt((2000.0 - kWater) * kS * kG / kWater) - 1e-3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace evovox::test
