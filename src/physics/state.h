// The mutable state of one simulation: flat per-voxel and per-link arrays, sized once.
#pragma once
#include <cstdint>
#include <vector>

#include "model.h"
#include "vec.h"

namespace evovox::physics {

struct Divergence {
  bool diverged = false;
  long step = 0;
  double t = 0.0;
  char reason[160] = {};
};

struct State {
  double t = 0.0;  // accumulated in double (MODEL.md 1)
  long step = 0;

  // Per voxel.
  std::vector<Vec3> position, lin_mom, ang_mom;
  std::vector<Quat> orientation;
  std::vector<double> phase_cos, phase_sin;  // of each voxel's actuation phase (set_phase)
  std::vector<double> temperature, rest_size;
  std::vector<Vec3> force, moment;           // world-frame sums of the current step
  std::vector<Flag> stuck, in_contact;    // floor friction state
  std::vector<Vec3> friction;                // kinetic friction force of the current step

  // Per link.
  std::vector<Flag> small_angle, damping_valid;
  std::vector<Vec3> prev_u, prev_theta1, prev_theta2;
  double max_abs_strain = 0.0;
  std::vector<double> link_work;  // SoA scratch of stage_links, one block of links at a time

  // Link forces on each voxel, one slot per face (Face order, 6 per voxel), in the voxel's
  // body frame. Each link writes its two slots; a face without a link keeps a zero slot.
  std::vector<Vec3> slot_force, slot_moment;

  // Voxel contacts: candidate pairs found by the spatial grid, and scratch space for it.
  std::vector<int32_t> pair_a, pair_b;
  std::vector<double> pair_k, pair_c;
  int n_pairs = 0;
  std::vector<Vec3> position_at_rebuild;
  struct GridEntry {
    uint64_t cell;
    int32_t voxel;
  };
  std::vector<GridEntry> grid;  // surface voxels sorted by grid cell
  bool contacts_valid = false;
  long contact_rebuilds = 0;

  Divergence divergence;
};

// A state at the scene's initial conditions: lattice positions, at rest, every voxel stuck.
State make_state(const Model& model);

// Sets voxel i's actuation phase (radians).
void set_phase(State& state, int i, double phase);

}  // namespace evovox::physics
