// The divergence reasons, formatted only when a caller asks (divergence.h).
#include "divergence.h"

#include <cstdio>

namespace evovox::physics {

std::string to_string(const Divergence& d) {
  char text[160] = {};  // the size of the reason field these texts were first written into
  switch (d.cause) {
    case DivergenceCause::None: return {};
    case DivergenceCause::NonFiniteVoxel:
      std::snprintf(text, sizeof text, "voxel %d has a non-finite position or momentum", d.index);
      break;
    case DivergenceCause::Speed:
      std::snprintf(text, sizeof text, "voxel %d speed %g m/s exceeds the limit %g m/s", d.index, d.value, d.limit);
      break;
    case DivergenceCause::Strain:
      std::snprintf(text, sizeof text, "link strain %g exceeds the limit %g", d.value, d.limit);
      break;
    case DivergenceCause::ContactCandidates:
      std::snprintf(text, sizeof text, "more than %d voxel contact candidates", static_cast<int>(d.limit));
      break;
  }
  return text;
}

std::string divergence_message(const Divergence& d) {
  char head[96] = {};
  std::snprintf(head, sizeof head, "simulation diverged at step %ld (t = %.6f s): ", d.step, d.t);
  return head + to_string(d);
}

}  // namespace evovox::physics
