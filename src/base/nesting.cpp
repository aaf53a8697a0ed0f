#include "base/nesting.h"

#include "base/error.h"

namespace evovox {

void fail_nesting(const std::string& source, const std::string& where) {
  throw InputError(source + ": nested deeper than " + std::to_string(kMaxNesting) + " levels (at " + where + ")");
}

}  // namespace evovox
