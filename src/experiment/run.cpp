#include "experiment/run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "experiment/checkpoint.h"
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

// The results files; the checkpoint vouches for the first three (kVouched), timing.csv is
// machine-dependent and cut back by generation instead.
const char* const kFileNames[] = {"generations.csv", "individuals.csv", "population.csv", "timing.csv"};
constexpr int kVouched = 3;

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
  const auto column = std::find(rows[0].begin(), rows[0].end(), "best_" + objective + "_id") - rows[0].begin();
  std::string previous;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string>& row = rows[r];
    if (static_cast<std::size_t>(column) >= row.size() || row[static_cast<std::size_t>(column)].empty()) continue;
    const int g = std::atoi(row[0].c_str());
    const std::string& id = row[static_cast<std::size_t>(column)];
    if (g <= last_generation && (which == BestRobots::Every || id != previous)) out.push_back(g);
    previous = id;
  }
  return out;
}

}  // namespace

void check_best_robot_files(const RunSpec& spec, const evolve::Problem& problem, const Checkpoint& cp) {
  const auto mark = cp.files.find(kFileNames[0]);
  if (mark == cp.files.end() || spec.best_robots == BestRobots::None) return;  // check_checkpoint's to refuse
  // Only the bytes the checkpoint vouches for: rows written after it (a killed run) do not count.
  std::string csv = io::read_text_file((fs::path(spec.dir) / kFileNames[0]).string(), "the run's generations.csv");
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

CsvRow timing_header() {
  CsvRow timing;
  for (const char* c : {"generation", "wall_s", "simulations", "simulations_per_s", "voxel_steps_per_s", "threads",
                        "host"}) {
    timing.add(c);
  }
  return timing;
}

class Run {
 public:
  Run(const RunSpec& spec, const evolve::Problem& problem, exec::EvaluationService& service, RunObserver* observer)
      : spec_(spec),
        problem_(problem),
        service_(service),
        observer_(observer),
        afp_(with_bounds(spec.afp, problem), problem.units(), problem.genome_size(), spec.seed),
        objectives_(problem.objective_names()),
        traits_(problem.trait_names()),
        host_(host_name()) {
    last_best_.assign(objectives_.size(), -1);
  }

  RunOutcome execute(bool resume, const std::atomic<bool>* stop);

 private:
  static evolve::AfpConfig with_bounds(evolve::AfpConfig c, const evolve::Problem& p) {
    c.gene_min = p.gene_min();
    c.gene_max = p.gene_max();
    return c;
  }
  std::string path(const std::string& name) const { return (fs::path(spec_.dir) / name).string(); }
  void start_fresh(bool resume);
  void continue_from(const Checkpoint& cp);
  void generation(int g);
  void write_rows(int g, const std::vector<evolve::Individual>& candidates, const evolve::GenerationCounts& counts,
                  double wall_s, GenerationReport& report);
  void write_checkpoint_now();
  void record_segment(int first) const;

  const RunSpec& spec_;
  const evolve::Problem& problem_;
  exec::EvaluationService& service_;
  RunObserver* observer_;
  evolve::Afp afp_;
  std::vector<std::string> objectives_, traits_;
  std::string host_;
  ResultsFile files_[4];
  std::vector<std::int64_t> last_best_;
};

void Run::start_fresh(bool resume) {
  if (!resume) {
    for (const char* name : kFileNames) {
      if (fs::exists(path(name))) {
        throw InputError(already_holds(spec_.dir, "results (" + std::string(name) + ")", spec_.names));
      }
    }
  }
  CsvRow ind;
  ind.add("id").add("birth").add("origin").add("parent1").add("parent2").add("age").add("invalid_before");
  ind.add("body_hash").add_each("", traits_).add("cache_hits").add("diverged").add_each("fitness_", objectives_);
  ind.add("reason");
  CsvRow gen;
  for (const char* c : {"generation", "population", "evaluated", "simulations", "cache_hits", "invalid", "diverged",
                        "front"}) {
    gen.add(c);
  }
  for (const std::string& o : objectives_) {
    gen.add_each("best_", {o}).add_each("best_", {o}, "_id").add_each("best_" + o + "_", traits_);
    gen.add_each("mean_", {o});
  }
  gen.add("voxel_steps");
  CsvRow pop;
  pop.add("generation").add("id").add("age").add_each("fitness_", objectives_).add("diverged").add("nondominated");
  const CsvRow timing = timing_header();
  files_[0].create(path(kFileNames[0]), gen.line());
  files_[1].create(path(kFileNames[1]), ind.line());
  files_[2].create(path(kFileNames[2]), pop.line());
  files_[3].create(path(kFileNames[3]), timing.line());
}

void Run::continue_from(const Checkpoint& cp) {
  const std::string cp_path = path("checkpoint.json");
  check_checkpoint(spec_, cp, objectives_.size(), cp_path);
  for (int f = 0; f < kVouched; ++f) {
    const auto it = cp.files.find(kFileNames[f]);
    if (it == cp.files.end()) {
      throw InputError(cp_path + ": does not record " + std::string(kFileNames[f]) + "; cannot resume");
    }
    files_[f].resume(path(kFileNames[f]), it->second);
  }
  files_[3].resume_rows(path(kFileNames[3]), cp.generation, timing_header().line());
  for (const evolve::Individual& ind : cp.population) {
    if (static_cast<int>(ind.genes.size()) != problem_.genome_size() ||
        ind.fitness.size() != objectives_.size()) {
      throw InputError(cp_path + ": individual " + std::to_string(ind.id) +
                           " has the wrong number of genes or fitnesses; cannot resume");
    }
  }
  check_best_robot_files(spec_, problem_, cp);
  afp_.restore(cp.generation, cp.next_id, cp.population);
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
  for (ResultsFile& f : files_) f.sync();
  Checkpoint cp;
  cp.condition = spec_.condition.name;
  cp.run = spec_.index;
  cp.seed = spec_.seed;
  cp.config = spec_.config_text;
  cp.generation = afp_.generation();
  cp.next_id = afp_.next_id();
  cp.population = afp_.population();
  cp.cache = service_.cache().entries();
  for (int f = 0; f < kVouched; ++f) cp.files[kFileNames[f]] = files_[f].mark();
  cp.last_best = last_best_;
  write_checkpoint(cp, path("checkpoint.json"));
}

void Run::write_rows(int g, const std::vector<evolve::Individual>& candidates, const evolve::GenerationCounts& counts,
                     double wall_s, GenerationReport& report) {
  const std::vector<evolve::Individual>& pop = afp_.population();
  const std::vector<std::size_t> front = evolve::non_dominated(pop);
  std::vector<char> in_front(pop.size(), 0);
  for (const std::size_t i : front) in_front[i] = 1;

  std::string rows;
  for (const evolve::Individual& ind : candidates) {
    CsvRow row;
    row.add(ind.id).add(ind.birth).add(evolve::kOriginNames.name(ind.origin));
    row.add(ind.parent1 == evolve::kNoParent ? std::string() : std::to_string(ind.parent1));
    row.add(ind.parent2 == evolve::kNoParent ? std::string() : std::to_string(ind.parent2));
    row.add(ind.birth_age).add(ind.invalid_before).add(hex64(ind.key));
    for (std::size_t t = 0; t < traits_.size(); ++t) {
      row.add(t < ind.traits.size() ? std::to_string(ind.traits[t]) : std::string());
    }
    row.add(ind.cache_hits).add(ind.diverged ? "1" : "0");
    for (const double f : ind.fitness) row.add(csv_double(f));
    row.add(csv_field(ind.reason));
    rows += row.line();
  }
  files_[1].append(rows);

  CsvRow gen;
  gen.add(g).add(static_cast<std::uint64_t>(pop.size())).add(counts.evaluated).add(counts.simulations);
  gen.add(counts.cache_hits).add(counts.invalid).add(counts.diverged).add(static_cast<std::uint64_t>(front.size()));
  report.best.assign(objectives_.size(), std::nan(""));
  for (std::size_t k = 0; k < objectives_.size(); ++k) {
    const int b = best_index(pop, k);
    double sum = 0.0;
    int n = 0;
    for (const evolve::Individual& ind : pop) {
      if (!ind.diverged && std::isfinite(ind.fitness[k])) sum += ind.fitness[k], ++n;
    }
    if (b < 0) {
      gen.add("").add("");
      for (std::size_t t = 0; t < traits_.size(); ++t) gen.add("");
    } else {
      const evolve::Individual& best = pop[static_cast<std::size_t>(b)];
      report.best[k] = best.fitness[k];
      gen.add(format_double(best.fitness[k])).add(best.id);
      for (std::size_t t = 0; t < traits_.size(); ++t) {
        gen.add(t < best.traits.size() ? std::to_string(best.traits[t]) : std::string());
      }
    }
    gen.add(n ? format_double(sum / n) : std::string());

    // The best robot file of this generation.
    if (b >= 0 && spec_.best_robots != BestRobots::None) {
      const evolve::Individual& best = pop[static_cast<std::size_t>(b)];
      const bool changed = last_best_[k] != static_cast<std::int64_t>(best.id);
      if (spec_.best_robots == BestRobots::Every || changed) {
        const std::string text = problem_.phenotype_file(best.genes);
        if (!text.empty()) {
          const fs::path folder = fs::path(spec_.dir) / "best" / objectives_[k];
          fs::create_directories(folder);
          char name[32];
          std::snprintf(name, sizeof name, "gen-%04d.json", g);
          io::write_file_atomic((folder / name).string(), text, io::Links::Refuse);
        }
      }
      last_best_[k] = static_cast<std::int64_t>(best.id);
    }
  }
  gen.add(counts.voxel_steps);
  files_[0].append(gen.line());

  if (spec_.population_csv) {
    std::string p;
    for (std::size_t i = 0; i < pop.size(); ++i) {
      const evolve::Individual& ind = pop[i];
      CsvRow row;
      row.add(g).add(ind.id).add(ind.age);
      for (const double f : ind.fitness) row.add(csv_double(f));
      row.add(ind.diverged ? "1" : "0").add(in_front[i] ? "1" : "0");
      p += row.line();
    }
    files_[2].append(p);
  }

  char timing[256];
  const double sims_per_s = wall_s > 0 ? counts.simulations / wall_s : 0.0;
  const double vs_per_s = wall_s > 0 ? static_cast<double>(counts.voxel_steps) / wall_s : 0.0;
  std::snprintf(timing, sizeof timing, "%d,%.3f,%d,%.3f,%.0f,%d", g, wall_s, counts.simulations, sims_per_s,
                vs_per_s, service_.threads());
  CsvRow trow;
  trow.add(timing).add(csv_field(host_));
  files_[3].append(trow.line());

  report.front = static_cast<int>(front.size());
}

void Run::generation(int g) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<evolve::Individual> candidates = g == 0 ? afp_.initial() : afp_.breed();
  GenerationReport report;
  report.spec = &spec_;
  report.generation = g;
  report.objectives = objectives_;
  report.counts = evolve::evaluate_candidates(candidates, g, afp_, problem_, service_);
  report.selection = afp_.select(candidates);
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_rows(g, candidates, report.counts, report.wall_s, report);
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
    out.start = afp_.generation() >= spec_.generations ? RunStart::Complete : RunStart::Resumed;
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
  out.first_generation = afp_.generation() + 1;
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
    const int b = best_index(afp_.population(), k);
    if (b >= 0) out.best[k] = afp_.population()[static_cast<std::size_t>(b)].fitness[k];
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
