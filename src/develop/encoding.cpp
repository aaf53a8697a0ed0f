#include "develop/encoding.h"

#include <stdexcept>
#include <string>

#include "develop/cppn_body.h"
#include "develop/grow.h"
#include "develop/random_robot.h"

namespace evovox::develop {

int gene_count(Encoding encoding) { return encoding == Encoding::Cppn ? kCppnGeneCount : kGenomeSize; }

namespace {
template <class Array>
Array array_of(const std::vector<double>& genes) {
  Array a{};
  if (genes.size() != a.size()) {
    throw std::invalid_argument("develop_body: a genome has " + std::to_string(genes.size()) + " genes, not " +
                                std::to_string(a.size()));
  }
  std::copy(genes.begin(), genes.end(), a.begin());
  return a;
}
}  // namespace

Body develop_body(const std::vector<double>& genes, const DevelopConfig& config) {
  if (config.encoding == Encoding::Cppn) return cppn_body(array_of<CppnGenome>(genes), config.design_size);
  return grow(array_of<Genome>(genes), config).body;
}

std::vector<double> random_genes(Rng& rng, Encoding encoding) {
  std::vector<double> genes(static_cast<std::size_t>(gene_count(encoding)));
  for (double& w : genes) w = rng.uniform(-1.0, 1.0);
  return genes;
}

RandomGenes random_valid_genes(Rng& rng, const DevelopConfig& config) {
  RandomGenes r;
  for (r.attempts = 1; r.attempts <= config.max_attempts; ++r.attempts) {
    r.genes = random_genes(rng, config.encoding);
    r.body = develop_body(r.genes, config);
    if (check_validity(r.body) == Validity::Valid) return r;
  }
  throw NoValidBody("no valid body after " + std::to_string(config.max_attempts) +
                    " random genomes (develop.max_attempts); every one was empty, split or without a muscle voxel");
}

}  // namespace evovox::develop
