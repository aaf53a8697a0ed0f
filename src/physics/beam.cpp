#include "beam.h"

#include <cmath>

namespace evovox::physics {

void set_beam_stiffness(LinkBeamColumns& beam, int l, double modulus, double s) {
  const double e = modulus, h = 0.5 * std::sqrt(modulus);  // h: the dashpots' weight on half the change
  const double s2 = s * s, s3 = s2 * s, s5 = s3 * s2;
  const auto set = [&](BeamTerm t, double v) { beam[t][l] = static_cast<Real>(v); };
  set(kEA, e * s2), set(kA2, e * s3 / 12.0), set(kB1, e * s), set(kB2, e * s2 / 2.0), set(kB3, e * s3 / 6.0);
  set(kDampA1, h * std::sqrt(s)), set(kDampB2, h * std::sqrt(s3 / 4.0));
  set(kDampA2, h * std::sqrt(s5 / 72.0)), set(kDampB3, h * std::sqrt(s5 / 36.0));
}

}  // namespace evovox::physics
