// The 1x1x10 cantilever of docs/model.md §2.11 against Euler-Bernoulli and Voxelyze.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.h"

namespace evovox::test {
namespace {

constexpr double kE = 1e7, kRho = 1000;

physics::Model cantilever(bool gravity, double tip_load) {
  physics::Settings s = reference_settings();
  s.bond_damping = 1.0;
  s.gravity = gravity;
  physics::SceneDef scene = physics::block_scene(10, 1, 1, material(kE, kRho), s);
  physics::Material clamp = scene.materials[0];
  clamp.fixed = true;
  scene.materials.push_back(clamp);
  scene.voxels[0].material = 1;
  scene.voxels[9].ext_force = {0, 0, tip_load};
  return physics::compile_model(scene);
}

double lumped_gravity_deflection() {
  const double m = kRho * kS * kS * kS, L = 9 * kS, EI = kE * std::pow(kS, 4) / 12.0;
  double d = 0;
  for (int i = 1; i <= 9; ++i) {
    const double x = i * kS;
    d += m * kG * x * x * (3 * L - x) / (6 * EI);
  }
  return d;
}

// Mean crossing interval of the tip through its static value, from upward crossings.
double period_from_crossings(const std::vector<double>& t, const std::vector<double>& z, double mean, double t_max) {
  std::vector<double> ups;
  for (size_t i = 1; i < t.size() && t[i] < t_max; ++i)
    if (z[i - 1] < mean && z[i] >= mean)
      ups.push_back(t[i - 1] + (t[i] - t[i - 1]) * (mean - z[i - 1]) / (z[i] - z[i - 1]));
  return (ups.back() - ups.front()) / (ups.size() - 1);
}

struct Trace {
  std::vector<double> t, z;
};

Trace run_tip(const physics::Model& m, double seconds) {
  physics::State st = physics::make_state(m);
  Trace tr;
  EXPECT_TRUE(run_sampled(m, st, seconds, 0.001, [&](const physics::State& s) {
    tr.t.push_back(s.t);
    tr.z.push_back(s.position[9].z);
  }));
  return tr;
}

double mean_after(const Trace& tr, double t_from) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < tr.t.size(); ++i)
    if (tr.t[i] >= t_from) {
      sum += tr.z[i];
      ++n;
    }
  return sum / n;
}

TEST(Cantilever, TimeStepIsTheRecommendedOne) {
  // 1 / (2 pi sqrt(E s / m)) = 1.5915e-5 s; the reference header says 1.592e-5.
  EXPECT_NEAR(cantilever(true, 0).dt, 1.0 / (2 * M_PI * std::sqrt(kE * kS / (kRho * 1e-6))), 1e-12);
}

TEST(Cantilever, GravityDeflectionPeriodAndVoxelyzeSeries) {
  const physics::Model m = cantilever(true, 0);
  const Trace tr = run_tip(m, 20.0);
  const double analytic = lumped_gravity_deflection();
  EXPECT_NEAR(analytic, 1.112074e-3, 1e-8);
  const double statics = -mean_after(tr, 19.5);
  EXPECT_NEAR(statics, analytic, 0.005 * analytic);  // docs/model.md §2.11: within 0.5 %
  const double period = period_from_crossings(tr.t, tr.z, -statics, 3.0);
  EXPECT_NEAR(period, 0.055966, 0.005 * 0.055966);

  // The whole Voxelyze series (20,000 rows of tip_z). Same dt and sampling rule, so rows align.
  // Voxelyze keeps link-local quantities in float (~1e-7 relative) and its own rotation-vector
  // and summation order; we measured 6.6e-7 m at most against a 2.2e-3 m swing. A tolerance of
  // 0.05 % of the swing passes that and still fails a wrong damping factor (2e-6 m for a full
  // instead of half rotational bond damping) or any sign error (order 1e-3 m).
  const Table ref = read_reference("cantilever_gravity.csv");
  const auto ref_t = ref.column(0), ref_z = ref.column(2);
  ASSERT_LE(ref_t.size(), tr.t.size());
  for (size_t i = 0; i < ref_t.size(); ++i) ASSERT_NEAR(ref_t[i], tr.t[i], 2e-5) << "row " << i;
  EXPECT_LT(max_abs_difference(ref_z, tr.z), 5e-4 * max_abs(ref_z));
}

TEST(Cantilever, TipLoadDeflectionAndVoxelyzeSeries) {
  const double P = -0.05;
  const physics::Model m = cantilever(false, P);
  const Trace tr = run_tip(m, 20.0);
  const double L = 9 * kS, EI = kE * std::pow(kS, 4) / 12.0;
  const double analytic = std::abs(P) * L * L * L / (3 * EI);  // 1.458e-3 m
  EXPECT_NEAR(-mean_after(tr, 19.5), analytic, 0.005 * analytic);
  const Table ref = read_reference("cantilever_tipload.csv");
  const auto ref_z = ref.column(1);
  ASSERT_LE(ref_z.size(), tr.z.size());
  EXPECT_LT(max_abs_difference(ref_z, tr.z), 5e-4 * max_abs(ref_z));  // as for the gravity case
}

}  // namespace
}  // namespace evovox::test
