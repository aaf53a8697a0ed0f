// Beam forces of every link (docs/model.md §2.2-2.3), in each end voxel's body frame, into the SoA
// link_force columns that stage_voxels gathers. Links are independent: order is irrelevant.
//
// For speed, links go in blocks: the voxel data of a block is gathered into SoA columns; two
// branch-free loops, which the compiler vectorises, compute the small-angle case for the whole
// block (kinematics, then forces) straight into the output and history columns. The few links
// that are (or switch to or from) large-angle, or rotate more than that series allows, are then
// packed into dense rows and redone by a third vectorised loop, in either mode; only links that
// rotate beyond its series too (over 0.4 rad) take the scalar path. All paths evaluate the same
// formulas (link_frame.h, beam.h); none divides more than it must (a SIMD division costs ~8
// cycles).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "beam.h"
#include "block_gather.h"
#include "link_frame.h"
#include "stages.h"

namespace evovox::physics {
namespace {

// The largest squared tan(angle/2) that rotation_vector's series covers (and the largest
// squared tan(angle/4) that rotation_vector_half's does).
constexpr Real kSeriesLimit = 0.01;

// Row l of the columns x and the two after it, of the per-link history or forces (whole
// layouts or views of them).
template <class C, class Column>
Vec3R load3(const C& c, Column x, int l) {
  return {c[x][l], c[column_after(x, 1)][l], c[column_after(x, 2)][l]};
}
template <class C, class Column>
void store3(C& c, Column x, int l, Vec3R v) {
  c[x][l] = v.x;
  c[column_after(x, 1)][l] = v.y;
  c[column_after(x, 2)][l] = v.z;
}

template <int Axis, class Out>
void store_forces(Out& out, int l, const BeamForces& b, QuatR to_neg, QuatR to_pos, bool rotate_neg) {
  store3(out, kF1x, l, from_link_axis(Axis, rotate_neg ? rotate_inv(to_neg, b.f1) : b.f1));
  store3(out, kM1x, l, from_link_axis(Axis, rotate_neg ? rotate_inv(to_neg, b.m1) : b.m1));
  store3(out, kF2x, l, from_link_axis(Axis, rotate_inv(to_pos, b.f2)));
  store3(out, kM2x, l, from_link_axis(Axis, rotate_inv(to_pos, b.m2)));
}

// The full scalar path: either mode, with the switch and its damping skip.
// Returns the link's |axial strain|, also kept in link_strain.
template <int Axis>
Real link_scalar(const Model& m, State& st, const BeamConstants& k, int l) {
  const LinkHistoryColumns& prev = st.history[st.current];
  LinkHistoryColumns& next = st.history[1 - st.current];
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

// The block's end-voxel data (LinkGathered, state.h): both orientations, the offset pos - neg and
// the mean rest size. (ivdep: the scratch never overlaps the State's arrays, which GCC cannot
// always see through restrict members, and without it does not vectorise these index loads.)
void gather(const Model& m, const State& st, LinkGatheredColumns::View g, int first, int count) {
  const int32_t* __restrict neg = m.link_neg.data() + first;
  const int32_t* __restrict pos = m.link_pos.data() + first;
  gather_orientations(st.orientation.data(), neg, count, g, kQnW);
  gather_orientations(st.orientation.data(), pos, count, g, kQpW);
  const double *__restrict x = st.position.x(), *__restrict y = st.position.y(), *__restrict z = st.position.z();
  const double* __restrict rest = st.rest_size.data();
#pragma GCC ivdep
  for (int k = 0; k < count; ++k) {
    const int n = neg[k], p = pos[k];
    g[kDx][k] = x[p] - x[n], g[kDy][k] = y[p] - y[n], g[kDz][k] = z[p] - z[n];
    g[kRest][k] = 0.5 * (rest[n] + rest[p]);
  }
}

// Output and history columns of one block, as restrict pointers for the vectorised loops.
struct BlockOut {
  LinkForceColumns::View f;
  LinkHistoryColumns::View next;
  LinkHistoryColumns::ConstView prev;
  Real* __restrict strain;
};

// Pass 1 of the small-angle case: the link's kinematics (docs/model.md §2.2) in double, since u is a
// small difference of voxel positions and q_rel's vector part a small difference of
// orientations; both are then rounded to Real, where they keep their small sizes' precision
// (docs/engine.md, "Precision"). Two passes instead of one keep each loop within the vector
// registers (no spills). The strain of a link that changes mode is left to the large-angle pass.
template <int Axis>
void small_angle_kinematics(LinkGatheredColumns::ConstView g, LinkLocalColumns::View c, const BlockOut& o, int count) {
#pragma GCC ivdep
  for (int k = 0; k < count; ++k) {
    const Vec3 offset{g[kDx][k], g[kDy][k], g[kDz][k]};
    const Quat qn{g[kQnW][k], g[kQnX][k], g[kQnY][k], g[kQnZ][k]};
    const Quat qp{g[kQpW][k], g[kQpX][k], g[kQpY][k], g[kQpZ][k]};
    const double rest = g[kRest][k];
    const auto [d, q_rel] = link_relative(Axis, offset, qn, qp);
    const bool was_small = o.prev[kSmallAngle][k] != 0;
    const bool small = next_link_mode(was_small, d, rest);
    const Vec3R u = cast<Real>(Vec3{d.x - rest, d.y, d.z});
    const Real inv_rest = static_cast<Real>(1.0 / rest);
    const bool stays_small = was_small & small;
    c[kInvRest][k] = inv_rest;
    c[kNewSmall][k] = small ? Real(1) : Real(0);
    c[kLocalUx][k] = u.x, c[kLocalUy][k] = u.y, c[kLocalUz][k] = u.z;
    const QuatR q = cast<Real>(q_rel);
    c[kRelW][k] = q.w, c[kRelX][k] = q.x, c[kRelY][k] = q.y, c[kRelZ][k] = q.z;
    o.next[kUx][k] = u.x, o.next[kUy][k] = u.y, o.next[kUz][k] = u.z;
    o.next[kT1x][k] = 0, o.next[kT1y][k] = 0, o.next[kT1z][k] = 0;
    o.next[kSmallAngle][k] = 1;
    o.next[kDampingValid][k] = 1;
    const Real strain = stays_small ? std::abs(u.x * inv_rest) : Real(0);
    o.strain[k] = strain;
    c[kRedo][k] = stays_small ? Real(0) : Real(1);
  }
}

// The Model's per-link constants of one block.
struct BlockConstants {
  const Real *__restrict modulus, *__restrict modulus_sqrt, *__restrict damp_neg, *__restrict damp_pos;
};

// What the small-angle passes leave to the caller: links for the large-angle pass, a broken strain limit.
struct BlockFlags {
  bool redo, over;
};

// Pass 2: theta2, the beam forces, and the forces in each end voxel's frame; and the block's
// flags, as integer OR reductions (those vectorise; conditional ones do not).
template <int Axis>
BlockFlags small_angle_forces(const BlockConstants& link, const BeamConstants& kc, Real max_strain,
                              LinkLocalColumns::View c, const BlockOut& o, int count) {
  RealBits any_redo = 0;  // flag_bits ORed
  // For floats >= 0 the bits, as integers, order like the numbers (NaN above +Inf), so strain >
  // max_strain exactly when bits(max_strain) - bits(strain) is negative: the OR keeps that sign.
  const RealSignedBits max_bits = std::bit_cast<RealSignedBits>(max_strain);
  RealBits any_over = 0;
#pragma GCC ivdep
  for (int k = 0; k < count; ++k) {
    const Vec3R u{c[kLocalUx][k], c[kLocalUy][k], c[kLocalUz][k]};
    const QuatR q_rel{c[kRelW][k], c[kRelX][k], c[kRelY][k], c[kRelZ][k]};
    const Real inv_rest = c[kInvRest][k];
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
    o.f[kF1x][k] = f1.x, o.f[kF1y][k] = f1.y, o.f[kF1z][k] = f1.z;
    o.f[kM1x][k] = m1.x, o.f[kM1y][k] = m1.y, o.f[kM1z][k] = m1.z;
    o.f[kF2x][k] = f2.x, o.f[kF2y][k] = f2.y, o.f[kF2z][k] = f2.z;
    o.f[kM2x][k] = m2.x, o.f[kM2y][k] = m2.y, o.f[kM2z][k] = m2.z;
    o.next[kT2x][k] = t2.x, o.next[kT2y][k] = t2.y, o.next[kT2z][k] = t2.z;
    // Not small-angle before and after, or beyond the series: the large-angle pass redoes it.
    const Real redo = r2 < kSeriesLimit ? c[kRedo][k] : Real(1);
    c[kRedo][k] = redo;
    any_redo |= flag_bits(redo);
    any_over |= static_cast<RealBits>(max_bits - std::bit_cast<RealSignedBits>(o.strain[k]));
  }
  return {any_redo != 0, (any_over >> (8 * sizeof(Real) - 1)) != 0};
}

// Rotation vector of the unit quaternion q (the shorter of q and -q) by the half-angle series:
// angle = 4 atan(r) with r = s / (1 + |w|) = tan(angle / 4), so the series covers twice
// rotation_vector's range, up to 0.4 rad (r^2 < kSeriesLimit). r2 is returned for that check.
[[gnu::always_inline]] inline Vec3R rotation_vector_half(QuatR q, Real& r2) {
  const Real sign = std::copysign(Real(1), q.w);
  const Real inv = Real(1) / (Real(1) + sign * q.w);
  r2 = (q.x * q.x + q.y * q.y + q.z * q.z) * (inv * inv);
  const Real k = sign * (Real(4) * inv) * atan_series(r2);
  return {k * q.x, k * q.y, k * q.z};
}

template <class T>
[[gnu::always_inline]] inline QuatT<T> select(bool c, QuatT<T> a, QuatT<T> b) {
  return {c ? a.w : b.w, c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z};
}

// link_frame's result in the link's new mode, from pass 1's u = d - rest e_x and q_rel, without
// branches; `beyond` is 1 where a rotation is past rotation_vector_half's series.
struct PackedFrame {
  Vec3R u, t1, t2;
  QuatR to_neg, to_pos;
  Real beyond;
};
// squares is |d|^2 - rest^2, formed in double: the stretch |d| - rest is squares / (|d| + rest),
// with no cancellation in float (|d| from the rounded u loses ~1e-9 m of it, which is more than
// the stretch of a link turned by 0.4 rad, ~1e-5 m, can afford).
[[gnu::always_inline]] inline PackedFrame packed_frame(Vec3R u, QuatR q_rel, Real rest, Real squares, bool small) {
  const Vec3R d{u.x + rest, u.y, u.z};
  const Real lateral2 = u.y * u.y + u.z * u.z, length = std::sqrt(d.x * d.x + lateral2);
  // rotation_onto_x(d) is (|d| + d.x, 0, d.z, -d.y) normalised; its squared norm is 2|d|(|d| + d.x).
  const Real ahead = length + d.x, inv_norm2 = Real(1) / (Real(2) * length * ahead);
  const Real inv_norm = std::sqrt(inv_norm2);
  PackedFrame f;
  f.to_neg = select(small, QuatR{}, QuatR{ahead * inv_norm, 0, d.z * inv_norm, -d.y * inv_norm});
  f.to_pos = f.to_neg * q_rel;
  const Real stretch = squares / (length + rest);
  f.u = {small ? u.x : stretch, small ? u.y : Real(0), small ? u.z : Real(0)};
  Real r2_neg, r2_pos;
  f.t1 = rotation_vector_half(f.to_neg, r2_neg);
  f.t2 = rotation_vector_half(f.to_pos, r2_pos);
  f.beyond = (r2_neg < kSeriesLimit) & (r2_pos < kSeriesLimit) ? Real(0) : Real(1);
  return f;
}

// The large-angle pass over the n packed links: link_scalar's work, in Real and vectorised.
template <int Axis>
void large_angle_forces(const BeamConstants& kc, LinkPacked& p, int n) {
  const auto in = p.local.view();
  const auto prev = p.prev.view();
  const auto next = p.next.view();
  const auto out = p.force.view();
  const auto x = p.extra.view();
#pragma GCC ivdep
  for (int r = 0; r < n; ++r) {
    const QuatR q_rel{in[kRelW][r], in[kRelX][r], in[kRelY][r], in[kRelZ][r]};
    const Real small = in[kNewSmall][r], inv_rest = in[kInvRest][r];
    const PackedFrame f = packed_frame(load3(in, kLocalUx, r), q_rel, x[kPackedRest][r], x[kPackedSquares][r], small != 0);
    // No damping on the first step or across a mode switch (docs/model.md §2.3).
    const Real damp = small == prev[kSmallAngle][r] ? prev[kDampingValid][r] : Real(0);
    const BeamForces b = beam_forces(kc, x[kPackedModulus][r], x[kPackedModulusSqrt][r], inv_rest, f.u, f.t1, f.t2,
                                     Real(0.5) * (f.u - load3(prev, kUx, r)), Real(0.5) * (f.t1 - load3(prev, kT1x, r)),
                                     Real(0.5) * (f.t2 - load3(prev, kT2x, r)), damp * x[kPackedDampNeg][r],
                                     damp * x[kPackedDampPos][r]);
    store_forces<Axis>(out, r, b, f.to_neg, f.to_pos, true);  // to_neg is the identity when small
    store3(next, kUx, r, f.u);
    store3(next, kT1x, r, f.t1);
    store3(next, kT2x, r, f.t2);
    next[kSmallAngle][r] = small;
    next[kDampingValid][r] = 1;
    x[kPackedStrain][r] = std::abs(f.u.x * inv_rest);
    x[kPackedBeyond][r] = f.beyond;
  }
}

// Rows row[0, n) of a block's columns to the first n rows of packed ones (kPack), or back. A row
// at a time, so that the loop over the columns unrolls (n is a few rows, the columns a dozen).
template <bool kPack, class T, class U, auto kCount, int kDstRows, int kSrcRows>
void copy_rows(ColumnsView<T, kCount, kDstRows> dst, ColumnsView<U, kCount, kSrcRows> src, const int32_t* row, int n) {
  using Column = decltype(kCount);
  for (int r = 0; r < n; ++r) {
    const int from = kPack ? row[r] : r, to = kPack ? r : row[r];
    for (int c = 0; c < static_cast<int>(kCount); ++c) dst[static_cast<Column>(c)][to] = src[static_cast<Column>(c)][from];
  }
}

// The block's end-voxel data and its output columns, as the passes see them.
struct Block {
  LinkGatheredColumns::ConstView g;
  LinkLocalColumns::ConstView c;
  BlockConstants link;
  BlockOut o;
};

// The rows whose flag is set, in order, into row; returns their number. Most links are not
// flagged: a chunk of 8 without a flag costs one OR reduction, the others a branch-free scan.
int flagged_rows(const Real* flag, int count, int32_t* row) {
  int n = 0;
  for (int first = 0; first < count; first += 8) {
    const int end = std::min(first + 8, count);
    RealBits any = 0;
    for (int k = first; k < end; ++k) any |= flag_bits(flag[k]);
    if (any == 0) continue;
    for (int k = first; k < end; ++k) {
      row[n] = k;
      n += flag[k] != 0;
    }
  }
  return n;
}

// Packs the links that pass 2 flagged (kRedo) and their inputs into the first rows of p;
// returns their number.
int pack_flagged(const Block& b, LinkPacked& p, int count) {
  const int n = flagged_rows(b.c[kRedo], count, p.row);
  copy_rows<true>(p.local.view(), b.c, p.row, n);
  copy_rows<true>(p.prev.view(), b.o.prev, p.row, n);
  const auto x = p.extra.view();
  for (int r = 0; r < n; ++r) {
    const int k = p.row[r];
    const double rest = b.g[kRest][k];
    x[kPackedRest][r] = static_cast<Real>(rest);
    x[kPackedSquares][r] =
        static_cast<Real>(b.g[kDx][k] * b.g[kDx][k] + b.g[kDy][k] * b.g[kDy][k] + b.g[kDz][k] * b.g[kDz][k] - rest * rest);
    x[kPackedModulus][r] = b.link.modulus[k], x[kPackedModulusSqrt][r] = b.link.modulus_sqrt[k];
    x[kPackedDampNeg][r] = b.link.damp_neg[k], x[kPackedDampPos][r] = b.link.damp_pos[k];
  }
  return n;
}

// The flagged links through the large-angle pass, and its results back into the block; those
// beyond its series through the scalar path. Returns whether one broke the strain limit.
template <int Axis>
bool flagged_links(const Model& m, State& st, const BeamConstants& k, Real max_strain, const Block& b, int first,
                   int count) {
  LinkPacked& p = st.link_packed;
  const int n = pack_flagged(b, p, count);
  large_angle_forces<Axis>(k, p, n);
  copy_rows<false>(b.o.next, p.next.view(), p.row, n);
  copy_rows<false>(b.o.f, p.force.view(), p.row, n);
  bool over = false;
  for (int r = 0; r < n; ++r) {
    const int l = first + p.row[r];
    b.o.strain[p.row[r]] = p.extra[kPackedStrain][r];
    const Real strain = p.extra[kPackedBeyond][r] != 0 ? link_scalar<Axis>(m, st, k, l) : p.extra[kPackedStrain][r];
    over |= !(strain <= max_strain);
  }
  return over;
}

// Returns whether a link of the axis broke the strain limit.
template <int Axis>
bool links_of_axis(const Model& m, State& st, const BeamConstants& k) {
  const Real max_strain = static_cast<Real>(m.settings.max_strain);
  bool over = false;
  const LinkGatheredColumns::View g = st.link_gathered.view();
  const LinkLocalColumns::View c = st.link_local.view();
  const LinkHistoryColumns& prev = st.history[st.current];
  LinkHistoryColumns& next = st.history[1 - st.current];
  for (int first = m.axis_begin[Axis]; first < m.axis_begin[Axis + 1]; first += kLinkBlock) {
    const int count = std::min(kLinkBlock, m.axis_begin[Axis + 1] - first);
    gather(m, st, g, first, count);
    const BlockOut o{st.link_force.view(first), next.view(first), prev.view(first), st.link_strain.data() + first};
    small_angle_kinematics<Axis>(g, c, o, count);
    const BlockConstants link{m.link_modulus.data() + first, m.link_modulus_sqrt.data() + first,
                              m.link_damp_neg.data() + first, m.link_damp_pos.data() + first};
    const BlockFlags flags = small_angle_forces<Axis>(link, k, max_strain, c, o, count);
    over |= flags.over;
    if (flags.redo) over |= flagged_links<Axis>(m, st, k, max_strain, Block{g, c, link, o}, first, count);
  }
  return over;
}

}  // namespace

void stage_links(const Model& m, State& st) {
  const BeamConstants k(m.s);
  const bool over = links_of_axis<0>(m, st, k) | links_of_axis<1>(m, st, k) | links_of_axis<2>(m, st, k);
  st.current = 1 - st.current;
  if (over) {
    const int worst = largest_strain_link(st);
    report_divergence(st, DivergenceCause::Strain, worst, largest_link_strain(st), m.settings.max_strain);
  }
}

}  // namespace evovox::physics
