// What the three parts of the MPI backend share (internal; only in a build with MPI): the process
// (mpi_backend.cpp), rank 0's dispatcher (mpi_dispatcher.cpp) and the worker ranks
// (mpi_worker.cpp). Messages are wire.h's bytes, sent with plain MPI_BYTE counts.
#pragma once
#ifdef EVOVOX_HAVE_MPI
#include <mpi.h>

#include <chrono>
#include <optional>

#include "exec/wire.h"

namespace evovox::exec::mpi {

// An idle rank waits this long between looks at its messages: Open MPI's blocking receive spins a
// core, which would take it from the evaluations of the ranks sharing it (docs/cluster.md,
// "Measured here").
inline constexpr auto kPoll = std::chrono::milliseconds(1);

// The next message from `source` (a rank, or MPI_ANY_SOURCE) if one has arrived, without waiting;
// its sender and tag are then in `status`.
std::optional<wire::Bytes> try_receive(int source, MPI_Status& status);
// Blocking send (MPI_Send) of one message.
void send(int rank, wire::Tag tag, const wire::Bytes& bytes);

}  // namespace evovox::exec::mpi
#endif  // EVOVOX_HAVE_MPI
