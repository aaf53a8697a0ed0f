// The scratch folder of the develop tests (tests/develop/temp_dir.h), under the evolve tests' name.
#pragma once
#include "../develop/temp_dir.h"

namespace evovox::evolve::testing {
using develop::testing::TempDir;
}  // namespace evovox::evolve::testing
