#include "stage_profile.h"

#include <algorithm>
#include <cmath>

namespace evovox::app {

namespace {
constexpr double kBinRatio = 1.01;
}

StageProfile::StageProfile() : counts_(physics::kStageCount) {
  for (auto& c : counts_) c.fill(0);
}

int StageProfile::bin_of(double ns) {
  if (!(ns > 1)) return 0;
  return std::min(kBins - 1, static_cast<int>(std::log(ns) / std::log(kBinRatio)));
}

double StageProfile::bin_value(int bin) { return std::pow(kBinRatio, bin + 0.5); }  // its geometric middle

void StageProfile::add(const physics::StageTimes& stage_ns) {
  for (int s = 0; s < physics::kStageCount; ++s) {
    ++counts_[s][bin_of(stage_ns[s])];
    sum_ns_[s] += stage_ns[s];
  }
  ++steps_;
}

double StageProfile::median_ns(int stage) const {
  long seen = 0;
  for (int b = 0; b < kBins; ++b)
    if ((seen += counts_[stage][b]) * 2 >= steps_) return bin_value(b);
  return 0;
}

void StageProfile::print(std::FILE* out) const {
  if (steps_ == 0) return;
  physics::StageTimes median{};
  double median_sum = 0;
  for (int s = 0; s < physics::kStageCount; ++s) median_sum += median[s] = median_ns(s);
  std::fprintf(out, "stages       wall time per step, median and mean (us), and the median's share\n");
  for (int s = 0; s < physics::kStageCount; ++s)
    std::fprintf(out, "  %-12s %9.3f %9.3f %6.1f %%\n", physics::stage_name(s), median[s] / 1e3,
                 sum_ns_[s] / steps_ / 1e3, 100 * median[s] / median_sum);
  double mean_sum = 0;
  for (double ns : sum_ns_) mean_sum += ns;
  std::fprintf(out, "  %-12s %9.3f %9.3f\n", "all", median_sum / 1e3, mean_sum / steps_ / 1e3);
}

}  // namespace evovox::app
