#include "develop/grow.h"

#include <algorithm>
#include <stdexcept>

namespace evovox::develop {

namespace {
int checked_design_size(const DevelopConfig& config) {
  validate(config);
  return config.design_size;
}
}  // namespace

Grower::Grower(const DevelopConfig& config) : config_(config), lattice_(checked_design_size(config)) {
  for (int i = 0; i < config_.design_size; ++i) position_.push_back(position_input(i, config_));
  const std::size_t cells = static_cast<std::size_t>(config_.design_size) * config_.design_size * config_.design_size;
  voxels_.reserve(cells);
  decisions_.reserve(cells);
  removed_.reserve(cells);
  added_.reserve(cells);
}

void Grower::reset() {
  lattice_.clear_all();
  voxels_.clear();
  const int c = config_.design_size / 2;
  voxels_.push_back(lattice_.index(c, c, c));
  lattice_.set(voxels_.back(), kFat);
  seed_material_pending_ = true;
  split_ = false;
}

void Grower::reset(const std::vector<develop::RobotCell>& cells) {
  lattice_.clear_all();
  voxels_.clear();
  const int d = config_.design_size;
  for (const develop::RobotCell& c : cells) {
    if (c.x < 0 || c.y < 0 || c.z < 0 || c.x >= d || c.y >= d || c.z >= d || c.material < 0 ||
        c.material >= kMaterialCount) {
      throw std::invalid_argument("Grower::reset: a cell outside the design space or material");
    }
    const int index = lattice_.index(c.x, c.y, c.z);
    if (!lattice_.occupied(index)) voxels_.push_back(index);
    lattice_.set(index, c.material);
  }
  std::sort(voxels_.begin(), voxels_.end());
  seed_material_pending_ = false;
  split_ = false;
}

NetworkInputs Grower::inputs(int index, int n) const {
  const auto [x, y, z] = lattice_.cell(index);
  const auto [muscle, passive] = lattice_.morphogens(index, config_.neighbourhood, config_.morphogen_divisor);
  const double t = config_.steps > 0 ? static_cast<double>(n) / config_.steps : 0.0;
  return {t, position_[x], position_[y], position_[z], muscle, passive};
}

bool Grower::step(const Genome& genome, int n) {
  // Every decision comes from the state at the start of the step (synchronous update).
  decisions_.clear();
  const bool output_bias = config_.bias_units == BiasUnits::InputAndHidden;
  for (int index : voxels_) decisions_.push_back(decide(evaluate(genome, inputs(index, n), output_bias), config_));
  return apply(decisions_);
}

int Grower::add_target(int index, Action action) const {
  switch (action) {
    case Action::AddPosX: return index + lattice_.face_offset(0);
    case Action::AddNegX: return index + lattice_.face_offset(1);
    case Action::AddPosY: return index + lattice_.face_offset(2);
    case Action::AddNegY: return index + lattice_.face_offset(3);
    case Action::AddPosZ: return index + lattice_.face_offset(4);
    case Action::AddNegZ: return index + lattice_.face_offset(5);
    default: return -1;
  }
}

bool Grower::apply(const std::vector<Decision>& decisions) {
  if (decisions.size() != voxels_.size()) throw std::invalid_argument("Grower::apply: one decision per voxel");
  bool changed = apply_materials(decisions);
  removed_.assign(voxels_.size(), 0);
  const bool together = config_.removals == Removals::Together;
  changed = (together ? remove_together(decisions) : remove_one_by_one(decisions)) || changed;
  // Then additions, in ascending order of the parent; a removed voxel's action was Remove, so it
  // never adds. A cell emptied by a removal of this step may be refilled.
  changed = add_voxels(decisions) || changed;
  if (changed) commit();
  split_ = together && changed && lattice_.component_count() > 1;
  return changed;
}

bool Grower::apply_materials(const std::vector<Decision>& decisions) {
  // materials = when-added: a voxel keeps the material it was added with; only the seed, which no
  // parent added, takes the material its own first output names.
  if (config_.materials == MaterialUpdate::WhenAdded && !seed_material_pending_) return false;
  seed_material_pending_ = false;
  bool changed = false;
  for (std::size_t i = 0; i < voxels_.size(); ++i) {
    if (lattice_.material(voxels_[i]) != decisions[i].material) {
      lattice_.set(voxels_[i], decisions[i].material);
      changed = true;
    }
  }
  return changed;
}

// One at a time in ascending order, each checked against the body as it is now.
bool Grower::remove_one_by_one(const std::vector<Decision>& decisions) {
  bool changed = false;
  for (std::size_t i = 0; i < voxels_.size(); ++i) {
    if (decisions[i].action != Action::Remove) continue;
    if (lattice_.count() <= 1 || !lattice_.stays_connected_without(voxels_[i])) continue;
    lattice_.clear(voxels_[i]);
    removed_[i] = 1;
    changed = true;
  }
  return changed;
}

// All of the step's removals at once, unless they would leave no voxel; whether the body split is
// known after the additions (apply).
bool Grower::remove_together(const std::vector<Decision>& decisions) {
  const auto removes = [&](std::size_t i) { return decisions[i].action == Action::Remove; };
  std::size_t count = 0;
  for (std::size_t i = 0; i < voxels_.size(); ++i) count += removes(i) ? 1 : 0;
  if (count == 0 || count >= voxels_.size()) return false;
  for (std::size_t i = 0; i < voxels_.size(); ++i) {
    if (!removes(i)) continue;
    lattice_.clear(voxels_[i]);
    removed_[i] = 1;
  }
  return true;
}

bool Grower::add_voxels(const std::vector<Decision>& decisions) {
  added_.clear();
  for (std::size_t i = 0; i < voxels_.size(); ++i) {
    const int target = add_target(voxels_[i], decisions[i].action);
    if (target < 0 || lattice_.outside(target) || lattice_.occupied(target)) continue;
    if (lattice_.count() >= config_.max_voxels) continue;
    lattice_.set(target, decisions[i].material);
    added_.push_back(target);
  }
  return !added_.empty();
}

void Grower::commit() {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < voxels_.size(); ++i) {
    if (!removed_[i]) voxels_[kept++] = voxels_[i];
  }
  voxels_.resize(kept);
  voxels_.insert(voxels_.end(), added_.begin(), added_.end());
  std::sort(voxels_.begin(), voxels_.end());
}

Body Grower::body() const {
  Body body;
  body.design_size = config_.design_size;
  body.cells.reserve(voxels_.size());
  for (int index : voxels_) {
    const auto [x, y, z] = lattice_.cell(index);
    body.cells.push_back({x, y, z, lattice_.material(index)});
  }
  return body;
}

GrowthResult Grower::grow(const Genome& genome, bool trace) {
  reset();
  GrowthResult result;
  if (trace) result.sizes.reserve(config_.steps);
  for (int n = 0; n < config_.steps; ++n) {
    if (step(genome, n)) result.settled_at = n + 1;
    if (trace) result.sizes.push_back(lattice_.count());
    if (split_) {
      result.split_at = n + 1;
      break;
    }
  }
  result.body = body();
  return result;
}

GrowthResult grow(const Genome& genome, const DevelopConfig& config) {
  Grower grower(config);
  return grower.grow(genome);
}

}  // namespace evovox::develop
