// The evolutionary algorithm of a run behind one small interface (docs/algorithms.md), so that the
// driver (experiment/run.cpp), the evaluation of candidates (generation.h), the checkpoint and the
// results files serve every algorithm alike: AFP (afp.h, the paper's), NSGA-II (nsga2.h) and
// MAP-Elites (map_elites.h). Every random draw comes from streams derived from (run seed,
// generation, purpose), so a run continued from its checkpoint draws what the uninterrupted run drew.
//
// A generation g: g == 0 ? initial() : breed() gives the candidates; the caller develops and
// evaluates them (an invalid body is replaced by replacement_genes() from the slot's stream);
// select() takes them back. population() is the state a checkpoint keeps (the population, or
// MAP-Elites' archive of elites) and what the results files report; restore() sets it back.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "base/name_table.h"
#include "base/rng.h"
#include "evolve/individual.h"
#include "evolve/pareto.h"

namespace evovox::evolve {

enum class AlgorithmKind : int { Afp, Nsga2, MapElites };
inline constexpr NameTable<AlgorithmKind, 3> kAlgorithmNames{"algorithm", {"afp", "nsga2", "map-elites"}};

class Algorithm {
 public:
  virtual ~Algorithm() = default;

  // The last generation whose selection is done (-1 before initial() is selected).
  virtual int generation() const = 0;
  virtual std::uint64_t next_id() const = 0;
  // The individuals kept: the population (AFP, NSGA-II) or the archive's elites (MAP-Elites).
  virtual const std::vector<Individual>& population() const = 0;
  // Indices into population() of its first non-dominated front (population.csv's nondominated).
  virtual std::vector<std::size_t> front() const = 0;

  // Generation 0's candidates (only when generation() == -1).
  virtual std::vector<Individual> initial() = 0;
  // Generation generation()+1's candidates.
  virtual std::vector<Individual> breed() = 0;
  // The stream and genes that replace an invalid body of candidate `slot` of `generation`.
  virtual Rng replacement_stream(int generation, std::size_t slot) const = 0;
  virtual Genes replacement_genes(Rng& slot_stream) const = 0;
  // Ends the generation of `candidates` (all evaluated).
  virtual SelectionStats select(std::vector<Individual> candidates) = 0;

  // For checkpoints: the complete state.
  virtual void restore(int generation, std::uint64_t next_id, std::vector<Individual> population) = 0;
};

}  // namespace evovox::evolve
