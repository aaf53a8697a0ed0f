// The results CSVs of a run (docs/evolve.md, "The results folder") as column tables: each column
// is a name and a getter over the row's context, and one table writes its file's header and every
// row, so a column is declared once and the header and the rows cannot disagree. The report reads
// the columns back by name (report/results_reader.cpp). Columns per objective and per trait are
// made from the problem's names, so any number of objectives (environments) gets its columns.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "base/text.h"
#include "evolve/generation.h"
#include "evolve/individual.h"

namespace evovox::experiment {

template <class Row>
struct Column {
  std::string name;
  std::function<std::string(const Row&)> value;  // the field's text, CSV-ready
};

template <class Row>
class ColumnTable {
 public:
  explicit ColumnTable(std::vector<Column<Row>> columns) : columns_(std::move(columns)) {}
  const std::vector<Column<Row>>& columns() const { return columns_; }
  std::string header() const {
    CsvRow h;
    for (const Column<Row>& c : columns_) h.add(c.name);
    return h.line();
  }
  std::string line(const Row& row) const {
    CsvRow r;
    for (const Column<Row>& c : columns_) r.add(c.value(row));
    return r.line();
  }

 private:
  std::vector<Column<Row>> columns_;
};

// individuals.csv: one row per evaluated individual.
using IndividualRow = evolve::Individual;
ColumnTable<IndividualRow> individual_columns(const std::vector<std::string>& objectives,
                                              const std::vector<std::string>& traits);

// generations.csv: one row per generation; per objective its best individual (null: none) and the
// mean fitness over the population's `finite` individuals with a finite fitness.
struct ObjectiveSummary {
  const evolve::Individual* best = nullptr;
  double sum = 0.0;
  int finite = 0;
};
struct GenerationRow {
  int generation = 0;
  std::uint64_t population = 0, front = 0;
  evolve::GenerationCounts counts;
  std::vector<ObjectiveSummary> objectives;
};
ColumnTable<GenerationRow> generation_columns(const std::vector<std::string>& objectives,
                                              const std::vector<std::string>& traits);

// population.csv: the population after each generation, with its non-dominated set.
struct PopulationRow {
  int generation = 0;
  const evolve::Individual* individual = nullptr;
  bool nondominated = false;
};
ColumnTable<PopulationRow> population_columns(const std::vector<std::string>& objectives);

// timing.csv: wall times and throughput, the one machine-dependent file.
struct TimingRow {
  int generation = 0;
  double wall_s = 0.0;
  evolve::GenerationCounts counts;
  int threads = 0;
  std::string host;
};
const ColumnTable<TimingRow>& timing_columns();

}  // namespace evovox::experiment
