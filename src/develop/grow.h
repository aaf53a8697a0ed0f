// Growth (docs/model.md §4.2–4.3): from one voxel at the centre of the design space, `steps`
// synchronous steps. In each step every voxel's network is evaluated on the state at the start of
// the step; then materials are applied; then removals in ascending cell order (skipped if the body
// would be left empty or split); then additions in ascending order of the parent (skipped if the
// target is outside the design space, occupied — also by an addition of this step — or the cap is
// reached). A new voxel takes the material its parent's output named. The readings of
// DevelopConfig (materials, removals, morphogen divisor, bias units) change these rules as
// docs/model.md §4 says.
#pragma once
#include <vector>

#include "develop/body.h"
#include "develop/config.h"
#include "develop/genome.h"
#include "develop/lattice.h"
#include "develop/network.h"

namespace evovox::develop {

struct GrowthResult {
  Body body;
  // The number of steps after which the body no longer changed (cells or materials): the body
  // after step `settled_at` (1-based) is the final body; 0 if no step changed the seed voxel.
  int settled_at = 0;
  // develop.removals = together: the step (1-based) whose removals split the body, which ends the
  // growth (the body is then invalid, docs/model.md §4.5); 0: none did.
  int split_at = 0;
  std::vector<int> sizes;  // voxels after each step, when a trace was asked for
};

// Grows bodies with one config; reuses its buffers, so one Grower per thread grows many genomes
// without allocating per step.
class Grower {
 public:
  explicit Grower(const DevelopConfig& config = {});  // validates the config (InputError)

  GrowthResult grow(const Genome& genome, bool trace = false);

  // Step-level access, for tests and tools.
  void reset();  // the seed: one fat voxel at the centre cell (its step-0 output re-materials it)
  void reset(const std::vector<develop::RobotCell>& cells);
  bool step(const Genome& genome, int n);  // step n (0-based); true if the body changed
  // Applies decisions[i] to voxels()[i]; true if the body changed.
  bool apply(const std::vector<Decision>& decisions);
  // Whether the last apply() split the body (removals = together only).
  bool split() const { return split_; }
  NetworkInputs inputs(int index, int n) const;  // inputs of the voxel at lattice index in step n

  const DevelopConfig& config() const { return config_; }
  const Lattice& lattice() const { return lattice_; }
  const std::vector<int>& voxels() const { return voxels_; }  // occupied indices, ascending
  Body body() const;

 private:
  int add_target(int index, Action action) const;  // lattice index an addition aims at
  bool apply_materials(const std::vector<Decision>& decisions);
  bool remove_one_by_one(const std::vector<Decision>& decisions);
  bool remove_together(const std::vector<Decision>& decisions);
  bool add_voxels(const std::vector<Decision>& decisions);
  void commit();  // voxels_ from removed_ and added_

  DevelopConfig config_;
  Lattice lattice_;
  std::vector<double> position_;  // position input of each coordinate 0..design_size-1
  std::vector<int> voxels_;
  std::vector<Decision> decisions_;
  std::vector<char> removed_;
  std::vector<int> added_;
  bool seed_material_pending_ = false;  // materials = when-added: the seed's first output sets it
  bool split_ = false;
};

// Convenience: one growth with a fresh Grower.
GrowthResult grow(const Genome& genome, const DevelopConfig& config = {});

}  // namespace evovox::develop
