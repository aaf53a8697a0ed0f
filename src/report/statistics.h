// The statistics of the report (docs/report.md, "Figures" and "The paper's claims"): the Student t
// interval of a mean, the Mann–Whitney U test (exact for small samples without ties, else the
// normal approximation with tie correction) and an interval for a ratio of two means. Distributions
// from Boost.Math.
#pragma once
#include <vector>

namespace evovox::report {

// The fewest runs over which the report draws and states a confidence interval; with fewer, the
// figures show the runs' range and the claims are "too early".
constexpr int kMinRunsForInterval = 3;

// The q quantile of Student's t distribution with `df` degrees of freedom (df >= 1).
double t_quantile(double q, double df);
// The q quantile of the standard normal distribution.
double normal_quantile(double q);

// The mean of `values` with its 95 % interval mean ± t(0.975, n−1)·sd/√n; lo = hi = mean for n = 1
// (no interval: `defined` false), all NaN for none.
struct MeanInterval {
  double mean = 0.0, lo = 0.0, hi = 0.0;
  int n = 0;
  bool defined = false;  // n >= 2
};
MeanInterval mean_interval(const std::vector<double>& values);

// The two-sided Mann–Whitney U test of samples a and b: u is a's U (pairs with a above b, ties
// counting one half), p its two-sided p-value. Exact (the U distribution enumerated) when both
// samples have at most kExactMannWhitney values and no value is tied; else the normal
// approximation with tie correction and a continuity correction of 1/2.
constexpr int kExactMannWhitney = 20;
struct MannWhitney {
  double u = 0.0, p = 1.0;
  bool exact = false;
  int sign = 0;  // +1: a tends higher than b (u > m·n/2), −1: lower, 0: neither
};
MannWhitney mann_whitney(const std::vector<double>& a, const std::vector<double>& b);

// The ratio of the means of a and b (independent samples) with a 95 % interval by the delta
// method: r ± z(0.975)·r·√(sd_a²/(n_a·mean_a²) + sd_b²/(n_b·mean_b²)). defined: both have two or
// more values and b's mean is not 0.
struct RatioInterval {
  double ratio = 0.0, lo = 0.0, hi = 0.0;
  bool defined = false;
};
RatioInterval ratio_interval(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace evovox::report
