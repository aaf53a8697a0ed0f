#include "experiment/results_columns.h"

#include <cstdio>

namespace evovox::experiment {

namespace {

using evolve::Individual;

std::string bit_text(bool v) { return v ? "1" : "0"; }
std::string parent_text(std::int64_t id) { return id == evolve::kNoParent ? std::string() : std::to_string(id); }
std::string trait_text(const std::vector<int>& traits, std::size_t t) {
  return t < traits.size() ? std::to_string(traits[t]) : std::string();
}
std::string fitness_text(const std::vector<double>& f, std::size_t k) { return k < f.size() ? csv_double(f[k]) : ""; }

// `v` with `digits` decimals ("%.3f"): timing.csv's rounding.
std::string decimals(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Columns PREFIX<name>SUFFIX, one per name, the k-th reading item k through `value`.
template <class Row>
void add_columns(std::vector<Column<Row>>& out, const std::string& prefix, const std::vector<std::string>& names,
                 const std::string& suffix, std::function<std::string(const Row&, std::size_t)> value) {
  for (std::size_t k = 0; k < names.size(); ++k) {
    out.push_back({prefix + names[k] + suffix, [value, k](const Row& r) { return value(r, k); }});
  }
}

// The best individual of objective k of a generation row, or null.
const Individual* objective_best(const GenerationRow& r, std::size_t k) { return r.objectives[k].best; }

}  // namespace

ColumnTable<IndividualRow> individual_columns(const std::vector<std::string>& objectives,
                                              const std::vector<std::string>& traits) {
  using R = IndividualRow;
  std::vector<Column<R>> c = {
      {"id", [](const R& i) { return std::to_string(i.id); }},
      {"birth", [](const R& i) { return std::to_string(i.birth); }},
      {"origin", [](const R& i) { return std::string(evolve::kOriginNames.name(i.origin)); }},
      {"parent1", [](const R& i) { return parent_text(i.parent1); }},
      {"parent2", [](const R& i) { return parent_text(i.parent2); }},
      {"age", [](const R& i) { return std::to_string(i.birth_age); }},  // the age it was born with
      {"invalid_before", [](const R& i) { return std::to_string(i.invalid_before); }},
      {"body_hash", [](const R& i) { return hex64(i.key); }},
  };
  add_columns<R>(c, "", traits, "", [](const R& i, std::size_t t) { return trait_text(i.traits, t); });
  c.push_back({"cache_hits", [](const R& i) { return std::to_string(i.cache_hits); }});
  c.push_back({"diverged", [](const R& i) { return bit_text(i.diverged); }});
  add_columns<R>(c, "fitness_", objectives, "", [](const R& i, std::size_t k) { return fitness_text(i.fitness, k); });
  c.push_back({"reason", [](const R& i) { return csv_field(i.reason); }});
  return ColumnTable<R>(std::move(c));
}

ColumnTable<GenerationRow> generation_columns(const std::vector<std::string>& objectives,
                                              const std::vector<std::string>& traits) {
  using R = GenerationRow;
  std::vector<Column<R>> c = {
      {"generation", [](const R& r) { return std::to_string(r.generation); }},
      {"population", [](const R& r) { return std::to_string(r.population); }},
      {"evaluated", [](const R& r) { return std::to_string(r.counts.evaluated); }},
      {"simulations", [](const R& r) { return std::to_string(r.counts.simulations); }},
      {"cache_hits", [](const R& r) { return std::to_string(r.counts.cache_hits); }},
      {"invalid", [](const R& r) { return std::to_string(r.counts.invalid); }},
      {"diverged", [](const R& r) { return std::to_string(r.counts.diverged); }},
      {"front", [](const R& r) { return std::to_string(r.front); }},
  };
  for (std::size_t k = 0; k < objectives.size(); ++k) {
    const std::string best = "best_" + objectives[k];
    c.push_back({best, [k](const R& r) {
                   const Individual* b = objective_best(r, k);
                   return b ? format_double(b->fitness[k]) : std::string();
                 }});
    c.push_back({best + "_id", [k](const R& r) {
                   const Individual* b = objective_best(r, k);
                   return b ? std::to_string(b->id) : std::string();
                 }});
    add_columns<R>(c, best + "_", traits, "", [k](const R& r, std::size_t t) {
      const Individual* b = objective_best(r, k);
      return b ? trait_text(b->traits, t) : std::string();
    });
    c.push_back({"mean_" + objectives[k], [k](const R& r) {
                   const ObjectiveSummary& s = r.objectives[k];
                   return s.finite ? format_double(s.sum / s.finite) : std::string();
                 }});
  }
  c.push_back({"voxel_steps", [](const R& r) { return std::to_string(r.counts.voxel_steps); }});
  return ColumnTable<R>(std::move(c));
}

ColumnTable<PopulationRow> population_columns(const std::vector<std::string>& objectives) {
  using R = PopulationRow;
  std::vector<Column<R>> c = {
      {"generation", [](const R& r) { return std::to_string(r.generation); }},
      {"id", [](const R& r) { return std::to_string(r.individual->id); }},
      {"age", [](const R& r) { return std::to_string(r.individual->age); }},
  };
  add_columns<R>(c, "fitness_", objectives, "",
                 [](const R& r, std::size_t k) { return fitness_text(r.individual->fitness, k); });
  c.push_back({"diverged", [](const R& r) { return bit_text(r.individual->diverged); }});
  c.push_back({"nondominated", [](const R& r) { return bit_text(r.nondominated); }});
  return ColumnTable<R>(std::move(c));
}

const ColumnTable<TimingRow>& timing_columns() {
  using R = TimingRow;
  const auto per_s = [](const R& r, double amount) { return r.wall_s > 0 ? amount / r.wall_s : 0.0; };
  static const ColumnTable<R> table({
      {"generation", [](const R& r) { return std::to_string(r.generation); }},
      {"wall_s", [](const R& r) { return decimals(r.wall_s, 3); }},
      {"simulations", [](const R& r) { return std::to_string(r.counts.simulations); }},
      {"simulations_per_s", [per_s](const R& r) { return decimals(per_s(r, r.counts.simulations), 3); }},
      {"voxel_steps_per_s",
       [per_s](const R& r) { return decimals(per_s(r, static_cast<double>(r.counts.voxel_steps)), 0); }},
      {"threads", [](const R& r) { return std::to_string(r.threads); }},
      {"host", [](const R& r) { return csv_field(r.host); }},
  });
  return table;
}

}  // namespace evovox::experiment
