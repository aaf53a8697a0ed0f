// The mutable state of one simulation: flat per-voxel and per-link arrays, sized once.
#pragma once
#include <cstdint>
#include <vector>

#include "model.h"
#include "vec.h"
#include "vec3_columns.h"

namespace evovox::physics {

struct Divergence {
  bool diverged = false;
  long step = 0;
  double t = 0.0;
  char reason[160] = {};
};

// Columns of per-link arrays.
enum LinkHistory : int { kUx, kUy, kUz, kT1x, kT1y, kT1z, kT2x, kT2y, kT2z, kSmallAngle, kDampingValid, kHistoryColumns };
enum LinkForce : int { kF1x, kF1y, kF1z, kM1x, kM1y, kM1z, kF2x, kF2y, kF2z, kM2x, kM2y, kM2z, kForceColumns };

// Columns of Real (real.h), one row per link.
struct LinkColumns {
  std::vector<Real> data;
  int stride = 0;
  Real* operator[](int column) { return data.data() + static_cast<size_t>(column) * stride; }
  const Real* operator[](int column) const { return data.data() + static_cast<size_t>(column) * stride; }
  void resize(int columns, int rows) {
    stride = rows;
    data.assign(static_cast<size_t>(columns) * rows, 0.0);
  }
};

struct State {
  double t = 0.0;  // accumulated in double (docs/model.md §1)
  long step = 0;

  // Per voxel.
  Vec3Columns position, lin_mom, ang_mom;  // SoA, see vec3_columns.h
  std::vector<Quat> orientation;
  std::vector<double> phase_cos, phase_sin;  // of each voxel's actuation phase (set_phase)
  std::vector<double> temperature, rest_size;
  Vec3Columns force, moment;  // fluid and contact forces of the current step (world)
  std::vector<Flag> stuck;                // floor friction state (1: static friction holds)

  // Per link, SoA (one column of Real per quantity; see LinkColumns). The history of the
  // previous step is double-buffered: stage_links reads history[current] and writes the other,
  // then flips `current`, so the vector pass and the scalar pass never see each other's writes.
  LinkColumns history[2];
  int current = 0;
  LinkColumns link_force;           // this step's beam forces, in each end voxel's body frame;
                                    // one extra zero row that faces without a link point at
  std::vector<Real> link_strain;    // |axial strain| of this step
  std::vector<double> link_gathered;  // SoA scratch of stage_links, one block of links at a time:
  std::vector<Real> link_local;       // the gathered voxel data, and the link-frame kinematics
  std::vector<double> voxel_work;   // SoA scratch of stage_voxels: 7 columns x voxels

  // Voxel contacts: candidate pairs found by the spatial grid, and scratch space for it.
  std::vector<int32_t> pair_a, pair_b;
  std::vector<double> pair_k, pair_c;
  int n_pairs = 0;
  Vec3Columns position_at_rebuild;  // of surface voxels at the last search; NaN for the others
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

// Whether link l is in small-angle mode, and the beam force and moment on voxel v through its
// face f (in v's body frame; zero for a face without a link).
bool link_small_angle(const State& state, int l);
Vec3 face_force(const Model& model, const State& state, int v, int face);
Vec3 face_moment(const Model& model, const State& state, int v, int face);
// The largest |axial strain| of the links in the last step (NaN if one is NaN).
double largest_link_strain(const State& state);

// Sets voxel i's actuation phase (radians); or a phase in [0, pi] by its cosine (no trigonometry).
void set_phase(State& state, int i, double phase);
void set_phase_from_cos(State& state, int i, double cos_phase);

}  // namespace evovox::physics
