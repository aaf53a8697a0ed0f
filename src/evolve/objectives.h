// What the algorithms (algorithm.h) optimise, behind one small interface: a problem develops a genome into a phenotype
// (valid or not) and evaluates each objective of a valid phenotype. The robot problem
// (robot_problem.h) grows a body and simulates it in each environment of the condition; tests use
// cheap synthetic problems. Every method may be called from several threads at once and must be a
// pure function of its arguments.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "evolve/crossover.h"
#include "evolve/individual.h"
#include "exec/evaluation.h"

namespace evovox::evolve {

struct Phenotype {
  virtual ~Phenotype() = default;
  bool valid = true;
  std::string invalid_reason;  // when not valid
  std::uint64_t hash = 0;      // identifies the phenotype (the body hash)
  std::vector<int> traits;     // a summary for the logs, one value per Problem::trait_names()
};

class Problem {
 public:
  virtual ~Problem() = default;

  virtual int genome_size() const = 0;
  virtual double gene_min() const { return -1.0; }
  virtual double gene_max() const { return 1.0; }
  // The crossover units (ranges of genes).
  virtual std::vector<Unit> units() const = 0;
  // One name per objective (maximised): the environments, for the robot problem.
  virtual std::vector<std::string> objective_names() const = 0;
  // Names of Phenotype::traits (CSV column names).
  virtual std::vector<std::string> trait_names() const { return {}; }
  // The body descriptors MAP-Elites can grid on (map_elites.h): by default the traits themselves.
  virtual std::vector<std::string> descriptor_names() const { return trait_names(); }
  // Descriptor d (an index into descriptor_names()) of a phenotype with `traits`.
  virtual double descriptor(const std::vector<int>& traits, std::size_t d) const {
    return d < traits.size() ? static_cast<double>(traits[d]) : std::nan("");
  }
  // The most genomes tried for one slot before giving up (the original and its replacements).
  virtual int max_attempts() const { return 1000; }

  virtual std::unique_ptr<Phenotype> develop(const Genes& genes) const = 0;
  // The cache key of objective k of a valid phenotype: equal keys must give equal evaluations.
  virtual std::uint64_t cache_key(const Phenotype& phenotype, int objective) const = 0;
  // The expected relative cost of evaluating a phenotype (the costliest run first; 0: unknown).
  virtual double cost(const Phenotype&) const { return 0.0; }
  // Evaluates objective k: values = {fitness}, or diverged with a reason.
  virtual exec::Evaluation evaluate(const Phenotype& phenotype, int objective) const = 0;

  // The text of a file describing the phenotype of `genes` (the robot JSON), or "" for none.
  virtual std::string phenotype_file(const Genes&) const { return {}; }
  // Throws InputError naming `path` if a file that phenotype_file wrote no longer reads back
  // (checked on resume: docs/reliability.md, "Input"); by default nothing is checked.
  virtual void check_phenotype_file(const std::string& /*path*/) const {}
};

}  // namespace evovox::evolve
