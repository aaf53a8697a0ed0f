// Gaits driven by per-voxel phases and amplitudes, and a robot pushing a box, against Voxelyze
// (tests/data/voxelyze/gaits/README.md says how the references were made).
//
// Tolerance, per sample and axis: 2 x the largest spread of Voxelyze against itself so far (its
// runs at DtFrac x(1 +- 1e-6) and x(1 +- 1%)) + 2e-5 m. evovox is a re-implementation in other
// arithmetic, so its difference from Voxelyze is of the kind Voxelyze shows against a rounding-level
// or 1 % change of step; the running maximum because such a difference, once made, is carried on;
// 2e-5 m (0.2 % of a voxel) is the float-level noise of Voxelyze's early, not yet amplified samples.
// The pusher is compared along x only, the push: its sideways motion is chaotic (Voxelyze's own
// runs end the box anywhere within +-19 cm in y), and an ensemble of twelve cannot bound it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/vxa_read.h"
#include "physics/measure.h"
#include "physics/model.h"
#include "physics/state.h"
#include "physics/step.h"
#include "../physics/helpers.h"  // run_sampled, the references' sampling rule

namespace evovox::io {
namespace {

struct Sample {
  double t;
  int body;
  double com[3], spread[3];
};

std::string gait_file(const std::string& name) { return std::string(EVOVOX_TEST_DATA) + "/voxelyze/gaits/" + name; }

// The rows of gaits/NAME (test::read_reference, the reader of every Voxelyze table).
std::vector<Sample> read_reference(const std::string& name) {
  std::vector<Sample> rows;
  for (const std::vector<double>& r : test::read_reference("gaits/" + name).rows)
    rows.push_back({r.at(0), static_cast<int>(r.at(1)), {r.at(2), r.at(3), r.at(4)}, {r.at(5), r.at(6), r.at(7)}});
  return rows;
}

// Each body's centre of mass at t = 0 and at the first step at or after each multiple of `every`,
// in the reference's row order (sample, then body by lowest voxel index).
std::vector<physics::Vec3> simulate(const physics::SceneDef& scene, double every) {
  const physics::Model m = physics::compile_model(scene);
  physics::State st = physics::make_state(m);
  std::vector<physics::Vec3> out;
  EXPECT_TRUE(test::run_sampled(m, st, scene.settings.duration, every, [&](const physics::State& s) {
    for (const physics::Vec3& c : physics::body_centres(m, s)) out.push_back(c);
  })) << physics::to_string(st.divergence);
  return out;
}

// The first sample index at which evovox leaves the tolerance on the first `axes` axes, or -1.
int first_mismatch(const std::vector<Sample>& ref, const std::vector<physics::Vec3>& got, int n_bodies, int axes = 3) {
  std::vector<double> worst(3 * n_bodies, 0.0);
  for (size_t k = 0; k < ref.size() && k < got.size(); ++k) {
    const double value[3] = {got[k].x, got[k].y, got[k].z};
    for (int a = 0; a < axes; ++a) {
      double& w = worst[3 * ref[k].body + a];
      w = std::max(w, ref[k].spread[a]);
      if (!(std::abs(value[a] - ref[k].com[a]) <= 2 * w + 2e-5)) return static_cast<int>(k);
    }
  }
  return ref.size() == got.size() ? -1 : static_cast<int>(std::min(ref.size(), got.size()));
}

struct Case {
  const char* scene;
  double every;
  int bodies;
  int axes;  // compared: 3 (x, y, z) or 1 (x only)
};

class VoxelyzeGait : public ::testing::TestWithParam<Case> {};

TEST_P(VoxelyzeGait, CentresOfMassFollowVoxelyze) {
  const Case c = GetParam();
  const physics::SceneDef scene = read_vxa(gait_file(std::string(c.scene) + ".vxa"));
  const std::vector<Sample> ref = read_reference(std::string(c.scene) + ".csv");
  const std::vector<physics::Vec3> got = simulate(scene, c.every);
  ASSERT_EQ(got.size(), ref.size());
  const int k = first_mismatch(ref, got, c.bodies, c.axes);
  EXPECT_EQ(k, -1) << c.scene << ": sample " << k << " (t " << ref[k].t << ", body " << ref[k].body << "): evovox ("
                   << got[k].x << ", " << got[k].y << ", " << got[k].z << "), Voxelyze (" << ref[k].com[0] << ", "
                   << ref[k].com[1] << ", " << ref[k].com[2] << ")";
}

INSTANTIATE_TEST_SUITE_P(Scenes, VoxelyzeGait,
                         ::testing::Values(Case{"antiphase_block", 0.01, 1, 3}, Case{"wave_bar", 0.01, 1, 3},
                                           Case{"amplitude_block", 0.01, 1, 3}, Case{"pusher_box", 0.05, 2, 1}),
                         [](const auto& info) { return std::string(info.param.scene); });

// The comparison sees the phases: without them the same bodies leave the tolerance.
TEST(VoxelyzeGait, IgnoringThePhasesFailsTheComparison) {
  for (const char* name : {"antiphase_block", "wave_bar"}) {
    physics::SceneDef scene = read_vxa(gait_file(std::string(name) + ".vxa"));
    for (physics::VoxelDef& v : scene.voxels) v.phase = 0.0;
    EXPECT_NE(first_mismatch(read_reference(std::string(name) + ".csv"), simulate(scene, 0.01), 1), -1) << name;
  }
}

// The same for per-voxel amplitudes: every voxel at the scene's largest amplitude.
TEST(VoxelyzeGait, IgnoringTheAmplitudesFailsTheComparison) {
  physics::SceneDef scene = read_vxa(gait_file("amplitude_block.vxa"));
  for (physics::VoxelDef& v : scene.voxels) v.amplitude = 12.0;
  EXPECT_NE(first_mismatch(read_reference("amplitude_block.csv"), simulate(scene, 0.01), 1), -1);
}

}  // namespace
}  // namespace evovox::io
