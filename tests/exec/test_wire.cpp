// The messages between MPI ranks (exec/wire.h), without MPI: every message reads back as it was
// written, doubles bit for bit, and a message that is cut short, too long or counts more than it
// holds is refused with a WireError naming it, never read past its end.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "exec/wire.h"

namespace evovox::exec::wire {
namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Doubles whose bits a conversion through text or another type could change.
const std::vector<double> kAwkward = {0.1,
                                      -0.0,
                                      std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::denorm_min(),
                                      -1e308};

JobMessage a_job() {
  JobMessage m;
  m.id = 0x0123456789abcdefULL;
  m.batch = 7;
  m.job.problem = 2;
  m.job.objective = 1;
  m.job.key = 0xfedcba9876543210ULL;
  m.job.genes = kAwkward;
  return m;
}

ResultMessage a_result() {
  ResultMessage m;
  m.id = 41;
  m.evaluation.values = kAwkward;
  m.evaluation.diverged = true;
  m.evaluation.reason = "step 12, t = 0.5 s: a voxel moved too far";
  m.evaluation.voxel_steps = 1ULL << 40;
  return m;
}

// The message of the WireError that decoding `bytes` throws ("" if none is thrown).
template <class Decode>
std::string refusal(Decode decode, const Bytes& bytes) {
  try {
    decode(bytes);
  } catch (const WireError& e) {
    return e.what();
  }
  return "";
}

TEST(Wire, AJobReadsBackAsItWasWritten) {
  const JobMessage m = a_job();
  const JobMessage back = decode_job(encode_job(m));
  EXPECT_EQ(back.id, m.id);
  EXPECT_EQ(back.batch, 7u);
  EXPECT_EQ(back.job.problem, 2);
  EXPECT_EQ(back.job.objective, 1);
  EXPECT_EQ(back.job.key, m.job.key);
  EXPECT_TRUE(same_bits(back.job.genes, m.job.genes));
}

TEST(Wire, AResultReadsBackBitForBit) {
  const ResultMessage m = a_result();
  const ResultMessage back = decode_result(encode_result(m));
  EXPECT_EQ(back.id, 41u);
  EXPECT_FALSE(back.failed);
  EXPECT_TRUE(same_bits(back.evaluation.values, m.evaluation.values));
  EXPECT_TRUE(back.evaluation.diverged);
  EXPECT_EQ(back.evaluation.reason, m.evaluation.reason);
  EXPECT_EQ(back.evaluation.voxel_steps, m.evaluation.voxel_steps);
}

TEST(Wire, AFailedJobKeepsItsMessageEvenAnEmptyOne) {
  for (const std::string error : {"no problem 7 on this rank", ""}) {
    ResultMessage m;
    m.id = 3;
    m.failed = true;
    m.error = error;
    const ResultMessage back = decode_result(encode_result(m));
    EXPECT_TRUE(back.failed);
    EXPECT_EQ(back.error, error);
    EXPECT_EQ(back.evaluation, Evaluation{});
  }
}

TEST(Wire, SetupReadyAndFailureReadBack) {
  using namespace std::string_literals;
  const std::string config = "[experiment]\nconditions = [\"ground\"]\n\0 and after a NUL"s;
  EXPECT_EQ(decode_setup(encode_setup(config)), config);
  EXPECT_EQ(decode_setup(encode_setup("")), "");
  EXPECT_EQ(decode_ready(encode_ready(16)), 16);
  EXPECT_EQ(decode_failed(encode_failed("conditions: unknown condition 'lava'")),
            "conditions: unknown condition 'lava'");
}

TEST(Wire, EmptyGenesAndValuesReadBack) {
  JobMessage job = a_job();
  job.job.genes.clear();
  EXPECT_TRUE(decode_job(encode_job(job)).job.genes.empty());
  ResultMessage result = a_result();
  result.evaluation = Evaluation{};
  EXPECT_EQ(decode_result(encode_result(result)).evaluation, Evaluation{});
}

TEST(Wire, AMessageCutShortAnywhereIsRefused) {
  const Bytes job = encode_job(a_job()), result = encode_result(a_result());
  for (std::size_t n = 0; n < job.size(); ++n) {
    EXPECT_NE(refusal(decode_job, Bytes(job.begin(), job.begin() + static_cast<std::ptrdiff_t>(n))), "") << n;
  }
  for (std::size_t n = 0; n < result.size(); ++n) {
    EXPECT_NE(refusal(decode_result, Bytes(result.begin(), result.begin() + static_cast<std::ptrdiff_t>(n))), "") << n;
  }
  EXPECT_EQ(refusal(decode_ready, Bytes(3, '\0')),
            "a ready message of 3 bytes was cut short: 4 more byte(s) needed at byte 0");
  EXPECT_EQ(refusal(decode_failed, Bytes{}),
            "a failure message of 0 bytes was cut short: 4 more byte(s) needed at byte 0");
}

TEST(Wire, AMessageWithBytesLeftOverIsRefused) {
  Bytes job = encode_job(a_job());
  job.push_back('x');
  EXPECT_EQ(refusal(decode_job, job),
            "a job message of " + std::to_string(job.size()) + " bytes has 1 byte(s) left over after its last field");
  Bytes ready = encode_ready(2);
  ready.push_back('\0');
  EXPECT_NE(refusal(decode_ready, ready), "");
}

TEST(Wire, ACountLargerThanTheMessageIsRefusedBeforeAnythingIsAllocated) {
  // A job whose gene count says 2^32 - 1 (32 GiB of doubles) but that holds none.
  JobMessage m = a_job();
  m.job.genes.clear();
  Bytes bytes = encode_job(m);
  const std::size_t count_at = bytes.size() - sizeof(std::uint32_t);
  const std::uint32_t huge = std::numeric_limits<std::uint32_t>::max();
  std::memcpy(bytes.data() + count_at, &huge, sizeof huge);
  EXPECT_EQ(refusal(decode_job, bytes), "a job message of " + std::to_string(bytes.size()) +
                                            " bytes was cut short: 34359738360 more byte(s) needed at byte " +
                                            std::to_string(bytes.size()));
}

}  // namespace
}  // namespace evovox::exec::wire
