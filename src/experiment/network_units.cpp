#include "experiment/network_units.h"

#include <stdexcept>

#include "develop/genome.h"

namespace evovox::experiment {

const char* unit_set_name(UnitSet set) {
  switch (set) {
    case UnitSet::Any: return "any";
    case UnitSet::Hidden: return "hidden";
    case UnitSet::Output: return "output";
    case UnitSet::Genome: return "genome";
  }
  return "unknown";
}

std::vector<std::string> unit_set_names() { return {"any", "hidden", "output", "genome"}; }

UnitSet unit_set_from_name(const std::string& name) {
  for (UnitSet s : {UnitSet::Any, UnitSet::Hidden, UnitSet::Output, UnitSet::Genome}) {
    if (name == unit_set_name(s)) return s;
  }
  throw std::invalid_argument("unknown unit set '" + name + "'");
}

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
