// Beam forces of every link (docs/model.md §2.2-2.3), in each end voxel's body frame, into the SoA
// link_force columns that stage_voxels gathers. Links are independent: order is irrelevant.
//
// For speed, links go in blocks: the voxel data of a block is gathered into SoA columns; two
// branch-free loops, which the compiler vectorises, compute the small-angle case for the whole
// block (kinematics, then forces) straight into the output and history columns; then the few
// links that are (or switch to) large-angle, or rotate more than the series allows, are redone
// on the scalar path, only in blocks that have one. Both paths evaluate the same formulas
// (link_frame.h, beam.h); neither divides more than it must (a SIMD division costs ~8 cycles).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "beam.h"
#include "link_frame.h"
#include "stages.h"

namespace evovox::physics {
namespace {

// Columns of the block scratch. Gathered (double): the end voxels' data. Local (Real): what pass 1
// leaves to pass 2, the link-frame kinematics, and the flag for the scalar path.
enum Gathered { kDx, kDy, kDz, kQnW, kQnX, kQnY, kQnZ, kQpW, kQpX, kQpY, kQpZ, kRest, kGatheredColumns };
enum Local { kLocalUx, kLocalUy, kLocalUz, kRelW, kRelX, kRelY, kRelZ, kInvRest, kScalar, kLocalColumns };
static_assert(kGatheredColumns == kLinkGatheredColumns && kLocalColumns == kLinkLocalColumns);

// The largest squared tan(angle/2) that rotation_vector's series covers.
constexpr Real kSeriesLimit = 0.01;

template <int Axis>
void store_forces(LinkColumns& out, int l, const BeamForces& b, QuatR to_neg, QuatR to_pos, bool rotate_neg) {
  const Vec3R f1 = from_link_axis(Axis, rotate_neg ? rotate_inv(to_neg, b.f1) : b.f1);
  const Vec3R m1 = from_link_axis(Axis, rotate_neg ? rotate_inv(to_neg, b.m1) : b.m1);
  const Vec3R f2 = from_link_axis(Axis, rotate_inv(to_pos, b.f2));
  const Vec3R m2 = from_link_axis(Axis, rotate_inv(to_pos, b.m2));
  const Vec3R v[4] = {f1, m1, f2, m2};
  for (int k = 0; k < 4; ++k) {
    out[kF1x + 3 * k][l] = v[k].x;
    out[kF1x + 3 * k + 1][l] = v[k].y;
    out[kF1x + 3 * k + 2][l] = v[k].z;
  }
}

Vec3R load3(const LinkColumns& c, int column, int l) { return {c[column][l], c[column + 1][l], c[column + 2][l]}; }
void store3(LinkColumns& c, int column, int l, Vec3R v) {
  c[column][l] = v.x;
  c[column + 1][l] = v.y;
  c[column + 2][l] = v.z;
}

// The full scalar path: either mode, with the switch and its damping skip.
// Returns the link's |axial strain|, also kept in link_strain.
template <int Axis>
Real link_scalar(const Model& m, State& st, const BeamConstants& k, int l) {
  const LinkColumns& prev = st.history[st.current];
  LinkColumns& next = st.history[1 - st.current];
  const int n = m.link_neg[l], p = m.link_pos[l];
  const double rest_length = 0.5 * (st.rest_size[n] + st.rest_size[p]);
  const Flag was_small = prev[kSmallAngle][l] != 0;
  Flag small = was_small;
  // The kinematics in double, the beam in Real, as on the vectorised path.
  const LinkFrame<double> fd = link_frame(Axis, Vec3(st.position[p]) - Vec3(st.position[n]), st.orientation[n],
                                          st.orientation[p], rest_length, small);
  const Vec3R u = cast<Real>(fd.u), t1 = cast<Real>(fd.theta1), t2 = cast<Real>(fd.theta2);
  const bool damp = prev[kDampingValid][l] != 0 && small == was_small;
  const Vec3R du = Real(0.5) * (u - load3(prev, kUx, l));
  const Vec3R d1 = Real(0.5) * (t1 - load3(prev, kT1x, l)), d2 = Real(0.5) * (t2 - load3(prev, kT2x, l));
  const Real cn = damp ? m.link_damp_neg[l] : Real(0), cp = damp ? m.link_damp_pos[l] : Real(0);
  const Real inv_rest = static_cast<Real>(1.0 / rest_length);
  const BeamForces b = beam_forces(k, m.link_modulus[l], m.link_modulus_sqrt[l], inv_rest, u, t1, t2, du, d1, d2, cn, cp);
  store_forces<Axis>(st.link_force, l, b, cast<Real>(fd.to_neg_frame), cast<Real>(fd.to_pos_frame), !small);
  store3(next, kUx, l, u);
  store3(next, kT1x, l, t1);
  store3(next, kT2x, l, t2);
  next[kSmallAngle][l] = static_cast<Real>(small);
  next[kDampingValid][l] = 1;
  return st.link_strain[l] = std::abs(u.x * inv_rest);
}

// Four doubles as one value: GCC lowers these to whatever vector instructions the target has.
using Double4 = double __attribute__((vector_size(32)));
Double4 load4(const double* p) {
  Double4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
void store4(double* p, Double4 v) { std::memcpy(p, &v, sizeof v); }

// The orientations of the voxels idx[k..k+3] into the w, x, y, z columns at k: four whole
// quaternion loads and a 4x4 transpose, where index loads would take one instruction or two
// per number.
void gather_quats(const Quat* __restrict q, const int32_t* __restrict idx, double* __restrict c, int column, int k) {
  const Double4 a = load4(&q[idx[k]].w), b = load4(&q[idx[k + 1]].w);
  const Double4 e = load4(&q[idx[k + 2]].w), d = load4(&q[idx[k + 3]].w);
  const Double4 ab_wy = __builtin_shufflevector(a, b, 0, 4, 2, 6), ab_xz = __builtin_shufflevector(a, b, 1, 5, 3, 7);
  const Double4 ed_wy = __builtin_shufflevector(e, d, 0, 4, 2, 6), ed_xz = __builtin_shufflevector(e, d, 1, 5, 3, 7);
  store4(c + column * kLinkBlock + k, __builtin_shufflevector(ab_wy, ed_wy, 0, 1, 4, 5));
  store4(c + (column + 1) * kLinkBlock + k, __builtin_shufflevector(ab_xz, ed_xz, 0, 1, 4, 5));
  store4(c + (column + 2) * kLinkBlock + k, __builtin_shufflevector(ab_wy, ed_wy, 2, 3, 6, 7));
  store4(c + (column + 3) * kLinkBlock + k, __builtin_shufflevector(ab_xz, ed_xz, 2, 3, 6, 7));
}

template <int Axis>
void gather(const Model& m, const State& st, double* __restrict c, int first, int count) {
  // Raw pointers: the column stores cannot alias them, so nothing is reloaded per link.
  const int32_t* __restrict neg = m.link_neg.data() + first;
  const int32_t* __restrict pos = m.link_pos.data() + first;
  const double *__restrict x = st.position.x(), *__restrict y = st.position.y(), *__restrict z = st.position.z();
  const Quat* __restrict q = st.orientation.data();
  const double* __restrict rest = st.rest_size.data();
  int k = 0;
  for (; k + 4 <= count; k += 4) {
    gather_quats(q, neg, c, kQnW, k);
    gather_quats(q, pos, c, kQpW, k);
  }
  for (; k < count; ++k) {
    const Quat qn = q[neg[k]], qp = q[pos[k]];
    c[kQnW * kLinkBlock + k] = qn.w;
    c[kQnX * kLinkBlock + k] = qn.x;
    c[kQnY * kLinkBlock + k] = qn.y;
    c[kQnZ * kLinkBlock + k] = qn.z;
    c[kQpW * kLinkBlock + k] = qp.w;
    c[kQpX * kLinkBlock + k] = qp.x;
    c[kQpY * kLinkBlock + k] = qp.y;
    c[kQpZ * kLinkBlock + k] = qp.z;
  }
  for (int k = 0; k < count; ++k) {
    const int n = neg[k], p = pos[k];
    c[kDx * kLinkBlock + k] = x[p] - x[n];
    c[kDy * kLinkBlock + k] = y[p] - y[n];
    c[kDz * kLinkBlock + k] = z[p] - z[n];
    c[kRest * kLinkBlock + k] = 0.5 * (rest[n] + rest[p]);
  }
}

// Output and history columns of one block, as raw pointers for the vectorised loop.
struct BlockOut {
  Real* __restrict f[12];
  Real* __restrict next[kHistoryColumns];
  const Real* __restrict prev[kHistoryColumns];
  Real* __restrict strain;
};

// Pass 1 of the small-angle case: the link's kinematics (docs/model.md §2.2) in double, since u is a
// small difference of voxel positions and q_rel's vector part a small difference of
// orientations; both are then rounded to Real, where they keep their small sizes' precision
// (docs/engine.md, "Precision"). Two passes instead of one keep each loop within the vector
// registers (no spills). The strain of a link that changes mode is left to the scalar path.
template <int Axis>
void small_angle_kinematics(const double* __restrict g, Real* __restrict c, const BlockOut& o, int count) {
  auto in = [g](int k) { return g + k * kLinkBlock; };
  auto col = [c](int k) { return c + k * kLinkBlock; };
#pragma GCC ivdep
  for (int k = 0; k < count; ++k) {
    const Vec3 offset{in(kDx)[k], in(kDy)[k], in(kDz)[k]};
    const Quat qn{in(kQnW)[k], in(kQnX)[k], in(kQnY)[k], in(kQnZ)[k]};
    const Quat qp{in(kQpW)[k], in(kQpX)[k], in(kQpY)[k], in(kQpZ)[k]};
    const double rest = in(kRest)[k];
    const auto [d, q_rel] = link_relative(Axis, offset, qn, qp);
    const bool was_small = o.prev[kSmallAngle][k] != 0;
    const bool small = next_link_mode(was_small, d, rest);
    const Vec3R u = cast<Real>(Vec3{d.x - rest, d.y, d.z});
    const Real inv_rest = static_cast<Real>(1.0 / rest);
    const bool stays_small = was_small & small;
    col(kInvRest)[k] = inv_rest;
    col(kLocalUx)[k] = u.x, col(kLocalUy)[k] = u.y, col(kLocalUz)[k] = u.z;
    const QuatR q = cast<Real>(q_rel);
    col(kRelW)[k] = q.w, col(kRelX)[k] = q.x, col(kRelY)[k] = q.y, col(kRelZ)[k] = q.z;
    o.next[kUx][k] = u.x, o.next[kUy][k] = u.y, o.next[kUz][k] = u.z;
    o.next[kT1x][k] = 0, o.next[kT1y][k] = 0, o.next[kT1z][k] = 0;
    o.next[kSmallAngle][k] = 1;
    o.next[kDampingValid][k] = 1;
    const Real strain = stays_small ? std::abs(u.x * inv_rest) : Real(0);
    o.strain[k] = strain;
    col(kScalar)[k] = stays_small ? Real(0) : Real(1);
  }
}

// The Model's per-link constants of one block.
struct BlockConstants {
  const Real *__restrict modulus, *__restrict modulus_sqrt, *__restrict damp_neg, *__restrict damp_pos;
};

// What the vectorised pass leaves to the caller: links for the scalar path, a broken strain limit.
struct BlockFlags {
  bool scalar, over;
};

// Pass 2: theta2, the beam forces, and the forces in each end voxel's frame; and the block's
// flags, as integer OR reductions (those vectorise; conditional ones do not).
template <int Axis>
BlockFlags small_angle_forces(const BlockConstants& link, const BeamConstants& kc, Real max_strain,
                              Real* __restrict c, const BlockOut& o, int count) {
  auto col = [c](int k) { return c + k * kLinkBlock; };
  RealBits any_scalar = 0;  // flag_bits ORed
  // For floats >= 0 the bits, as integers, order like the numbers (NaN above +Inf), so strain >
  // max_strain exactly when bits(max_strain) - bits(strain) is negative: the OR keeps that sign.
  const RealSignedBits max_bits = std::bit_cast<RealSignedBits>(max_strain);
  RealBits any_over = 0;
#pragma GCC ivdep
  for (int k = 0; k < count; ++k) {
    const Vec3R u{col(kLocalUx)[k], col(kLocalUy)[k], col(kLocalUz)[k]};
    const QuatR q_rel{col(kRelW)[k], col(kRelX)[k], col(kRelY)[k], col(kRelZ)[k]};
    const Real inv_rest = col(kInvRest)[k];
    // rotation_vector's series branch, written without branches.
    const Real sign = std::copysign(Real(1), q_rel.w);
    const Real inv_w = Real(1) / (sign * q_rel.w);
    const Real r2 = (q_rel.x * q_rel.x + q_rel.y * q_rel.y + q_rel.z * q_rel.z) * (inv_w * inv_w);
    const Real kk = sign * (Real(2) * inv_w) * atan_series(r2);
    const Vec3R t2{kk * q_rel.x, kk * q_rel.y, kk * q_rel.z};
    const Vec3R pu{o.prev[kUx][k], o.prev[kUy][k], o.prev[kUz][k]};
    const Vec3R pt2{o.prev[kT2x][k], o.prev[kT2y][k], o.prev[kT2z][k]};
    const Real valid = o.prev[kDampingValid][k];  // 0 on the first step: nothing to difference
    const BeamForces b =
        beam_forces(kc, link.modulus[k], link.modulus_sqrt[k], inv_rest, u, Vec3R{}, t2, Real(0.5) * (u - pu), Vec3R{},
                    Real(0.5) * (t2 - pt2), valid * link.damp_neg[k], valid * link.damp_pos[k]);
    const Vec3R f1 = from_link_axis(Axis, b.f1), m1 = from_link_axis(Axis, b.m1);
    const Vec3R f2 = from_link_axis(Axis, rotate_inv(q_rel, b.f2)), m2 = from_link_axis(Axis, rotate_inv(q_rel, b.m2));
    o.f[0][k] = f1.x, o.f[1][k] = f1.y, o.f[2][k] = f1.z;
    o.f[3][k] = m1.x, o.f[4][k] = m1.y, o.f[5][k] = m1.z;
    o.f[6][k] = f2.x, o.f[7][k] = f2.y, o.f[8][k] = f2.z;
    o.f[9][k] = m2.x, o.f[10][k] = m2.y, o.f[11][k] = m2.z;
    o.next[kT2x][k] = t2.x, o.next[kT2y][k] = t2.y, o.next[kT2z][k] = t2.z;
    // Not small-angle before and after, or beyond the series: the scalar path redoes it.
    const Real scalar = r2 < kSeriesLimit ? col(kScalar)[k] : Real(1);
    col(kScalar)[k] = scalar;
    any_scalar |= flag_bits(scalar);
    any_over |= static_cast<RealBits>(max_bits - std::bit_cast<RealSignedBits>(o.strain[k]));
  }
  return {any_scalar != 0, (any_over >> (8 * sizeof(Real) - 1)) != 0};
}

// Returns whether a link of the axis broke the strain limit.
template <int Axis>
bool links_of_axis(const Model& m, State& st, const BeamConstants& k) {
  const Real max_strain = static_cast<Real>(m.settings.max_strain);
  bool over = false;
  double* g = st.link_gathered.data();
  Real* c = st.link_local.data();
  LinkColumns& prev = st.history[st.current];
  LinkColumns& next = st.history[1 - st.current];
  for (int first = m.axis_begin[Axis]; first < m.axis_begin[Axis + 1]; first += kLinkBlock) {
    const int count = std::min(kLinkBlock, m.axis_begin[Axis + 1] - first);
    gather<Axis>(m, st, g, first, count);
    BlockOut o;
    for (int j = 0; j < 12; ++j) o.f[j] = st.link_force[j] + first;
    for (int j = 0; j < kHistoryColumns; ++j) {
      o.next[j] = next[j] + first;
      o.prev[j] = prev[j] + first;
    }
    o.strain = st.link_strain.data() + first;
    small_angle_kinematics<Axis>(g, c, o, count);
    const BlockConstants link{m.link_modulus.data() + first, m.link_modulus_sqrt.data() + first,
                              m.link_damp_neg.data() + first, m.link_damp_pos.data() + first};
    const BlockFlags flags = small_angle_forces<Axis>(link, k, max_strain, c, o, count);
    over |= flags.over;
    if (!flags.scalar) continue;
    for (int j = 0; j < count; ++j)
      if (c[kScalar * kLinkBlock + j] != 0) over |= !(link_scalar<Axis>(m, st, k, first + j) <= max_strain);
  }
  return over;
}

}  // namespace

void stage_links(const Model& m, State& st) {
  const BeamConstants k(m.s);
  const bool over = links_of_axis<0>(m, st, k) | links_of_axis<1>(m, st, k) | links_of_axis<2>(m, st, k);
  st.current = 1 - st.current;
  if (over) {
    const double worst = largest_link_strain(st);
    report_divergence(st, "link strain %g exceeds the limit %g", worst, m.settings.max_strain);
  }
}

}  // namespace evovox::physics
