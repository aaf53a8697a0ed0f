// The messages between the ranks of an MPI job (docs/cluster.md, "Style 1: one MPI job"): what each
// one holds, and its bytes. Pure functions over bytes, with no MPI in them, so that every build
// compiles and tests them (tests/exec/test_wire.cpp), with or without MPI.
//
// Fixed-size fields are copied as they are in memory: every rank runs the same build on the same
// kind of machine (docs/cluster.md, "Build"), so doubles cross ranks bit for bit. A vector or a
// string is a uint32 count, then its elements. A message that is cut short, has bytes left over or
// counts more elements than it holds is refused (WireError, naming the message); nothing is read
// past its end.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "exec/evaluation.h"
#include "exec/mpi_backend.h"

namespace evovox::exec::wire {

using Bytes = std::vector<char>;

// What a message is: its MPI tag. Rank 0 -> worker: kSetup (rank 0's resolved config), kJob, kStop
// (no bytes). Worker -> rank 0: kReady (its thread count), kFailed (why it could not set up),
// kResult.
enum Tag : int { kSetup = 1, kStop, kReady, kFailed, kJob, kResult };

struct WireError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A job sent to a worker; `id` is rank 0's, and comes back with its result. `batch` numbers rank
// 0's batches from 1 in the order they were queued (one batch is one generation of one run), so a
// job of batch k > number of runs means some run has finished a generation (the test faults use it).
struct JobMessage {
  std::uint64_t id = 0;
  std::uint64_t batch = 0;
  RemoteJob job;
};

// A job's outcome: its Evaluation, or (failed) the message of what the job threw instead.
struct ResultMessage {
  std::uint64_t id = 0;
  bool failed = false;
  std::string error;
  Evaluation evaluation;
};

Bytes encode_setup(const std::string& config);  // the bytes are the text itself
std::string decode_setup(const Bytes& bytes);
Bytes encode_ready(int threads);
int decode_ready(const Bytes& bytes);
Bytes encode_failed(const std::string& why);
std::string decode_failed(const Bytes& bytes);
Bytes encode_job(const JobMessage& message);
JobMessage decode_job(const Bytes& bytes);
Bytes encode_result(const ResultMessage& message);
ResultMessage decode_result(const Bytes& bytes);

}  // namespace evovox::exec::wire
