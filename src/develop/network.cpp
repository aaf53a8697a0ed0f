#include "develop/network.h"

#include <algorithm>

namespace evovox::develop {

NetworkOutputs evaluate(const Genome& g, const NetworkInputs& in, bool output_bias) {
  std::array<double, kHidden> hidden;
  for (int h = 0; h < kHidden; ++h) {
    const double* w = &g[hidden_weight_index(h, 0)];
    double sum = w[kInputs];  // bias
    for (int i = 0; i < kInputs; ++i) sum += w[i] * in[i];
    hidden[h] = std::max(0.0, sum);
  }
  NetworkOutputs out;
  for (int o = 0; o < kOutputs; ++o) {
    const double* w = &g[output_weight_index(o, 0)];
    double sum = output_bias ? w[kHidden] : 0.0;  // bias
    for (int h = 0; h < kHidden; ++h) sum += w[h] * hidden[h];
    out[o] = std::max(0.0, sum);
  }
  return out;
}

Decision decide(const NetworkOutputs& out, const DevelopConfig& config) {
  const auto bit = [&](int o) { return out[o] > config.threshold ? 1 : 0; };
  const int action_bits = 4 * bit(kOutXAdd) + 2 * bit(kOutYAdd) + bit(kOutZAdd);
  const int material_bits = 2 * bit(kOutM1) + bit(kOutM2);
  return {config.actions[action_bits], config.material_bits[material_bits]};
}

double position_input(int i, const DevelopConfig& config) {
  const double last = config.design_size - 1;
  if (config.position_input == PositionInput::Unit) return i / last;
  const double centre = last / 2;
  return (i - centre) / centre;
}

}  // namespace evovox::develop
