#include "evolve/individual.h"

#include <stdexcept>

namespace evovox::evolve {

const char* origin_name(Origin origin) {
  switch (origin) {
    case Origin::Random: return "random";
    case Origin::Crossover: return "crossover";
    case Origin::Copy: return "copy";
  }
  return "unknown";
}

Origin origin_from_name(const std::string& name) {
  for (Origin o : {Origin::Random, Origin::Crossover, Origin::Copy}) {
    if (name == origin_name(o)) return o;
  }
  throw std::invalid_argument("unknown origin '" + name + "'");
}

}  // namespace evovox::evolve
