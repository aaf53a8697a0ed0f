#include "evolve/crossover.h"

#include <algorithm>
#include <stdexcept>

#include "develop/genome.h"

namespace evovox::evolve {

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

std::vector<Unit> network_units(UnitSet set) {
  using namespace develop;
  std::vector<Unit> units;
  if (set == UnitSet::Genome) return {Unit{0, kGenomeSize}};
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

std::vector<Unit> uniform_units(int genes, int size) {
  std::vector<Unit> units;
  for (int b = 0; b < genes; b += size) units.push_back({b, std::min(genes, b + size)});
  return units;
}

double blx_gene(double x1, double x2, double alpha, double min, double max, develop::Rng& rng) {
  const double lo = std::min(x1, x2), hi = std::max(x1, x2);
  const double spread = alpha * (hi - lo);
  const double a = std::max(lo - spread, min), b = std::min(hi + spread, max);
  const double u = rng.uniform01();  // drawn even for a degenerate interval: one draw per gene
  // Parents inside [min, max] keep a <= b; equal parents give their value.
  if (!(b > a)) return std::clamp(a, min, max);
  return std::clamp(a + (b - a) * u, a, b);  // the clamp only guards against rounding
}

Genes blx_unit(const Genes& parent1, const Genes& parent2, const Unit& unit, double alpha,
               double min, double max, develop::Rng& rng) {
  if (parent1.size() != parent2.size() || unit.begin < 0 || unit.end > static_cast<int>(parent1.size()) ||
      unit.begin > unit.end) {
    throw std::invalid_argument("blx_unit: parents of different sizes or a unit outside the genome");
  }
  Genes child = parent1;
  for (int g = unit.begin; g < unit.end; ++g) {
    child[g] = blx_gene(parent1[g], parent2[g], alpha, min, max, rng);
  }
  return child;
}

}  // namespace evovox::evolve
