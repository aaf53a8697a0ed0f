// The compiled, immutable description of one scene: voxels, links, surfaces, constants.
// Built once by compile_model() and shared read-only by every simulation of that body.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "real.h"
#include "scene.h"
#include "vec.h"
#include "vec3_columns.h"

namespace evovox::physics {

// Face directions of a voxel, in the order of its six link slots.
enum Face : int { PosX = 0, NegX = 1, PosY = 2, NegY = 3, PosZ = 4, NegZ = 5 };
inline constexpr int kNoLink = -1;

// This step's beam force and moment on one end voxel of a link, in that voxel's body frame: a
// record per link end (AoS), so that stage_voxels reads each face's six numbers with one vector
// load. The neg end's record (F1, M1) is row 2l, the pos end's (F2, M2) row 2l + 1 (neg_end,
// pos_end); the model's face_at points each face at its record.
struct alignas(8 * sizeof(Real)) LinkEndForce {
  enum Field : int { kFx, kFy, kFz, kMx, kMy, kMz, kPad0, kPad1, kFields };
  Real v[kFields];  // the pads make a float record one 256-bit vector; nothing reads them
};
static_assert(sizeof(LinkEndForce) == LinkEndForce::kFields * sizeof(Real), "records are packed vectors");

// The rows of a link's two end records in State::link_end_force (Model::face_at points at them).
inline int neg_end(int link) { return 2 * link; }
inline int pos_end(int link) { return 2 * link + 1; }

struct Model {
  Settings settings;
  // World-frame gravitational acceleration (m/s^2): settings.gravity_acc along z, tilted by the
  // floor slope; zero without gravity (gravity_vector).
  Vec3 gravity;
  bool gravity_tilted = false;  // gravity has an x or y component (a sloped floor)
  bool fluid_current = false;   // the fluid moves (Fluid::current is not zero)
  double s = 0.01;              // voxel edge (m)
  double dt = 0.0;              // the fixed time step (s)
  int n_voxels = 0;

  // Per voxel (index order = ascending global lattice index).
  std::vector<std::array<int, 3>> cell;
  std::vector<int> lattice_index;  // x + X*y + X*Y*z
  std::vector<int> material;
  std::vector<int> body;  // connected component, numbered by lowest lattice index
  int n_bodies = 0;
  std::vector<int> body_label;  // per body: its lowest lattice index (its name in outputs)
  std::vector<double> mass, inv_mass, inertia, inv_inertia, youngs, cte, mu_static, mu_kinetic;
  std::vector<double> amplitude;  // actuation amplitude (degC)
  std::vector<double> phase;      // initial actuation phase (rad); a task may change it in the State
  std::vector<uint8_t> fixed;
  std::vector<int32_t> fixed_voxels;  // the voxels with fixed[i]
  std::vector<Vec3> initial_position, initial_velocity;
  Vec3Columns ext_force, ext_moment;  // SoA, read across voxels each step
  // zeta_g * 2 sqrt(m E s), plus the medium's viscous drag (fluid_model.cpp)
  std::vector<double> global_damp_lin;
  std::vector<double> global_damp_ang;  // zeta_g * 2 sqrt(I E s^3), plus the viscous drag
  std::vector<double> floor_stiffness;  // 2 E s
  std::vector<double> contact_damping;  // zeta_c * 2 sqrt(m E s)
  std::vector<int32_t> voxel_link;      // 6 per voxel (Face order), link index or kNoLink
  // Per face, where its record starts in State::link_end_force seen as one flat array of Real (its
  // row times LinkEndForce::kFields; the zero record for kNoLink): an index that needs no scaling
  // beyond an address's own, so the voxel stage's face sum loads with one instruction. int32 holds
  // it: the lattice's 2^24 cells have under 2^26 links, 2^30 numbers in records.
  std::vector<int32_t> face_at;

  // Links, grouped by axis: [axis_begin[a], axis_begin[a+1]) have axis a (0 x, 1 y, 2 z).
  std::array<int, 4> axis_begin = {0, 0, 0, 0};
  std::vector<int32_t> link_neg, link_pos;  // neg: lower lattice coordinate along the axis
  // 4 link_neg, 4 link_pos: where the end voxels' records start in a per-voxel array of 4-double
  // records (orientations, the link stage's poses) seen as doubles, so that the gather's loads
  // take the index as it is (an address scales by 8 at most).
  std::vector<int32_t> link_neg_at, link_pos_at;
  // Per-link constants of the link stage, in its precision (real.h).
  std::vector<Real> link_modulus;                  // E_L, springs in series (link_modulus_of)
  std::vector<Real> link_modulus_sqrt;             // sqrt(E_L), for the bond dashpots
  std::vector<Real> link_damp_neg, link_damp_pos;  // 2 zeta_int sqrt(m) / dt of each end voxel
  int n_links() const { return static_cast<int>(link_neg.size()); }

  // Surfaces: voxels with a free face, and the free faces themselves (for fluid drag).
  std::vector<uint8_t> is_surface;
  std::vector<int32_t> surface_voxels;
  std::vector<int32_t> exposed_face_voxel;
  std::vector<uint8_t> exposed_face_dir;  // Face

  // Voxel contacts: voxels of one body fewer than 6 link hops apart never collide, and are at most
  // 5 lattice steps apart. For each surface voxel, the sorted surface voxels of its body within 5
  // steps that are 6 or more hops away (CSR; most lists are empty). Filled only when collisions
  // are enabled.
  std::vector<int32_t> hop_exception_begin, hop_exceptions;
  double max_rest_size = 0.0;  // largest rest size any voxel can reach under its actuation

  // Fluid (docs/model.md §2.7; filled by compile_fluid in fluid_model.cpp). Per voxel, the number
  // (0 or 1) of exposed faces on the + and the - side of each body axis ([axis][i], SoA; all 0 for
  // an interior voxel), and the cap on its drag's damping coefficient per axis,
  // max(m/dt - global_damp_lin, 0) in N s/m.
  std::array<std::vector<double>, 3> fluid_faces_pos, fluid_faces_neg;
  std::vector<double> fluid_drag_cap;
};

// The axis of link l (0 x, 1 y, 2 z), from the Model's grouping.
inline int link_axis(const Model& m, int l) { return l >= m.axis_begin[2] ? 2 : l >= m.axis_begin[1] ? 1 : 0; }

// Voxels of one body at most this many link hops apart never collide (docs/model.md §2.5: fewer
// than 6).
inline constexpr int kNearHops = 5;

// E_L of a link between voxels of moduli e1 and e2: the two half-voxels as springs in series.
inline double link_modulus_of(double e1, double e2) { return 2.0 * e1 * e2 / (e1 + e2); }
// The same for link l of a model, in double.
inline double link_modulus_of(const Model& m, int l) {
  return link_modulus_of(m.youngs[m.link_neg[l]], m.youngs[m.link_pos[l]]);
}

// Validates the scene and compiles it. Throws InputError naming `source` (the file) and what is
// wrong.
Model compile_model(const SceneDef& scene, const std::string& source = "scene");

// Gravity in the floor's frame: gravity_acc along z, tilted by floor_slope towards the downhill
// azimuth floor_slope_direction + 180 degrees; zero when gravity is off.
Vec3 gravity_vector(const Settings& settings);

// The recommended step 1/(2 pi omega_max) before DtFrac (docs/model.md §2.8).
double recommended_dt(const Model& model);

}  // namespace evovox::physics
