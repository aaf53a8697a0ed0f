// A run's results folder on a synthetic problem: byte-identical files for any thread count and
// across an interruption and --resume; refusals of mismatched or corrupt checkpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "experiment/checkpoint.h"
#include "experiment/config.h"
#include "evolve/pareto.h"
#include "experiment/run.h"
#include "exec/evaluation.h"
#include "base/error.h"
#include "support/synthetic.h"
#include "support/temp_dir.h"
#include "support/results_files.h"

namespace evovox::experiment {
namespace {

namespace fs = std::filesystem;
using evolve::testing::SmoothProblem;

RunSpec spec_for(const std::string& dir, int generations, const std::string& config = "") {
  RunSpec s;
  s.dir = dir;
  s.condition = named_condition("water");  // any: recorded and checked on resume
  s.index = 0;
  s.seed = evolve::run_seed(5, 0);
  s.afp.population = 8;
  s.afp.offspring = 8;
  s.generations = generations;
  s.config_text = config.empty() ? resolved_toml(ExperimentConfig{}) : config;
  return s;
}

const SmoothProblem& problem() {
  static const SmoothProblem* p = [] {
    auto* q = new SmoothProblem(6, {0.5, -0.3});
    q->invalid_if = [](const evolve::Genes& g) { return g[0] > 0.8; };
    q->diverged_if = [](const evolve::Genes& g) { return g[1] < -0.9; };
    return q;
  }();
  return *p;
}

RunOutcome run(const RunSpec& spec, int threads, bool resume = false) {
  exec::ThreadPool pool(threads);
  exec::EvaluationService service(pool);
  return run_evolution(spec, problem(), service, resume);
}

TEST(Run, WritesTheResultsFolder) {
  const test::TempDir dir;
  const RunOutcome out = run(spec_for(dir.file("r"), 3), 2);
  EXPECT_EQ(out.start, RunStart::Fresh);
  EXPECT_EQ(out.generations_computed, 4);
  for (const char* f : {"config.toml", "generations.csv", "individuals.csv", "population.csv", "timing.csv",
                        "checkpoint.json", "best/f0/gen-0000.json", "best/f1/gen-0003.json"}) {
    EXPECT_TRUE(fs::exists(fs::path(dir.file("r")) / f)) << f;
  }
  const std::string gens = test::read_file(fs::path(dir.file("r")) / "generations.csv");
  EXPECT_EQ(gens.substr(0, gens.find('\n')),
            "generation,population,evaluated,simulations,cache_hits,invalid,diverged,front,best_f0,best_f0_id,"
            "best_f0_positive,mean_f0,best_f1,best_f1_id,best_f1_positive,mean_f1,voxel_steps");
  EXPECT_EQ(std::count(gens.begin(), gens.end(), '\n'), 5);  // header + generations 0..3
  const std::string inds = test::read_file(fs::path(dir.file("r")) / "individuals.csv");
  EXPECT_EQ(std::count(inds.begin(), inds.end(), '\n'), 1 + 8 + 3 * 9);
  const Checkpoint cp = read_checkpoint((fs::path(dir.file("r")) / "checkpoint.json").string());
  EXPECT_EQ(cp.generation, 3);
  EXPECT_EQ(cp.population.size(), 8u);
}

TEST(Run, FilesAreIdenticalForAnyThreadCount) {
  const test::TempDir dir;
  run(spec_for(dir.file("t1"), 6), 1);
  run(spec_for(dir.file("t3"), 6), 3);
  const auto a = test::results_files(dir.file("t1")), b = test::results_files(dir.file("t3"));
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [name, text] : a) EXPECT_EQ(text, b.at(name)) << name;
}

TEST(Run, ResumingGivesTheFilesOfAnUninterruptedRun) {
  const test::TempDir dir;
  run(spec_for(dir.file("full"), 6), 2);

  // Stop after generation 2 (generations = 2), then continue to 6.
  const RunOutcome first = run(spec_for(dir.file("split"), 2), 1);
  EXPECT_EQ(first.generations_computed, 3);
  // A killed run may leave rows after its last checkpoint: they are cut off on resume.
  {
    std::ofstream junk(fs::path(dir.file("split")) / "generations.csv", std::ios::app);
    junk << "3,half a row";
    std::ofstream junk2(fs::path(dir.file("split")) / "individuals.csv", std::ios::app);
    junk2 << "999,3,copy\n";
  }
  const RunOutcome second = run(spec_for(dir.file("split"), 6), 2, true);
  EXPECT_EQ(second.start, RunStart::Resumed);
  EXPECT_EQ(second.first_generation, 3);
  EXPECT_EQ(second.generations_computed, 4);
  const auto a = test::results_files(dir.file("full")), b = test::results_files(dir.file("split"));
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [name, text] : a) EXPECT_EQ(text, b.at(name)) << name;

  // Resuming a complete run does nothing.
  const RunOutcome third = run(spec_for(dir.file("split"), 6), 2, true);
  EXPECT_EQ(third.start, RunStart::Complete);
  EXPECT_EQ(third.generations_computed, 0);
  EXPECT_EQ(test::results_files(dir.file("split")), b);
}

TEST(Run, ResumingACompleteRunRewritesNoneOfItsFiles) {
  const test::TempDir dir;
  run(spec_for(dir.file("run"), 2), 1);
  const std::string before = test::read_file(fs::path(dir.file("run")) / "config.toml");
  const auto files = test::results_files(dir.file("run"));
  // The same keys from another file: compatible, so the resume is accepted, and leaves the run alone.
  ExperimentConfig other;
  other.source = "elsewhere/other-name.toml";
  const RunOutcome again = run(spec_for(dir.file("run"), 2, resolved_toml(other)), 1, true);
  EXPECT_EQ(again.start, RunStart::Complete);
  EXPECT_EQ(test::read_file(fs::path(dir.file("run")) / "config.toml"), before);
  EXPECT_EQ(test::results_files(dir.file("run")), files);
}

