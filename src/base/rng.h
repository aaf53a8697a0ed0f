// A small, portable random number generator: xoshiro256** (Blackman & Vigna, 2018) seeded through
// splitmix64. Both are defined by integer arithmetic alone, so a seed gives the same sequence on
// every platform and compiler (std::mt19937 would too, but std::uniform_* distributions do not).
#pragma once
#include <array>
#include <cstdint>

namespace evovox {

// The splitmix64 finaliser: a bijection on 64-bit words with good avalanche (also the hashes' mixer).
std::uint64_t mix64(std::uint64_t z);
// splitmix64 (Vigna): advances `state` by the golden-ratio increment and returns mix64 of it.
std::uint64_t splitmix64(std::uint64_t& state);

class Rng {
 public:
  // The four state words are the first four splitmix64 outputs from `seed`.
  explicit Rng(std::uint64_t seed);

  // The next 64 random bits (xoshiro256**).
  std::uint64_t next_u64();
  // Uniform in [0, 1): the top 53 bits scaled by 2^-53 (exact, no rounding).
  double uniform01();
  // Uniform in [lo, hi): lo + (hi - lo) * uniform01(). For [-1, 1) this is exact.
  double uniform(double lo, double hi);
  // Uniform integer in [0, n), n > 0, unbiased (rejection of the top partial range).
  std::uint64_t below(std::uint64_t n);

  const std::array<std::uint64_t, 4>& state() const { return s_; }

 private:
  std::array<std::uint64_t, 4> s_;
};

}  // namespace evovox
