// Failures that are not bad input, each with its own exit status (docs/reliability.md, "Exit
// codes"): an output that cannot be written, and a results folder that another process holds.
// Bad input stays an io::InputError (io/error.h).
#pragma once
#include <stdexcept>
#include <string>

namespace evovox::io {

// An output cannot be written: its folder is missing or read-only, it names a directory, the disk
// is full. The message names the path and the reason.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A results folder (or a run in it) is locked by another process (io/folder_lock.h).
struct InUseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace evovox::io