std::string refusal(const RunSpec& spec, bool resume = true) {
  try {
    run(spec, 1, resume);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Run, RefusesToOverwriteOrToResumeAMismatch) {
  const test::TempDir dir;
  const std::string r = dir.file("r");
  run(spec_for(r, 2), 1);

  std::string e = refusal(spec_for(r, 2), false);
  EXPECT_NE(e.find("already holds a run"), std::string::npos) << e;
  EXPECT_NE(e.find("--resume"), std::string::npos) << e;

  const std::string other = resolved_toml(parse_experiment("", "x", {"evolution.blx_alpha=0.25"}));
  e = refusal(spec_for(r, 4, other));
  EXPECT_NE(e.find("different config (evolution.blx_alpha)"), std::string::npos) << e;

  RunSpec wrong_seed = spec_for(r, 4);
  wrong_seed.seed = 1;
  e = refusal(wrong_seed);
  EXPECT_NE(e.find("seed"), std::string::npos) << e;

  e = refusal(spec_for(r, 1));
  EXPECT_NE(e.find("beyond evolution.generations = 1"), std::string::npos) << e;

  // A results file changed after the checkpoint.
  {
    std::ofstream f(fs::path(r) / "population.csv", std::ios::trunc);
    f << "generation\n";
  }
  e = refusal(spec_for(r, 4));
  EXPECT_NE(e.find("population.csv"), std::string::npos) << e;

  // A corrupt checkpoint.
  {
    std::ofstream f(fs::path(r) / "checkpoint.json", std::ios::trunc);
    f << "{\"format\": \"evovox-checkpoint\", \"version\": 1, \"generation\": 2";
  }
  e = refusal(spec_for(r, 4));
  EXPECT_NE(e.find("corrupt checkpoint"), std::string::npos) << e;
}

TEST(Run, ResumeWithoutACheckpointStartsAfresh) {
  const test::TempDir dir;
  const std::string r = dir.file("r");
  fs::create_directories(r);
  {
    std::ofstream f(fs::path(r) / "generations.csv");
    f << "partial";
  }
  EXPECT_NE(refusal(spec_for(r, 1), false).find("already holds results"), std::string::npos);
  const RunOutcome out = run(spec_for(r, 1), 1, true);
  EXPECT_EQ(out.start, RunStart::Fresh);
  const test::TempDir other;
  run(spec_for(other.file("r"), 1), 1);
  EXPECT_EQ(test::results_files(r), test::results_files(other.file("r")));
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    if (!line.empty() && line.back() == ',') f.push_back("");
    rows.push_back(f);
  }
  return rows;
}

TEST(Run, TheFrontNeverHoldsADominatedIndividual) {
  // population.csv flags exactly the individuals that no other member of the population beats,
  // and the flagged set is never empty.
  const test::TempDir dir;
  run(spec_for(dir.file("r"), 12), 2);
  const auto rows = csv_rows(test::read_file(fs::path(dir.file("r")) / "population.csv"));
  std::map<int, std::vector<std::pair<evolve::Individual, bool>>> by_generation;
  for (const auto& f : rows) {
    ASSERT_EQ(f.size(), 7u);  // generation, id, age, fitness_f0, fitness_f1, diverged, nondominated
    evolve::Individual ind;
    ind.id = std::stoull(f[1]);
    ind.age = std::stoi(f[2]);
    ind.diverged = f[5] == "1";
    ind.fitness = {f[3].empty() ? std::nan("") : std::stod(f[3]), f[4].empty() ? std::nan("") : std::stod(f[4])};
    by_generation[std::stoi(f[0])].push_back({ind, f[6] == "1"});
  }
  ASSERT_EQ(by_generation.size(), 13u);
  for (const auto& [g, members] : by_generation) {
    EXPECT_EQ(members.size(), 8u);
    int front = 0;
    for (const auto& [a, flagged] : members) {
      bool beaten = false;
      for (const auto& [b, unused] : members) beaten = beaten || (b.id != a.id && beats(b, a));
      EXPECT_EQ(flagged, !beaten) << "generation " << g << " id " << a.id;
      front += flagged;
    }
    EXPECT_GT(front, 0);
  }
}

TEST(Run, EveryBodyIsEvaluatedOnce) {
  // Copies and unchanged crossovers are served from the cache; the problem sees each key once.
  const test::TempDir dir;
  SmoothProblem p(4, {0.5});
  exec::ThreadPool pool(2);
  exec::EvaluationService service(pool);
  RunSpec s = spec_for(dir.file("r"), 10);
  s.afp.crossover_rate = 0.5;  // many copies
  run_evolution(s, p, service, false);
  const std::string gens = test::read_file(fs::path(dir.file("r")) / "generations.csv");
  std::size_t simulations = 0, hits = 0;
  for (const auto& f : csv_rows(gens)) {
    simulations += std::stoul(f[3]);
    hits += std::stoul(f[4]);
  }
  EXPECT_EQ(simulations, static_cast<std::size_t>(p.evaluations.load()));
  EXPECT_EQ(simulations, service.cache().size());
  EXPECT_GT(hits, 0u);
  EXPECT_EQ(simulations + hits, 8u + 10u * 9u);
}

}  // namespace
}  // namespace evovox::experiment
