#include "develop/cppn_body.h"

#include "develop/largest_component.h"

namespace evovox::develop {

Body paint_cppn(const CppnGenome& genome, int design_size) {
  Body body{design_size, {}};
  // z outermost, x innermost: the cells come out in x + D*y + D*D*z order.
  for (int k = 0; k < design_size; ++k) {
    for (int j = 0; j < design_size; ++j) {
      for (int i = 0; i < design_size; ++i) {
        const int material = cppn_cell_material(evaluate_cppn(genome, cppn_inputs(i, j, k, design_size)));
        if (material >= 0) body.cells.push_back({i, j, k, material});
      }
    }
  }
  return body;
}

Body cppn_body(const CppnGenome& genome, int design_size) { return largest_component(paint_cppn(genome, design_size)); }

}  // namespace evovox::develop
