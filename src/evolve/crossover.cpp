#include "evolve/crossover.h"

#include <algorithm>
#include <stdexcept>

namespace evovox::evolve {

std::vector<Unit> uniform_units(int genes, int size) {
  std::vector<Unit> units;
  for (int b = 0; b < genes; b += size) units.push_back({b, std::min(genes, b + size)});
  return units;
}

double blx_gene(double x1, double x2, double alpha, double min, double max, Rng& rng) {
  const double lo = std::min(x1, x2), hi = std::max(x1, x2);
  const double spread = alpha * (hi - lo);
  const double a = std::max(lo - spread, min), b = std::min(hi + spread, max);
  const double u = rng.uniform01();  // drawn even for a degenerate interval: one draw per gene
  // Parents inside [min, max] keep a <= b; equal parents give their value.
  if (!(b > a)) return std::clamp(a, min, max);
  return std::clamp(a + (b - a) * u, a, b);  // the clamp only guards against rounding
}

Genes blx_unit(const Genes& parent1, const Genes& parent2, const Unit& unit, double alpha, double min, double max,
               Rng& rng) {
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
