// The problem of the paper (docs/model.md §4–6): a genome is the 245 weights of the developmental
// network (or, with develop.encoding = cppn, the 157 genes of a CPPN); it grows a body (develop/), which is invalid without a muscle voxel or when split; a
// valid body is simulated pushing the box in each environment of the condition (task::evaluate),
// one objective per environment. The cache key of an objective is task::cache_key of the robot,
// the environment and the task config.
#pragma once
#include <string>
#include <vector>

#include "experiment/config.h"
#include "evolve/objectives.h"
#include "develop/robot.h"
#include "physics/environment.h"
#include "task/scenario.h"

namespace evovox::experiment {

// The body descriptors MAP-Elites can grid on (evolution.map_elites_descriptors).
std::vector<std::string> robot_descriptor_names();

struct RobotPhenotype : evolve::Phenotype {
  develop::Robot robot;
};

class RobotProblem : public evolve::Problem {
 public:
  RobotProblem(const ExperimentConfig& config, const Condition& condition);

  int genome_size() const override;
  std::vector<evolve::Unit> units() const override;
  std::vector<std::string> objective_names() const override;
  // voxels, hard_muscle, soft_muscle, bone, fat
  std::vector<std::string> trait_names() const override;
  // The traits, then muscle_share: (hard_muscle + soft_muscle) / voxels, in [0, 1].
  std::vector<std::string> descriptor_names() const override { return robot_descriptor_names(); }
  double descriptor(const std::vector<int>& traits, std::size_t d) const override;
  int max_attempts() const override { return develop_.max_attempts; }

  std::unique_ptr<evolve::Phenotype> develop(const evolve::Genes& genes) const override;
  std::uint64_t cache_key(const evolve::Phenotype& phenotype, int objective) const override;
  // Robot and box voxels (the step count is about the same for every robot).
  double cost(const evolve::Phenotype& phenotype) const override;
  exec::Evaluation evaluate(const evolve::Phenotype& phenotype, int objective) const override;
  std::string phenotype_file(const evolve::Genes& genes) const override;
  void check_phenotype_file(const std::string& path) const override;

  // The robot a genome grows (whether valid or not).
  develop::Robot robot(const evolve::Genes& genes) const;
  const std::vector<physics::Environment>& environments() const { return envs_; }

 private:
  develop::DevelopConfig develop_;
  std::vector<develop::RobotMaterial> palette_;
  double voxel_size_;
  std::vector<physics::Environment> envs_;
  task::TaskConfig task_;
  UnitSet units_;
};

}  // namespace evovox::experiment
