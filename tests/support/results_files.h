// Reading a results folder in the tests: every file but the machine-dependent ones, by relative path.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "run_command.h"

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

// What the interrupted copy of a run said: the pass stopped by --stop-after and the last resume.
struct StoppedAndResumed {
  CommandResult stopped, rest;
};

// Runs the evolve command line `args` (without --out) whole into `whole`; and into `cut` first
// `to_generation_1` (the same experiment ended at generation 1), then `args` resumed under a limit
// shorter than any generation, which stops at the next boundary whatever the machine's speed (exit
// status 6), then `args` resumed to the end. `after_stop` checks the folder in between. Expects
// each exit status and, when all are right, the files of `whole` in `cut`.
inline StoppedAndResumed run_whole_and_stopped_at_generation_1(
    const std::string& args, const std::string& to_generation_1, const std::filesystem::path& whole,
    const std::filesystem::path& cut, const std::function<void()>& after_stop = [] {}) {
  const std::string into_whole = " --out '" + whole.string() + "'", into_cut = " --out '" + cut.string() + "'";
  const CommandResult w = run_evovox(args + into_whole);
  EXPECT_EQ(w.exit_code, 0) << w.output;
  const CommandResult first = run_evovox(to_generation_1 + into_cut);
  EXPECT_EQ(first.exit_code, 0) << first.output;
  StoppedAndResumed r;
  r.stopped = run_evovox(args + " --resume --stop-after 0.001s" + into_cut);
  EXPECT_EQ(r.stopped.exit_code, 6) << r.stopped.output;
  after_stop();
  r.rest = run_evovox(args + " --resume" + into_cut);
  EXPECT_EQ(r.rest.exit_code, 0) << r.rest.output;
  if (w.exit_code == 0 && first.exit_code == 0 && r.stopped.exit_code == 6 && r.rest.exit_code == 0) {
    expect_same_results(whole, cut);
  }
  return r;
}

}  // namespace evovox::test
