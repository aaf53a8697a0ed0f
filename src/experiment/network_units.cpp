#include "experiment/network_units.h"

#include <stdexcept>

#include "develop/cppn.h"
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

std::vector<evolve::Unit> cppn_units(UnitSet set) {
  using namespace develop;
  if (set == UnitSet::Genome) return {evolve::Unit{0, kCppnGeneCount}};
  std::vector<evolve::Unit> units;
  for (int layer = 0; layer < kCppnLayers; ++layer) {
    const bool output = layer == kCppnLayers - 1;
    if (output ? set == UnitSet::Hidden : set == UnitSet::Output) continue;
    for (int node = 0; node < cppn_layer_nodes(layer); ++node) {
      units.push_back({cppn_weight_index(layer, node, 0), cppn_weight_index(layer, node, 0) + cppn_fan_in(layer)});
    }
  }
  return units;
}

}  // namespace evovox::experiment
