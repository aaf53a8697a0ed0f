// Gaussian mutation (evolve/mutation.h) and its place in breeding: rate 0 draws nothing, so AFP
// without mutation breeds exactly as before; a rate moves genes within the box.
#include <gtest/gtest.h>

#include <cmath>

#include "evolve/afp.h"
#include "evolve/mutation.h"
#include "evolve/variation.h"

namespace evovox::evolve {
namespace {

TEST(Mutation, RateZeroChangesNoGeneAndTheChildrenDrawNothing) {
  Genes genes = {0.1, -0.2, 0.3};
  Rng rng(5);
  mutate(genes, {0.0, 0.5, -1.0, 1.0}, rng);
  EXPECT_EQ(genes, (Genes{0.1, -0.2, 0.3}));
  // Breeding does not even draw: AFP without mutation draws what it drew before mutation existed.
  std::vector<Individual> children(3);
  for (Individual& c : children) c.genes = genes;
  const auto before = rng.state();
  mutate_children(children, children.size(), AfpConfig{}, rng);
  EXPECT_EQ(rng.state(), before);
  for (const Individual& c : children) EXPECT_EQ(c.genes, genes);
}

TEST(Mutation, RateOneMovesEveryGeneAndKeepsItInTheBox) {
  Genes genes(200, 0.95);
  Rng rng(9);
  mutate(genes, {1.0, 0.5, -1.0, 1.0}, rng);
  int at_max = 0;
  for (const double g : genes) {
    EXPECT_GE(g, -1.0);
    EXPECT_LE(g, 1.0);
    EXPECT_NE(g, 0.95);
    at_max += g == 1.0;
  }
  EXPECT_GT(at_max, 50);  // about 46% of steps of σ 0.5 go past +0.05: clamped to the box
}

TEST(Mutation, NormalDrawsHaveMeanZeroAndUnitVariance) {
  Rng rng(3);
  const int n = 20000;
  double sum = 0, squares = 0;
  for (int i = 0; i < n; ++i) {
    const double x = normal_draw(rng);
    sum += x;
    squares += x * x;
  }
  // Fixed seed: deterministic; the bounds are 5 standard errors wide.
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(squares / n, 1.0, 5.0 * std::sqrt(2.0 / n));
}

Individual evaluated_random(std::uint64_t id, int genes, Rng& rng) {
  Individual ind;
  ind.id = id;
  ind.genes = random_genes(genes, -1, 1, rng);
  ind.fitness = {ind.genes[0]};
  ind.evaluated = true;
  return ind;
}

TEST(Mutation, ChangesOnlyTheChildrensGenesNotTheBreedingDraws) {
  AfpConfig plain;
  plain.population = plain.offspring = 6;
  AfpConfig mutated = plain;
  mutated.mutation_rate = 0.5;
  const std::vector<Unit> units = uniform_units(6, 2);
  Afp a(plain, units, 6, 11), b(mutated, units, 6, 11);
  Rng rng(1);
  std::vector<Individual> population;
  for (std::uint64_t i = 0; i < 6; ++i) population.push_back(evaluated_random(i, 6, rng));
  a.restore(0, 6, population);
  b.restore(0, 6, population);
  const std::vector<Individual> ca = a.breed(), cb = b.breed();
  ASSERT_EQ(ca.size(), cb.size());
  int changed = 0;
  for (std::size_t i = 0; i < ca.size(); ++i) {
    EXPECT_EQ(ca[i].id, cb[i].id);
    EXPECT_EQ(ca[i].parent1, cb[i].parent1);
    EXPECT_EQ(ca[i].parent2, cb[i].parent2);
    EXPECT_EQ(ca[i].origin, cb[i].origin);
    changed += ca[i].genes != cb[i].genes;
  }
  EXPECT_GE(changed, 5);                        // the six children, each of 6 genes at rate 0.5
  EXPECT_EQ(ca.back().genes, cb.back().genes);  // the newcomer is not mutated
}

}  // namespace
}  // namespace evovox::evolve
