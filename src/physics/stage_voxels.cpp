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
      return report_divergence(st, "voxel %d has a non-finite position or momentum", i);
    if (v2 > max_speed2)
      return report_divergence(st, "voxel %d speed %g m/s exceeds the limit %g m/s", i, std::sqrt(v2),
                               m.settings.max_speed);
  }
}

}  // namespace

void stage_clear_forces(const Model&, State& st) {
  st.force.fill(Vec3{});  // plain fills, which become memsets
  st.moment.fill(Vec3{});
}

namespace {

// Pass 1: the link forces through each voxel's six faces, summed in the body frame into SoA
// columns (+ faces, even, see this voxel as the neg end: F1, M1). Index loads; not vectorised
// (a version with gathers, one row column per face, ran slower here).
void sum_link_forces(const Model& m, State& st) {
  const LinkColumns& lf = st.link_force;
  const Real *__restrict f1x = lf[kF1x], *__restrict f1y = lf[kF1y], *__restrict f1z = lf[kF1z];
  const Real *__restrict m1x = lf[kM1x], *__restrict m1y = lf[kM1y], *__restrict m1z = lf[kM1z];
  const Real *__restrict f2x = lf[kF2x], *__restrict f2y = lf[kF2y], *__restrict f2z = lf[kF2z];
  const Real *__restrict m2x = lf[kM2x], *__restrict m2y = lf[kM2y], *__restrict m2z = lf[kM2z];
  double* __restrict out[6];
  for (int c = 0; c < 6; ++c) out[c] = st.voxel_work.data() + static_cast<std::size_t>(c) * m.n_voxels;
  const int32_t* __restrict rows = m.face_row.data();
  for (int i = 0; i < m.n_voxels; ++i) {
    const int32_t* row = rows + 6 * i;
    // In double: six floats then sum exactly (unless their sizes differ by over 2^29), so that a
    // link's equal and opposite forces still cancel across the body (summed in float, the centre
    // of mass of a free bar drifts ~1e-9 m in 1 s; docs/engine.md, "Precision").
    double fx = 0, fy = 0, fz = 0, mx = 0, my = 0, mz = 0;
    for (int face = 0; face < 6; face += 2) {
      const int a = row[face], b = row[face + 1];
      fx += f1x[a], fy += f1y[a], fz += f1z[a], mx += m1x[a], my += m1y[a], mz += m1z[a];
      fx += f2x[b], fy += f2y[b], fz += f2z[b], mx += m2x[b], my += m2y[b], mz += m2z[b];
    }
    out[0][i] = fx, out[1][i] = fy, out[2][i] = fz, out[3][i] = mx, out[4][i] = my, out[5][i] = mz;
  }
}

}  // namespace

