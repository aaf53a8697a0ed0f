// A small hand-made robot for tests: an L of the four materials, lifted off the floor.
#pragma once
#include "develop/body.h"
#include "develop/materials.h"

namespace evovox::test {

inline develop::Robot sample_robot() {
  using namespace develop;
  // The lowest layer is z = 3; cells (5,5,3) hard muscle, (6,5,3) bone, (5,5,4) soft muscle, (5,5,5) fat.
  const Body body{11, {{5, 5, 3, kHardMuscle}, {6, 5, 3, kBone}, {5, 5, 4, kSoftMuscle}, {5, 5, 5, kFat}}};
  return make_robot(body, nullptr);
}

}  // namespace evovox::test
