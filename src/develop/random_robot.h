// Random individuals (docs/model.md §4.5): a random genome whose body is invalid is replaced by a fresh
// random genome, developed again, until one is valid — at most config.max_attempts times.
#pragma once
#include <stdexcept>

#include "develop/grow.h"
#include "base/rng.h"

namespace evovox::develop {

struct RandomRobot {
  Genome genome;
  GrowthResult growth;
  int attempts = 0;  // genomes drawn, including the valid one
};

// Thrown when max_attempts random genomes in a row all grew invalid bodies.
struct NoValidBody : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Draws genomes from `rng` (245 values each) until one grows a valid body.
RandomRobot grow_random_valid(Rng& rng, Grower& grower);

}  // namespace evovox::develop
