// The errors that cross the layers, each with its own exit status (docs/reliability.md, "Exit
// codes"): bad input, an output that cannot be written, a results folder another process holds.
#pragma once
#include <stdexcept>
#include <string>

namespace evovox {

// Bad input: the message names the file, element, key or flag, what was expected and what was found.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An output cannot be written: its folder is missing or read-only, it names a directory, the disk
// is full. The message names the path and the reason.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A results folder (or a run in it) is locked by another process (io/folder_lock.h).
struct InUseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The system would not give a resource the work needs: a thread (`--threads 3000` under `ulimit
// -v`), file descriptors (`ulimit -n`). Exit status 5, as out of memory; the message says what was
// asked, the system's reason, and what to lower or raise.
struct ResourceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace evovox
