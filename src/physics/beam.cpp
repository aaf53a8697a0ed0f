#include "beam.h"

#include <cmath>

namespace evovox::physics {

BeamConstants::BeamConstants(double s)
    : area(Real(s * s)),
      a2(Real(s * s * s / 12.0)),
      b1(Real(s)),
      b2(Real(s * s / 2.0)),
      b3(Real(s * s * s / 6.0)),
      half_sqrt_a1(Real(0.5 * std::sqrt(s))),
      half_sqrt_b2(Real(0.5 * std::sqrt(s * s * s / 4.0))),
      half_sqrt_a2(Real(0.5 * std::sqrt(s * s * s * s * s / 72.0))),
      half_sqrt_b3(Real(0.5 * std::sqrt(s * s * s * s * s / 36.0))) {}

}  // namespace evovox::physics
