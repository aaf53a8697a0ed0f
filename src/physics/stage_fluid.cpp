// Fluid forces (docs/model.md §2.7; docs/fluid.md): buoyancy and face drag. Costs nothing when the
// fluid is off.
//
// Drag acts on every exposed face: outward normal n (rotated by q), area s^2, face-centre velocity
// v_f = v + omega x (b/2 n), normal speed w = v_f . n. Since (omega x n) . n = 0, w = v . n; and
// since the force is along n and applied at b/2 n, its torque (b/2 n) x F about the voxel centre
// is zero: rotation enters through n only. With n = q e_a (e_a a body axis), v . n = (q^-1 v)_a,
// the body-frame velocity component, so a voxel's drag is computed in its body frame, one
// component per axis, and rotated to world once.
//
// Per body axis a, u = (q^-1 v)_a, and c = the number of exposed faces that resist motion along
// it: two-sided, every exposed face on that axis (0, 1 or 2); one-sided, the + face if u > 0 and
// the - face if u < 0 (the face moving outwards). Then the drag is f_a = -k c |u| u with
// k = rho_f C_D s^2 / 2. Limit: one step of drag alone changes u by f_a dt / m, so the drag's
// damping coefficient k c |u| is capped at m / dt, which at most brings u to zero, never past it.
// The cap is lowered by the voxel's global damping coefficient c_g (stage_voxels applies
// -c_g v, the same on every axis), so that drag and global damping together never reverse u
// (Model::fluid_drag_cap = max(m/dt - c_g, 0), from compile_fluid).
#include <algorithm>
#include <cmath>

#include "stages.h"

namespace evovox::physics {
namespace {

// The drag of every voxel, in one loop across the voxels in order that GCC vectorises: no gather
// or scatter by index (a voxel without exposed faces has zero face counts and gets a zero drag).
// (ivdep: the arrays never overlap, which GCC cannot always see through restrict pointers.)
// kCurrent: the drag acts on the velocity relative to the fluid's current (compiled out when the
// fluid is at rest, so that still water costs nothing).
template <bool kTwoSided, bool kCurrent>
void face_drag(const Model& m, State& st, double k) {
  const double ux = m.settings.fluid.current[0], uy = m.settings.fluid.current[1], uz = m.settings.fluid.current[2];
  const double* __restrict qw = st.orientation.w(), * __restrict qx = st.orientation.x();
  const double* __restrict qy = st.orientation.y(), * __restrict qz = st.orientation.z();
  const Vec3Pointers<const double> p = st.lin_mom.pointers();
  const Vec3Pointers<double> out = st.force.pointers();
  const double* __restrict inv_mass = m.inv_mass.data();
  const double* __restrict px = m.fluid_faces_pos[0].data(), * __restrict nx = m.fluid_faces_neg[0].data();
  const double* __restrict py = m.fluid_faces_pos[1].data(), * __restrict ny = m.fluid_faces_neg[1].data();
  const double* __restrict pz = m.fluid_faces_pos[2].data(), * __restrict nz = m.fluid_faces_neg[2].data();
  const double* __restrict cap = m.fluid_drag_cap.data();
  // f_a = -min(k c |u_a|, cap) u_a, c the resisting faces on axis a.
  const auto axis = [k](double u, double pos, double neg, double limit) {
    const double c = kTwoSided ? pos + neg : (u > 0 ? pos : neg);
    return -std::min(k * c * std::abs(u), limit) * u;
  };
#pragma GCC ivdep
  for (int i = 0; i < m.n_voxels; ++i) {
    const double w = qw[i], x = qx[i], y = qy[i], z = qz[i];
    const double im = inv_mass[i];
    double vx = im * p.x[i], vy = im * p.y[i], vz = im * p.z[i];
    if constexpr (kCurrent) vx -= ux, vy -= uy, vz -= uz;
    // Rotation matrix of q (body -> world); the body-frame velocity is R^T v.
    const double x2 = x + x, y2 = y + y, z2 = z + z;
    const double xx = x * x2, yy = y * y2, zz = z * z2, xy = x * y2, xz = x * z2, yz = y * z2;
    const double wx = w * x2, wy = w * y2, wz = w * z2;
    const double r00 = 1 - yy - zz, r01 = xy - wz, r02 = xz + wy;
    const double r10 = xy + wz, r11 = 1 - xx - zz, r12 = yz - wx;
    const double r20 = xz - wy, r21 = yz + wx, r22 = 1 - xx - yy;
    const double ux = r00 * vx + r10 * vy + r20 * vz;
    const double uy = r01 * vx + r11 * vy + r21 * vz;
    const double uz = r02 * vx + r12 * vy + r22 * vz;
    const double fx = axis(ux, px[i], nx[i], cap[i]);
    const double fy = axis(uy, py[i], ny[i], cap[i]);
    const double fz = axis(uz, pz[i], nz[i], cap[i]);
    const double wfx = r00 * fx + r01 * fy + r02 * fz;  // the world-frame force
    const double wfy = r10 * fx + r11 * fy + r12 * fz;
    const double wfz = r20 * fx + r21 * fy + r22 * fz;
    out.x[i] += wfx, out.y[i] += wfy, out.z[i] += wfz;
  }
}

// Buoyancy's x and y components on a sloped floor, -rho_f V g_xy (`scale` = -rho_f).
void tilted_buoyancy(const Model& m, State& st, double scale) {
  const double lx = scale * m.gravity.x, ly = scale * m.gravity.y;
  const double* __restrict b = st.rest_size.data();
  double* __restrict fx = st.force.x(), * __restrict fy = st.force.y();
  for (int i = 0; i < m.n_voxels; ++i) {
    const double volume = b[i] * b[i] * b[i];
    fx[i] += lx * volume, fy[i] += ly * volume;
  }
}

}  // namespace

void stage_fluid(const Model& m, State& st) {
  const Fluid& fluid = m.settings.fluid;
  if (!fluid.enabled) return;

  // Buoyancy: -rho_f V g (against gravity, tilted on a slope), V = b^3 the current (actuated)
  // volume; fully submerged.
  if (m.settings.gravity) {
    const double lift = -fluid.density * m.gravity.z;  // gravity.z < 0: upward
    const double* __restrict b = st.rest_size.data();
    double* __restrict fz = st.force.z();
    for (int i = 0; i < m.n_voxels; ++i) fz[i] += lift * (b[i] * b[i] * b[i]);
    if (m.gravity_tilted) tilted_buoyancy(m, st, -fluid.density);
  }

  const double k = 0.5 * fluid.density * fluid.drag_coefficient * m.s * m.s;
  if (k == 0) return;
  const bool two_sided = fluid.drag_mode == DragMode::TwoSided;
  if (!m.fluid_current) return two_sided ? face_drag<true, false>(m, st, k) : face_drag<false, false>(m, st, k);
  two_sided ? face_drag<true, true>(m, st, k) : face_drag<false, true>(m, st, k);
}

}  // namespace evovox::physics
