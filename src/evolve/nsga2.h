// NSGA-II (Deb, Pratap, Agarwal & Meyarivan 2002) over the per-environment fitnesses, and with
// evolution.nsga2_age the age (minimised) as one objective more (docs/algorithms.md).
//
// One generation g >= 1:
//   breed():   every individual's age += 1; the population ranked by the fast non-dominated sort
//              and crowding distance (nondominated_sort.h); `offspring` children, each from two
//              parents chosen by binary tournaments (two members drawn uniformly, distinct: the
//              lower rank wins, then the larger crowding distance, then the first drawn), by the
//              shared crossover or copy; then `newcomers` and the mutation (population_algorithm.h);
//   select():  (μ+λ): population + candidates sorted into fronts; whole fronts are kept while they
//              fit in `population`, the front that does not fit by decreasing crowding distance
//              (equal distances: the lower position in the pool).
// A diverged individual's fitnesses count as −infinity: it is dominated by every finite one.
#pragma once
#include <cstddef>
#include <vector>

#include "evolve/nondominated_sort.h"
#include "evolve/population_algorithm.h"

namespace evovox::evolve {

// The objectives of an individual as a point to maximise: each fitness (−infinity when diverged or
// not finite), then, with `with_age`, minus its age.
Point objective_point(const Individual& individual, bool with_age);

// Indices of the first front of `individuals` (empty for none).
std::vector<std::size_t> first_front(const std::vector<Individual>& individuals, bool with_age);

// Each individual's rank (its front's index) and crowding distance within its front.
struct Ranking {
  std::vector<int> rank;
  std::vector<double> crowding;
};
Ranking rank_individuals(const std::vector<Individual>& individuals, bool with_age);

// Indices of the individuals of `pool` that (μ+λ) survival keeps, `target` of them, in pool order.
std::vector<std::size_t> nsga2_survivors(const std::vector<Individual>& pool, std::size_t target, bool with_age);

class Nsga2 : public PopulationAlgorithm {
 public:
  Nsga2(const AfpConfig& config, std::vector<Unit> units, int genome_size, std::uint64_t seed, bool with_age)
      : PopulationAlgorithm(config, std::move(units), genome_size, seed), with_age_(with_age) {}

  // The population's first front.
  std::vector<std::size_t> front() const override;
  std::vector<Individual> breed() override;
  SelectionStats select(std::vector<Individual> candidates) override;

 private:
  bool with_age_;
};

}  // namespace evovox::evolve
