// AFP against NSGA-II (pagmo 2, Debian's libpagmo-dev) on ZDT1 with 10 variables at equal numbers
// of evaluations: the hypervolume of each final population's (f1, f2) against the reference point
// (1, 11), over several seeds. A benchmark program, not a test: scripts/afp_vs_nsga2.sh installs
// pagmo, builds and runs it. AFP runs exactly as in the tests (tests/evolve/benchmark_problems.h:
// population = offspring = 30, one newcomer, BLX-0.5 at rate 0.9, age as the extra objective);
// NSGA-II with pagmo's defaults (SBX cr 0.95, eta_c 10, polynomial mutation m 0.01, eta_m 50) and
// population 32 (pagmo needs a multiple of 4), for as many generations as use AFP's evaluations.
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include "benchmark_problems.h"

namespace {

using evovox::evolve::Genes;
using evovox::evolve::testing::BenchmarkProblem;
using evovox::evolve::testing::zdt1;
using evovox::evolve::testing::zdt1_hypervolume;

constexpr int kVariables = 10;

// ZDT1 on the same genes in [-1, 1] as AFP sees, so both search the same space.
struct Zdt1Udp {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const Genes g(x.begin(), x.end());
    return {zdt1(g, 0), zdt1(g, 1)};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(kVariables, -1.0), pagmo::vector_double(kVariables, 1.0)};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
};

struct Stats {
  double mean = 0, sd = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x / static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean) / static_cast<double>(v.size() - 1);
  s.sd = std::sqrt(s.sd);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 10;
  const int generations = argc > 2 ? std::atoi(argv[2]) : 60;
  constexpr int kAfpPopulation = 30, kNsgaPopulation = 32;
  std::printf("ZDT1, %d variables; hypervolume of the final population against (1, 11); ideal %.4f\n", kVariables,
              11.0 - 1.0 / 3.0);
  std::printf("%4s  %10s %10s  %10s %10s %10s\n", "seed", "AFP evals", "AFP HV", "NSGA evals", "NSGA gens", "NSGA HV");
  std::vector<double> afp_hv, nsga_hv;
  for (int seed = 1; seed <= seeds; ++seed) {
    const BenchmarkProblem problem(kVariables, 2, zdt1);
    const auto history =
        evovox::evolve::testing::run_afp(problem, kAfpPopulation, generations, static_cast<std::uint64_t>(seed));
    const int afp_evals = problem.evaluations / 2;  // each evaluation computes both objectives
    afp_hv.push_back(zdt1_hypervolume(history.back()));

    pagmo::population pop{pagmo::problem{Zdt1Udp{}}, kNsgaPopulation, static_cast<unsigned>(seed)};
    pagmo::algorithm nsga{pagmo::nsga2(1, 0.95, 10.0, 0.01, 50.0, static_cast<unsigned>(seed))};
    int nsga_gens = 0;
    while (pop.get_problem().get_fevals() + kNsgaPopulation <= static_cast<unsigned long long>(afp_evals)) {
      pop = nsga.evolve(pop);
      ++nsga_gens;
    }
    std::vector<std::pair<double, double>> costs;
    for (const pagmo::vector_double& f : pop.get_f()) costs.push_back({f[0], f[1]});
    nsga_hv.push_back(zdt1_hypervolume(costs));
    std::printf("%4d  %10d %10.4f  %10llu %10d %10.4f\n", seed, afp_evals, afp_hv.back(),
                static_cast<unsigned long long>(pop.get_problem().get_fevals()), nsga_gens, nsga_hv.back());
  }
  const Stats a = stats(afp_hv), n = stats(nsga_hv);
  std::printf("mean ± sd over %d seeds: AFP %.4f ± %.4f, NSGA-II %.4f ± %.4f\n", seeds, a.mean, a.sd, n.mean, n.sd);
  return 0;
}
