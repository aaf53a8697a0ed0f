// Target sensing, docs/model.md §4.4: phi from the exposed faces and the direction to the target.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "helpers.h"
#include "physics/state.h"
#include "task/scene.h"
#include "task/sensing.h"
#include "task/simulation.h"

namespace evovox::task {
namespace {

using physics::Vec3;
constexpr double kPi = std::numbers::pi;

TEST(PhaseFromNormals, FaceTowardTheTargetGivesZero) {
  const std::vector<Vec3> normals = {face_normal(physics::PosX)};
  EXPECT_EQ(phase_from_normals(normals, {3.0, 0.0, 0.0}), 0.0);
}

TEST(PhaseFromNormals, PerpendicularFaceGivesHalfPi) {
  const std::vector<Vec3> normals = {face_normal(physics::PosY)};
  EXPECT_DOUBLE_EQ(phase_from_normals(normals, {2.0, 0.0, 0.0}), kPi / 2);
  // A rounding-level negative dot product still counts as perpendicular.
  EXPECT_NEAR(phase_from_normals(normals, {1.0, -1e-14, 0.0}), kPi / 2, 1e-12);
}

TEST(PhaseFromNormals, FacingAwayNoFaceOrNoDirectionGiveZero) {
  const std::vector<Vec3> away = {face_normal(physics::NegX), face_normal(physics::NegY)};
  EXPECT_EQ(phase_from_normals(away, {1.0, 0.5, 0.0}), 0.0);
  EXPECT_EQ(phase_from_normals({}, {1.0, 0.0, 0.0}), 0.0);  // enclosed voxel
  EXPECT_EQ(phase_from_normals(std::vector<Vec3>{face_normal(physics::PosX)}, {0.0, 0.0, 0.0}), 0.0);
}

TEST(PhaseFromNormals, SmallestAngleOverTheFacingFaces) {
  const std::vector<Vec3> normals = {face_normal(physics::PosX), face_normal(physics::PosY),
                                     face_normal(physics::NegZ)};
  // 30 degrees from +x toward +y: +x gives 30, +y gives 60.
  const Vec3 d = {std::cos(kPi / 6), std::sin(kPi / 6), 0.0};
  EXPECT_NEAR(phase_from_normals(normals, d), kPi / 6, 1e-12);
  EXPECT_NEAR(phase_from_normals(normals, {1.0, 1.0, 0.0}), kPi / 4, 1e-12);
}

TEST(FaceNormal, FaceOrder) {
  const Vec3 expect[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    EXPECT_EQ(face_normal(f).x, expect[f].x);
    EXPECT_EQ(face_normal(f).y, expect[f].y);
    EXPECT_EQ(face_normal(f).z, expect[f].z);
  }
}

// A 3x3x3 muscle cube at task cells x, y in -1..1, z in 0..2; the box centred at (15, 1).
struct CubeScene {
  TaskModel task;
  physics::State state;
  Vec3 target;

  CubeScene() {
    TaskConfig config;
    config.boxes = {BoxSpec{{15.0, 1.0}}};
    task = compile_task(
        build_scene(testing::centre_cube(develop::kHardMuscle), physics::environment_preset("ground"), config));
    state = physics::make_state(task.model);
    target = centre_of(task.model, state, task.box_voxels[0]);
  }

