// The crossover units of the developmental network's genome (docs/model.md §6) and of the CPPN's:
// the incoming weights of one hidden or output unit each, and which of them a crossover picks from.
#pragma once
#include <string>
#include <vector>

#include "base/name_table.h"

#include "evolve/crossover.h"

namespace evovox::experiment {

// Which units the crossover picks from, for the network genome of develop/genome.h.
enum class UnitSet : int {
  Any,     // the 20 hidden and 5 output units (default) [reading]
  Hidden,  // the 20 hidden units
  Output,  // the 5 output units (the paper: "selects one of the output units")
  Genome,  // one unit holding every gene: BLX-α on the whole genome
};
inline constexpr NameTable<UnitSet, 4> kUnitSetNames{"unit set", {"any", "hidden", "output", "genome"}};

// The units of the 245-gene network genome (hidden units first, in gene order).
std::vector<evolve::Unit> network_units(UnitSet set);
// The units of the 157-gene CPPN genome (develop/cppn.h): one per node's incoming weights, the 16
// hidden nodes (both layers) first, then the 5 outputs; `Genome`: one unit of every gene.
std::vector<evolve::Unit> cppn_units(UnitSet set);

}  // namespace evovox::experiment
