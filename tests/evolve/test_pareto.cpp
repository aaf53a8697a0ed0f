// Dominance, the tournament rules and the crowding cut of AFP's selection (docs/model.md §6 step 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "base/rng.h"
#include "evolve/pareto.h"

namespace evovox::evolve {
namespace {

Individual make(std::uint64_t id, std::vector<double> fitness, int age, bool diverged = false) {
  Individual ind;
  ind.id = id;
  ind.fitness = std::move(fitness);
  ind.age = age;
  ind.diverged = diverged;
  ind.evaluated = true;
  return ind;
}

TEST(Pareto, StrictDominanceOnFitnessAndAge) {
  EXPECT_TRUE(dominates(make(1, {2.0}, 3), make(2, {1.0}, 3)));   // fitter, same age
  EXPECT_TRUE(dominates(make(1, {1.0}, 2), make(2, {1.0}, 3)));   // younger, same fitness
  EXPECT_FALSE(dominates(make(1, {2.0}, 4), make(2, {1.0}, 3)));  // fitter but older
  EXPECT_FALSE(dominates(make(1, {1.0}, 3), make(2, {1.0}, 3)));  // equal: not strict
  EXPECT_TRUE(dominates(make(1, {2.0, 1.0}, 3), make(2, {1.0, 1.0}, 3)));
  EXPECT_FALSE(dominates(make(1, {2.0, 0.5}, 3), make(2, {1.0, 1.0}, 3)));
}

TEST(Pareto, ExactTieIsWonByTheNewerIndividual) {
  const Individual older = make(4, {1.5, 0.25}, 2), newer = make(9, {1.5, 0.25}, 2);
  EXPECT_TRUE(beats(newer, older));
  EXPECT_FALSE(beats(older, newer));
  // Not a tie when the ages differ.
  EXPECT_FALSE(beats(make(9, {1.5}, 3), make(4, {1.5}, 2)));
}

TEST(Pareto, DivergedIsDominatedByEveryone) {
  const double nan = std::nan("");
  const Individual diverged = make(1, {nan}, 0, true);
  const Individual weak_old = make(0, {0.001}, 50);
  EXPECT_TRUE(beats(weak_old, diverged));
  EXPECT_FALSE(beats(diverged, weak_old));
  // Two diverged ones: the younger wins, then the newer.
  EXPECT_TRUE(beats(make(2, {nan}, 1, true), make(3, {nan}, 4, true)));
  EXPECT_TRUE(beats(make(5, {nan}, 1, true), make(3, {nan}, 1, true)));
}

TEST(Pareto, NonDominatedSet) {
  std::vector<Individual> pool = {make(0, {1.0}, 5), make(1, {2.0}, 5), make(2, {0.5}, 0), make(3, {0.5}, 1),
                                  make(4, {3.0}, 9)};
  const std::vector<std::size_t> front = non_dominated(pool);
  EXPECT_EQ(front, (std::vector<std::size_t>{1, 2, 4}));
  for (std::size_t i = 0; i < pool.size(); ++i) {
    const bool in_front = std::find(front.begin(), front.end(), i) != front.end();
    bool beaten = false;
    for (std::size_t j = 0; j < pool.size(); ++j) beaten = beaten || (j != i && beats(pool[j], pool[i]));
    EXPECT_EQ(in_front, !beaten) << i;
  }
}

TEST(Pareto, CrowdingDistance) {
  // A front along fitness ↑ with age ↑: sorted the same way on both objectives.
  std::vector<Individual> set = {make(0, {0.0}, 0), make(1, {1.0}, 1), make(2, {3.0}, 2), make(3, {4.0}, 4)};
  const std::vector<double> d = crowding_distance(set);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(d[0], inf);
  EXPECT_EQ(d[3], inf);
  EXPECT_DOUBLE_EQ(d[1], 3.0 / 4.0 + 2.0 / 4.0);  // fitness gap 3 of 4, age gap 2 of 4
  EXPECT_DOUBLE_EQ(d[2], 3.0 / 4.0 + 3.0 / 4.0);
}

TEST(Pareto, OverFullFrontIsCutByCrowdingDistanceTiesByNewerId) {
  // Seven mutually non-dominated individuals, evenly spaced: the ends are infinite, the five
  // interior ones tie; selecting 4 keeps the two ends and the two newest interior ones.
  std::vector<Individual> pool;
  const std::uint64_t ids[] = {10, 3, 7, 1, 12, 5, 8};
  for (int i = 0; i < 7; ++i) pool.push_back(make(ids[i], {static_cast<double>(i)}, i));
  ASSERT_EQ(non_dominated(pool).size(), 7u);
  Rng rng(1);
  const SelectionStats stats = pareto_select(pool, {4, 2}, rng);
  EXPECT_EQ(stats.removed_by_tournament, 0);
  EXPECT_EQ(stats.removed_by_crowding, 3);
  std::set<std::uint64_t> kept;
  for (const Individual& ind : pool) kept.insert(ind.id);
  EXPECT_EQ(kept, (std::set<std::uint64_t>{10, 8, 12, 7}));
}

TEST(Pareto, SelectionRemovesOnlyBeatenIndividualsAndKeepsTheFront) {
  Rng gen(7);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Individual> pool;
    for (std::uint64_t id = 0; id < 61; ++id) {
      const bool diverged = gen.uniform01() < 0.05;
      pool.push_back(make(id, {diverged ? std::nan("") : std::floor(gen.uniform(0, 8)), std::floor(gen.uniform(0, 8))},
                          static_cast<int>(gen.below(6)), diverged));
    }
    std::set<std::uint64_t> front;
    for (std::size_t i : non_dominated(pool)) front.insert(pool[i].id);
    Rng rng(static_cast<std::uint64_t>(trial));
    std::vector<Individual> survivors = pool;
    const SelectionStats stats = pareto_select(survivors, {30, 2}, rng);
    ASSERT_GE(survivors.size(), std::min<std::size_t>(30, front.size()));
    ASSERT_LE(survivors.size(), 30u);
    if (stats.removed_by_crowding == 0) {
      // Every member of the pool's non-dominated set survives a tournament-only selection.
      std::set<std::uint64_t> kept;
      for (const Individual& ind : survivors) kept.insert(ind.id);
      for (std::uint64_t id : front) EXPECT_TRUE(kept.count(id)) << "trial " << trial << " id " << id;
      // Stopping before the target means only the non-dominated set is left.
      if (survivors.size() < 30u) {
        EXPECT_EQ(non_dominated(survivors).size(), survivors.size());
      }
    } else {
      EXPECT_EQ(survivors.size(), 30u);
      EXPECT_EQ(non_dominated(survivors).size(), 30u);
    }
    // Fewer than the target are left only when just the non-dominated set remains, which holds no
    // diverged individual while any individual did not diverge.
    if (survivors.size() < 30u) {
      for (const Individual& ind : survivors) EXPECT_FALSE(ind.diverged);
    }
  }
}

TEST(Pareto, SelectionStopsAtTheTarget) {
  std::vector<Individual> pool;
  for (std::uint64_t id = 0; id < 20; ++id) pool.push_back(make(id, {static_cast<double>(id % 4)}, 3));
  Rng rng(3);
  pareto_select(pool, {12, 2}, rng);
  EXPECT_EQ(pool.size(), 12u);
}

}  // namespace
}  // namespace evovox::evolve
