#include "experiment/run_config_of.h"

#include <filesystem>

namespace evovox::experiment {

namespace fs = std::filesystem;

std::string run_config_of(const std::string& robot_path) {
  const fs::path robot = fs::path(robot_path).lexically_normal();
  const fs::path best = fs::absolute(robot).parent_path().parent_path();  // RUN/best
  if (best.filename() != "best") return "";
  const fs::path config = best.parent_path() / "config.toml";
  if (!fs::is_regular_file(config)) return "";
  if (robot.is_absolute()) return config.string();
  return fs::relative(config).string();
}

}  // namespace evovox::experiment
