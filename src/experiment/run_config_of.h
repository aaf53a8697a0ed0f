// The settings a robot file of a run was scored under (docs/develop.md, "Robot file"): a run writes
// its best robots to RUN/best/<env>/gen-NNNN.json (run.h) and its resolved config to
// RUN/config.toml, so the config two folders above best/<env>/ holds the task and environment keys
// of the fitness it recorded. The robot file itself is left as the run wrote it.
#pragma once
#include <string>

namespace evovox::experiment {

// RUN/config.toml for a robot file at RUN/best/<env>/NAME.json when that config exists, else "".
// Relative to the working folder when `robot_path` is relative.
std::string run_config_of(const std::string& robot_path);

}  // namespace evovox::experiment
