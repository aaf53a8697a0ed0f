#include "develop/stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "develop/genome.h"
#include "develop/grow.h"

namespace evovox::develop {

double RandomGenomeStats::invalid_share() const {
  return sizes.empty() ? 0.0 : static_cast<double>(no_muscle + disconnected) / genomes();
}

double RandomGenomeStats::size_quantile(double q) const {
  if (sizes.empty()) return 0.0;
  std::vector<int> sorted = sizes;
  std::sort(sorted.begin(), sorted.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * sorted.size()));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

double RandomGenomeStats::mean_size() const {
  if (sizes.empty()) return 0.0;
  return std::accumulate(sizes.begin(), sizes.end(), 0.0) / genomes();
}

RandomGenomeStats random_genome_stats(std::uint64_t first_seed, int count, const DevelopConfig& config) {
  RandomGenomeStats stats;
  stats.first_seed = first_seed;
  stats.steps = config.steps;
  Grower grower(config);
  for (int i = 0; i < count; ++i) {
    const GrowthResult result = grower.grow(random_genome(first_seed + i));
    const std::array<int, 4> counts = material_counts(result.body);
    const int size = static_cast<int>(result.body.cells.size());
    stats.sizes.push_back(size);
    stats.settled_at.push_back(result.settled_at);
    for (int m = 0; m < 4; ++m) {
      stats.voxels_per_material[m] += counts[m];
      stats.mean_share[m] += static_cast<double>(counts[m]) / size;
    }
    const Validity v = check_validity(result.body);
    stats.valid.push_back(v == Validity::Valid);
    if (v == Validity::NoMuscle) ++stats.no_muscle;
    if (v == Validity::Disconnected) ++stats.disconnected;
  }
  for (double& share : stats.mean_share) share = count > 0 ? share / count : 0.0;
  return stats;
}

std::string format_stats(const RandomGenomeStats& s) {
  std::string out;
  char line[256];
  const auto add = [&](const char* format, auto... args) {
    std::snprintf(line, sizeof line, format, args...);
    out += line;
  };
  const int n = s.genomes();
  const auto percent = [n](long k) { return n > 0 ? 100.0 * k / n : 0.0; };
  add("Random genomes: %d (the first genome of seeds %llu..%llu)\n\n", n, static_cast<unsigned long long>(s.first_seed),
      static_cast<unsigned long long>(s.first_seed + n - 1));

  add("| voxels | min | p10 | p25 | median | p75 | p90 | max | mean |\n");
  add("|---|---|---|---|---|---|---|---|---|\n");
  add("| per body | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.1f |\n\n", s.size_quantile(0.0),
      s.size_quantile(0.1), s.size_quantile(0.25), s.size_quantile(0.5), s.size_quantile(0.75), s.size_quantile(0.9),
      s.size_quantile(1.0), s.mean_size());

  const int edges[] = {1, 2, 11, 51, 101, 201, 501, 1001, 1331, 1332};
  add("| body size | bodies | share |\n|---|---|---|\n");
  for (int b = 0; b + 1 < static_cast<int>(std::size(edges)); ++b) {
    const long k =
        std::count_if(s.sizes.begin(), s.sizes.end(), [&](int v) { return v >= edges[b] && v < edges[b + 1]; });
    if (edges[b + 1] - edges[b] == 1) {
      add("| %d | %ld | %.1f %% |\n", edges[b], k, percent(k));
    } else {
      add("| %d–%d | %ld | %.1f %% |\n", edges[b], edges[b + 1] - 1, k, percent(k));
    }
  }

  const long total = std::accumulate(s.voxels_per_material.begin(), s.voxels_per_material.end(), 0L);
  add("\n| material | share of all voxels | mean share per body |\n|---|---|---|\n");
  for (int m = 0; m < 4; ++m) {
    add("| %s | %.1f %% | %.1f %% |\n", material_name(m), total > 0 ? 100.0 * s.voxels_per_material[m] / total : 0.0,
        100.0 * s.mean_share[m]);
  }

  const long no_change = std::count(s.settled_at.begin(), s.settled_at.end(), 0);
  const long still = std::count(s.settled_at.begin(), s.settled_at.end(), s.steps);
  std::vector<int> settled = s.settled_at;
  std::sort(settled.begin(), settled.end());
  std::vector<int> valid_sizes;
  for (int i = 0; i < n; ++i) {
    if (s.valid[i]) valid_sizes.push_back(s.sizes[i]);
  }
  std::sort(valid_sizes.begin(), valid_sizes.end());
  if (!valid_sizes.empty()) {
    add("\nValid bodies only (%zu): voxels median %d, mean %.1f, max %d.\n", valid_sizes.size(),
        valid_sizes[valid_sizes.size() / 2],
        std::accumulate(valid_sizes.begin(), valid_sizes.end(), 0.0) / valid_sizes.size(), valid_sizes.back());
  }
  add("Invalid bodies: %d of %d (%.1f %%): %d without a muscle voxel, %d split.\n", s.no_muscle + s.disconnected, n,
      100.0 * s.invalid_share(), s.no_muscle, s.disconnected);
  add("Growth settled (last change) at step: median %d; %ld bodies never changed the seed, "
      "%ld still changed in the last step.\n",
      settled.empty() ? 0 : settled[settled.size() / 2], no_change, still);
  return out;
}

}  // namespace evovox::develop
