#include "experiment/run.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

#include "experiment/archive_file.h"
#include "experiment/checkpoint.h"
#include "experiment/results_columns.h"
#include "base/build_info.h"
#include "base/text.h"
#include "io/atomic_file.h"
#include "io/text_file.h"
#include "base/error.h"

namespace evovox::experiment {

namespace fs = std::filesystem;

std::string run_folder_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "run-%03d", index);
  return buf;
}

namespace {

// The results files; the checkpoint vouches for the first three (Run::vouched), timing.csv is
// machine-dependent and cut back by generation instead. Their columns: experiment/results_columns.h.
constexpr const char* kGenerationsCsv = "generations.csv";
constexpr const char* kIndividualsCsv = "individuals.csv";
constexpr const char* kPopulationCsv = "population.csv";
constexpr const char* kTimingCsv = "timing.csv";

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// The index of the best individual of objective k (max fitness, ties: lowest id), or -1.
int best_index(const std::vector<evolve::Individual>& population, std::size_t k) {
  int best = -1;
  for (std::size_t i = 0; i < population.size(); ++i) {
    const evolve::Individual& ind = population[i];
    if (ind.diverged || k >= ind.fitness.size() || !std::isfinite(ind.fitness[k])) continue;
    if (best < 0) {
      best = static_cast<int>(i);
      continue;
    }
    const evolve::Individual& b = population[static_cast<std::size_t>(best)];
    if (ind.fitness[k] > b.fitness[k] || (ind.fitness[k] == b.fitness[k] && ind.id < b.id)) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace

void check_checkpoint(const RunSpec& spec_, const Checkpoint& cp, std::size_t objectives, const std::string& cp_path) {
  if (cp.condition != spec_.condition.name || cp.run != spec_.index || cp.seed != spec_.seed) {
    throw InputError(cp_path + ": belongs to condition " + cp.condition + ", run " + std::to_string(cp.run) +
                     ", seed " + hex64(cp.seed) + ", not to condition " + to_string(spec_.condition) + ", run " +
                     std::to_string(spec_.index) + ", seed " + hex64(spec_.seed) + "; cannot resume");
  }
  const std::vector<std::string> differ = incompatible_keys(cp.config, spec_.config_text);
  if (!differ.empty()) {
    throw InputError(cp_path + ": was written with a different config (" + key_list(differ) +
                     "); resume with the same settings (only experiment.runs, experiment.conditions and "
                     "evolution.generations may change)");
  }
  if (cp.generation > spec_.generations) {
    throw InputError(cp_path + ": is at generation " + std::to_string(cp.generation) +
                     ", beyond evolution.generations = " + std::to_string(spec_.generations) +
                     "; cannot resume to fewer generations");
  }
  if (cp.last_best.size() != objectives) {
    throw InputError(cp_path + ": has " + std::to_string(cp.last_best.size()) + " objectives, the condition " +
                     std::to_string(objectives) + "; cannot resume");
  }
}

std::string already_holds(const std::string& dir, const std::string& what, const OptionNames& names) {
  return dir + ": already holds " + what + "; pass " + names.resume + " to continue the run, or choose another " +
         names.out;
}

namespace {

// The generations whose best robot of objective k has a file (the rows of generations.csv the
// checkpoint vouches for, its column best_<objective>_id): every one with a best, or with
// output.best_robots = "changed" those where the best changed, as write_rows wrote them.
std::vector<int> best_file_generations(const std::string& csv, const std::string& objective, BestRobots which,
                                       int last_generation) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> fields;
    std::stringstream cells(line);
    for (std::string f; std::getline(cells, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  std::vector<int> out;
  if (rows.empty() || which == BestRobots::None) return out;
  const auto column_of = [&rows](const std::string& name) {
    return static_cast<std::size_t>(std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin());
  };
  const std::size_t column = column_of("best_" + objective + "_id"), generation = column_of("generation");
  std::string previous;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string>& row = rows[r];
    if (column >= row.size() || generation >= row.size() || row[column].empty()) continue;
    const int g = std::atoi(row[generation].c_str());
    const std::string& id = row[column];
    if (g <= last_generation && (which == BestRobots::Every || id != previous)) out.push_back(g);
    previous = id;
  }
  return out;
}

}  // namespace

void check_best_robot_files(const RunSpec& spec, const evolve::Problem& problem, const Checkpoint& cp) {
  const auto mark = cp.files.find(kGenerationsCsv);
  if (mark == cp.files.end() || spec.best_robots == BestRobots::None) return;  // check_checkpoint's to refuse
  // Only the bytes the checkpoint vouches for: rows written after it (a killed run) do not count.
  std::string csv = io::read_text_file((fs::path(spec.dir) / kGenerationsCsv).string(), "the run's generations.csv");
  csv.resize(std::min<std::size_t>(csv.size(), mark->second.bytes));
  const std::vector<std::string> objectives = problem.objective_names();
  for (std::size_t k = 0; k < objectives.size() && k < cp.last_best.size(); ++k) {
    const auto is_last_best = [&](const evolve::Individual& i) {
      return static_cast<std::int64_t>(i.id) == cp.last_best[k];
    };
    const auto last = std::find_if(cp.population.begin(), cp.population.end(), is_last_best);
    if (last == cp.population.end() || problem.phenotype_file(last->genes).empty()) continue;
    for (const int g : best_file_generations(csv, objectives[k], spec.best_robots, cp.generation)) {
      char name[32];
      std::snprintf(name, sizeof name, "gen-%04d.json", g);
      const fs::path file = fs::path(spec.dir) / "best" / objectives[k] / name;
      try {
        if (!fs::exists(file)) throw InputError(file.string() + ": missing, but generations.csv has its best robot");
        problem.check_phenotype_file(file.string());
      } catch (const InputError& error) {
        throw InputError(std::string(error.what()) + " (the best robot of generation " + std::to_string(g) +
                         "); cannot resume: restore the file, or delete the run folder to start the run again");
      }
    }
  }
}

namespace {

// "2026-12-24T16:42:05Z".
std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm t{};
  ::gmtime_r(&now, &t);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &t);
  return buf;
}

class Run {
 public:
  Run(const RunSpec& spec, const evolve::Problem& problem, exec::EvaluationService& service, RunObserver* observer)
      : spec_(spec),
        problem_(problem),
        service_(service),
        observer_(observer),
        algorithm_(evolve::make_algorithm(spec.algorithm, spec.afp, problem, spec.seed)),
        objectives_(problem.objective_names()),
        traits_(problem.trait_names()),
        host_(host_name()),
        generation_columns_(generation_columns(objectives_, traits_)),
        individual_columns_(individual_columns(objectives_, traits_)),
        population_columns_(population_columns(objectives_)) {
    last_best_.assign(objectives_.size(), -1);
  }

  RunOutcome execute(bool resume, const std::atomic<bool>* stop);

 private:
  std::string path(const std::string& name) const { return (fs::path(spec_.dir) / name).string(); }
  void start_fresh(bool resume);
  void continue_from(const Checkpoint& cp);
  void generation(int g);
  void write_rows(int g, const std::vector<evolve::Individual>& candidates, const evolve::GenerationCounts& counts,
                  double wall_s, GenerationReport& report);
  GenerationRow generation_row(int g, const evolve::GenerationCounts& counts, std::size_t front) const;
  void write_best_robot(int g, std::size_t k, const evolve::Individual* best);
  // The files the checkpoint vouches for, with their names.
  std::array<std::pair<const char*, ResultsFile*>, 3> vouched() {
    return {{{kGenerationsCsv, &generations_}, {kIndividualsCsv, &individuals_}, {kPopulationCsv, &population_}}};
  }
  void write_checkpoint_now();
  void check_still_ours(int g) const;
  void record_segment(int first) const;

  const RunSpec& spec_;
  const evolve::Problem& problem_;
  exec::EvaluationService& service_;
  RunObserver* observer_;
  std::unique_ptr<evolve::Algorithm> algorithm_;
  std::vector<std::string> objectives_, traits_;
  std::string host_;
  ColumnTable<GenerationRow> generation_columns_;
  ColumnTable<IndividualRow> individual_columns_;
  ColumnTable<PopulationRow> population_columns_;
  ResultsFile generations_, individuals_, population_, timing_;
  std::vector<std::int64_t> last_best_;
};

void Run::start_fresh(bool resume) {
  if (!resume) {
    for (const char* name : {kGenerationsCsv, kIndividualsCsv, kPopulationCsv, kTimingCsv}) {
      if (fs::exists(path(name))) {
        throw InputError(already_holds(spec_.dir, "results (" + std::string(name) + ")", spec_.names));
      }
    }
  }
  generations_.create(path(kGenerationsCsv), generation_columns_.header());
  individuals_.create(path(kIndividualsCsv), individual_columns_.header());
  population_.create(path(kPopulationCsv), population_columns_.header());
  timing_.create(path(kTimingCsv), timing_columns().header());
}

void Run::continue_from(const Checkpoint& cp) {
  const std::string cp_path = path("checkpoint.json");
  check_checkpoint(spec_, cp, objectives_.size(), cp_path);
  for (const auto& [name, file] : vouched()) {
    const auto it = cp.files.find(name);
    if (it == cp.files.end()) throw InputError(cp_path + ": does not record " + std::string(name) + "; cannot resume");
    file->resume(path(name), it->second);
  }
  timing_.resume_rows(path(kTimingCsv), cp.generation, timing_columns().header());
  for (const evolve::Individual& ind : cp.population) {
    if (static_cast<int>(ind.genes.size()) != problem_.genome_size() || ind.fitness.size() != objectives_.size()) {
      throw InputError(cp_path + ": individual " + std::to_string(ind.id) +
                       " has the wrong number of genes or fitnesses; cannot resume");
    }
  }
  check_best_robot_files(spec_, problem_, cp);
  algorithm_->restore(cp.generation, cp.next_id, cp.population);
  write_archive_file(spec_.dir, *algorithm_, problem_);  // as of the checkpoint, should a kill have left a later one
  service_.cache().clear();
  for (const auto& [key, e] : cp.cache) service_.cache().insert(key, e);
  last_best_ = cp.last_best;
}

// segments.csv, the run's log: a row each time the run is started or continued, naming the machine
// and the build that compute its generations from `first` on (results are identical per build and
// CPU, not across them: docs/evolve.md, "Segments"). Like timing.csv it depends on the machine, and
// the checkpoint does not vouch for it; unlike timing.csv nothing in it is cut on resume.
void Run::record_segment(int first) const {
  CsvRow header;
  for (const char* c : {"first_generation", "started_utc", "host", "cpu", "isa", "build", "threads"}) header.add(c);
  ResultsFile log;
  log.resume_rows(path("segments.csv"), std::numeric_limits<int>::max(), header.line());
  CsvRow row;
  row.add(first).add(utc_now()).add(csv_field(host_)).add(csv_field(cpu_model())).add(csv_field(isa_text()));
  row.add(csv_field(build_text())).add(service_.threads());
  log.append(row.line());
  log.sync();
}

void Run::write_checkpoint_now() {
  for (ResultsFile* f : {&generations_, &individuals_, &population_, &timing_}) f->sync();
  Checkpoint cp;
  cp.condition = spec_.condition.name;
  cp.run = spec_.index;
  cp.seed = spec_.seed;
  cp.config = spec_.config_text;
  cp.generation = algorithm_->generation();
  cp.next_id = algorithm_->next_id();
  cp.population = algorithm_->population();
  cp.cache = service_.cache().entries();
  for (const auto& [name, file] : vouched()) cp.files[name] = file->mark();
  cp.last_best = last_best_;
  write_checkpoint(cp, path("checkpoint.json"));
}

// The generation's row: per objective the population's best (max fitness, ties: lowest id) and
// the sum and count of its finite fitnesses.
GenerationRow Run::generation_row(int g, const evolve::GenerationCounts& counts, std::size_t front) const {
  const std::vector<evolve::Individual>& pop = algorithm_->population();
  GenerationRow row{g, static_cast<std::uint64_t>(pop.size()), static_cast<std::uint64_t>(front), counts, {}};
  for (std::size_t k = 0; k < objectives_.size(); ++k) {
    ObjectiveSummary s;
    const int b = best_index(pop, k);
    if (b >= 0) s.best = &pop[static_cast<std::size_t>(b)];
    for (const evolve::Individual& ind : pop) {
      if (!ind.diverged && std::isfinite(ind.fitness[k])) s.sum += ind.fitness[k], ++s.finite;
    }
    row.objectives.push_back(s);
  }
  return row;
}

// The best robot file of objective k of generation g: every generation, or when the best changed.
void Run::write_best_robot(int g, std::size_t k, const evolve::Individual* best) {
  if (!best || spec_.best_robots == BestRobots::None) return;
  const bool changed = last_best_[k] != static_cast<std::int64_t>(best->id);
  last_best_[k] = static_cast<std::int64_t>(best->id);
  if (spec_.best_robots != BestRobots::Every && !changed) return;
  const std::string text = problem_.phenotype_file(best->genes);
  if (text.empty()) return;
  const fs::path folder = fs::path(spec_.dir) / "best" / objectives_[k];
  io::make_folders_without_links(spec_.dir, (fs::path("best") / objectives_[k]).string());
  char name[32];
  std::snprintf(name, sizeof name, "gen-%04d.json", g);
  io::write_file_atomic((folder / name).string(), text, io::Links::Refuse);
}

void Run::write_rows(int g, const std::vector<evolve::Individual>& candidates, const evolve::GenerationCounts& counts,
                     double wall_s, GenerationReport& report) {
  const std::vector<evolve::Individual>& pop = algorithm_->population();
  const std::vector<std::size_t> front = algorithm_->front();
  std::vector<char> in_front(pop.size(), 0);
  for (const std::size_t i : front) in_front[i] = 1;

  std::string rows;
  for (const evolve::Individual& ind : candidates) rows += individual_columns_.line(ind);
  individuals_.append(rows);

  const GenerationRow gen = generation_row(g, counts, front.size());
  report.best.assign(objectives_.size(), std::nan(""));
  for (std::size_t k = 0; k < objectives_.size(); ++k) {
    const evolve::Individual* best = gen.objectives[k].best;
    if (best) report.best[k] = best->fitness[k];
    write_best_robot(g, k, best);
  }
  generations_.append(generation_columns_.line(gen));

  if (spec_.population_csv) {
    std::string p;
    for (std::size_t i = 0; i < pop.size(); ++i) p += population_columns_.line({g, &pop[i], in_front[i] != 0});
    population_.append(p);
  }
  timing_.append(timing_columns().line({g, wall_s, counts, service_.threads(), host_}));
  report.front = static_cast<int>(front.size());
}

// A folder deleted, moved or replaced under a run is no longer its own: writing on would recreate
// it (best/<env>/ is made as needed) beside, or mixed with, another process's run of the same name.
void Run::check_still_ours(int g) const {
  if (!spec_.lock || spec_.lock->held()) return;
  throw OutputError(spec_.dir + ": the run's lock (.lock) is gone: the folder was deleted, moved or replaced while " +
                    "the run ran; generation " + std::to_string(g) + " is not written there");
}

void Run::generation(int g) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<evolve::Individual> candidates = g == 0 ? algorithm_->initial() : algorithm_->breed();
  GenerationReport report;
  report.spec = &spec_;
  report.generation = g;
  report.objectives = objectives_;
  report.counts = evolve::evaluate_candidates(candidates, g, *algorithm_, problem_, service_);
  report.selection = algorithm_->select(candidates);
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  check_still_ours(g);
  write_rows(g, candidates, report.counts, report.wall_s, report);
  write_archive_file(spec_.dir, *algorithm_, problem_);
  write_checkpoint_now();
  if (observer_) observer_->on_generation(report);
}

RunOutcome Run::execute(bool resume, const std::atomic<bool>* stop) {
  fs::create_directories(spec_.dir);
  // What a writer killed mid-write left (the run's lock is held: nothing else writes here).
  io::remove_leftover_temporaries(spec_.dir);
  RunOutcome out;
  const std::string cp_path = path("checkpoint.json");
  if (fs::exists(cp_path)) {
    if (!resume) {
      throw InputError(already_holds(spec_.dir, "a run (checkpoint.json)", spec_.names));
    }
    continue_from(read_checkpoint(cp_path));
    out.start = algorithm_->generation() >= spec_.generations ? RunStart::Complete : RunStart::Resumed;
  } else {
    service_.cache().clear();
    start_fresh(resume);
    out.start = RunStart::Fresh;
  }
  // A complete run is left as it is (docs/evolve.md), config.toml included.
  if (out.start != RunStart::Complete) {
    io::write_file_atomic(path("config.toml"),
                          spec_.config_text + "\n# this run: condition " + to_string(spec_.condition) + ", run " +
                              std::to_string(spec_.index) + ", seed " + hex64(spec_.seed) + "\n",
                          io::Links::Refuse);
  }
  out.first_generation = algorithm_->generation() + 1;
  if (out.first_generation <= spec_.generations && !(stop && stop->load())) record_segment(out.first_generation);
  if (observer_) observer_->on_start(spec_, out.first_generation);
  for (int g = out.first_generation; g <= spec_.generations; ++g) {
    if (stop && stop->load()) {
      out.stopped = true;
      break;
    }
    generation(g);
    ++out.generations_computed;
  }
  out.best.assign(objectives_.size(), std::nan(""));
  for (std::size_t k = 0; k < objectives_.size(); ++k) {
    const int b = best_index(algorithm_->population(), k);
    if (b >= 0) out.best[k] = algorithm_->population()[static_cast<std::size_t>(b)].fitness[k];
  }
  return out;
}

}  // namespace

RunOutcome run_evolution(const RunSpec& spec, const evolve::Problem& problem, exec::EvaluationService& service,
                         bool resume, RunObserver* observer, const std::atomic<bool>* stop) {
  Run run(spec, problem, service, observer);
  return run.execute(resume, stop);
}

}  // namespace evovox::experiment
