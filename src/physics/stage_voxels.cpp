// The per-voxel update (docs/model.md §2.8 step 3): the sum of the six faces' link forces (body frame,
// rotated once to world), external loads, gravity, global damping, the fluid and contact forces
// already accumulated this step, then floor contact and friction (docs/model.md §2.4, which needs every
// other force), semi-implicit Euler with the friction fix-up, fixed voxels, and the divergence
// checks. Three passes, so that the middle one, nearly all of the work, vectorises: the face sums
// (index loads) into SoA scratch; everything else branch-free across voxels; then the rare
// orientation update too large for the small-rotation series, only when there is one.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lanes.h"
#include "stages.h"

namespace evovox::physics {
namespace {

// Finds and reports the first voxel that broke a limit (only runs once a check has failed).
void report_bad_voxel(const Model& m, State& st) {
  const double max_speed2 = m.settings.max_speed * m.settings.max_speed;
  for (int i = 0; i < m.n_voxels; ++i) {
    const Vec3 p = st.lin_mom[i], x = st.position[i], L = st.ang_mom[i];
    const double v2 = dot(p, p) * m.inv_mass[i] * m.inv_mass[i];
    if (!std::isfinite(v2) || !std::isfinite(x.x + x.y + x.z + L.x + L.y + L.z))
      return report_divergence(st, DivergenceCause::NonFiniteVoxel, i, 0.0, 0.0);
    if (v2 > max_speed2) return report_divergence(st, DivergenceCause::Speed, i, std::sqrt(v2), m.settings.max_speed);
  }
}

}  // namespace

namespace {

// Pass 1: the link forces through each voxel's six faces, summed in the body frame into SoA
// columns. Each face's force and moment are one record (LinkEndForce, model.h), read as two
// vectors of four; four voxels at a time, so that a 4x4 transpose turns their sums into rows of
// the columns (voxel_work has rows for n rounded up to 4: lanes::for_groups_of_four).
void sum_link_forces(const Model& m, State& st) {
  const Real* __restrict rec = st.link_end_force.data()->v;
  const int32_t* __restrict at = m.face_at.data();
  double* const out[6] = {st.voxel_work[kSumFx], st.voxel_work[kSumFy], st.voxel_work[kSumFz],
                          st.voxel_work[kSumMx], st.voxel_work[kSumMy], st.voxel_work[kSumMz]};
  // In double: six floats then sum exactly (unless their sizes differ by over 2^29), so that a
  // link's equal and opposite forces still cancel across the body (summed in float, the centre
  // of mass of a free bar drifts ~1e-9 m in 1 s; docs/engine.md, "Precision").
  const auto face_sum = [&](int voxel, lanes::Double4& lo, lanes::Double4& hi) {
    const int32_t* face = at + 6 * voxel;
    lo = lanes::load_double4(rec + face[0]), hi = lanes::load_double4(rec + face[0] + 4);
    for (int f = 1; f < 6; ++f) lo += lanes::load_double4(rec + face[f]), hi += lanes::load_double4(rec + face[f] + 4);
  };
  lanes::for_groups_of_four(m.n_voxels, [&](int i, int a, int b, int e, int d) {
    lanes::Double4 sum[2][4];  // [fx fy fz mx], [my mz 0 0] of each of the four voxels
    face_sum(a, sum[0][0], sum[1][0]), face_sum(b, sum[0][1], sum[1][1]);
    face_sum(e, sum[0][2], sum[1][2]), face_sum(d, sum[0][3], sum[1][3]);
    lanes::transpose(sum[0]), lanes::transpose(sum[1]);
    for (int c = 0; c < 6; ++c) lanes::store(out[c] + i, sum[c / 4][c % 4]);
  });
}

// The arrays of pass 2, as restrict pointers: no aliasing reloads; the vectors are SoA
// (vec3_columns.h), so the loop loads and stores whole lanes.
// Laid out by hand: clang-format 14 spaces "* __restrict" in declarator lists and lists one initialiser a line.
// clang-format off
struct VoxelArrays {
  Vec3Pointers<double> pos, mom, ang;
  QuatPointers<double> ori;
  double* __restrict stuck;
  Vec3Pointers<double> acc_f, acc_m;  // fluid and contact forces: zeroed once read, for the next step
  Vec3Pointers<const double> ext_f, ext_m;  // loads
  const double *__restrict rest, *__restrict mass, *__restrict inv_mass, *__restrict inv_inertia;
  const double *__restrict damp_lin, *__restrict damp_ang, *__restrict k_floor, *__restrict c_floor;
  const double *__restrict mu_s, *__restrict mu_k;
  VoxelWorkColumns::View work;  // the face sums (pass 1), the big-turn flags (for pass 3)
};

VoxelArrays voxel_arrays(const Model& m, State& st) {
  return {st.position.pointers(), st.lin_mom.pointers(), st.ang_mom.pointers(), st.orientation.pointers(),
          st.stuck.data(), st.force.pointers(), st.moment.pointers(), m.ext_force.pointers(),
          m.ext_moment.pointers(), st.rest_size.data(), m.mass.data(), m.inv_mass.data(),
          m.inv_inertia.data(), m.global_damp_lin.data(), m.global_damp_ang.data(),
          m.floor_stiffness.data(), m.contact_damping.data(), m.mu_static.data(), m.mu_kinetic.data(),
          st.voxel_work.view()};
}
// clang-format on

// What pass 2 leaves to pass 3: some voxel too fast or non-finite; some voxel turned beyond the
// series.
struct VoxelFlags {
  bool bad, turn;
};

// Pass 2, branch-free so that it vectorises, in two loops that each fit the vector registers
// (one loop spilled a quarter of its instructions): translate, then rotate; the first reads the
// orientation before the second updates it. (ivdep: the arrays never overlap, which GCC cannot
// always see through restrict pointers in a struct.) The flags are ORs of flag_bits (stages.h).
//
// Translate: the face sums' force rotated to world, loads, gravity, global damping, the floor
// and friction, semi-implicit Euler with the friction fix-up. Returns whether some voxel is too
// fast or has a non-finite position or momentum. kTilted: gravity has x and y components (a
// sloped floor); a level floor compiles them out, so that it costs nothing (and adds no -0).
template <bool kTilted>
bool translate(const Model& m, State& st) {
  const VoxelArrays a = voxel_arrays(m, st);  // built here: as a by-value parameter, the loop
                                              // no longer vectorised (GCC 12)
  const double dt = m.dt, max_speed2 = m.settings.max_speed * m.settings.max_speed;
  const double g = m.gravity.z, gx = m.gravity.x, gy = m.gravity.y;
  const double floor_on = m.settings.floor ? 1.0 : 0.0;
  const int n = m.n_voxels;
  const double s = m.s;
  uint64_t any_bad = 0;
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const Quat q = a.ori[i];
    const Vec3 p0 = a.mom[i], x0 = a.pos[i];
    const Vec3 fw = rotate(q, Vec3{a.work[kSumFx][i], a.work[kSumFy][i], a.work[kSumFz][i]});
    const double dl = a.damp_lin[i] * a.inv_mass[i];
    double fx = fw.x + a.ext_f.x[i] + a.acc_f.x[i] - dl * p0.x;
    double fy = fw.y + a.ext_f.y[i] + a.acc_f.y[i] - dl * p0.y;
    double fz = fw.z + a.ext_f.z[i] + a.acc_f.z[i] - dl * p0.z;
    a.acc_f.x[i] = 0, a.acc_f.y[i] = 0, a.acc_f.z[i] = 0;
    fz += a.mass[i] * g;
    if constexpr (kTilted) fx += a.mass[i] * gx, fy += a.mass[i] * gy;

    // Floor: penalty normal force with a dashpot; Coulomb friction with a stick/slip state. The
    // conditions are 0/1 doubles: GCC vectorises those, not bools mixed with 32-bit flags.
    const double pen = 0.5 * (a.rest[i] - s) - x0.z;
    const double contact = pen >= 0 ? floor_on : 0.0;
    const double normal = contact * (a.k_floor[i] * pen);  // the spring part carries friction
    fz += contact * (normal - a.c_floor[i] * a.inv_mass[i] * p0.z);
    const double was_stuck = contact * a.stuck[i];
    const double hold_limit = a.mu_s[i] * normal;  // >= 0: compared squared, no square root
    const double breaks = fx * fx + fy * fy > hold_limit * hold_limit ? 1.0 : 0.0;
    const double holds = was_stuck * (1.0 - breaks);
    const double ph = std::sqrt(p0.x * p0.x + p0.y * p0.y);
    const double slips = contact * (1.0 - was_stuck) * (ph > 0 ? 1.0 : 0.0);
    const double kf = slips * (-a.mu_k[i] * normal / (ph > 0 ? ph : 1.0));
    const double fric_x = kf * p0.x, fric_y = kf * p0.y;
    fx += fric_x, fy += fric_y;

    // Semi-implicit Euler.
    double px = p0.x + dt * fx, py = p0.y + dt * fy;
    const double pz = p0.z + dt * fz;
    const double k = dt * a.inv_mass[i];
    double dx = k * px, dy = k * py;
    // Friction that would reverse the horizontal motion this step sticks the voxel instead.
    const double work = fric_x * dx + fric_y * dy;
    const double ke = 0.5 * a.inv_mass[i] * (px * px + py * py);
    const double now_stuck = contact * std::max(holds, ke + work <= 0 ? 1.0 : 0.0);
    a.stuck[i] = now_stuck;
    const double keep = 1.0 - now_stuck;
    px *= keep, py *= keep, dx *= keep, dy *= keep;
    a.mom.x[i] = px, a.mom.y[i] = py, a.mom.z[i] = pz;
    const double x = x0.x + dx, y = x0.y + dy, z = x0.z + k * pz;
    a.pos.x[i] = x, a.pos.y[i] = y, a.pos.z[i] = z;

    const double v2 = (px * px + py * py + pz * pz) * a.inv_mass[i] * a.inv_mass[i];
    const double sum = (x + y + z) + v2;
    const double check = v2 + (sum - sum);  // x - x is NaN for NaN and Inf
    any_bad |= flag_bits(check <= max_speed2 ? 0.0 : 1.0);
  }
  return any_bad != 0;
}

// Rotate: the face sums' moment rotated to world, loads, global damping, the angular momentum,
// and the orientation by the small-rotation series; a larger turn keeps q here and is flagged
// for pass 3 (kBigTurn). Returns whether some voxel's angular momentum is not finite.
VoxelFlags rotate_voxels(const Model& m, State& st) {
  const VoxelArrays a = voxel_arrays(m, st);
  const double dt = m.dt;
  const int n = m.n_voxels;
  uint64_t any_bad = 0, any_turn = 0;
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const Quat q = a.ori[i];
    const Vec3 L0 = a.ang[i];
    const Vec3 mw = rotate(q, Vec3{a.work[kSumMx][i], a.work[kSumMy][i], a.work[kSumMz][i]});
    const double da = a.damp_ang[i] * a.inv_inertia[i];
    const double mx = mw.x + a.ext_m.x[i] + a.acc_m.x[i] - da * L0.x;
    const double my = mw.y + a.ext_m.y[i] + a.acc_m.y[i] - da * L0.y;
    const double mz = mw.z + a.ext_m.z[i] + a.acc_m.z[i] - da * L0.z;
    a.acc_m.x[i] = 0, a.acc_m.y[i] = 0, a.acc_m.z[i] = 0;
    const double Lx = L0.x + dt * mx, Ly = L0.y + dt * my, Lz = L0.z + dt * mz;
    a.ang.x[i] = Lx, a.ang.y[i] = Ly, a.ang.z[i] = Lz;
    // q <- quat(L dt / I) q by from_rotation_vector's series.
    const double r = dt * a.inv_inertia[i];
    const Vec3 turn{r * Lx, r * Ly, r * Lz};
    const double a2 = dot(turn, turn);
    const bool series = a2 < kRotationSeriesLimit;
    const Quat qn = renormalized(rotation_series(turn, a2) * q);
    a.ori.w[i] = series ? qn.w : q.w, a.ori.x[i] = series ? qn.x : q.x;
    a.ori.y[i] = series ? qn.y : q.y, a.ori.z[i] = series ? qn.z : q.z;
    const double turned = series ? 0.0 : 1.0;
    a.work[kBigTurn][i] = turned;
    any_turn |= flag_bits(turned);
    const double sum = Lx + Ly + Lz;
    any_bad |= flag_bits(sum - sum == 0 ? 0.0 : 1.0);  // x - x is NaN for NaN and Inf
  }
  return {any_bad != 0, any_turn != 0};
}

