// The report's statistics against values worked out independently: the t quantile, the t interval,
// the exact Mann–Whitney p (counted by hand), the normal approximation with tie correction, and
// the ratio interval.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "report/statistics.h"

namespace evovox::report {
namespace {

TEST(Statistics, TQuantileMatchesTheTable) {
  EXPECT_NEAR(t_quantile(0.975, 4), 2.7764451, 1e-7);
  EXPECT_NEAR(t_quantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(normal_quantile(0.975), 1.9599640, 1e-7);
}

TEST(Statistics, MeanIntervalIsTheStudentTInterval) {
  // 1..5: mean 3, sd √2.5; 3 ± 2.7764451·√2.5/√5.
  const MeanInterval ci = mean_interval({1, 2, 3, 4, 5});
  EXPECT_TRUE(ci.defined);
  EXPECT_EQ(ci.n, 5);
  EXPECT_DOUBLE_EQ(ci.mean, 3.0);
  EXPECT_NEAR(ci.lo, 1.0367568, 1e-6);
  EXPECT_NEAR(ci.hi, 4.9632432, 1e-6);
}

TEST(Statistics, MeanIntervalOfOneValueIsUndefined) {
  const MeanInterval one = mean_interval({7});
  EXPECT_FALSE(one.defined);
  EXPECT_DOUBLE_EQ(one.mean, 7.0);
  EXPECT_TRUE(std::isnan(mean_interval({}).mean));
}

TEST(Statistics, ExactMannWhitneyOfSeparatedSamples) {
  // 3 vs 3 fully separated: 1 of the C(6,3) = 20 orders at each end, two-sided p = 2/20.
  const MannWhitney up = mann_whitney({4, 5, 6}, {1, 2, 3});
  EXPECT_TRUE(up.exact);
  EXPECT_DOUBLE_EQ(up.u, 9.0);
  EXPECT_EQ(up.sign, 1);
  EXPECT_NEAR(up.p, 0.1, 1e-12);
  const MannWhitney down = mann_whitney({1, 2, 3}, {4, 5, 6});
  EXPECT_DOUBLE_EQ(down.u, 0.0);
  EXPECT_EQ(down.sign, -1);
  EXPECT_NEAR(down.p, 0.1, 1e-12);
  // 5 vs 5: 2 of the C(10,5) = 252 orders.
  EXPECT_NEAR(mann_whitney({6, 7, 8, 9, 10}, {1, 2, 3, 4, 5}).p, 2.0 / 252, 1e-12);
}

TEST(Statistics, ExactMannWhitneyInTheMiddle) {
  // a = {2, 5, 6}, b = {1, 3, 4}: U = 1 + 3 + 3 = 7. The U distribution of 3 vs 3 counts
  // 1 1 2 3 3 3 3 2 1 1 orders for U = 0..9, so P(U >= 7) = 4/20 and p = 0.4.
  const MannWhitney mw = mann_whitney({2, 5, 6}, {1, 3, 4});
  EXPECT_TRUE(mw.exact);
  EXPECT_DOUBLE_EQ(mw.u, 7.0);
  EXPECT_NEAR(mw.p, 0.4, 1e-12);
  // U at the centre: p is capped at 1.
  EXPECT_DOUBLE_EQ(mann_whitney({1, 4}, {2, 3}).p, 1.0);
}

TEST(Statistics, MannWhitneyWithTiesUsesTheTieCorrectedNormal) {
  // a = {1, 2, 2}, b = {2, 3, 3}: U = 0.5 + 0.5 = 1; ties: three 2s and two 3s, Σ(t³ − t) = 24 + 6,
  // var = 9/12 · (7 − 30/30) = 4.5; z = (|1 − 4.5| − 0.5) / √4.5 = √2, p = 2(1 − Φ(√2)) = erfc(1).
  // Without the tie correction (var 5.25) p would be 0.19.
  const MannWhitney mw = mann_whitney({1, 2, 2}, {2, 3, 3});
  EXPECT_FALSE(mw.exact);
  EXPECT_DOUBLE_EQ(mw.u, 1.0);
  EXPECT_EQ(mw.sign, -1);
  EXPECT_NEAR(mw.p, std::erfc(1.0), 1e-12);
  // Every value tied: no evidence either way.
  EXPECT_DOUBLE_EQ(mann_whitney({2, 2, 2}, {2, 2, 2}).p, 1.0);
}

TEST(Statistics, MannWhitneyOfLargeSamplesUsesTheNormalApproximation) {
  // 21 vs 21 without ties, fully separated: U = 441, var = 441 · 43 / 12, z = (220.5 − 0.5) / √var.
  std::vector<double> a, b;
  for (int i = 0; i < 21; ++i) a.push_back(100 + i), b.push_back(i);
  const MannWhitney mw = mann_whitney(a, b);
  EXPECT_FALSE(mw.exact);
  EXPECT_DOUBLE_EQ(mw.u, 441.0);
  EXPECT_NEAR(mw.p, std::erfc(220.0 / std::sqrt(441.0 * 43 / 12) / std::sqrt(2.0)), 1e-15);
}

TEST(Statistics, RatioIntervalByTheDeltaMethod) {
  // a = {2, 4}, b = {4, 8}: 3 / 6 = 0.5; relative variance 2/(2·9) + 8/(2·36) = 2/9.
  const RatioInterval r = ratio_interval({2, 4}, {4, 8});
  EXPECT_TRUE(r.defined);
  EXPECT_DOUBLE_EQ(r.ratio, 0.5);
  EXPECT_NEAR(r.hi - r.ratio, 1.959963985 * 0.5 * std::sqrt(2.0 / 9), 1e-8);
  EXPECT_NEAR(r.ratio - r.lo, r.hi - r.ratio, 1e-12);
  EXPECT_FALSE(ratio_interval({2}, {4, 8}).defined);
  EXPECT_FALSE(ratio_interval({2, 4}, {0, 0}).defined);
}

}  // namespace
}  // namespace evovox::report
