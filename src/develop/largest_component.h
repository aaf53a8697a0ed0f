// The largest face-connected piece of a body: what a CPPN body keeps of the cells it paints
// (docs/develop.md, "CPPN encoding"), as evosoro does.
#pragma once
#include "develop/body.h"

namespace evovox::develop {

// The largest face-connected piece of `body` (of pieces of equal size, the one holding the lowest
// cell in x + D*y + D*D*z order), its cells sorted; the empty body for an empty one.
Body largest_component(const Body& body);

}  // namespace evovox::develop
