#include "develop/random_robot.h"

#include <string>

namespace evovox::develop {

RandomRobot grow_random_valid(Rng& rng, Grower& grower) {
  RandomRobot robot;
  const int limit = grower.config().max_attempts;
  for (robot.attempts = 1; robot.attempts <= limit; ++robot.attempts) {
    robot.genome = random_genome(rng);
    robot.growth = grower.grow(robot.genome);
    if (check_validity(robot.growth.body) == Validity::Valid) return robot;
  }
  throw NoValidBody("no valid body after " + std::to_string(limit) +
                    " random genomes (develop.max_attempts); every one lacked a muscle voxel or "
                    "split into several bodies");
}

}  // namespace evovox::develop
