#include "beam.h"

#include <cmath>

namespace evovox::physics {

BeamConstants::BeamConstants(double s)
    : area(s * s), a2(s * s * s / 12.0), b1(s), b2(s * s / 2.0), b3(s * s * s / 6.0),
      sqrt_a1(std::sqrt(s)), sqrt_b2(std::sqrt(s * s * s / 4.0)),
      sqrt_a2(std::sqrt(s * s * s * s * s / 72.0)), sqrt_b3(std::sqrt(s * s * s * s * s / 36.0)) {}

}  // namespace evovox::physics
