// The CPPN encoding (docs/develop.md, "CPPN encoding"): a compositional pattern-producing network of
// fixed topology, evaluated once for every cell of the design space. Inputs (x, y, z, d) and a bias;
// two hidden layers of 8 nodes whose activations cycle sin, gaussian, sigmoid, linear; 5 linear
// outputs: presence (a voxel where it is > 0) and one score per material (the voxel takes the
// material of the highest, the lower palette index on a tie).
// Genes, in order: for each layer (hidden 1, hidden 2, outputs), for each node its incoming weights
// from the previous layer's nodes and then the bias. 8*5 + 8*9 + 5*9 = 157 genes in [-1, 1].
#pragma once
#include <array>
#include <string>
#include <vector>

#include "develop/materials.h"

namespace evovox::develop {

inline constexpr int kCppnInputs = 4;                    // x, y, z, d (without the bias)
inline constexpr int kCppnHidden = 8;                    // nodes per hidden layer
inline constexpr int kCppnOutputs = 1 + kMaterialCount;  // presence, then one score per material
inline constexpr int kCppnLayers = 3;                    // hidden 1, hidden 2, outputs

enum CppnInput : int { kCppnX = 0, kCppnY, kCppnZ, kCppnD, kCppnBias };
inline constexpr int kCppnPresence = 0;  // output index; material m is output 1 + m

// Nodes of layer l and the weights into each (the previous layer's nodes, then the bias).
constexpr int cppn_layer_nodes(int layer) { return layer < 2 ? kCppnHidden : kCppnOutputs; }
constexpr int cppn_fan_in(int layer) { return (layer == 0 ? kCppnInputs : kCppnHidden) + 1; }
// Index of the first gene of layer l.
constexpr int cppn_layer_start(int layer) {
  int start = 0;
  for (int l = 0; l < layer; ++l) start += cppn_layer_nodes(l) * cppn_fan_in(l);
  return start;
}
// Index of the weight from node (or input) `from` of the previous layer into `node` of `layer`;
// from = cppn_fan_in(layer) - 1 is the bias.
constexpr int cppn_weight_index(int layer, int node, int from) {
  return cppn_layer_start(layer) + node * cppn_fan_in(layer) + from;
}
inline constexpr int kCppnGeneCount = cppn_layer_start(kCppnLayers);  // 157

enum class Activation : int { Sin, Gaussian, Sigmoid, Linear };
// The activation of hidden node `node` (either hidden layer): sin, gaussian, sigmoid, linear, ...
constexpr Activation cppn_activation(int node) { return static_cast<Activation>(node % 4); }
double activate(Activation a, double sum);

using CppnGenome = std::array<double, kCppnGeneCount>;
using CppnInputs = std::array<double, kCppnInputs>;
using CppnOutputs = std::array<double, kCppnOutputs>;

CppnOutputs evaluate_cppn(const CppnGenome& genome, const CppnInputs& inputs);

// The inputs of cell (i, j, k) of a design space of `design_size` cells per side:
// x = (i - c) / c with c = (D - 1) / 2 (likewise y, z), d = 2 |(x, y, z)| / sqrt(3) - 1, all in [-1, 1].
CppnInputs cppn_inputs(int i, int j, int k, int design_size);

// What the outputs of one cell say: -1 for no voxel (presence <= 0), else the palette index of the
// material with the highest score (the lower index on a tie).
int cppn_cell_material(const CppnOutputs& outputs);

// kCppnGeneCount values, each in [-1, 1], as a CPPN genome; errors name `source` (InputError), with
// the messages of genome_from_weights.
CppnGenome cppn_genome_from_genes(const std::vector<double>& genes, const std::string& source);

}  // namespace evovox::develop
