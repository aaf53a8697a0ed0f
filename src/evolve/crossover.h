// Variation of AFP (docs/model.md §6 step 2): unit-wise BLX-α crossover. A genome is split into units,
// each a range of genes (for the developmental network: the incoming weights of one hidden or
// output unit). The child is parent 1 with the genes of one randomly chosen unit replaced by BLX-α
// blends of both parents: per gene, uniform in [lo − αI, hi + αI] ∩ [min, max] with lo, hi the
// parents' genes and I = hi − lo.
#pragma once
#include <string>
#include <vector>

#include "base/rng.h"
#include "evolve/individual.h"

namespace evovox::evolve {

struct Unit {
  int begin = 0, end = 0;  // gene indices [begin, end)
  friend bool operator==(const Unit&, const Unit&) = default;
};

// Consecutive units of `size` genes covering `genes` genes (the last may be shorter).
std::vector<Unit> uniform_units(int genes, int size);

// One BLX-α gene: uniform in [lo − αI, hi + αI] ∩ [min, max] (one rng draw).
double blx_gene(double x1, double x2, double alpha, double min, double max, Rng& rng);

// Parent 1 with `unit` replaced by BLX-α blends of parents 1 and 2 (one draw per gene, in order).
Genes blx_unit(const Genes& parent1, const Genes& parent2, const Unit& unit, double alpha, double min, double max,
               Rng& rng);

}  // namespace evovox::evolve
