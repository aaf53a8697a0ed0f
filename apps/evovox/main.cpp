// evovox: evolves voxel soft robots. Subcommands live in cmd_*.cpp.
#include <cstdio>
#include <exception>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"evovox: co-evolve soft robot bodies and brains in a voxel physics engine"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "evovox 0.1.0");
  evovox::app::add_simulate_command(app);
  evovox::app::add_bench_command(app);
  evovox::app::add_develop_command(app);
  evovox::app::add_evolve_command(app);
  evovox::app::add_evaluate_command(app);
  evovox::app::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "evovox: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
