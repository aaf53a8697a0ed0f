#include "evolve/afp_config.h"

#include "base/error.h"

namespace evovox::evolve {

void validate(const AfpConfig& c, const std::string& source, const std::string& prefix) {
  const auto bad = [&](const std::string& field, const std::string& expected) {
    throw InputError((source.empty() ? "" : source + ": ") + prefix + field + ": expected " + expected);
  };
  if (c.population < 1) bad("population", "an integer >= 1");
  if (c.offspring < 0) bad("offspring", "an integer >= 0");
  if (c.newcomers < 0) bad("newcomers", "an integer >= 0");
  if (!(c.crossover_rate >= 0.0 && c.crossover_rate <= 1.0)) bad("crossover_rate", "a number in [0, 1]");
  if (!(c.blx_alpha >= 0.0 && c.blx_alpha <= 10.0)) bad("blx_alpha", "a number in [0, 10]");
  if (c.tournament_size < 2) bad("tournament_size", "an integer >= 2");
  if (!(c.mutation_rate >= 0.0 && c.mutation_rate <= 1.0)) bad("mutation_rate", "a number in [0, 1]");
  if (!(c.mutation_sigma > 0.0 && c.mutation_sigma <= 100.0)) bad("mutation_sigma", "a number in (0, 100]");
  if (!(c.gene_min < c.gene_max)) bad("gene_min", "a number below gene_max");
}

}  // namespace evovox::evolve