// Pass 3: the orientation of a voxel that turned beyond the series (left as it was by pass 2),
// with sin and cos.
void redo_big_turns(const Model& m, State& st) {
  const double* big_turn = st.voxel_work[kBigTurn];
  for (int i = 0; i < m.n_voxels; ++i) {
    if (big_turn[i] != 0.0) {
      const double r = m.dt * m.inv_inertia[i];
      const Vec3 L = st.ang_mom[i];
      st.orientation[i] = renormalized(from_rotation_vector(Vec3{r * L.x, r * L.y, r * L.z}) * Quat(st.orientation[i]));
    }
  }
}

void hold_fixed_voxels(const Model& m, State& st) {  // at the initial pose
  for (int i : m.fixed_voxels) {
    st.position[i] = m.initial_position[i];
    st.orientation[i] = Quat{};
    st.lin_mom[i] = {};
    st.ang_mom[i] = {};
  }
}

}  // namespace

void stage_voxels(const Model& m, State& st) {
  sum_link_forces(m, st);
  const bool bad_translation = m.gravity_tilted ? translate<true>(m, st) : translate<false>(m, st);
  const VoxelFlags flags = rotate_voxels(m, st);
  if (flags.turn) redo_big_turns(m, st);
  hold_fixed_voxels(m, st);
  if (bad_translation || flags.bad) report_bad_voxel(m, st);
}

}  // namespace evovox::physics
