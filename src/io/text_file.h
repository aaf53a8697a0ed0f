// Reading a whole input file (a scene, VXD, robot, genome, config, scenario, checkpoint or
// trajectory), the one way every reader does it: refused with an InputError that names the
// path when it is a directory, block device or socket, cannot be opened or read, or is larger
// than a bound (so that `--config /dev/zero` fails at once instead of filling the memory). A FIFO
// or a character device is read as it comes (`--config <(...)`, /dev/stdin), but one that gives
// nothing for kInputWaitMs (a named pipe that no process writes) is an error, not a hang
// (docs/reliability.md, "Input").
#pragma once
#include <cstddef>
#include <string>

namespace evovox::io {

inline constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;  // 256 MiB
inline constexpr int kInputWaitMs = 5000;  // as an output FIFO waits for its reader (io/atomic_file.cpp)

// `what` names the file in messages, e.g. "the config file": "PATH: cannot read the config file: ...".
std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes = kMaxInputBytes);

}  // namespace evovox::io
