// Checks of command-line values, one set for every command (docs/reliability.md, "Input"):
// CLI11's PositiveNumber lets nan through (every comparison with nan is false) and its range
// messages print DBL_MAX in 309 digits; these refuse nan and inf and quote the value as given.
#pragma once
#include <charconv>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "task/work_limits.h"

namespace evovox::app {

namespace detail {

inline bool parse_whole(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

inline CLI::Validator number_check(std::string expected, bool (*accept)(double)) {
  return CLI::Validator(
      [expected, accept](std::string& input) -> std::string {
        double v = 0;
        if (parse_whole(input, v) && std::isfinite(v) && accept(v)) return "";
        return "expected " + expected + ", got '" + input + "'";
      },
      expected);
}

}  // namespace detail

inline CLI::Validator finite_positive() {
  return detail::number_check("a finite number > 0", [](double v) { return v > 0; });
}
inline CLI::Validator finite_non_negative() {
  return detail::number_check("a finite number >= 0", [](double v) { return v >= 0; });
}
inline CLI::Validator positive_integer() {
  return detail::number_check("a whole number >= 1", [](double v) { return v >= 1 && v == std::floor(v) && v <= 2e9; });
}
inline CLI::Validator non_negative_integer() {
  return detail::number_check("a whole number >= 0", [](double v) { return v >= 0 && v == std::floor(v) && v <= 2e9; });
}

// A 64-bit seed: digits only (CLI11 would read "-1" as 2^64 - 1).
inline CLI::Validator seed_number() {
  return CLI::Validator(
      [](std::string& input) -> std::string {
        std::uint64_t v = 0;
        const char* end = input.data() + input.size();
        const auto r = std::from_chars(input.data(), end, v);
        if (!input.empty() && r.ec == std::errc() && r.ptr == end) return "";
        return "expected a whole number from 0 to 18446744073709551615, got '" + input + "'";
      },
      "a whole number >= 0");
}

// An empty value of a number (`--duration ''`), which CLI11 takes as 0 or as the default: refused, on
// every number option of every command (main calls it once all commands are added).
inline void refuse_empty_numbers(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) refuse_empty_numbers(*sub);
  const CLI::Validator non_empty(
      [](std::string& input) -> std::string { return input.empty() ? "expected a number, got an empty value" : ""; },
      "");
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    for (const char* number : {"FLOAT", "INT", "UINT", "NUMBER"})
      if (type.rfind(number, 0) == 0) opt->check(non_empty);
  }
}

// --max-steps and --max-memory (task/work_limits.h).
inline void add_work_limits(CLI::App* cmd, task::WorkLimits& limits) {
  cmd->add_option("--max-steps", limits.max_steps,
                  "refuse a simulation of more steps than this (default 1e9; docs/reliability.md, \"Limits\")")
      ->check(finite_positive());
  cmd->add_option("--max-memory", limits.max_gib,
                  "refuse work whose engine needs more GiB than this (default 16; docs/reliability.md, \"Limits\")")
      ->check(finite_positive());
}

// The callback of a command that simulates: `run(options)` returns the exit status (exit_codes.h),
// which a non-zero status passes on to main through CLI11.
template <class Options, class Run>
void run_simulating_command(CLI::App* cmd, std::shared_ptr<Options> options, Run run) {
  add_work_limits(cmd, options->limits);
  cmd->callback([options, run] {
    if (const int status = run(*options)) throw CLI::RuntimeError(status);
  });
}

}  // namespace evovox::app
