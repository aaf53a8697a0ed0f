// Reading a results folder in the tests: every file but the machine-dependent ones, by relative path.
#pragma once
#include <gtest/gtest.h>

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

// Expects the same results files (by results_files) under `a` and `b`, byte for byte.
inline void expect_same_results(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto fa = results_files(a), fb = results_files(b);
  EXPECT_EQ(fa.size(), fb.size()) << a << " and " << b;
  EXPECT_GT(fa.size(), 5u) << a;
  for (const auto& [name, text] : fa) {
    ASSERT_TRUE(fb.count(name)) << name << " is in " << a << " but not in " << b;
    EXPECT_TRUE(text == fb.at(name)) << name << " differs between " << a << " and " << b;
  }
}

}  // namespace evovox::test
