#include "experiment/run_config_of.h"

#include <filesystem>

namespace evovox::experiment {

namespace fs = std::filesystem;

std::string run_config_of(const std::string& robot_path) {
  std::error_code ec;  // a folder that cannot be looked at holds no run config
  const fs::path robot = fs::path(robot_path).lexically_normal();
  const fs::path best = fs::absolute(robot, ec).parent_path().parent_path();  // RUN/best
  if (ec || best.filename() != "best") return "";
  const fs::path config = best.parent_path() / "config.toml";
  if (!fs::is_regular_file(config, ec)) return "";
  if (robot.is_absolute()) return config.string();
  const fs::path relative = fs::relative(config, ec);
  return ec ? config.string() : relative.string();
}

}  // namespace evovox::experiment