void stage_voxels(const Model& m, State& st) {
  sum_link_forces(m, st);
  const double dt = m.dt, max_speed2 = m.settings.max_speed * m.settings.max_speed;
  const double g = m.settings.gravity ? m.settings.gravity_acc : 0.0;
  const double floor_on = m.settings.floor ? 1.0 : 0.0;
  const int n = m.n_voxels;
  // Raw column pointers and component-wise stores: no aliasing reloads; the State's vectors are
  // SoA (vec3_columns.h), so the loop loads and stores whole lanes.
  double *__restrict pos_x = st.position.x(), *__restrict pos_y = st.position.y(), *__restrict pos_z = st.position.z();
  double *__restrict mom_x = st.lin_mom.x(), *__restrict mom_y = st.lin_mom.y(), *__restrict mom_z = st.lin_mom.z();
  double *__restrict ang_x = st.ang_mom.x(), *__restrict ang_y = st.ang_mom.y(), *__restrict ang_z = st.ang_mom.z();
  double* __restrict ori = &st.orientation.data()->w;
  Flag* __restrict stuck = st.stuck.data();
  const double *__restrict acc_fx = st.force.x(), *__restrict acc_fy = st.force.y(), *__restrict acc_fz = st.force.z();
  const double *__restrict acc_mx = st.moment.x(), *__restrict acc_my = st.moment.y(),
               *__restrict acc_mz = st.moment.z();
  const double *__restrict ext_fx = m.ext_force.x(), *__restrict ext_fy = m.ext_force.y(),
               *__restrict ext_fz = m.ext_force.z();
  const double *__restrict ext_mx = m.ext_moment.x(), *__restrict ext_my = m.ext_moment.y(),
               *__restrict ext_mz = m.ext_moment.z();
  const double* __restrict rest = st.rest_size.data();
  const double* __restrict mass = m.mass.data();
  const double* __restrict inv_mass = m.inv_mass.data();
  const double* __restrict inv_inertia = m.inv_inertia.data();
  const double* __restrict damp_lin = m.global_damp_lin.data();
  const double* __restrict damp_ang = m.global_damp_ang.data();
  const double* __restrict k_floor = m.floor_stiffness.data();
  const double* __restrict c_floor = m.contact_damping.data();
  const double* __restrict mu_s = m.mu_static.data();
  const double* __restrict mu_k = m.mu_kinetic.data();
  const double* __restrict fbx = st.voxel_work.data();
  const double *__restrict fby = fbx + n, *__restrict fbz = fbx + 2 * n;
  const double *__restrict mbx = fbx + 3 * n, *__restrict mby = fbx + 4 * n, *__restrict mbz = fbx + 5 * n;
  double* __restrict big_turn = st.voxel_work.data() + 6 * n;  // 1: beyond the rotation series
  const double s = m.s;
  // Pass 2, branch-free so that it vectorises: rotate to world, loads, floor and friction,
  // semi-implicit Euler, the orientation update by the small-rotation series. (ivdep: the arrays
  // never overlap, which GCC cannot see through local restrict pointers.) The two flags say
  // whether pass 3 has anything to do; they are ORs of flag_bits (stages.h).
  uint64_t any_bad = 0;   // some voxel too fast, or a NaN or Inf anywhere
  uint64_t any_turn = 0;  // some voxel turned beyond the series
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const double qw = ori[4 * i], qx = ori[4 * i + 1], qy = ori[4 * i + 2], qz = ori[4 * i + 3];
    const Quat q{qw, qx, qy, qz};
    const Vec3 p0{mom_x[i], mom_y[i], mom_z[i]};
    const Vec3 L0{ang_x[i], ang_y[i], ang_z[i]};
    const Vec3 x0{pos_x[i], pos_y[i], pos_z[i]};
    const Vec3 fw = rotate(q, Vec3{fbx[i], fby[i], fbz[i]});
    const Vec3 mw = rotate(q, Vec3{mbx[i], mby[i], mbz[i]});
    const double dl = damp_lin[i] * inv_mass[i], da = damp_ang[i] * inv_inertia[i];
    double fx = fw.x + ext_fx[i] + acc_fx[i] - dl * p0.x;
    double fy = fw.y + ext_fy[i] + acc_fy[i] - dl * p0.y;
    double fz = fw.z + ext_fz[i] + acc_fz[i] - dl * p0.z;
    const double mx = mw.x + ext_mx[i] + acc_mx[i] - da * L0.x;
    const double my = mw.y + ext_my[i] + acc_my[i] - da * L0.y;
    const double mz = mw.z + ext_mz[i] + acc_mz[i] - da * L0.z;
    fz += mass[i] * g;

    // Floor: penalty normal force with a dashpot; Coulomb friction with a stick/slip state. The
    // conditions are 0/1 doubles: GCC vectorises those, not bools mixed with 32-bit flags.
    const double pen = 0.5 * (rest[i] - s) - x0.z;
    const double contact = pen >= 0 ? floor_on : 0.0;
    const double normal = contact * (k_floor[i] * pen);  // the spring part carries friction
    fz += contact * (normal - c_floor[i] * inv_mass[i] * p0.z);
    const double was_stuck = contact * static_cast<double>(stuck[i]);
    const double hold_limit = mu_s[i] * normal;  // >= 0: compared squared, no square root
    const double breaks = fx * fx + fy * fy > hold_limit * hold_limit ? 1.0 : 0.0;
    const double holds = was_stuck * (1.0 - breaks);
    const double ph = std::sqrt(p0.x * p0.x + p0.y * p0.y);
    const double slips = contact * (1.0 - was_stuck) * (ph > 0 ? 1.0 : 0.0);
    const double kf = slips * (-mu_k[i] * normal / (ph > 0 ? ph : 1.0));
    const double fric_x = kf * p0.x, fric_y = kf * p0.y;
    fx += fric_x, fy += fric_y;

    // Semi-implicit Euler.
    double px = p0.x + dt * fx, py = p0.y + dt * fy;
    const double pz = p0.z + dt * fz;
    const double k = dt * inv_mass[i];
    double dx = k * px, dy = k * py;
    // Friction that would reverse the horizontal motion this step sticks the voxel instead.
    const double work = fric_x * dx + fric_y * dy;
    const double ke = 0.5 * inv_mass[i] * (px * px + py * py);
    const double now_stuck = contact * std::max(holds, ke + work <= 0 ? 1.0 : 0.0);
    stuck[i] = static_cast<Flag>(now_stuck);
    const double keep = 1.0 - now_stuck;
    px *= keep, py *= keep, dx *= keep, dy *= keep;
    mom_x[i] = px, mom_y[i] = py, mom_z[i] = pz;
    const double x = x0.x + dx, y = x0.y + dy, z = x0.z + k * pz;
    pos_x[i] = x, pos_y[i] = y, pos_z[i] = z;

    const double Lx = L0.x + dt * mx, Ly = L0.y + dt * my, Lz = L0.z + dt * mz;
    ang_x[i] = Lx, ang_y[i] = Ly, ang_z[i] = Lz;
    // q <- quat(L dt / I) q by from_rotation_vector's series; a larger turn keeps q here and is
    // redone below with sin and cos.
    const double r = dt * inv_inertia[i];
    const Vec3 turn{r * Lx, r * Ly, r * Lz};
    const double a2 = dot(turn, turn);
    const bool series = a2 < kRotationSeriesLimit;
    const Quat qn = renormalized(rotation_series(turn, a2) * q);
    ori[4 * i] = series ? qn.w : qw, ori[4 * i + 1] = series ? qn.x : qx;
    ori[4 * i + 2] = series ? qn.y : qy, ori[4 * i + 3] = series ? qn.z : qz;
    const double turned = series ? 0.0 : 1.0;
    big_turn[i] = turned;
    any_turn |= flag_bits(turned);

    const double v2 = (px * px + py * py + pz * pz) * inv_mass[i] * inv_mass[i];
    const double sum = (x + y + z) + (Lx + Ly + Lz) + v2;
    const double check = v2 + (sum - sum);  // x - x is NaN for NaN and Inf
    const double bad = check <= max_speed2 ? 0.0 : 1.0;
    any_bad |= flag_bits(bad);
  }
  for (int i = 0; any_turn != 0 && i < n; ++i) {
    if (big_turn[i] != 0.0) {  // left as it was above
      const double r = dt * inv_inertia[i];
      const Vec3 L = st.ang_mom[i];
      st.orientation[i] = renormalized(from_rotation_vector(Vec3{r * L.x, r * L.y, r * L.z}) * st.orientation[i]);
    }
  }
  for (int i : m.fixed_voxels) {  // held at the initial pose
    st.position[i] = m.initial_position[i];
    st.orientation[i] = Quat{};
    st.lin_mom[i] = {};
    st.ang_mom[i] = {};
  }
  if (any_bad != 0) report_bad_voxel(m, st);
}

}  // namespace evovox::physics
