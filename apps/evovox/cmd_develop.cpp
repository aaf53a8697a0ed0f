// `evovox develop`: grows the body of one genome (a file, or a seed's random genome) and writes it
// as a robot file and/or a VXA scene; `--stats N` summarises the bodies of N random genomes.
// --config and --set choose the growth readings ([develop]), the robot's materials ([materials])
// and, for --evaluate, the environments and the task, as for evolve (docs/evolve.md).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/text.h"
#include "checks.h"
#include "commands.h"
#include "config_options.h"
#include "develop/body.h"
#include "develop/cppn_body.h"
#include "develop/encoding.h"
#include "develop/largest_component.h"
#include "develop/grow.h"
#include "develop/materials.h"
#include "develop/random_robot.h"
#include "develop/robot_scene.h"
#include "develop/stats.h"
#include "base/error.h"
#include "io/genome_json.h"
#include "io/atomic_file.h"
#include "io/robot_json.h"
#include "io/vxa_write.h"
#include "experiment/config.h"
#include "task/evaluate.h"

namespace evovox::app {

namespace {

struct DevelopOptions {
  std::string genome_path;
  std::optional<std::uint64_t> seed;
  std::string robot_path;
  std::string vxa_path;
  bool trace = false;
  bool first = false;
  int stats = 0;
  std::string encoding;                    // --encoding: develop.encoding
  std::vector<std::string> evaluate_envs;  // --evaluate: score the robot in these environments
  ConfigOptions config;
};

void print_stats(const DevelopOptions& o, const experiment::ExperimentConfig& config) {
  const develop::RandomGenomeStats stats = develop::random_genome_stats(o.seed.value_or(1), o.stats, config.develop);
  std::fputs(develop::format_stats(stats).c_str(), stdout);
}

// The config of --config and --set; develop uses the growth, the materials and, to --evaluate,
// the environments and the task.
experiment::ExperimentConfig develop_config(const DevelopOptions& o) {
  std::vector<std::string> extra;
  if (!o.encoding.empty()) extra.push_back("develop.encoding=" + o.encoding);
  experiment::ExperimentConfig config = load_config(o.config, extra, {}, !o.evaluate_envs.empty());
  std::vector<std::string> used = {"develop.", "materials."};
  if (!o.evaluate_envs.empty()) used.insert(used.end(), {"environment.", "task."});
  check_sets_used(o.config, used, "develop",
                  o.evaluate_envs.empty() ? "environment.* and task.* only with --evaluate" : "it evolves nothing");
  for (const std::string& env : o.evaluate_envs)
    experiment::config_environment(config, env, "--evaluate");  // before any work
  return config;
}

// The genome file at `path`; its encoding is the one used, unless develop.encoding names the other
// (a file without "encoding" is developmental).
io::GenomeFile genome_file_of(const std::string& path, develop::DevelopConfig& config) {
  io::GenomeFile file = io::read_genome_file(path);
  if (config.encoding != develop::Encoding::Developmental && file.encoding != config.encoding) {
    throw InputError(path + ": a \"" + std::string(develop::kEncodingNames.name(file.encoding)) +
                     "\" genome, but develop.encoding = " + develop::kEncodingNames.name(config.encoding));
  }
  config.encoding = file.encoding;
  return file;
}

void print_counts(const develop::Body& body) {
  const std::array<int, 4> counts = develop::material_counts(body);
  std::printf("voxels: %zu (", body.cells.size());
  for (int m = 0; m < develop::kMaterialCount; ++m) {
    std::printf("%s%s %d", m ? ", " : "", develop::material_name(m), counts[m]);
  }
  std::printf(")\n");
}

struct Developed {
  std::vector<double> genes;
  develop::Body body;
};

// Grows a developmental genome (the file's, or the seed's) and prints what growth did.
Developed grow_genome(const DevelopOptions& o, const develop::DevelopConfig& config, const io::GenomeFile* file) {
  develop::Grower grower(config);
  develop::Genome genome;
  develop::GrowthResult growth;
  if (file) {
    genome = develop::genome_from_weights(file->genes, o.genome_path);
    growth = grower.grow(genome, o.trace);
    std::printf("genome: %s\n", o.genome_path.c_str());
  } else if (o.first) {
    genome = develop::random_genome(*o.seed);
    growth = grower.grow(genome, o.trace);
    std::printf("genome: seed %llu, first genome\n", static_cast<unsigned long long>(*o.seed));
  } else {
    // docs/model.md §4.5: a random genome that grows an invalid body is replaced by the next one.
    Rng rng(*o.seed);
    const develop::RandomRobot robot = develop::grow_random_valid(rng, grower);
    genome = robot.genome;
    growth = o.trace ? grower.grow(genome, true) : robot.growth;
    std::printf("genome: seed %llu, genome %d of the seed's stream (%d invalid before it)\n",
                static_cast<unsigned long long>(*o.seed), robot.attempts, robot.attempts - 1);
  }
  for (std::size_t n = 0; n < growth.sizes.size(); ++n) {
    std::printf("step %3zu: %d voxels\n", n + 1, growth.sizes[n]);
  }
  print_counts(growth.body);
  if (growth.split_at > 0) {
    std::printf("growth ended at step %d: its removals split the body (develop.removals = together)\n",
                growth.split_at);
  } else if (growth.settled_at == 0) {
    std::printf("growth stopped changing: no step changed the seed voxel\n");
  } else {
    std::printf("growth stopped changing after step %d of %d\n", growth.settled_at, config.steps);
  }
  return {{genome.begin(), genome.end()}, growth.body};
}

// Paints a CPPN genome (the file's, or the seed's) and prints how much of the painting it kept.
Developed paint_genome(const DevelopOptions& o, const develop::DevelopConfig& config, const io::GenomeFile* file) {
  Developed d;
  if (file) {
    d.genes = file->genes;
    std::printf("genome: %s (cppn)\n", o.genome_path.c_str());
  } else if (o.first) {
    Rng rng(*o.seed);
    d.genes = develop::random_genes(rng, config.encoding);
    std::printf("genome: seed %llu, first cppn genome\n", static_cast<unsigned long long>(*o.seed));
  } else {
    // docs/model.md §4.5, as for growth: an invalid body's genome is replaced by the next one.
    Rng rng(*o.seed);
    const develop::RandomGenes r = develop::random_valid_genes(rng, config);
    d.genes = r.genes;
    std::printf("genome: seed %llu, cppn genome %d of the seed's stream (%d invalid before it)\n",
                static_cast<unsigned long long>(*o.seed), r.attempts, r.attempts - 1);
  }
  const develop::Body painted =
      develop::paint_cppn(develop::cppn_genome_from_genes(d.genes, "genome"), config.design_size);
  d.body = develop::largest_component(painted);
  print_counts(d.body);
  std::printf("painted %zu of %d cells; kept the largest piece\n", painted.cells.size(),
              config.design_size * config.design_size * config.design_size);
  return d;
}

void run_develop(const DevelopOptions& o) {
  experiment::ExperimentConfig config = develop_config(o);
  if (o.stats > 0 && config.develop.encoding == develop::Encoding::Cppn) {
    throw InputError("develop: --stats: only with develop.encoding = developmental");
  }
  if (o.stats > 0) return print_stats(o, config);
  if (o.genome_path.empty() == !o.seed.has_value()) {
    throw InputError("develop: give either --genome FILE.json or --seed N");
  }
  std::optional<io::GenomeFile> file;
  if (!o.genome_path.empty()) file = genome_file_of(o.genome_path, config.develop);
  if (config.develop.encoding == develop::Encoding::Cppn && o.trace) {
    throw InputError("develop: --trace: only with develop.encoding = developmental (a CPPN paints in one pass)");
  }
  // Before any work (docs/reliability.md, "Outputs").
  if (!o.robot_path.empty()) io::check_output_path(o.robot_path, "-o");
  if (!o.vxa_path.empty()) io::check_output_path(o.vxa_path, "--vxa");
  io::check_distinct_outputs({{"-o", o.robot_path}, {"--vxa", o.vxa_path}});
  const io::GenomeFile* genome_file = file ? &*file : nullptr;
  const Developed developed = config.develop.encoding == develop::Encoding::Cppn
                                  ? paint_genome(o, config.develop, genome_file)
                                  : grow_genome(o, config.develop, genome_file);
  const develop::Body& body = developed.body;
  const develop::Validity validity = develop::check_validity(body);
  std::printf("valid: %s\n", validity == develop::Validity::Valid
                                 ? "yes"
                                 : (std::string("no (") + develop::validity_name(validity) + ")").c_str());
  std::printf("body hash: %s\n", hex64(develop::body_hash(body)).c_str());

  const develop::Robot robot = develop::make_robot(body, developed.genes, config.voxel_size, config.palette);
  if (!o.robot_path.empty()) {
    io::write_robot(robot, o.robot_path);
    std::printf("wrote %s\n", o.robot_path.c_str());
  }
  if (!o.vxa_path.empty()) {
    develop::RobotSceneOptions export_options;
    export_options.zero_passive_cte = true;
    io::write_vxa(develop::robot_scene(robot, export_options), o.vxa_path);
    std::printf("wrote %s\n", o.vxa_path.c_str());
  }
  for (const std::string& env : o.evaluate_envs) {
    const task::EvaluationResult r =
        task::evaluate(robot, experiment::config_environment(config, env, "--evaluate"), config.task);
    std::printf("%s\n", task::result_text(r).c_str());
  }
}

}  // namespace

void add_develop_command(CLI::App& app) {
  auto options = std::make_shared<DevelopOptions>();
  CLI::App* cmd =
      app.add_subcommand("develop", "Grow the body of a genome (docs/model.md §4) and write it as a robot file or VXA");
  auto* genome = cmd->add_option("--genome", options->genome_path,
                                 "genome file: {\"encoding\": \"developmental\" or \"cppn\", \"weights\": [245 or "
                                 "157 numbers in [-1, 1]]}");
  auto* seed = cmd->add_option("--seed", options->seed,
                               "grow a random genome from this seed (invalid bodies are replaced by "
                               "the seed's next genome, docs/model.md §4.5)")
                   ->check(seed_number());
  genome->excludes(seed);
  cmd->add_option("--encoding", options->encoding,
                  "develop.encoding: developmental (the growth network) or cppn (docs/develop.md); a genome file "
                  "names its own")
      ->check(CLI::IsMember(develop::kEncodingNames.list()));
  cmd->add_option("-o,--output", options->robot_path, "write the robot file (JSON)");
  cmd->add_option("--vxa", options->vxa_path, "write the robot as a VXA scene (VoxCAD, voxcraft-viz)");
  cmd->add_option("--evaluate", options->evaluate_envs,
                  "then score the robot on the paper's task (evovox evaluate) in these environments, e.g. "
                  "ground,water (a preset, or with --config one of its)")
      ->delimiter(',');
  cmd->add_flag("--trace", options->trace, "print the body size after every step");
  cmd->add_flag("--first", options->first, "with --seed: grow the seed's first genome even if its body is invalid");
  cmd->add_option("--stats", options->stats,
                  "print size and material statistics of the first genomes of N seeds "
                  "(from --seed, default 1)")
      ->check(positive_integer())
      ->excludes(genome);
  add_config_options(cmd, options->config,
                     "experiment file (TOML) whose [develop], [materials] and, for --evaluate, [environment.*] and "
                     "[task] keys are used; default: docs/model.md's values");
  cmd->callback([options] { run_develop(*options); });
}

}  // namespace evovox::app
