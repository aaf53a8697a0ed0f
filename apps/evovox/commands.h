// Each subcommand of the evovox program registers itself on the CLI11 app.
#pragma once
#include <CLI/CLI.hpp>

namespace evovox::app {

void add_simulate_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_develop_command(CLI::App& app);
void add_evolve_command(CLI::App& app);
void add_evaluate_command(CLI::App& app);
void add_report_command(CLI::App& app);

}  // namespace evovox::app
