// AFP on the standard test problems the issue names: Rastrigin in 10 dimensions (one objective,
// multimodal) and ZDT1 (two objectives), both with age as the extra objective. Loose bounds: the
// point is steady improvement, not a tuned optimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numbers>

#include "evolve/afp.h"
#include "evolve/generation.h"
#include "exec/evaluation.h"
#include "exec/thread_pool.h"
#include "synthetic.h"

namespace evovox::evolve {
namespace {

// Genes in [-1, 1] mapped onto each problem's domain; objectives are maximised, so each returns
// the negated cost.
class BenchmarkProblem : public testing::SmoothProblem {
 public:
  using Cost = std::function<double(const Genes&, int)>;
  BenchmarkProblem(int genes, int objectives, Cost cost)
      : SmoothProblem(genes, std::vector<double>(static_cast<std::size_t>(objectives), 0.0), 2), cost_(std::move(cost)) {}
  exec::Evaluation evaluate(const Phenotype& phenotype, int k) const override {
    exec::Evaluation e;
    e.voxel_steps = 1;
    e.values = {-cost_(static_cast<const testing::GenesPhenotype&>(phenotype).genes, k)};
    return e;
  }

 private:
  Cost cost_;
};

double rastrigin(const Genes& g, int) {
  double f = 10.0 * static_cast<double>(g.size());
  for (double v : g) {
    const double x = 5.12 * v;
    f += x * x - 10.0 * std::cos(2 * std::numbers::pi * x);
  }
  return f;
}

double zdt1(const Genes& g, int k) {
  auto x = [&](std::size_t i) { return 0.5 * (g[i] + 1.0); };  // [0, 1]
  if (k == 0) return x(0);
  double s = 0;
  for (std::size_t i = 1; i < g.size(); ++i) s += x(i);
  const double h = 1.0 + 9.0 * s / static_cast<double>(g.size() - 1);
  return h * (1.0 - std::sqrt(x(0) / h));
}

std::vector<std::vector<Individual>> run(const Problem& problem, int population, int generations) {
  exec::ThreadPool pool(2);
  exec::EvaluationService service(pool);
  AfpConfig c;
  c.population = population;
  c.offspring = population;
  Afp afp(c, problem.units(), problem.genome_size(), 7);
  std::vector<std::vector<Individual>> history;
  for (int g = 0; g <= generations; ++g) {
    std::vector<Individual> candidates = g == 0 ? afp.initial() : afp.breed();
    evaluate_candidates(candidates, g, afp, problem, service);
    afp.select(candidates);
    history.push_back(afp.population());
  }
  return history;
}

double best_cost(const std::vector<Individual>& population) {
  double best = INFINITY;
  for (const Individual& ind : population) best = std::min(best, -ind.fitness[0]);
  return best;
}

// Hypervolume of the population's (f1, f2) costs against the reference point (1, 11), by a sweep.
double hypervolume(const std::vector<Individual>& population) {
  std::vector<std::pair<double, double>> pts;
  for (const Individual& ind : population) pts.push_back({-ind.fitness[0], -ind.fitness[1]});
  std::sort(pts.begin(), pts.end());
  double volume = 0, f2_limit = 11.0;
  for (const auto& [f1, f2] : pts)
    if (f1 < 1.0 && f2 < f2_limit) {
      volume += (1.0 - f1) * (f2_limit - f2);
      f2_limit = f2;
    }
  return volume;
}

TEST(AfpBenchmarks, RastriginTenDimensionsImprovesSteadily) {
  const BenchmarkProblem problem(10, 1, rastrigin);
  const auto history = run(problem, 30, 60);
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
  const auto history = run(problem, 30, 60);
  const double first = hypervolume(history.front()), mid = hypervolume(history[30]), last = hypervolume(history.back());
  std::printf("ZDT1 hypervolume (ref 1, 11): %.3f, %.3f, %.3f at generations 0, 30, 60\n", first, mid, last);
  EXPECT_GT(mid, first);
  EXPECT_GT(last, mid);
  EXPECT_GT(last, first + 1.0) << first << " -> " << mid << " -> " << last;  // of 11 at most
}

}  // namespace
}  // namespace evovox::evolve
