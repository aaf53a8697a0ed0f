// Reading a results folder in the tests: every file but the machine-dependent ones, by relative path.
#pragma once
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace evovox::test {

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The files whose content depends on the machine, the build or the clock (docs/evolve.md,
// "Results"): timing.csv and segments.csv.
inline bool machine_dependent(const std::filesystem::path& file) {
  return file.filename() == "timing.csv" || file.filename() == "segments.csv";
}

// Every file under `dir` but the machine-dependent ones, by relative path.
inline std::map<std::string, std::string> results_files(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || machine_dependent(e.path())) continue;
    out[std::filesystem::relative(e.path(), dir).string()] = read_file(e.path());
  }
  return out;
}

}  // namespace evovox::test
