// The MPI backend's process part (mpi_backend.h): starting and ending MPI, the world, aborting,
// stopping the workers, and sending and receiving one message (mpi_comm.h). Rank 0's dispatcher is
// in mpi_dispatcher.cpp, the worker ranks' loop in mpi_worker.cpp, the messages in wire.h. Compiled
// into something only when CMake found MPI (EVOVOX_HAVE_MPI), else mpi_stub.cpp stands in.
#ifdef EVOVOX_HAVE_MPI
#include "exec/mpi_backend.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "exec/mpi_comm.h"

namespace evovox::exec {

namespace {

bool g_initialised = false;
bool g_workers_stopped = false;
MpiWorld g_world;
void (*g_previous_sigterm)(int) = SIG_DFL;  // io/temp_files.h's, which removes the lock files

// Rank 0 is ended with SIGTERM when mpirun ends the job (another rank died) or a scheduler's time
// limit is reached: say what that means for the results before going, with write(2) (unbuffered,
// and safe in a signal handler) so that it reaches the log before the process ends.
void on_sigterm(int signal_number) {
  static const char text[] =
      "evovox: terminated (SIGTERM: the MPI job is being ended; if a rank died, mpirun names it). The last "
      "checkpoint of every run is intact: rerun the same command with --resume to continue.\n";
  const ssize_t ignored = ::write(STDERR_FILENO, text, sizeof text - 1);
  (void)ignored;
  if (g_previous_sigterm != SIG_DFL && g_previous_sigterm != SIG_IGN && g_previous_sigterm != SIG_ERR) {
    g_previous_sigterm(signal_number);  // ends the process by the signal
    return;
  }
  ::signal(SIGTERM, SIG_DFL);
  ::raise(SIGTERM);
}

}  // namespace

void mpi_init(int& argc, char**& argv) {
  if (g_initialised || !started_by_mpi_launcher()) return;
  int provided = MPI_THREAD_SINGLE;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  g_initialised = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_world.size);
  if (provided < MPI_THREAD_FUNNELED) {
    if (g_world.rank == 0) {
      mpi_abort("this MPI library does not support MPI_THREAD_FUNNELED (a thread pool beside the MPI calls)");
    }
    MPI_Finalize();
    std::exit(1);
  }
  // Any world size: a job of one rank is ended the same way, and its log needs the note as much.
  if (g_world.rank == 0) g_previous_sigterm = ::signal(SIGTERM, on_sigterm);
}

void mpi_finalize() {
  if (!g_initialised) return;
  g_initialised = false;
  MPI_Finalize();
}

MpiWorld mpi_world() { return g_world; }

void mpi_abort(const std::string& message) {
  std::fprintf(stderr, "evovox: error: %s\n", message.c_str());
  std::fflush(stderr);
  std::fflush(stdout);
  if (g_initialised) MPI_Abort(MPI_COMM_WORLD, 1);
  std::_Exit(1);
}

void mpi_stop_workers() {
  if (!g_initialised || g_world.rank != 0 || g_workers_stopped) return;
  g_workers_stopped = true;
  for (int r = 1; r < g_world.size; ++r) mpi::send(r, wire::kStop, {});
}

namespace mpi {

std::optional<wire::Bytes> try_receive(int source, MPI_Status& status) {
  int flag = 0;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  int n = 0;
  MPI_Get_count(&status, MPI_BYTE, &n);
  wire::Bytes bytes(static_cast<std::size_t>(n));
  MPI_Recv(bytes.data(), n, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

void send(int rank, wire::Tag tag, const wire::Bytes& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, rank, tag, MPI_COMM_WORLD);
}

}  // namespace mpi

}  // namespace evovox::exec
#endif  // EVOVOX_HAVE_MPI
