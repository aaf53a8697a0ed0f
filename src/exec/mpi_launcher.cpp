// started_by_mpi_launcher (mpi_backend.h): compiled with MPI or without, since a build without MPI
// is started by mpirun too (mpi_stub.cpp) and progress lines depend on it either way.
#include "exec/mpi_backend.h"

namespace evovox::exec {

bool started_by_mpi_launcher(const EnvLookup& env) {
  // Open MPI's mpirun, PMIx (mpirun 4+, srun --mpi=pmix), PMI-1/2 (srun --mpi=pmi2, MPICH's hydra).
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (env(v)) return true;
  }
  return false;
}

}  // namespace evovox::exec
