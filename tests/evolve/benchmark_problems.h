// The standard test problems of the AFP benchmarks: Rastrigin in 10 dimensions (one objective,
// multimodal) and ZDT1 (two objectives), costs minimised by the textbook definitions and
// handed to AFP as maximised fitness (the negated cost), plus the ZDT1 hypervolume. Shared by
// tests/evolve/test_benchmarks.cpp, tests/evolve/test_nsga2.cpp and the NSGA-II comparison (bench/nsga2/).
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <utility>
#include <vector>

#include "evolve/afp.h"
#include "evolve/generation.h"
#include "exec/evaluation.h"
#include "exec/thread_pool.h"
#include "support/synthetic.h"

namespace evovox::evolve::testing {

// Genes in [-1, 1] mapped onto each problem's domain; objectives are maximised, so each returns
// the negated cost.
class BenchmarkProblem : public SmoothProblem {
 public:
  using Cost = std::function<double(const Genes&, int)>;
  BenchmarkProblem(int genes, int objectives, Cost cost)
      : SmoothProblem(genes, std::vector<double>(static_cast<std::size_t>(objectives), 0.0), 2),
        cost_(std::move(cost)) {}
  exec::Evaluation evaluate(const Phenotype& phenotype, int k) const override {
    ++evaluations;  // per objective: one ZDT1 evaluation counts twice
    exec::Evaluation e;
    e.voxel_steps = 1;
    e.values = {-cost_(static_cast<const GenesPhenotype&>(phenotype).genes, k)};
    return e;
  }

 private:
  Cost cost_;
};

// x_i = 5.12 g_i in [-5.12, 5.12].
inline double rastrigin(const Genes& g, int) {
  double f = 10.0 * static_cast<double>(g.size());
  for (double v : g) {
    const double x = 5.12 * v;
    f += x * x - 10.0 * std::cos(2 * std::numbers::pi * x);
  }
  return f;
}

// x_i = (g_i + 1) / 2 in [0, 1]; objective k of ZDT1.
inline double zdt1_x(const Genes& g, std::size_t i) { return 0.5 * (g[i] + 1.0); }
inline double zdt1(const Genes& g, int k) {
  if (k == 0) return zdt1_x(g, 0);
  double s = 0;
  for (std::size_t i = 1; i < g.size(); ++i) s += zdt1_x(g, i);
  const double h = 1.0 + 9.0 * s / static_cast<double>(g.size() - 1);
  return h * (1.0 - std::sqrt(zdt1_x(g, 0) / h));
}

// The population after each generation 0..generations of `algorithm` on `problem`.
inline std::vector<std::vector<Individual>> run_algorithm(Algorithm& algorithm, const Problem& problem,
                                                          int generations) {
  exec::ThreadPool pool(2);
  exec::EvaluationService service(pool);
  std::vector<std::vector<Individual>> history;
  for (int g = 0; g <= generations; ++g) {
    std::vector<Individual> candidates = g == 0 ? algorithm.initial() : algorithm.breed();
    evaluate_candidates(candidates, g, algorithm, problem, service);
    algorithm.select(candidates);
    history.push_back(algorithm.population());
  }
  return history;
}

// The same for AFP (population = offspring = N, the other settings AFP's defaults) from `seed`.
inline std::vector<std::vector<Individual>> run_afp(const Problem& problem, int population, int generations,
                                                    std::uint64_t seed = 7) {
  AfpConfig c;
  c.population = population;
  c.offspring = population;
  Afp afp(c, problem.units(), problem.genome_size(), seed);
  return run_algorithm(afp, problem, generations);
}

// Hypervolume dominated by cost points (f1, f2) against the reference point (1, 11), by a sweep.
// ZDT1's true front (f2 = 1 - sqrt f1) reaches 11 - 1/3 ≈ 10.667.
inline double zdt1_hypervolume(std::vector<std::pair<double, double>> costs) {
  std::sort(costs.begin(), costs.end());
  double volume = 0, f2_limit = 11.0;
  for (const auto& [f1, f2] : costs)
    if (f1 < 1.0 && f2 < f2_limit) {
      volume += (1.0 - f1) * (f2_limit - f2);
      f2_limit = f2;
    }
  return volume;
}

inline double zdt1_hypervolume(const std::vector<Individual>& population) {
  std::vector<std::pair<double, double>> costs;
  for (const Individual& ind : population) costs.push_back({-ind.fitness[0], -ind.fitness[1]});
  return zdt1_hypervolume(std::move(costs));
}

}  // namespace evovox::evolve::testing
