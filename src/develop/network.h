// The developmental network (docs/model.md §4.1): 6 inputs + bias -> 20 ReLU + bias -> 5 ReLU outputs,
// evaluated in double, and the binarisation of its outputs into an action and a material.
#pragma once
#include <array>

#include "develop/config.h"
#include "develop/genome.h"

namespace evovox::develop {

// (t, x, y, z, morphogen_muscle, morphogen_passive).
using NetworkInputs = std::array<double, kInputs>;
// (xadd, yadd, zadd, m1, m2), each max(0, .).
using NetworkOutputs = std::array<double, kOutputs>;

// `output_bias` false: the output units have no bias (develop.bias_units = input; the genome's five
// output-bias weights are unused).
NetworkOutputs evaluate(const Genome& genome, const NetworkInputs& inputs, bool output_bias = true);

// What one voxel does in one step.
struct Decision {
  Action action = Action::None;
  int material = kFat;
};

// Binarises outputs (bit = output > threshold) and looks the bits up in the config's tables.
Decision decide(const NetworkOutputs& outputs, const DevelopConfig& config);

// The position input of cell coordinate i (0..design_size-1).
double position_input(int i, const DevelopConfig& config);

}  // namespace evovox::develop
