// Hand-set genomes for tests: all weights 0 except those set. Hidden unit 0 has bias weight 1, so
// it is always 1; an output whose weight from hidden 0 is 1 is then 1 (> 0.5: bit 1), else 0.
#pragma once
#include "develop/genome.h"

namespace evovox::develop::testing {

inline Genome zero_genome() {
  Genome g;
  g.fill(0.0);
  return g;
}

// A genome whose outputs are constant: action bits (xadd, yadd, zadd) = the three low bits of
// `action_bits` read as 4*xadd + 2*yadd + zadd, material bits (m1, m2) likewise.
inline Genome constant_genome(int action_bits, int material_bits) {
  Genome g = zero_genome();
  g[hidden_weight_index(0, kInBias)] = 1.0;
  const int bits[kOutputs] = {(action_bits >> 2) & 1, (action_bits >> 1) & 1, action_bits & 1, (material_bits >> 1) & 1,
                              material_bits & 1};
  for (int o = 0; o < kOutputs; ++o) g[output_weight_index(o, 0)] = bits[o] ? 1.0 : 0.0;
  return g;
}

}  // namespace evovox::develop::testing
