// MAP-Elites (evolve/map_elites.h) on a synthetic problem whose two descriptors are the counts of
// positive genes in each half of the genome: the archive keeps the best per cell by the lowest
// fitness over the objectives, never loses a cell, and continues from its archive as it would have.
#include <gtest/gtest.h>

#include <map>

#include "benchmark_problems.h"
#include "evolve/map_elites.h"

namespace evovox::evolve {
namespace {

class HalvesProblem : public testing::SmoothProblem {
 public:
  HalvesProblem() : SmoothProblem(6, {0.5, -0.2}, 2) {}
  std::vector<std::string> trait_names() const override { return {"left", "right"}; }
  std::unique_ptr<Phenotype> develop(const Genes& genes) const override {
    std::unique_ptr<Phenotype> p = SmoothProblem::develop(genes);
    p->traits = {0, 0};
    for (std::size_t i = 0; i < genes.size(); ++i) p->traits[i < 3 ? 0 : 1] += genes[i] > 0;
    return p;
  }
};

MapElitesGrid halves_grid() {
  MapElitesGrid grid;
  grid.descriptors = {"left", "right"};
  grid.bins = {4, 4};
  grid.min = {0, 0};
  grid.max = {4, 4};  // counts 0..3: one bin each
  return grid;
}

AfpConfig variation() {
  AfpConfig c;
  c.population = 10;
  c.offspring = 10;
  c.mutation_rate = 0.2;
  return c;
}

struct ArchiveTrace {
  std::vector<std::vector<Individual>> archives;
  std::vector<Individual> candidates;  // every candidate ever evaluated, in order
};

ArchiveTrace run_map_elites(MapElites& me, const Problem& problem, int from, int to) {
  exec::ThreadPool pool(2);
  exec::EvaluationService service(pool);
  ArchiveTrace t;
  for (int g = from; g <= to; ++g) {
    std::vector<Individual> candidates = g == 0 ? me.initial() : me.breed();
    evaluate_candidates(candidates, g, me, problem, service);
    t.candidates.insert(t.candidates.end(), candidates.begin(), candidates.end());
    me.select(candidates);
    t.archives.push_back(me.population());
  }
  return t;
}

TEST(MapElites, EveryCellHoldsTheBestCandidateThatEverFellInIt) {
  const HalvesProblem problem;
  MapElites me(variation(), problem.units(), problem.genome_size(), 3, halves_grid(), problem);
  const ArchiveTrace t = run_map_elites(me, problem, 0, 15);
  std::map<int, const Individual*> best;  // the first with the highest elite fitness
  for (const Individual& c : t.candidates) {
    const int cell = me.cell_of(c);
    if (!best.count(cell) || elite_fitness(c) > elite_fitness(*best[cell])) best[cell] = &c;
  }
  ASSERT_EQ(me.population().size(), best.size());
  for (const ArchiveCell& a : me.archive()) {
    EXPECT_EQ(a.elite->id, best.at(a.cell)->id) << "cell " << a.cell;
    EXPECT_EQ(a.cell, a.bin[0] * 4 + a.bin[1]);
  }
  EXPECT_GT(best.size(), 8u);  // of 16 cells
}

TEST(MapElites, NoCellIsLostAndNoEliteGetsWorse) {
  const HalvesProblem problem;
  MapElites me(variation(), problem.units(), problem.genome_size(), 4, halves_grid(), problem);
  const ArchiveTrace t = run_map_elites(me, problem, 0, 12);
  for (std::size_t g = 1; g < t.archives.size(); ++g) {
    std::map<int, double> before;
    for (const Individual& e : t.archives[g - 1]) before[me.cell_of(e)] = elite_fitness(e);
    std::map<int, double> after;
    for (const Individual& e : t.archives[g]) after[me.cell_of(e)] = elite_fitness(e);
    for (const auto& [cell, f] : before) {
      ASSERT_TRUE(after.count(cell)) << "generation " << g << " lost cell " << cell;
      EXPECT_GE(after[cell], f);
    }
  }
}

TEST(MapElites, AnEliteIsElectedByItsLowestFitnessAndADivergedOneNever) {
  const HalvesProblem problem;
  AfpConfig c = variation();
  c.population = 3;
  MapElites me(c, problem.units(), problem.genome_size(), 5, halves_grid(), problem);
  std::vector<Individual> candidates = me.initial();
  for (Individual& ind : candidates) {
    ind.traits = {1, 2};  // one cell
    ind.evaluated = true;
  }
  candidates[0].fitness = {0.9, 0.1};
  candidates[1].fitness = {0.5, 0.4};
  candidates[2].fitness = {2.0, 2.0};
  candidates[2].diverged = true;
  me.select(candidates);
  ASSERT_EQ(me.population().size(), 1u);
  EXPECT_EQ(me.population()[0].id, candidates[1].id);
  EXPECT_EQ(me.archive()[0].cell, 1 * 4 + 2);
}

TEST(MapElites, ValuesOutsideTheRangeFallInTheEdgeBins) {
  const HalvesProblem problem;
  MapElitesGrid grid = halves_grid();
  grid.min = {1, 1};
  grid.max = {2, 2};
  grid.bins = {2, 3};
  const MapElites me(variation(), problem.units(), problem.genome_size(), 5, grid, problem);
  Individual ind;
  ind.traits = {0, 3};
  std::array<int, 2> bin{};
  EXPECT_EQ(me.cell_of(ind, &bin), 0 * 3 + 2);
  EXPECT_EQ(bin, (std::array<int, 2>{0, 2}));
}

TEST(MapElites, RestoredFromItsArchiveItContinuesAsTheUninterruptedRun) {
  const HalvesProblem problem;
  MapElites whole(variation(), problem.units(), problem.genome_size(), 6, halves_grid(), problem);
  run_map_elites(whole, problem, 0, 10);
  MapElites first(variation(), problem.units(), problem.genome_size(), 6, halves_grid(), problem);
  run_map_elites(first, problem, 0, 4);
  MapElites second(variation(), problem.units(), problem.genome_size(), 6, halves_grid(), problem);
  second.restore(first.generation(), first.next_id(), first.population());
  run_map_elites(second, problem, 5, 10);
  ASSERT_EQ(second.population().size(), whole.population().size());
  for (std::size_t i = 0; i < whole.population().size(); ++i) {
    EXPECT_EQ(second.population()[i].id, whole.population()[i].id);
    EXPECT_EQ(second.population()[i].genes, whole.population()[i].genes);
  }
}

TEST(MapElites, AGridThatDoesNotFitTheProblemIsRefusedNamingTheKey) {
  const HalvesProblem problem;
  const auto refused = [&](MapElitesGrid grid, const std::string& part) {
    try {
      MapElites me(variation(), problem.units(), problem.genome_size(), 1, grid, problem);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  MapElitesGrid unknown = halves_grid();
  unknown.descriptors[1] = "height";
  refused(unknown, "evolution.map_elites_descriptors: expected two descriptors, each left or right, got \"height\"");
  MapElitesGrid twice = halves_grid();
  twice.descriptors[1] = "left";
  refused(twice, "two different descriptors");
  MapElitesGrid empty = halves_grid();
  empty.max[0] = 0;
  refused(empty, "evolution.map_elites_min: expected each below map_elites_max");
}

}  // namespace
}  // namespace evovox::evolve
