// The mutable state of one simulation: flat per-voxel and per-link arrays, sized once.
#pragma once
#include <cstdint>
#include <vector>

#include "columns.h"
#include "divergence.h"
#include "model.h"
#include "vec.h"
#include "vec3_columns.h"

namespace evovox::physics {

// The State's column layouts (columns.h): each enum names its columns and ends with their count.
// Per link, in Real: the history of the previous step (theta1 only where the link was large-angle;
// in small-angle mode it is 0, and stage_links reads it as that).
enum LinkHistory : int { kUx, kUy, kUz, kT1x, kT1y, kT1z, kT2x, kT2y, kT2z, kSmallAngle, kHistoryColumns };
using LinkHistoryColumns = Columns<Real, kHistoryColumns>;

// LinkEndForce, the per-end records of the link forces, is in model.h (the Model points faces at them).

// stage_links works on blocks of this many links, so its scratch stays in the L1 cache. Its
// scratch: the end voxels' data gathered in double (the offset pos - neg, both orientations, the
// mean rest size), what the kinematics pass leaves to the forces pass in Real (u, q_rel, 1/rest,
// and the row's path after the passes: stage_links' kDone, kToBatch, kToScalar), and the forces in columns (F1, M1 on the neg end, F2, M2 on
// the pos end) before they go into the LinkEndForce records. The vectors in these columns are in
// the links' permuted axes (link_frame.h), the records' in the voxels' own. docs/engine.md, "The link stage,
// laid out for SIMD".
inline constexpr int kLinkBlock = 128;
enum LinkGathered : int { kDx, kDy, kDz, kQnW, kQnX, kQnY, kQnZ, kQpW, kQpX, kQpY, kQpZ, kRest, kGatheredColumns };
enum LinkLocal : int { kLocalUx, kLocalUy, kLocalUz, kRelW, kRelX, kRelY, kRelZ, kInvRest, kScalar, kLocalColumns };
enum LinkForce : int { kF1x, kF1y, kF1z, kM1x, kM1y, kM1z, kF2x, kF2y, kF2z, kM2x, kM2y, kM2z, kForceColumns };
using LinkGatheredColumns = Columns<double, kGatheredColumns, kLinkBlock>;
using LinkLocalColumns = Columns<Real, kLocalColumns, kLinkBlock>;
using LinkForceColumns = Columns<Real, kForceColumns, kLinkBlock>;
// The large-angle pass works on a batch of up to kLinkBlock links of every axis, gathered from
// the blocks as they go and computed once the batch is full or the last block is done, so that its
// loops run on whole vectors (~5 such links a block in the paper's evaluation). Per batch row:
// the link (State::large_link), its gathered data (large_gathered, in the link's permuted axes as
// the block's), and, in Real, its history and constants (large_in), so that both loops read in
// order. What the kinematics loop leaves to the forces loop, in Real (link_large): the axial
// displacement, both end rotations, the link frame as each end voxel sees it, 1/rest, and 1
// where the link is left to the scalar path. The forces go into a LinkForceColumns of their own
// (large_force).
enum LinkLargeIn : int {
  kInUx,
  kInUy,
  kInUz,
  kInT1x,
  kInT1y,
  kInT1z,
  kInT2x,
  kInT2y,
  kInT2z,
  kInModulus,
  kInModulusSqrt,
  kInDampNeg,
  kInDampPos,
  kLargeInColumns
};
using LinkLargeInColumns = Columns<Real, kLargeInColumns, kLinkBlock>;
static_assert(kInT2z - kInUx == kT2z - kUx, "large_in starts with the history's u, theta1, theta2, in its order");
enum LinkLarge : int {
  kLargeUx,
  kLargeT1x,
  kLargeT1y,
  kLargeT1z,
  kLargeT2x,
  kLargeT2y,
  kLargeT2z,
  kLargeNegW,
  kLargeNegX,
  kLargeNegY,
  kLargeNegZ,
  kLargePosW,
  kLargePosX,
  kLargePosY,
  kLargePosZ,
  kLargeInvRest,
  kLargeScalar,
  kLargeColumns
};
using LinkLargeColumns = Columns<Real, kLargeColumns, kLinkBlock>;
static_assert(kM1x - kF1x == LinkEndForce::kMx && kF2x - kF1x == 6, "a record's fields follow the columns' order");
static_assert(kQnZ - kQnW == 3 && kQpZ - kQpW == 3, "gather_orientations fills w, x, y, z in turn");

// A voxel's position and rest size as one record: stage_links packs them, and the orientations
// (as Quat records), from the State's columns at its start, so that its gather loads each link
// end's with one vector load (block_gather.h).
struct alignas(4 * sizeof(double)) VoxelPose {
  double x, y, z, rest;
};

// stage_voxels' scratch, per voxel: the six faces' link forces summed in the body frame (pass 1),
// and 1 where the voxel turned beyond the rotation series (pass 2, for pass 3). Its rows are
// rounded up to a multiple of 4: pass 1 writes four voxels at a time.
enum VoxelWork : int { kSumFx, kSumFy, kSumFz, kSumMx, kSumMy, kSumMz, kBigTurn, kVoxelWorkColumns };
using VoxelWorkColumns = Columns<double, kVoxelWorkColumns>;

struct State {
  double t = 0.0;  // accumulated in double (docs/model.md §1)
  long step = 0;