  // Index into task.sensing of the voxel at task cell (x, y, z).
  int entry(int x, int y, int z) const {
    const double s = task.model.s;
    for (size_t k = 0; k < task.sensing.voxel.size(); ++k) {
      const Vec3 p = state.position[task.sensing.voxel[k]] - task.origin;
      if (std::abs(p.x - x * s) < 1e-9 && std::abs(p.y - y * s) < 1e-9 && std::abs(p.z - z * s) < 1e-9)
        return static_cast<int>(k);
    }
    ADD_FAILURE() << "no sensing voxel at " << x << "," << y << "," << z;
    return 0;
  }
  double phase(int x, int y, int z) const { return voxel_phase(state, task.sensing, entry(x, y, z), target); }
};

TEST(VoxelPhase, ExposedFacesOfACube) {
  const CubeScene c;
  EXPECT_EQ(c.task.sensing.voxel.size(), 27u);  // every voxel is a muscle
  // The target centre: (15, 1, 1) voxels.
  EXPECT_NEAR((c.target - c.task.origin).x, 0.15, 1e-12);
  EXPECT_NEAR((c.target - c.task.origin).y, 0.01, 1e-12);
  EXPECT_NEAR((c.target - c.task.origin).z, 0.01, 1e-12);
  // +x and +y exposed (an edge, level with the target): +x points at it.
  EXPECT_NEAR(c.phase(1, 1, 1), 0.0, 1e-7);
  // Only +y exposed, the target straight along +x: perpendicular.
  EXPECT_NEAR(c.phase(0, 1, 1), kPi / 2, 1e-9);
  // Enclosed: the cube's centre.
  EXPECT_EQ(c.task.sensing.face_begin[c.entry(0, 0, 1) + 1] - c.task.sensing.face_begin[c.entry(0, 0, 1)], 0);
  EXPECT_EQ(c.phase(0, 0, 1), 0.0);
  // Only -x exposed: facing away.
  EXPECT_EQ(c.phase(-1, 0, 1), 0.0);
  // Only +x exposed, the target 14 voxels ahead and 1 to the side: atan(1/14).
  EXPECT_NEAR(c.phase(1, 0, 1), std::atan(1.0 / 14.0), 1e-9);
  // +x and +z exposed (top edge): +x is the closer one.
  EXPECT_NEAR(c.phase(1, 1, 2), std::atan(1.0 / 14.0), 1e-9);
}

TEST(VoxelPhase, RotatingTheBodyRotatesTheFaces) {
  CubeScene c;
  // Turn every voxel 90 degrees about +z: body +x now points along world +y, body -y along +x.
  const physics::Quat quarter = {std::cos(kPi / 4), 0.0, 0.0, std::sin(kPi / 4)};
  c.state.orientation.fill(quarter);
  // (1, 0, 1): its exposed body +x face points along world +y; the target is at (14, 1) from it.
  EXPECT_NEAR(c.phase(1, 0, 1), std::acos(1.0 / std::hypot(14.0, 1.0)), 1e-9);
  // (0, -1, 1): its exposed body -y face now points along world +x; the target is at (15, 2).
  EXPECT_NEAR(c.phase(0, -1, 1), std::atan(2.0 / 15.0), 1e-9);
  // (-1, 0, 1): body -x points along world -y, away from the target (dy = +1): 0.
  EXPECT_EQ(c.phase(-1, 0, 1), 0.0);
  // The other way round (-90 degrees): (-1, 0, 1)'s -x face points along world +y.
  const physics::Quat back = {std::cos(kPi / 4), 0.0, 0.0, -std::sin(kPi / 4)};
  c.state.orientation.fill(back);
  EXPECT_NEAR(c.phase(-1, 0, 1), std::acos(1.0 / std::hypot(16.0, 1.0)), 1e-9);
}

TEST(UpdatePhases, NoTargetGivesZeroAndOnlyMusclesSense) {
  CubeScene c;
  update_phases(c.task.sensing, &c.target, c.state);
  const int k = c.entry(0, 1, 1);
  const int i = c.task.sensing.voxel[k];
  EXPECT_NEAR(std::atan2(c.state.phase_sin[i], c.state.phase_cos[i]), kPi / 2, 1e-9);
  update_phases(c.task.sensing, nullptr, c.state);
  for (int v : c.task.sensing.voxel) {
    EXPECT_EQ(c.state.phase_sin[v], 0.0);
    EXPECT_EQ(c.state.phase_cos[v], 1.0);
  }
  // A passive robot and the boxes have no sensing voxels.
  const TaskModel passive = compile_task(
      build_scene(testing::centre_cube(develop::kBone), physics::environment_preset("ground"), TaskConfig{}));
  EXPECT_TRUE(passive.sensing.voxel.empty());
}

TEST(TaskSimulationSensing, PhasesAreSetBeforeTheFirstStepAndEveryInterval) {
  TaskConfig config = testing::short_config(0.0101);
  config.boxes = {BoxSpec{{15.0, 1.0}}};
  TaskSimulation sim(testing::centre_cube(develop::kHardMuscle), physics::environment_preset("ground"), config);
  ASSERT_TRUE(sim.advance_to(1e-9));  // one step
  EXPECT_EQ(sim.phase_updates(), 1);
  EXPECT_EQ(sim.target(), 0);
  ASSERT_TRUE(sim.run());
  // At t = 0 and at the first step at or after each of 1, 2, ..., 10 ms.
  EXPECT_EQ(sim.phase_updates(), 11);

  config.phase_update_interval = 0.0;  // every step
  TaskSimulation every(testing::centre_cube(develop::kHardMuscle), physics::environment_preset("ground"), config);
  ASSERT_TRUE(every.run());
  EXPECT_EQ(every.phase_updates(), every.state().step);

  config.phase_update_interval = 1e-12;  // shorter than a step: also every step
  TaskSimulation tiny(testing::centre_cube(develop::kHardMuscle), physics::environment_preset("ground"), config);
  ASSERT_TRUE(tiny.run());
  EXPECT_EQ(tiny.phase_updates(), tiny.state().step);
  EXPECT_TRUE(testing::identical(tiny.result(), every.result()));
}

}  // namespace
}  // namespace evovox::task
