// The AFP generation loop on synthetic problems (docs/model.md §6): ages, offspring, newcomers,
// replacement of invalid genomes, divergence, improvement, and independence of the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "evolve/afp.h"
#include "evolve/generation.h"
#include "exec/evaluation.h"
#include "exec/thread_pool.h"
#include "support/synthetic.h"

namespace evovox::evolve {
namespace {

using testing::SmoothProblem;

struct Trace {
  std::vector<double> best;  // per generation, objective 0
  std::vector<std::vector<Individual>> populations;
  std::vector<std::vector<Individual>> candidates;
  std::vector<GenerationCounts> counts;
};

Trace evolve(const Problem& problem, const AfpConfig& config, int generations, int threads, std::uint64_t seed = 42) {
  exec::ThreadPool pool(threads);
  exec::EvaluationService service(pool);
  AfpConfig c = config;
  c.gene_min = problem.gene_min();
  c.gene_max = problem.gene_max();
  Afp afp(c, problem.units(), problem.genome_size(), seed);
  Trace trace;
  for (int g = 0; g <= generations; ++g) {
    std::vector<Individual> candidates = g == 0 ? afp.initial() : afp.breed();
    trace.counts.push_back(evaluate_candidates(candidates, g, afp, problem, service));
    trace.candidates.push_back(candidates);
    afp.select(candidates);
    EXPECT_EQ(afp.generation(), g);
    trace.populations.push_back(afp.population());
    double best = -1;
    for (const Individual& ind : afp.population()) {
      if (!ind.diverged) best = std::max(best, ind.fitness[0]);
    }
    trace.best.push_back(best);
  }
  return trace;
}

AfpConfig small(int population = 12) {
  AfpConfig c;
  c.population = population;
  c.offspring = population;
  return c;
}

TEST(Afp, TheBestImprovesOnASmoothFunction) {
  const SmoothProblem problem(8, {0.5});
  const Trace t = evolve(problem, small(16), 40, 2);
  for (std::size_t g = 1; g < t.best.size(); ++g) EXPECT_GE(t.best[g], t.best[g - 1]) << g;
  EXPECT_GT(t.best.back(), t.best.front() + 0.2) << t.best.front() << " -> " << t.best.back();
}

TEST(Afp, TwoObjectivesBothImprove) {
  const SmoothProblem problem(6, {0.5, -0.5});
  const Trace t = evolve(problem, small(16), 30, 2);
  auto best_of = [](const std::vector<Individual>& pop, std::size_t k) {
    double b = 0;
    for (const Individual& ind : pop) b = std::max(b, ind.fitness[k]);
    return b;
  };
  EXPECT_GT(best_of(t.populations.back(), 0), best_of(t.populations.front(), 0));
  EXPECT_GT(best_of(t.populations.back(), 1), best_of(t.populations.front(), 1));
}

TEST(Afp, CandidatesAreOffspringThenNewcomers) {
  const SmoothProblem problem(8);
  AfpConfig c = small(10);
  c.offspring = 7;
  c.newcomers = 2;
  const Trace t = evolve(problem, c, 3, 1);
  EXPECT_EQ(t.candidates[0].size(), 10u);
  for (int g = 1; g <= 3; ++g) {
    const auto& cand = t.candidates[static_cast<std::size_t>(g)];
    ASSERT_EQ(cand.size(), 9u);
    for (std::size_t i = 0; i < 7; ++i) {
      EXPECT_NE(cand[i].origin, Origin::Random);
      EXPECT_NE(cand[i].parent1, cand[i].parent2);  // distinct parents
    }
    for (std::size_t i = 7; i < 9; ++i) {
      EXPECT_EQ(cand[i].origin, Origin::Random);
      EXPECT_EQ(cand[i].age, 0);
      EXPECT_EQ(cand[i].parent1, kNoParent);
    }
    for (const Individual& ind : cand) EXPECT_EQ(ind.birth, g);
    EXPECT_EQ(t.populations[static_cast<std::size_t>(g)].size(), 10u);
  }
}

TEST(Afp, AgesAreRight) {
  const SmoothProblem problem(8);
  const Trace t = evolve(problem, small(10), 12, 2);
  // id -> (birth generation, age at birth)
  std::map<std::uint64_t, std::pair<int, int>> born;
  for (std::size_t g = 0; g < t.candidates.size(); ++g) {
    for (const Individual& ind : t.candidates[g]) {
      const int gen = static_cast<int>(g);
      EXPECT_EQ(ind.birth, gen);
      EXPECT_EQ(ind.age, ind.birth_age);
      if (ind.origin == Origin::Random) {
        EXPECT_EQ(ind.birth_age, 0);
      } else {
        // The older parent's age in this generation (after this generation's aging).
        int older = -1;
        for (std::int64_t p : {ind.parent1, ind.parent2}) {
          const auto& [b, a] = born.at(static_cast<std::uint64_t>(p));
          older = std::max(older, a + (gen - b));
        }
        EXPECT_EQ(ind.birth_age, older) << "id " << ind.id;
      }
      born[ind.id] = {ind.birth, ind.birth_age};
    }
    for (const Individual& ind : t.populations[g]) {
      EXPECT_EQ(ind.age, ind.birth_age + (static_cast<int>(g) - ind.birth)) << "id " << ind.id;
    }
  }
  // Individuals of the initial population that survive are as old as the generation.
  for (const Individual& ind : t.populations.back()) {
    if (ind.birth == 0) {
      EXPECT_EQ(ind.age, 12);
    }
  }
}

TEST(Afp, GenesStayInTheBox) {
  const SmoothProblem problem(8, {0.99});  // pulls genes against the upper bound
  const Trace t = evolve(problem, small(10), 25, 2);
  for (const auto& cand : t.candidates) {
    for (const Individual& ind : cand) {
      for (double g : ind.genes) {
        ASSERT_GE(g, -1.0);
        ASSERT_LE(g, 1.0);
      }
    }
  }
}

TEST(Afp, CrossoverRateZeroCopiesAndOneAlwaysCrosses) {
  const SmoothProblem problem(8);
  AfpConfig c = small(8);
  c.crossover_rate = 0.0;
  Trace t = evolve(problem, c, 3, 1);
  for (std::size_t g = 1; g < t.candidates.size(); ++g) {
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(t.candidates[g][i].origin, Origin::Copy);
    // Copies are served from the cache: parent 1 was evaluated before.
    EXPECT_GE(t.counts[g].cache_hits, 8);
  }
  c.crossover_rate = 1.0;
  t = evolve(problem, c, 3, 1);
  for (std::size_t g = 1; g < t.candidates.size(); ++g) {
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(t.candidates[g][i].origin, Origin::Crossover);
  }
}

TEST(Afp, InvalidGenomesAreReplacedByFreshRandomOnes) {
  SmoothProblem problem(8);
  problem.invalid_if = [](const Genes& g) { return g[0] > 0.2; };  // 40 % of random genomes
  const Trace t = evolve(problem, small(10), 6, 2);
  int invalid = 0, replaced = 0;
  for (std::size_t g = 0; g < t.candidates.size(); ++g) {
    int slot_invalid = 0;
    for (const Individual& ind : t.candidates[g]) {
      EXPECT_LE(ind.genes[0], 0.2);  // every evaluated genome is valid
      slot_invalid += ind.invalid_before;
      if (ind.invalid_before > 0) {
        ++replaced;
        EXPECT_EQ(ind.origin, Origin::Random);
        EXPECT_EQ(ind.age, 0);
        EXPECT_EQ(ind.parent1, kNoParent);
        EXPECT_EQ(ind.parent2, kNoParent);
      }
    }
    EXPECT_EQ(t.counts[g].invalid, slot_invalid);
    invalid += slot_invalid;
  }
  EXPECT_GT(invalid, 0);
  EXPECT_GT(replaced, 0);
}

TEST(Afp, TooManyInvalidGenomesFailTheRun) {
  SmoothProblem problem(4);
  problem.invalid_if = [](const Genes&) { return true; };
  problem.attempts = 5;
  EXPECT_THROW(evolve(problem, small(4), 0, 1), NoValidPhenotype);
}

TEST(Afp, DivergedEvaluationsAreCountedAndDominated) {
  SmoothProblem problem(8);
  problem.diverged_if = [](const Genes& g) { return g[1] > 0.6; };  // 20 %
  const Trace t = evolve(problem, small(12), 8, 2);
  int diverged = 0;
  for (std::size_t g = 0; g < t.candidates.size(); ++g) {
    int n = 0;
    for (const Individual& ind : t.candidates[g]) {
      if (ind.diverged) {
        ++n;
        EXPECT_TRUE(std::isnan(ind.fitness[0]));
        EXPECT_NE(ind.reason.find("synthetic divergence"), std::string::npos);
      }
    }
    EXPECT_EQ(t.counts[g].diverged, n);
    diverged += n;
    // The non-dominated set never holds a diverged individual next to a sane one.
    const auto& pop = t.populations[g];
    for (std::size_t i : non_dominated(pop)) EXPECT_FALSE(pop[i].diverged);
  }
  EXPECT_GT(diverged, 0);
}

TEST(Afp, ResultsDoNotDependOnTheThreadCount) {
  SmoothProblem problem(8, {0.5, -0.25});
  problem.invalid_if = [](const Genes& g) { return g[2] > 0.7; };
  const Trace a = evolve(problem, small(10), 8, 1);
  const Trace b = evolve(problem, small(10), 8, 4);
  ASSERT_EQ(a.populations.size(), b.populations.size());
  for (std::size_t g = 0; g < a.populations.size(); ++g) {
    ASSERT_EQ(a.populations[g].size(), b.populations[g].size());
    for (std::size_t i = 0; i < a.populations[g].size(); ++i) {
      EXPECT_EQ(a.populations[g][i].id, b.populations[g][i].id);
      EXPECT_EQ(a.populations[g][i].genes, b.populations[g][i].genes);
      EXPECT_EQ(a.populations[g][i].fitness, b.populations[g][i].fitness);
    }
    EXPECT_EQ(a.counts[g].cache_hits, b.counts[g].cache_hits);
    EXPECT_EQ(a.counts[g].invalid, b.counts[g].invalid);
  }
  // Another seed gives another run.
  const Trace c = evolve(problem, small(10), 1, 1, 43);
  EXPECT_NE(c.populations[0][0].genes, a.populations[0][0].genes);
}

TEST(Afp, StreamsDependOnSeedGenerationAndPurpose) {
  EXPECT_NE(stream_seed(1, 0, Stream::Breed), stream_seed(1, 1, Stream::Breed));
  EXPECT_NE(stream_seed(1, 3, Stream::Breed), stream_seed(1, 3, Stream::Select));
  EXPECT_NE(stream_seed(1, 3, Stream::Replace, 0), stream_seed(1, 3, Stream::Replace, 1));
  EXPECT_NE(stream_seed(1, 3, Stream::Breed), stream_seed(2, 3, Stream::Breed));
  EXPECT_EQ(stream_seed(9, 4, Stream::Initial), stream_seed(9, 4, Stream::Initial));
  EXPECT_NE(run_seed(1, 0), run_seed(1, 1));
  EXPECT_NE(run_seed(1, 0), run_seed(2, 0));
}

}  // namespace
}  // namespace evovox::evolve
