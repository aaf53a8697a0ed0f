#include "develop/cppn.h"

#include <algorithm>
#include <cmath>

#include "develop/genome.h"

namespace evovox::develop {

double activate(Activation a, double sum) {
  switch (a) {
    case Activation::Sin: return std::sin(sum);
    case Activation::Gaussian: return std::exp(-sum * sum);
    case Activation::Sigmoid: return 1.0 / (1.0 + std::exp(-sum));
    case Activation::Linear: return sum;
  }
  return sum;
}

namespace {

// One layer: every node's weighted sum of `in` (in gene order, the bias last), activated.
template <std::size_t N, std::size_t M>
std::array<double, N> cppn_layer(const CppnGenome& g, int layer, const std::array<double, M>& in) {
  std::array<double, N> out;
  for (std::size_t node = 0; node < N; ++node) {
    const double* w = &g[cppn_weight_index(layer, static_cast<int>(node), 0)];
    double sum = w[M];  // bias
    for (std::size_t i = 0; i < M; ++i) sum += w[i] * in[i];
    const bool output = layer == kCppnLayers - 1;  // outputs are linear
    out[node] = output ? sum : activate(cppn_activation(static_cast<int>(node)), sum);
  }
  return out;
}

}  // namespace

CppnOutputs evaluate_cppn(const CppnGenome& g, const CppnInputs& in) {
  const auto h1 = cppn_layer<kCppnHidden>(g, 0, in);
  const auto h2 = cppn_layer<kCppnHidden>(g, 1, h1);
  return cppn_layer<kCppnOutputs>(g, 2, h2);
}

CppnInputs cppn_inputs(int i, int j, int k, int design_size) {
  const double c = (design_size - 1) / 2.0;
  const double x = (i - c) / c, y = (j - c) / c, z = (k - c) / c;
  const double d = 2.0 * std::sqrt((x * x + y * y + z * z) / 3.0) - 1.0;
  return {x, y, z, d};
}

int cppn_cell_material(const CppnOutputs& out) {
  if (!(out[kCppnPresence] > 0.0)) return -1;
  int best = 0;
  for (int m = 1; m < kMaterialCount; ++m) {
    if (out[1 + m] > out[1 + best]) best = m;
  }
  return best;
}

CppnGenome cppn_genome_from_genes(const std::vector<double>& genes, const std::string& source) {
  CppnGenome g;
  check_weights(genes, kCppnGeneCount, source);
  std::copy(genes.begin(), genes.end(), g.begin());
  return g;
}

}  // namespace evovox::develop
