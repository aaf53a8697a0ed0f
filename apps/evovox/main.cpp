// evovox: evolves voxel soft robots. Subcommands live in cmd_*.cpp.
#include <signal.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <exception>
#include <new>
#include <sstream>
#include <system_error>

#include "checks.h"
#include "commands.h"
#include "exec/mpi_backend.h"
#include "exit_codes.h"
#include "base/error.h"
#include "io/temp_files.h"

namespace {

using namespace evovox::app;

// A command-line error is bad usage; --help and --version end well, and a command that ends
// with a status of its own (simulate's divergence) throws CLI::RuntimeError with it.
int parse_error_code(CLI::App& app, const CLI::ParseError& e, bool quiet) {
  int code;
  if (quiet) {
    std::ostringstream ignored;
    code = app.exit(e, ignored, ignored);
  } else {
    code = app.exit(e);
  }
  if (dynamic_cast<const CLI::RuntimeError*>(&e) || code == 0) return code;
  return kExitBadInput;
}

int report(const char* what, const std::exception& e, bool quiet, int code) {
  if (!quiet) std::fprintf(stderr, "evovox: %s: %s\n", what, e.what());
  return code;
}

// A file system that refuses an operation on a path (too long, read-only, full, no permission)
// is an output that cannot be written, not a bug: the std::filesystem calls that throw are the
// ones on the results folders and outputs (the readers report their files as InputError).
bool refused_by_file_system(const std::filesystem::filesystem_error& e) {
  static const std::errc refusals[] = {std::errc::filename_too_long,
                                       std::errc::permission_denied,
                                       std::errc::operation_not_permitted,
                                       std::errc::read_only_file_system,
                                       std::errc::no_space_on_device,
                                       std::errc::not_a_directory,
                                       std::errc::too_many_symbolic_link_levels,
                                       std::errc::is_a_directory,
                                       std::errc::file_exists,
                                       std::errc::io_error};
  for (const std::errc r : refusals)
    if (e.code() == r) return true;
  return e.code().value() == EDQUOT;
}

int run(int argc, char** argv) {
  CLI::App app{"evovox: co-evolve soft robot bodies and brains in a voxel physics engine"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "evovox 0.1.0");
  add_simulate_command(app);
  add_bench_command(app);
  add_develop_command(app);
  add_evolve_command(app);
  add_evaluate_command(app);
  add_report_command(app);
  refuse_empty_numbers(app);
  // Under mpirun every rank parses the same command line; only rank 0 speaks.
  const bool quiet = evovox::exec::mpi_world().rank != 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parse_error_code(app, e, quiet);
  } catch (const evovox::InputError& e) {
    return report("error", e, quiet, kExitBadInput);
  } catch (const evovox::OutputError& e) {
    return report("error", e, quiet, kExitOutput);
  } catch (const evovox::InUseError& e) {
    return report("error", e, quiet, kExitInUse);
  } catch (const std::filesystem::filesystem_error& e) {
    if (!refused_by_file_system(e)) return report("internal error", e, quiet, kExitInternal);
    const evovox::OutputError refused(e.path1().string() + ": " + e.code().message());
    return report("error", refused, quiet, kExitOutput);
  } catch (const evovox::ResourceError& e) {
    return report("error", e, quiet, kExitInternal);
  } catch (const std::bad_alloc& e) {
    return report("error: out of memory", e, quiet, kExitInternal);
  } catch (const std::exception& e) {
    return report("internal error", e, quiet, kExitInternal);
  }
  return kExitOk;
}

}  // namespace

// MPI is initialised only when an MPI launcher started the process (exec/mpi_backend.h).
// The temporary files' signal handlers first: rank 0's SIGTERM note (mpi_init) chains to them.
int main(int argc, char** argv) {
  evovox::io::remove_temp_files_on_signals();
  // A reader that goes away (`evovox evolve ... | head -1`) stops the printing, not the work: with
  // SIGPIPE ignored a write to the pipe fails (EPIPE) and is dropped, and the command ends as it
  // would have, its results and status its own (docs/reliability.md, "Signals").
  ::signal(SIGPIPE, SIG_IGN);
  evovox::exec::mpi_init(argc, argv);
  const int code = run(argc, argv);
  evovox::exec::mpi_finalize();
  return code;
}
