// mpi_backend.h without MPI (CMake did not find it, or EVOVOX_MPI=OFF): the world is one process,
// so callers take the threaded path and none of the rank-0 or worker parts is ever reached.
#ifndef EVOVOX_HAVE_MPI
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "exec/mpi_backend.h"

namespace evovox::exec {

// Started by mpirun with several processes, a build without MPI would run the same experiment N
// times into one folder: refuse (rank 0 says why).
void mpi_init(int&, char**&) {
  for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* v = std::getenv(size);
    if (!v || std::atoi(v) <= 1) continue;
    const char* rank = std::getenv(std::strcmp(size, "PMI_SIZE") == 0 ? "PMI_RANK" : "OMPI_COMM_WORLD_RANK");
    if (!rank || std::atoi(rank) == 0) {
      std::fprintf(stderr,
                   "evovox: error: started by an MPI launcher with %s processes, but this evovox was built "
                   "without MPI (install libopenmpi-dev and configure again with -DEVOVOX_MPI=ON)\n",
                   v);
    }
    std::exit(1);
  }
}
void mpi_finalize() {}
MpiWorld mpi_world() { return {}; }
void mpi_stop_workers() {}

void mpi_abort(const std::string& message) {
  std::fprintf(stderr, "evovox: error: %s\n", message.c_str());
  std::fflush(stderr);
  std::_Exit(1);
}

struct MpiDispatcher::State {};

MpiDispatcher::MpiDispatcher(int, double) { throw std::logic_error("evovox was built without MPI"); }
MpiDispatcher::~MpiDispatcher() = default;
void MpiDispatcher::start(const std::string&, std::vector<std::string>, std::vector<std::vector<std::string>>) {}
JobRunner& MpiDispatcher::runner(int) { throw std::logic_error("evovox was built without MPI"); }
void MpiDispatcher::serve(const std::function<bool()>&) {}
int MpiDispatcher::threads() const { return 1; }

void mpi_serve_worker(int, const std::function<RemoteEvaluator(const std::string&)>&) {
  throw std::logic_error("evovox was built without MPI");
}

}  // namespace evovox::exec
#endif  // EVOVOX_HAVE_MPI
