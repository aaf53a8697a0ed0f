// The one error type for bad input: a file, element, key or flag, and what was expected.
#pragma once
#include <stdexcept>
#include <string>

namespace evovox {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace evovox
