// Gaussian mutation (docs/algorithms.md): each gene, with probability `rate`, moves by a normal draw
// of standard deviation `sigma` (in gene units) and is clamped to [min, max]. One uniform draw per
// gene decides, and a gene that mutates draws two more (Box-Muller) for its step.
#pragma once
#include "base/rng.h"
#include "evolve/individual.h"

namespace evovox::evolve {

struct Mutation {
  double rate = 0.0;   // per gene probability
  double sigma = 0.1;  // standard deviation, in gene units
  double min = -1.0, max = 1.0;
};

// A standard normal draw (Box-Muller from two uniform draws).
double normal_draw(Rng& rng);

// Mutates `genes` in place: per gene one draw for whether, and normal_draw for how much.
void mutate(Genes& genes, const Mutation& mutation, Rng& rng);

}  // namespace evovox::evolve
