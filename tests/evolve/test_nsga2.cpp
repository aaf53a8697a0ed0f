// NSGA-II (evolve/nsga2.h): the fast non-dominated sort and the crowding distance on hand-made
// fronts, (μ+λ) survival, and the real implementation converging on ZDT1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "benchmark_problems.h"
#include "evolve/nondominated_sort.h"
#include "evolve/nsga2.h"

namespace evovox::evolve {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(NonDominatedSort, SplitsHandMadePointsIntoTheirFronts) {
  // Maximised: front 0 = {(3,1), (2,2), (1,3)}, front 1 = {(2,1), (1,2)}, front 2 = {(1,1)}; a copy
  // of a point dominates nothing and shares its front.
  const std::vector<Point> points = {{1, 1}, {3, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 3}, {2, 2}};
  const std::vector<std::vector<std::size_t>> fronts = non_dominated_sort(points);
  ASSERT_EQ(fronts.size(), 3u);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{1, 3, 5, 6}));
  EXPECT_EQ(fronts[1], (std::vector<std::size_t>{2, 4}));
  EXPECT_EQ(fronts[2], (std::vector<std::size_t>{0}));
  EXPECT_TRUE(non_dominated_sort({}).empty());
}

TEST(NonDominatedSort, MinusInfinityIsDominatedByEveryFinitePoint) {
  const std::vector<std::vector<std::size_t>> fronts = non_dominated_sort({{-kInf, -kInf}, {0, -5}, {-5, 0}});
  ASSERT_EQ(fronts.size(), 2u);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(fronts[1], (std::vector<std::size_t>{0}));
}

TEST(CrowdingDistance, IsTheNormalisedGapBetweenNeighboursSummedOverObjectives) {
  // Objective 0: 1, 2, 4, 5 (range 4); objective 1: 5, 3, 2, 1 (range 4).
  const std::vector<Point> points = {{1, 5}, {2, 3}, {4, 2}, {5, 1}};
  const std::vector<double> d = crowding_distances(points, {0, 1, 2, 3});
  EXPECT_EQ(d[0], kInf);
  EXPECT_EQ(d[3], kInf);
  EXPECT_DOUBLE_EQ(d[1], (4 - 1) / 4.0 + (5 - 2) / 4.0);
  EXPECT_DOUBLE_EQ(d[2], (5 - 2) / 4.0 + (3 - 1) / 4.0);
}

TEST(CrowdingDistance, AnObjectiveWithoutRangeAddsNothing) {
  const std::vector<Point> points = {{0, 7}, {1, 7}, {3, 7}, {9, 9}};
  const std::vector<double> d = crowding_distances(points, {0, 1, 2});  // the last point is not in the front
  EXPECT_EQ(d[0], kInf);
  EXPECT_DOUBLE_EQ(d[1], 3.0 / 3.0);
  EXPECT_EQ(d[2], kInf);
}

Individual scored(std::uint64_t id, std::vector<double> fitness, int age = 0) {
  Individual ind;
  ind.id = id;
  ind.fitness = std::move(fitness);
  ind.age = age;
  ind.evaluated = true;
  return ind;
}

TEST(Nsga2Survival, KeepsWholeFrontsThenTheLeastCrowdedOfTheFrontThatDoesNotFit) {
  // Front 0: ids 0, 1; front 1: ids 2 (an end), 3 (the middle), 4 (an end); front 2: id 5.
  const std::vector<Individual> pool = {scored(0, {4, 1}), scored(1, {1, 4}), scored(2, {3, 0}),
                                        scored(3, {2, 1}), scored(4, {0, 3}), scored(5, {0, 0})};
  EXPECT_EQ(nsga2_survivors(pool, 4, false), (std::vector<std::size_t>{0, 1, 2, 4}));
  EXPECT_EQ(nsga2_survivors(pool, 2, false), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(nsga2_survivors(pool, 6, false).size(), 6u);
}

TEST(Nsga2Survival, AgeCountsAsAnObjectiveOnlyWhenAsked) {
  // Id 1 is dominated in fitness but younger: with age it joins the first front.
  const std::vector<Individual> pool = {scored(0, {2}, 5), scored(1, {1}, 0)};
  EXPECT_EQ(first_front(pool, false), (std::vector<std::size_t>{0}));
  EXPECT_EQ(first_front(pool, true), (std::vector<std::size_t>{0, 1}));
}

TEST(Nsga2Survival, ADivergedIndividualIsDominatedByEveryOther) {
  Individual bad = scored(0, {std::nan(""), std::nan("")});
  bad.diverged = true;
  const std::vector<Individual> pool = {bad, scored(1, {-100, -100})};
  EXPECT_EQ(nsga2_survivors(pool, 1, false), (std::vector<std::size_t>{1}));
}

// Mean distance of the population above ZDT1's true front in the g(x) term: h − 1 = 9 Σ x_i / (n − 1)
// over i >= 1, 0 exactly on the front; uniform random points average 4.5.
double zdt1_front_distance(const std::vector<Individual>& population) {
  double total = 0;
  for (const Individual& ind : population) {
    double s = 0;
    for (std::size_t i = 1; i < ind.genes.size(); ++i) s += testing::zdt1_x(ind.genes, i);
    total += 9.0 * s / static_cast<double>(ind.genes.size() - 1);
  }
  return total / static_cast<double>(population.size());
}

std::vector<std::vector<Individual>> nsga2_on_zdt1(int generations) {
  const testing::BenchmarkProblem problem(10, 2, testing::zdt1);
  AfpConfig c;
  c.population = c.offspring = 40;
  c.newcomers = 0;  // the textbook NSGA-II: children only
  c.mutation_rate = 0.1;
  c.mutation_sigma = 0.1;
  Nsga2 nsga2(c, problem.units(), problem.genome_size(), 7, false);
  return testing::run_algorithm(nsga2, problem, generations);
}

TEST(Nsga2, ConvergesToTheTrueFrontOfZdt1) {
  const auto history = nsga2_on_zdt1(100);
  const double hv0 = testing::zdt1_hypervolume(history.front()), hv = testing::zdt1_hypervolume(history.back());
  const double d0 = zdt1_front_distance(history.front()), d = zdt1_front_distance(history.back());
  std::printf(
      "NSGA-II on ZDT1 (10 genes, 40 x 100, seed 7): hypervolume %.3f -> %.3f (true front 10.667), "
      "distance to the front %.3f -> %.3f\n",
      hv0, hv, d0, d);
  // Measured 10.647 and 0.005 (random points: ~7.9 and 4.5): the limits leave a margin of 0.25 in
  // hypervolume and twenty times the distance, and still fail a search that does not converge.
  EXPECT_GT(hv, 10.4);
  EXPECT_LT(d, 0.1);
}

}  // namespace
}  // namespace evovox::evolve
