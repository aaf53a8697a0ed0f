// AFP on the standard test problems the issue names: Rastrigin in 10 dimensions (one objective,
// multimodal) and ZDT1 (two objectives), both with age as the extra objective. Loose bounds: the
// point is steady improvement, not a tuned optimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "benchmark_problems.h"

namespace evovox::evolve {
namespace {

using testing::BenchmarkProblem;
using testing::rastrigin;
using testing::zdt1;

double best_cost(const std::vector<Individual>& population) {
  double best = INFINITY;
  for (const Individual& ind : population) best = std::min(best, -ind.fitness[0]);
  return best;
}

TEST(AfpBenchmarks, RastriginTenDimensionsImprovesSteadily) {
  const BenchmarkProblem problem(10, 1, rastrigin);
  const auto history = testing::run_afp(problem, 30, 60);
  // The best never gets worse (the best of a generation is never dominated), and it falls far:
  // random points cost ~170 on average; the best of 30 is ~100.
  for (std::size_t g = 1; g < history.size(); ++g) EXPECT_LE(best_cost(history[g]), best_cost(history[g - 1]) + 1e-12);
  std::printf("Rastrigin-10 best cost: %.2f at generation 0, %.2f at 60\n", best_cost(history.front()),
              best_cost(history.back()));
  EXPECT_LT(best_cost(history.back()), 0.6 * best_cost(history.front()))
      << best_cost(history.front()) << " -> " << best_cost(history.back());
}

TEST(AfpBenchmarks, Zdt1HypervolumeGrows) {
  const BenchmarkProblem problem(10, 2, zdt1);
  const auto history = testing::run_afp(problem, 30, 60);
  const double first = testing::zdt1_hypervolume(history.front()), mid = testing::zdt1_hypervolume(history[30]),
               last = testing::zdt1_hypervolume(history.back());
  std::printf("ZDT1 hypervolume (ref 1, 11): %.3f, %.3f, %.3f at generations 0, 30, 60\n", first, mid, last);
  EXPECT_GT(mid, first);
  EXPECT_GT(last, mid);
  EXPECT_GT(last, first + 1.0) << first << " -> " << mid << " -> " << last;  // of 11 at most
}

}  // namespace
}  // namespace evovox::evolve
