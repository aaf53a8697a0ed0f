#include "experiment/network_units.h"

#include <stdexcept>

#include "develop/genome.h"

namespace evovox::experiment {

std::vector<evolve::Unit> network_units(UnitSet set) {
  using namespace develop;
  std::vector<evolve::Unit> units;
  if (set == UnitSet::Genome) return {evolve::Unit{0, kGenomeSize}};
  if (set == UnitSet::Any || set == UnitSet::Hidden) {
    for (int h = 0; h < kHidden; ++h) {
      units.push_back({hidden_weight_index(h, 0), hidden_weight_index(h, 0) + kHiddenFanIn});
    }
  }
  if (set == UnitSet::Any || set == UnitSet::Output) {
    for (int o = 0; o < kOutputs; ++o) {
      units.push_back({output_weight_index(o, 0), output_weight_index(o, 0) + kOutputFanIn});
    }
  }
  return units;
}

}  // namespace evovox::experiment
