// Cheap synthetic problems for the AFP tests: a genome of a few genes, objectives that are smooth
// functions of it (maximised at a target point each), optional invalid and diverging regions.
#pragma once
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "evolve/objectives.h"
#include "base/text.h"

namespace evovox::evolve::testing {

struct GenesPhenotype : Phenotype {
  Genes genes;
};

class SmoothProblem : public Problem {
 public:
  // Objective k is 1 / (1 + |x - t_k|^2) with t_k = (targets[k], targets[k], ...).
  explicit SmoothProblem(int genes = 8, std::vector<double> targets = {0.5}, int unit_size = 3)
      : genes_(genes), targets_(std::move(targets)), unit_size_(unit_size) {}

  std::function<bool(const Genes&)> invalid_if;   // optional
  std::function<bool(const Genes&)> diverged_if;  // optional
  int attempts = 1000;
  mutable std::atomic<int> evaluations{0};

  int genome_size() const override { return genes_; }
  std::vector<Unit> units() const override { return uniform_units(genes_, unit_size_); }
  std::vector<std::string> objective_names() const override {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < targets_.size(); ++k) {
      std::string name = "f";
      name += std::to_string(k);
      names.push_back(name);
    }
    return names;
  }
  std::vector<std::string> trait_names() const override { return {"positive"}; }
  int max_attempts() const override { return attempts; }

  std::unique_ptr<Phenotype> develop(const Genes& genes) const override {
    auto p = std::make_unique<GenesPhenotype>();
    p->genes = genes;
    p->valid = !(invalid_if && invalid_if(genes));
    if (!p->valid) p->invalid_reason = "synthetic invalid region";
    p->hash = fnv1a(genes.data(), genes.size() * sizeof(double));
    int positive = 0;
    for (double g : genes) positive += g > 0;
    p->traits = {positive};
    return p;
  }
  std::uint64_t cache_key(const Phenotype& p, int k) const override {
    return p.hash ^ (0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(k + 1));
  }
  exec::Evaluation evaluate(const Phenotype& phenotype, int k) const override {
    ++evaluations;
    const auto& p = static_cast<const GenesPhenotype&>(phenotype);
    exec::Evaluation e;
    e.voxel_steps = 10;
    if (diverged_if && diverged_if(p.genes)) {
      e.diverged = true;
      e.reason = "synthetic divergence";
      return e;
    }
    double d2 = 0;
    for (double g : p.genes)
      d2 += (g - targets_[static_cast<std::size_t>(k)]) * (g - targets_[static_cast<std::size_t>(k)]);
    e.values = {1.0 / (1.0 + d2)};
    return e;
  }
  std::string phenotype_file(const Genes& genes) const override {
    std::string s = "{\"genes\": [";
    for (std::size_t i = 0; i < genes.size(); ++i) {
      if (i) s += ", ";
      s += format_double(genes[i]);
    }
    return s + "]}\n";
  }

 private:
  int genes_;
  std::vector<double> targets_;
  int unit_size_;
};

}  // namespace evovox::evolve::testing
