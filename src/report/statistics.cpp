#include "report/statistics.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace evovox::report {

namespace {

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// The sample variance (n − 1 in the denominator); 0 for fewer than two values.
double variance_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean_of(v);
  double sq = 0.0;
  for (double x : v) sq += (x - m) * (x - m);
  return sq / static_cast<double>(v.size() - 1);
}

// a's U: pairs (x in a, y in b) with x > y, plus one half per tie.
double u_statistic(const std::vector<double>& a, const std::vector<double>& b) {
  double u = 0.0;
  for (double x : a)
    for (double y : b) u += x > y ? 1.0 : x == y ? 0.5 : 0.0;
  return u;
}

// The sizes of the groups of equal values among a and b together.
std::vector<int> tie_groups(const std::vector<double>& a, const std::vector<double>& b) {
  std::map<double, int> count;
  for (double x : a) ++count[x];
  for (double y : b) ++count[y];
  std::vector<int> out;
  for (const auto& [value, n] : count) out.push_back(n);
  return out;
}

// How many of the C(m+n, m) orders of m a's and n b's have each U = 0 .. m·n: the largest value
// is either an a (beating all n b's) or a b, so N(m, n, u) = N(m−1, n, u−n) + N(m, n−1, u).
std::vector<double> u_counts(int m, int n) {
  std::vector<std::vector<std::vector<double>>> c(m + 1, std::vector<std::vector<double>>(n + 1));
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= n; ++j) {
      c[i][j].assign(static_cast<std::size_t>(i * j + 1), 0.0);
      if (i == 0 || j == 0) {
        c[i][j][0] = 1.0;
        continue;
      }
      for (int u = 0; u <= i * j; ++u)
        c[i][j][u] =
            (u - j >= 0 && u - j <= (i - 1) * j ? c[i - 1][j][u - j] : 0.0) + (u <= i * (j - 1) ? c[i][j - 1][u] : 0.0);
    }
  return c[m][n];
}

double exact_p(double u, int m, int n) {
  const std::vector<double> counts = u_counts(m, n);
  double total = 0.0, below = 0.0, above = 0.0;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    total += counts[k];
    if (static_cast<double>(k) <= u) below += counts[k];
    if (static_cast<double>(k) >= u) above += counts[k];
  }
  return std::min(1.0, 2.0 * std::min(below, above) / total);
}

double normal_p(double u, int m, int n, const std::vector<int>& ties) {
  const double big_n = m + n;
  double t = 0.0;
  for (int g : ties) t += static_cast<double>(g) * g * g - g;
  const double var = m * n / 12.0 * ((big_n + 1) - t / (big_n * (big_n - 1)));
  if (!(var > 0)) return 1.0;  // every value tied
  const double z = std::max(0.0, std::abs(u - m * n / 2.0) - 0.5) / std::sqrt(var);
  return std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(boost::math::normal(), z)));
}

}  // namespace

double t_quantile(double q, double df) { return boost::math::quantile(boost::math::students_t(df), q); }

double normal_quantile(double q) { return boost::math::quantile(boost::math::normal(), q); }

MeanInterval mean_interval(const std::vector<double>& values) {
  MeanInterval r;
  r.n = static_cast<int>(values.size());
  if (values.empty()) {
    r.mean = r.lo = r.hi = std::nan("");
    return r;
  }
  r.mean = r.lo = r.hi = mean_of(values);
  if (r.n < 2) return r;
  const double half = t_quantile(0.975, r.n - 1) * std::sqrt(variance_of(values) / r.n);
  r.lo = r.mean - half;
  r.hi = r.mean + half;
  r.defined = true;
  return r;
}

MannWhitney mann_whitney(const std::vector<double>& a, const std::vector<double>& b) {
  MannWhitney r;
  const int m = static_cast<int>(a.size()), n = static_cast<int>(b.size());
  if (m == 0 || n == 0) return r;
  r.u = u_statistic(a, b);
  r.sign = r.u > m * n / 2.0 ? 1 : r.u < m * n / 2.0 ? -1 : 0;
  const std::vector<int> ties = tie_groups(a, b);
  r.exact = m <= kExactMannWhitney && n <= kExactMannWhitney && static_cast<int>(ties.size()) == m + n;
  r.p = r.exact ? exact_p(r.u, m, n) : normal_p(r.u, m, n, ties);
  return r;
}

RatioInterval ratio_interval(const std::vector<double>& a, const std::vector<double>& b) {
  RatioInterval r;
  if (a.size() < 2 || b.size() < 2 || mean_of(b) == 0.0) return r;
  const double ma = mean_of(a), mb = mean_of(b);
  r.ratio = ma / mb;
  const double rel = variance_of(a) / (a.size() * ma * ma) + variance_of(b) / (b.size() * mb * mb);
  const double half = normal_quantile(0.975) * std::abs(r.ratio) * std::sqrt(rel);
  r.lo = r.ratio - half;
  r.hi = r.ratio + half;
  r.defined = std::isfinite(half);
  return r;
}

}  // namespace evovox::report