  // Per voxel.
  Vec3Columns position, lin_mom, ang_mom;    // SoA, see vec3_columns.h
  QuatColumns orientation;                   // SoA, as the vectors above
  std::vector<double> phase_cos, phase_sin;  // of each voxel's actuation phase (set_phase)
  std::vector<double> temperature, rest_size;
  Vec3Columns force, moment;  // fluid and contact forces of the current step (world)
  std::vector<double> stuck;  // floor friction state, 0 or 1 (static friction holds): a double,
                              // so that the voxel pass keeps one lane width (docs/engine.md)

  // Per link, SoA (the layouts above). The history of the previous step, which stage_links
  // updates in place: a link's row is rewritten only once the path that computes it has read it.
  LinkHistoryColumns history;
  bool history_valid = false;                // false until the first step: no previous step to difference against
  std::vector<LinkEndForce> link_end_force;  // this step's beam forces, two per link; then one
                                             // zero record that faces without a link point at
  std::vector<Real> link_strain;             // |axial strain| of this step

  // The stages' scratch (the layouts above).
  LinkGatheredColumns link_gathered;
  LinkLocalColumns link_local;
  LinkForceColumns link_block_force;
  std::vector<int32_t> large_link;  // the large-angle batch (kLinkBlock rows): its links
  int n_large = 0;                  // and how many it holds
  LinkGatheredColumns large_gathered;
  LinkLargeInColumns large_in;
  LinkLargeColumns link_large;
  LinkForceColumns large_force;
  std::vector<VoxelPose> link_pose;    // per voxel
  std::vector<Quat> link_orientation;  // per voxel: the orientations as records, for the gather
  VoxelWorkColumns voxel_work;

  // Voxel contacts: candidate pairs found by the spatial grid, and scratch space for it.
  std::vector<int32_t> pair_a, pair_b;
  std::vector<double> pair_k, pair_c;
  int n_pairs = 0;
  Vec3Columns position_at_rebuild;  // of surface voxels at the last search; NaN for the others
  struct GridEntry {
    uint64_t cell;
    int32_t voxel;
  };
  std::vector<GridEntry> grid;  // the sort's scratch: surface voxels by grid cell
  // The sorted grid as columns, which the search scans in order: cell key, voxel, position; and
  // one scan's entries that pass its distance test.
  std::vector<uint64_t> grid_cell;
  std::vector<int32_t> grid_voxel, grid_hits;
  Vec3Columns grid_position;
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
// The largest |axial strain| of the links in the last step (NaN if one is NaN), and the link that
// has it (-1 if no strain is above 0).
double largest_link_strain(const State& state);
int largest_strain_link(const State& state);

// Sets voxel i's actuation phase (radians); or a phase in [0, pi] by its cosine (no trigonometry).
void set_phase(State& state, int i, double phase);
void set_phase_from_cos(State& state, int i, double cos_phase);

}  // namespace evovox::physics
