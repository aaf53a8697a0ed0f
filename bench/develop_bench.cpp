// Development speed: growing the body of a random genome (the bar: under 5 ms on average).
#include <benchmark/benchmark.h>

#include <vector>

#include "develop/grow.h"

namespace {

using namespace evovox::develop;

std::vector<Genome> random_genomes(int count) {
  std::vector<Genome> genomes;
  for (int i = 1; i <= count; ++i) genomes.push_back(random_genome(static_cast<std::uint64_t>(i)));
  return genomes;
}

// The genomes of seeds 1..1000 in turn, one Grower reused (as a worker thread would).
void BM_GrowRandomGenome(benchmark::State& state) {
  const std::vector<Genome> genomes = random_genomes(1000);
  Grower grower;
  std::size_t next = 0;
  long voxels = 0;
  for (auto _ : state) {
    const GrowthResult r = grower.grow(genomes[next]);
    voxels += static_cast<long>(r.body.cells.size());
    benchmark::DoNotOptimize(r.body.cells.data());
    next = (next + 1) % genomes.size();
  }
  state.counters["voxels/body"] = static_cast<double>(voxels) / state.iterations();
}
BENCHMARK(BM_GrowRandomGenome)->Unit(benchmark::kMicrosecond);

// The largest body among seeds 1..1000: the slow end of the distribution.
void BM_GrowLargestRandomBody(benchmark::State& state) {
  const std::vector<Genome> genomes = random_genomes(1000);
  Grower grower;
  std::size_t largest = 0, size = 0;
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    const std::size_t n = grower.grow(genomes[i]).body.cells.size();
    if (n > size) size = n, largest = i;
  }
  for (auto _ : state) {
    const GrowthResult r = grower.grow(genomes[largest]);
    benchmark::DoNotOptimize(r.body.cells.data());
  }
  state.counters["voxels"] = static_cast<double>(size);
}
BENCHMARK(BM_GrowLargestRandomBody)->Unit(benchmark::kMicrosecond);

// One forward pass of the network (245 multiply-adds).
void BM_NetworkEvaluate(benchmark::State& state) {
  const Genome genome = random_genome(1);
  NetworkInputs inputs = {0.5, 0.2, -0.4, 0.0, 0.1, 0.3};
  for (auto _ : state) {
    benchmark::DoNotOptimize(inputs);
    benchmark::DoNotOptimize(evaluate(genome, inputs));
  }
}
BENCHMARK(BM_NetworkEvaluate);

}  // namespace
