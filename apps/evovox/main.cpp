// evovox: evolves voxel soft robots. Subcommands live in cmd_*.cpp.
#include <cstdio>
#include <exception>
#include <sstream>

#include "commands.h"
#include "exec/mpi_backend.h"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"evovox: co-evolve soft robot bodies and brains in a voxel physics engine"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "evovox 0.1.0");
  evovox::app::add_simulate_command(app);
  evovox::app::add_bench_command(app);
  evovox::app::add_develop_command(app);
  evovox::app::add_evolve_command(app);
  evovox::app::add_evaluate_command(app);
  evovox::app::add_report_command(app);
  // Under mpirun every rank parses the same command line; only rank 0 speaks.
  const bool quiet = evovox::exec::mpi_world().rank != 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (quiet) {
      std::ostringstream ignored;
      return app.exit(e, ignored, ignored);
    }
    return app.exit(e);
  } catch (const std::exception& e) {
    if (!quiet) std::fprintf(stderr, "evovox: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

// MPI is initialised only when an MPI launcher started the process (exec/mpi_backend.h).
int main(int argc, char** argv) {
  evovox::exec::mpi_init(argc, argv);
  const int code = run(argc, argv);
  evovox::exec::mpi_finalize();
  return code;
}
