// Beam forces of every link (MODEL.md 2.2-2.3), written to the two face slots of its end voxels
// in their body frames. Links are independent, so the order does not matter.
//
// For speed, links go in blocks through three passes: gather their inputs into SoA columns;
// compute the small-angle case for the whole block in one branch-free loop the compiler
// vectorises; then store the results, or, for the few links that are (or switch to) large-angle
// or rotate more than the series allows, redo them on the scalar path. Both paths evaluate the
// same formulas (link_frame.h, beam.h).
#include <algorithm>
#include <cmath>

#include "beam.h"
#include "link_frame.h"
#include "stages.h"

namespace evovox::physics {
namespace {

// SoA columns of the link work buffer.
enum Column {
  kDx, kDy, kDz, kQnW, kQnX, kQnY, kQnZ, kQpW, kQpX, kQpY, kQpZ, kRest, kMode, kCneg, kCpos,
  kPux, kPuy, kPuz, kPt2x, kPt2y, kPt2z,
  kF1x, kF1y, kF1z, kM1x, kM1y, kM1z, kF2x, kF2y, kF2z, kM2x, kM2y, kM2z,
  kUx, kUy, kUz, kT2x, kT2y, kT2z, kScalar,
  kColumnCount
};
static_assert(kColumnCount == kLinkColumns);

// The largest squared tan(angle/2) that rotation_vector's series covers.
constexpr double kSeriesLimit = 0.01;

struct Columns {
  double* c;
  double* operator[](Column k) const { return c + k * kLinkBlock; }
};

template <int Axis>
void write_slots(State& st, int n, int p, Vec3 f1, Vec3 m1, Vec3 f2, Vec3 m2) {
  st.slot_force[6 * n + 2 * Axis] = from_link_axis(Axis, f1);
  st.slot_moment[6 * n + 2 * Axis] = from_link_axis(Axis, m1);
  st.slot_force[6 * p + 2 * Axis + 1] = from_link_axis(Axis, f2);
  st.slot_moment[6 * p + 2 * Axis + 1] = from_link_axis(Axis, m2);
}

// The full scalar path: either mode, with the switch and its damping skip.
template <int Axis>
double link_scalar(const Model& m, State& st, const BeamConstants& k, int l) {
  const int n = m.link_neg[l], p = m.link_pos[l];
  const double rest_length = 0.5 * (st.rest_size[n] + st.rest_size[p]);
  Flag small = st.small_angle[l];
  const LinkFrame f = link_frame(Axis, st.position[n], st.orientation[n], st.position[p],
                                 st.orientation[p], rest_length, small);
  const bool damp = st.damping_valid[l] && small == st.small_angle[l];
  const Vec3 du = 0.5 * (f.u - st.prev_u[l]);
  const Vec3 d1 = 0.5 * (f.theta1 - st.prev_theta1[l]), d2 = 0.5 * (f.theta2 - st.prev_theta2[l]);
  const double cn = damp ? m.bond_damp_mult[n] : 0.0, cp = damp ? m.bond_damp_mult[p] : 0.0;
  BeamForces b = beam_forces(k, m.link_modulus[l], m.link_modulus_sqrt[l], rest_length, f.u, f.theta1,
                             f.theta2, du, d1, d2, cn, cp);
  if (!small) {  // in small-angle mode the link frame is the neg voxel's frame
    b.f1 = rotate_inv(f.to_neg_frame, b.f1);
    b.m1 = rotate_inv(f.to_neg_frame, b.m1);
  }
  write_slots<Axis>(st, n, p, b.f1, b.m1, rotate_inv(f.to_pos_frame, b.f2), rotate_inv(f.to_pos_frame, b.m2));
  st.small_angle[l] = small;
  st.damping_valid[l] = 1;
  st.prev_u[l] = f.u;
  st.prev_theta1[l] = f.theta1;
  st.prev_theta2[l] = f.theta2;
  return std::abs(f.u.x / rest_length);
}

template <int Axis>
void gather(const Model& m, const State& st, Columns w, int first, int count) {
  for (int k = 0; k < count; ++k) {
    const int l = first + k, n = m.link_neg[l], p = m.link_pos[l];
    const Vec3 d = st.position[p] - st.position[n];
    const Quat qn = st.orientation[n], qp = st.orientation[p];
    w[kDx][k] = d.x, w[kDy][k] = d.y, w[kDz][k] = d.z;
    w[kQnW][k] = qn.w, w[kQnX][k] = qn.x, w[kQnY][k] = qn.y, w[kQnZ][k] = qn.z;
    w[kQpW][k] = qp.w, w[kQpX][k] = qp.x, w[kQpY][k] = qp.y, w[kQpZ][k] = qp.z;
    w[kRest][k] = 0.5 * (st.rest_size[n] + st.rest_size[p]);
    // Small-angle links that were small last step too; others take the scalar path anyway.
    w[kMode][k] = st.small_angle[l];
    const bool damp = st.damping_valid[l];
    w[kCneg][k] = damp ? m.bond_damp_mult[n] : 0.0;
    w[kCpos][k] = damp ? m.bond_damp_mult[p] : 0.0;
    const Vec3 pu = st.prev_u[l], pt = st.prev_theta2[l];
    w[kPux][k] = pu.x, w[kPuy][k] = pu.y, w[kPuz][k] = pu.z;
    w[kPt2x][k] = pt.x, w[kPt2y][k] = pt.y, w[kPt2z][k] = pt.z;
  }
}

template <int Axis>
void compute_small_angle(const double* __restrict modulus, const double* __restrict modulus_sqrt,
                         const BeamConstants& kc, Columns w, int count) {
  double* __restrict c = w.c;
  auto col = [c](Column k) { return c + k * kLinkBlock; };
#pragma GCC ivdep
  for (int k = 0; k < count; ++k) {
    const Vec3 offset{col(kDx)[k], col(kDy)[k], col(kDz)[k]};
    const Quat qn{col(kQnW)[k], col(kQnX)[k], col(kQnY)[k], col(kQnZ)[k]};
    const Quat qp{col(kQpW)[k], col(kQpX)[k], col(kQpY)[k], col(kQpZ)[k]};
    const double rest = col(kRest)[k];
    const auto [d, q_rel] = link_relative(Axis, offset, qn, qp);
    const bool was_small = col(kMode)[k] != 0.0;
    const bool small = next_link_mode(was_small, d, rest);
    // rotation_vector's series branch, written without branches.
    const double sign = q_rel.w < 0 ? -1.0 : 1.0;
    const double w_abs = sign * q_rel.w;
    const double r2 = (q_rel.x * q_rel.x + q_rel.y * q_rel.y + q_rel.z * q_rel.z) / (w_abs * w_abs);
    const double kk = sign * (2.0 / w_abs) *
                      (1.0 + r2 * (-1.0 / 3 + r2 * (1.0 / 5 + r2 * (-1.0 / 7 + r2 * (1.0 / 9)))));
    const Vec3 t2{kk * q_rel.x, kk * q_rel.y, kk * q_rel.z};
    const Vec3 t1{};
    const Vec3 u{d.x - rest, d.y, d.z};
    const Vec3 pu{col(kPux)[k], col(kPuy)[k], col(kPuz)[k]};
    const Vec3 pt2{col(kPt2x)[k], col(kPt2y)[k], col(kPt2z)[k]};
    const BeamForces b = beam_forces(kc, modulus[k], modulus_sqrt[k], rest, u, t1, t2, 0.5 * (u - pu),
                                     Vec3{}, 0.5 * (t2 - pt2), col(kCneg)[k], col(kCpos)[k]);
    const Vec3 f2 = rotate_inv(q_rel, b.f2), m2 = rotate_inv(q_rel, b.m2);
    col(kF1x)[k] = b.f1.x, col(kF1y)[k] = b.f1.y, col(kF1z)[k] = b.f1.z;
    col(kM1x)[k] = b.m1.x, col(kM1y)[k] = b.m1.y, col(kM1z)[k] = b.m1.z;
    col(kF2x)[k] = f2.x, col(kF2y)[k] = f2.y, col(kF2z)[k] = f2.z;
    col(kM2x)[k] = m2.x, col(kM2y)[k] = m2.y, col(kM2z)[k] = m2.z;
    col(kUx)[k] = u.x, col(kUy)[k] = u.y, col(kUz)[k] = u.z;
    col(kT2x)[k] = t2.x, col(kT2y)[k] = t2.y, col(kT2z)[k] = t2.z;
    // Not small-angle before and after, or beyond the series: the scalar path redoes it.
    col(kScalar)[k] = (!was_small | !small | !(r2 < kSeriesLimit)) ? 1.0 : 0.0;
  }
}

template <int Axis>
double scatter(const Model& m, State& st, const BeamConstants& k, Columns w, int first, int count) {
  double max_strain = 0;
  for (int j = 0; j < count; ++j) {
    const int l = first + j;
    if (w[kScalar][j] != 0.0) {
      max_strain = std::max(max_strain, link_scalar<Axis>(m, st, k, l));
      continue;
    }
    write_slots<Axis>(st, m.link_neg[l], m.link_pos[l], {w[kF1x][j], w[kF1y][j], w[kF1z][j]},
                      {w[kM1x][j], w[kM1y][j], w[kM1z][j]}, {w[kF2x][j], w[kF2y][j], w[kF2z][j]},
                      {w[kM2x][j], w[kM2y][j], w[kM2z][j]});
    st.damping_valid[l] = 1;
    st.prev_u[l] = {w[kUx][j], w[kUy][j], w[kUz][j]};
    st.prev_theta1[l] = {};
    st.prev_theta2[l] = {w[kT2x][j], w[kT2y][j], w[kT2z][j]};
    max_strain = std::max(max_strain, std::abs(w[kUx][j] / w[kRest][j]));
  }
  return max_strain;
}

template <int Axis>
double links_of_axis(const Model& m, State& st, const BeamConstants& k) {
  const Columns w{st.link_work.data()};
  double max_strain = 0;
  for (int first = m.axis_begin[Axis]; first < m.axis_begin[Axis + 1]; first += kLinkBlock) {
    const int count = std::min(kLinkBlock, m.axis_begin[Axis + 1] - first);
    gather<Axis>(m, st, w, first, count);
    compute_small_angle<Axis>(m.link_modulus.data() + first, m.link_modulus_sqrt.data() + first, k, w, count);
    max_strain = std::max(max_strain, scatter<Axis>(m, st, k, w, first, count));
  }
  return max_strain;
}

}  // namespace

void stage_links(const Model& m, State& st) {
  const BeamConstants k(m.s);
  st.max_abs_strain = std::max({links_of_axis<0>(m, st, k), links_of_axis<1>(m, st, k), links_of_axis<2>(m, st, k)});
  if (!(st.max_abs_strain <= m.settings.max_strain))
    report_divergence(st, "link strain %g exceeds the limit %g", st.max_abs_strain, m.settings.max_strain);
}

}  // namespace evovox::physics
