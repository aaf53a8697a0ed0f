// The results CSVs' column tables (experiment/results_columns.h): one table writes a file's header
// and its rows, so they agree column by column, for any number of objectives.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "experiment/results_columns.h"

namespace evovox::experiment {
namespace {

const std::vector<std::string> kObjectives = {"ground", "water", "ice"};
const std::vector<std::string> kTraits = {"voxels", "bone"};

std::size_t fields(const std::string& line) {
  std::size_t n = 1;
  for (const char c : line) n += c == ',';
  return n;
}

evolve::Individual individual() {
  evolve::Individual i;
  i.id = 7;
  i.birth = 2;
  i.origin = evolve::Origin::Crossover;
  i.parent1 = 3;
  i.parent2 = 4;
  i.birth_age = 1;
  i.age = 2;
  i.key = 0xabcULL;
  i.traits = {12, 5};
  i.fitness = {1.5, std::nan(""), 2.0};
  i.reason = "water: diverged";
  return i;
}

TEST(ResultsColumns, IndividualsRowFollowsItsHeader) {
  const ColumnTable<IndividualRow> t = individual_columns(kObjectives, kTraits);
  EXPECT_EQ(t.header(),
            "id,birth,origin,parent1,parent2,age,invalid_before,body_hash,voxels,bone,cache_hits,diverged,"
            "fitness_ground,fitness_water,fitness_ice,reason\n");
  EXPECT_EQ(t.line(individual()), "7,2,crossover,3,4,1,0,0000000000000abc,12,5,0,0,1.5,,2,water: diverged\n");
}

TEST(ResultsColumns, GenerationsHaveEveryColumnOfEachObjective) {
  const ColumnTable<GenerationRow> t = generation_columns(kObjectives, kTraits);
  EXPECT_EQ(t.header(),
            "generation,population,evaluated,simulations,cache_hits,invalid,diverged,front,"
            "best_ground,best_ground_id,best_ground_voxels,best_ground_bone,mean_ground,"
            "best_water,best_water_id,best_water_voxels,best_water_bone,mean_water,"
            "best_ice,best_ice_id,best_ice_voxels,best_ice_bone,mean_ice,voxel_steps\n");
  const evolve::Individual best = individual();
  GenerationRow row{3, 8, 2, {}, {{&best, 3.0, 2}, {nullptr, 0.0, 0}, {&best, 2.0, 1}}};
  row.counts.voxel_steps = 99;
  const std::string line = t.line(row);
  EXPECT_EQ(line, "3,8,0,0,0,0,0,2,1.5,7,12,5,1.5,,,,,,2,7,12,5,2,99\n");
  EXPECT_EQ(fields(line), fields(t.header()));
}

TEST(ResultsColumns, PopulationAndTimingRowsFollowTheirHeaders) {
  const evolve::Individual ind = individual();
  const ColumnTable<PopulationRow> p = population_columns(kObjectives);
  EXPECT_EQ(p.header(), "generation,id,age,fitness_ground,fitness_water,fitness_ice,diverged,nondominated\n");
  EXPECT_EQ(p.line({4, &ind, true}), "4,7,2,1.5,,2,0,1\n");
  evolve::GenerationCounts counts;
  counts.simulations = 10;
  counts.voxel_steps = 5000;
  EXPECT_EQ(timing_columns().header(),
            "generation,wall_s,simulations,simulations_per_s,voxel_steps_per_s,threads,host\n");
  EXPECT_EQ(timing_columns().line({4, 2.0, counts, 2, "a,b"}), "4,2.000,10,5.000,2500,2,\"a,b\"\n");
  EXPECT_EQ(timing_columns().line({0, 0.0, counts, 1, "h"}), "0,0.000,10,0.000,0,1,h\n");
}

}  // namespace
}  // namespace evovox::experiment
