// Where a simulation's time goes, stage by stage (`evovox simulate --stages`): each stage's wall
// time in every step, kept as a histogram whose medians a busy machine's interruptions hardly
// move (docs/engine.md, "Speed").
#pragma once
#include <array>
#include <cstdio>
#include <vector>

#include "physics/step.h"

namespace evovox::app {

class StageProfile {
 public:
  StageProfile();
  void add(const physics::StageTimes& stage_ns);
  void print(std::FILE* out) const;  // a table of medians, means and shares

 private:
  // Bins 1 % wide from 1 ns to ~100 ms; times beyond fall into the last.
  static constexpr int kBins = 1900;
  static int bin_of(double ns);
  static double bin_value(int bin);
  double median_ns(int stage) const;

  std::vector<std::array<long, kBins>> counts_;  // per stage
  physics::StageTimes sum_ns_{};
  long steps_ = 0;
};

}  // namespace evovox::app
