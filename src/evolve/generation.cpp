#include "evolve/generation.h"

#include <cmath>
#include <memory>
#include <string>

namespace evovox::evolve {

GenerationCounts evaluate_candidates(std::vector<Individual>& candidates, int generation, const Algorithm& algorithm,
                                     const Problem& problem, exec::EvaluationService& service) {
  GenerationCounts counts;
  const std::size_t n = candidates.size();
  std::vector<std::unique_ptr<Phenotype>> phenotypes(n);

  // Development, with replacement of invalid bodies (docs/model.md §4.5), slot by slot in parallel.
  const int limit = problem.max_attempts();
  service.pool().run(n, [&](std::size_t i) {
    Individual& ind = candidates[i];
    std::unique_ptr<Phenotype> p = problem.develop(ind.genes);
    if (!p->valid) {
      Rng stream = algorithm.replacement_stream(generation, i);
      while (!p->valid) {
        if (ind.invalid_before + 1 >= limit) {
          throw NoValidPhenotype("no valid body after " + std::to_string(limit) +
                                 " genomes in a row (develop.max_attempts); the last one: " + p->invalid_reason);
        }
        ++ind.invalid_before;
        ind.genes = algorithm.replacement_genes(stream);
        ind.origin = Origin::Random;
        ind.parent1 = ind.parent2 = kNoParent;
        ind.age = ind.birth_age = 0;
        p = problem.develop(ind.genes);
      }
    }
    ind.key = p->hash;
    ind.traits = p->traits;
    phenotypes[i] = std::move(p);
  });

  // Evaluation: one job per (candidate, objective), in slot order.
  const int objectives = static_cast<int>(problem.objective_names().size());
  std::vector<exec::Job> jobs;
  jobs.reserve(n * static_cast<std::size_t>(objectives));
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < objectives; ++k) {
      const Phenotype* p = phenotypes[i].get();
      // The genes too: a worker in another process (MPI) grows the same phenotype from them.
      jobs.push_back({problem.cache_key(*p, k), [&problem, p, k] { return problem.evaluate(*p, k); }, problem.cost(*p),
                      k, candidates[i].genes});
    }
  }
  const exec::BatchResult batch = service.evaluate(jobs);

  for (std::size_t i = 0; i < n; ++i) {
    Individual& ind = candidates[i];
    ind.evaluated = true;
    ind.diverged = false;
    ind.reason.clear();
    ind.fitness.assign(static_cast<std::size_t>(objectives), std::nan(""));
    ind.cache_hits = 0;
    for (int k = 0; k < objectives; ++k) {
      const std::size_t j = i * static_cast<std::size_t>(objectives) + static_cast<std::size_t>(k);
      const exec::Evaluation& e = batch.results[j];
      if (batch.from_cache[j]) ++ind.cache_hits;
      const bool bad = e.diverged || e.values.empty() || !std::isfinite(e.values[0]);
      if (bad && !ind.diverged) {
        ind.diverged = true;
        ind.reason = problem.objective_names()[static_cast<std::size_t>(k)] + ": " +
                     (e.diverged ? e.reason : std::string("no finite fitness"));
      }
      if (!bad) ind.fitness[static_cast<std::size_t>(k)] = e.values[0];
    }
    if (ind.diverged) ++counts.diverged;
    counts.invalid += ind.invalid_before;
  }
  counts.evaluated = static_cast<int>(n);
  counts.simulations = static_cast<int>(batch.runs);
  counts.cache_hits = static_cast<int>(batch.hits);
  counts.voxel_steps = batch.voxel_steps;
  return counts;
}

}  // namespace evovox::evolve
