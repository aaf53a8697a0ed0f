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

#include "block_gather.h"
#include "stages.h"

namespace evovox::physics {
namespace {

// Gathers the orientations and velocities of fluid voxels [first, first + count) into the block
// scratch (FluidWork, state.h; kFluidBlock voxels per block, which stay in the L1 cache).
// The view goes by value, as in stage_links' gather, so that the loop vectorises.
void gather_fluid_block(const Model& m, const State& st, FluidWorkColumns::View block, int first, int count) {
  const int32_t* __restrict voxel = m.fluid_voxel.data() + first;
  gather_orientations(st.orientation.data(), voxel, count, block, kFluidQw);
  const Vec3Pointers<const double> p = st.lin_mom.pointers();
  const double* __restrict inv_mass = m.inv_mass.data();
  for (int b = 0; b < count; ++b) {
    const int i = voxel[b];
    const double im = inv_mass[i];
    block[kFluidVx][b] = im * p.x[i], block[kFluidVy][b] = im * p.y[i], block[kFluidVz][b] = im * p.z[i];
  }
}

// One block of fluid voxels [first, first + count): gather (q, v) into columns, compute the
// body-frame drag in a loop the compiler vectorises, scatter the world-frame forces.
template <bool kTwoSided>
void drag_block(const Model& m, State& st, double k, int first, int count) {
  const FluidWorkColumns::View block = st.fluid_work.view();
  gather_fluid_block(m, st, block, first, count);
  const double *__restrict qw = block[kFluidQw], *__restrict qx = block[kFluidQx];
  const double *__restrict qy = block[kFluidQy], *__restrict qz = block[kFluidQz];
  double *__restrict vx = block[kFluidVx], *__restrict vy = block[kFluidVy], *__restrict vz = block[kFluidVz];

  const double* __restrict px = m.fluid_faces_pos[0].data() + first;
  const double* __restrict py = m.fluid_faces_pos[1].data() + first;
  const double* __restrict pz = m.fluid_faces_pos[2].data() + first;
  const double* __restrict nx = m.fluid_faces_neg[0].data() + first;
  const double* __restrict ny = m.fluid_faces_neg[1].data() + first;
  const double* __restrict nz = m.fluid_faces_neg[2].data() + first;
  const double* __restrict cap = m.fluid_drag_cap.data() + first;
  // f_a = -min(k c |u_a|, cap) u_a, c the resisting faces on axis a.
  const auto axis = [k](double u, double pos, double neg, double limit) {
    const double c = kTwoSided ? pos + neg : (u > 0 ? pos : neg);
    return -std::min(k * c * std::abs(u), limit) * u;
  };
  for (int b = 0; b < count; ++b) {
    const double w = qw[b], x = qx[b], y = qy[b], z = qz[b];
    // Rotation matrix of q (body -> world); the body-frame velocity is R^T v.
    const double x2 = x + x, y2 = y + y, z2 = z + z;
    const double xx = x * x2, yy = y * y2, zz = z * z2, xy = x * y2, xz = x * z2, yz = y * z2;
    const double wx = w * x2, wy = w * y2, wz = w * z2;
    const double r00 = 1 - yy - zz, r01 = xy - wz, r02 = xz + wy;
    const double r10 = xy + wz, r11 = 1 - xx - zz, r12 = yz - wx;
    const double r20 = xz - wy, r21 = yz + wx, r22 = 1 - xx - yy;
    const double ux = r00 * vx[b] + r10 * vy[b] + r20 * vz[b];
    const double uy = r01 * vx[b] + r11 * vy[b] + r21 * vz[b];
    const double uz = r02 * vx[b] + r12 * vy[b] + r22 * vz[b];
    const double fx = axis(ux, px[b], nx[b], cap[b]);
    const double fy = axis(uy, py[b], ny[b], cap[b]);
    const double fz = axis(uz, pz[b], nz[b], cap[b]);
    vx[b] = r00 * fx + r01 * fy + r02 * fz;  // the columns now hold the world-frame force
    vy[b] = r10 * fx + r11 * fy + r12 * fz;
    vz[b] = r20 * fx + r21 * fy + r22 * fz;
  }

  const int32_t* __restrict voxel = m.fluid_voxel.data() + first;
  double *__restrict fx = st.force.x(), *__restrict fy = st.force.y(), *__restrict fz = st.force.z();
  for (int b = 0; b < count; ++b) {
    const int i = voxel[b];
    fx[i] += vx[b], fy[i] += vy[b], fz[i] += vz[b];
  }
}

template <bool kTwoSided>
void face_drag(const Model& m, State& st, double k) {
  const int n = static_cast<int>(m.fluid_voxel.size());
  for (int first = 0; first < n; first += kFluidBlock)
    drag_block<kTwoSided>(m, st, k, first, std::min(kFluidBlock, n - first));
}

}  // namespace

void stage_fluid(const Model& m, State& st) {
  const Fluid& fluid = m.settings.fluid;
  if (!fluid.enabled) return;

  // Buoyancy: rho_f V g upward, V = b^3 the current (actuated) volume; fully submerged.
  if (m.settings.gravity) {
    const double lift = -fluid.density * m.settings.gravity_acc;  // gravity_acc < 0: upward
    const double* __restrict b = st.rest_size.data();
    double* __restrict fz = st.force.z();
    for (int i = 0; i < m.n_voxels; ++i) fz[i] += lift * (b[i] * b[i] * b[i]);
  }

  const double k = 0.5 * fluid.density * fluid.drag_coefficient * m.s * m.s;
  if (k == 0) return;
  if (fluid.drag_mode == DragMode::TwoSided)
    face_drag<true>(m, st, k);
  else
    face_drag<false>(m, st, k);
}

}  // namespace evovox::physics
