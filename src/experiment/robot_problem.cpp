#include "experiment/robot_problem.h"

#include <cmath>
#include <stdexcept>

#include "develop/body.h"
#include "develop/encoding.h"
#include "develop/materials.h"
#include "io/robot_json.h"
#include "task/evaluate.h"

namespace evovox::experiment {

RobotProblem::RobotProblem(const ExperimentConfig& config, const Condition& condition)
    : develop_(config.develop),
      palette_(config.palette),
      voxel_size_(config.voxel_size),
      envs_(condition_environments(config, condition)),
      task_(config.task),
      units_(config.crossover_units) {
  develop::validate(develop_);
}

int RobotProblem::genome_size() const { return develop::gene_count(develop_.encoding); }

std::vector<evolve::Unit> RobotProblem::units() const {
  return develop_.encoding == develop::Encoding::Cppn ? cppn_units(units_) : network_units(units_);
}

std::vector<std::string> RobotProblem::objective_names() const {
  std::vector<std::string> names;
  for (const physics::Environment& e : envs_) names.push_back(e.name);
  return names;
}

std::vector<std::string> RobotProblem::trait_names() const { return develop::body_traits(); }

std::vector<std::string> robot_descriptor_names() {
  return {"voxels", "hard_muscle", "soft_muscle", "bone", "fat", "muscle_share"};
}

double RobotProblem::descriptor(const std::vector<int>& traits, std::size_t d) const {
  if (d + 1 < robot_descriptor_names().size()) return Problem::descriptor(traits, d);
  if (traits.size() < 3 || traits[0] <= 0) return std::nan("");
  return static_cast<double>(traits[1] + traits[2]) / traits[0];
}

develop::Robot RobotProblem::robot(const evolve::Genes& genes) const {
  return develop::make_robot(develop::develop_body(genes, develop_), genes, voxel_size_, palette_);
}

std::unique_ptr<evolve::Phenotype> RobotProblem::develop(const evolve::Genes& genes) const {
  const develop::Body body = develop::develop_body(genes, develop_);
  auto p = std::make_unique<RobotPhenotype>();
  const develop::Validity validity = develop::check_validity(body);
  p->valid = validity == develop::Validity::Valid;
  if (!p->valid) p->invalid_reason = develop::validity_name(validity);
  p->hash = develop::body_hash(body);
  const std::array<int, 4> counts = develop::material_counts(body);
  p->traits = {static_cast<int>(body.cells.size()), counts[develop::kHardMuscle], counts[develop::kSoftMuscle],
               counts[develop::kBone], counts[develop::kFat]};
  p->robot = develop::make_robot(body, genes, voxel_size_, palette_);
  return p;
}

std::uint64_t RobotProblem::cache_key(const evolve::Phenotype& phenotype, int objective) const {
  const auto& p = static_cast<const RobotPhenotype&>(phenotype);
  return task::cache_key(p.robot, envs_[static_cast<std::size_t>(objective)], task_);
}

double RobotProblem::cost(const evolve::Phenotype& phenotype) const {
  const auto& p = static_cast<const RobotPhenotype&>(phenotype);
  const double box = static_cast<double>(task_.box_size[0]) * task_.box_size[1] * task_.box_size[2];
  return static_cast<double>(p.robot.cells.size()) + box * static_cast<double>(task_.boxes.size());
}

exec::Evaluation RobotProblem::evaluate(const evolve::Phenotype& phenotype, int objective) const {
  const auto& p = static_cast<const RobotPhenotype&>(phenotype);
  const task::EvaluationResult r = task::evaluate(p.robot, envs_[static_cast<std::size_t>(objective)], task_);
  exec::Evaluation e;
  e.diverged = r.diverged;
  e.reason = r.reason;
  if (!r.diverged) e.values = {r.fitness};
  e.voxel_steps = static_cast<std::uint64_t>(r.steps) * static_cast<std::uint64_t>(r.scene_voxels);
  return e;
}

std::string RobotProblem::phenotype_file(const evolve::Genes& genes) const { return io::robot_text(robot(genes)); }

void RobotProblem::check_phenotype_file(const std::string& path) const { io::read_robot(path); }

}  // namespace evovox::experiment
