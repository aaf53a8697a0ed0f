// The genome: the 245 weights of the developmental network (docs/model.md §4.1), in [-1, 1].
// Layout: the hidden layer first, for each hidden unit h = 0..19 its 7 incoming weights from
// (t, x, y, z, morphogen_muscle, morphogen_passive, bias); then the output layer, for each output
// o = 0..4 in the order (xadd, yadd, zadd, m1, m2) its 21 incoming weights from (hidden 0..19, bias).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "base/rng.h"

namespace evovox::develop {

inline constexpr int kInputs = 6;   // network inputs, without the bias
inline constexpr int kHidden = 20;  // hidden ReLU units, without the bias
inline constexpr int kOutputs = 5;
inline constexpr int kHiddenFanIn = kInputs + 1;                                      // 7
inline constexpr int kOutputFanIn = kHidden + 1;                                      // 21
inline constexpr int kGenomeSize = kHidden * kHiddenFanIn + kOutputs * kOutputFanIn;  // 245

// Input and output positions, for readable hand-set genomes.
enum Input : int { kInT = 0, kInX, kInY, kInZ, kInMuscle, kInPassive, kInBias };
enum Output : int { kOutXAdd = 0, kOutYAdd, kOutZAdd, kOutM1, kOutM2 };

using Genome = std::array<double, kGenomeSize>;

// Index of the weight from input `input` (0..6, 6 = bias) into hidden unit `hidden`.
constexpr int hidden_weight_index(int hidden, int input) { return hidden * kHiddenFanIn + input; }
// Index of the weight from hidden unit `from` (0..20, 20 = bias) into output `output`.
constexpr int output_weight_index(int output, int from) {
  return kHidden * kHiddenFanIn + output * kOutputFanIn + from;
}

// 245 draws of rng.uniform(-1, 1), in genome order.
Genome random_genome(Rng& rng);
// The first genome of the generator seeded with `seed`.
Genome random_genome(std::uint64_t seed);

// 245 weights, each in [-1, 1], as a genome; errors name `source` (InputError). Genome files:
// io/genome_json.h.
Genome genome_from_weights(const std::vector<double>& weights, const std::string& source);
// That `weights` holds `count` values, each in [-1, 1]; else an InputError naming `source`.
void check_weights(const std::vector<double>& weights, int count, const std::string& source);

}  // namespace evovox::develop
