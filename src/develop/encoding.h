// One entry to both encodings (develop.encoding, docs/develop.md): the genes of a genome of either
// encoding, and the body they develop into.
#pragma once
#include <vector>

#include "base/rng.h"
#include "develop/body.h"
#include "develop/config.h"

namespace evovox::develop {

// Genes of a genome of `encoding`: 245 (the growth network) or kCppnGeneCount (157).
int gene_count(Encoding encoding);

// The body `genes` develop into under `config` (growth, or the CPPN over the design space).
// `genes` must hold gene_count(config.encoding) values (else std::invalid_argument).
Body develop_body(const std::vector<double>& genes, const DevelopConfig& config);

// A random genome of `encoding` whose body is valid (docs/model.md §4.5: an invalid one is replaced
// by the generator's next, at most config.max_attempts times; NoValidBody after that).
struct RandomGenes {
  std::vector<double> genes;
  Body body;
  int attempts = 0;  // genomes drawn, including the valid one
};
RandomGenes random_valid_genes(Rng& rng, const DevelopConfig& config);
// The generator's next genome of `encoding`, valid or not.
std::vector<double> random_genes(Rng& rng, Encoding encoding);

}  // namespace evovox::develop
