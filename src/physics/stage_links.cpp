// Beam forces of every link (docs/model.md §2.2-2.3), in each end voxel's body frame, into the
// per-end records that stage_voxels sums by face. Links are independent: order is irrelevant.
//
// For speed, links go in blocks: the voxel data of a block is gathered into SoA columns; two
// branch-free loops, which the compiler vectorises, compute the small-angle case for the whole
// block (kinematics, then forces) straight into the output and history columns; then, only in
// blocks that have some, the few links that are not small-angle before and after are redone:
// those that switch mode, or rotate more than the series allows, at once on the scalar path, and
// those that stay large-angle later, by two loops for that mode, on a batch that collects them
// from every block of every axis (so that the loops run on whole vectors); the block's forces go
// from columns into the records by transposes, the batch's straight into its links'. All paths evaluate
// the same formulas (link_frame.h, beam.h); none divides more than it must (a SIMD division costs
// ~8 cycles).
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "beam.h"
#include "block_gather.h"
#include "lanes.h"
#include "link_frame.h"
#include "stages.h"

namespace evovox::physics {
namespace {

// Row l of the columns x and the two after it, of the per-link history or the block's forces.
template <auto kCount, int kRows>
Vec3R load3(const Columns<Real, kCount, kRows>& c, decltype(kCount) x, int l) {
  return {c[x][l], c[column_after(x, 1)][l], c[column_after(x, 2)][l]};
}
template <auto kCount, int kRows>
void store3(Columns<Real, kCount, kRows>& c, decltype(kCount) x, int l, Vec3R v) {
  c[x][l] = v.x;
  c[column_after(x, 1)][l] = v.y;
  c[column_after(x, 2)][l] = v.z;
}

// The beam forces in each end voxel's frame, with the link's axes (permuted: link_frame.h).
void store_forces(LinkForceColumns& out, int l, const BeamForces& b, QuatR to_neg, QuatR to_pos, bool rotate_neg) {
  store3(out, kF1x, l, rotate_neg ? rotate_inv(to_neg, b.f1) : b.f1);
  store3(out, kM1x, l, rotate_neg ? rotate_inv(to_neg, b.m1) : b.m1);
  store3(out, kF2x, l, rotate_inv(to_pos, b.f2));
  store3(out, kM2x, l, rotate_inv(to_pos, b.m2));
}

// Field `field` (0..5) of an end record, in the voxel's own axes, is this force column (of F1, M1
// from first = kF1x, of F2, M2 from kF2x), in the link's permuted axes: from_link_axis as the
// AxisMap says.
LinkForce record_column(LinkForce first, const AxisMap& a, int field) {
  return column_after(first, 3 * (field / 3) + a.to[field % 3]);
}

// Row k of the block's gathered columns (LinkGathered).
struct GatheredLink {
  Vec3 offset;
  Quat qn, qp;
  double rest;
};
[[gnu::always_inline]] inline GatheredLink gathered_row(LinkGatheredColumns::ConstView g, int k) {
  return {{g[kDx][k], g[kDy][k], g[kDz][k]},
          {g[kQnW][k], g[kQnX][k], g[kQnY][k], g[kQnZ][k]},
          {g[kQpW][k], g[kQpX][k], g[kQpY][k], g[kQpZ][k]},
          g[kRest][k]};
}

// Row k of a block's force columns, from the vectorised passes.
[[gnu::always_inline]] inline void store_row(LinkForceColumns::View f, int k, Vec3R f1, Vec3R m1, Vec3R f2, Vec3R m2) {
  f[kF1x][k] = f1.x, f[kF1y][k] = f1.y, f[kF1z][k] = f1.z;
  f[kM1x][k] = m1.x, f[kM1y][k] = m1.y, f[kM1z][k] = m1.z;
  f[kF2x][k] = f2.x, f[kF2y][k] = f2.y, f[kF2z][k] = f2.z;
  f[kM2x][k] = m2.x, f[kM2y][k] = m2.y, f[kM2z][k] = m2.z;
}

// The full scalar path: either mode, with the switch and its damping skip; its forces go into
// row `row` of `out` (a block's or the large-angle batch's force columns), with the link's axes,
// as the vectorised paths leave theirs. Returns the link's |axial strain|, also kept in
// link_strain.
Real link_scalar(const Model& m, State& st, const BeamConstants& k, int l, LinkForceColumns& out, int row) {
  LinkHistoryColumns& hist = st.history;  // read before it is written, as the vectorised passes do
  const int n = m.link_neg[l], p = m.link_pos[l];
  const double rest_length = 0.5 * (st.rest_size[n] + st.rest_size[p]);
  const Flag was_small = hist[kSmallAngle][l] != 0;
  Flag small = was_small;
  // The kinematics in double, the beam in Real, as on the vectorised path.
  const LinkFrame<double> fd = link_frame(link_axis(m, l), Vec3(st.position[p]) - Vec3(st.position[n]),
                                          Quat(st.orientation[n]), Quat(st.orientation[p]), rest_length, small);
  const Vec3R u = cast<Real>(fd.u), t1 = cast<Real>(fd.theta1), t2 = cast<Real>(fd.theta2);
  const bool damp = st.history_valid && small == was_small;
  const Vec3R du = u - load3(hist, kUx, l);
  const Vec3R prev_t1 = was_small ? Vec3R{} : load3(hist, kT1x, l);  // 0 in small-angle mode, not stored
  const Vec3R d1 = t1 - prev_t1, d2 = t2 - load3(hist, kT2x, l);
  const Real cn = damp ? m.link_damp_neg[l] : Real(0), cp = damp ? m.link_damp_pos[l] : Real(0);
  const Real inv_rest = static_cast<Real>(1.0 / rest_length);
  const BeamForces b =
      beam_forces(k, m.link_modulus[l], m.link_modulus_sqrt[l], inv_rest, u, t1, t2, du, d1, d2, cn, cp);
  store_forces(out, row, b, cast<Real>(fd.to_neg_frame), cast<Real>(fd.to_pos_frame), !small);
  store3(hist, kUx, l, u);
  store3(hist, kT1x, l, t1);
  store3(hist, kT2x, l, t2);
  hist[kSmallAngle][l] = static_cast<Real>(small);
  return st.link_strain[l] = std::abs(u.x * inv_rest);
}

// Four columns of n numbers into n records of four (row i of column j into field j of record i),
// four records at a time by a 4x4 transpose; the last few one by one.
void pack_records(const std::array<const double*, 4>& col, double* __restrict out, int n) {
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    lanes::Double4 r[4] = {lanes::load_double4(col[0] + i), lanes::load_double4(col[1] + i),
                           lanes::load_double4(col[2] + i), lanes::load_double4(col[3] + i)};
    lanes::transpose(r);
    for (int j = 0; j < 4; ++j) lanes::store(out + 4 * (i + j), r[j]);
  }
  for (; i < n; ++i)
    for (int j = 0; j < 4; ++j) out[4 * i + j] = col[j][i];
}

// Every voxel's position and rest size into its VoxelPose record, its orientation into its Quat
// record (state.h), for the gather.
void pack_voxels(const Model& m, State& st) {
  pack_records({st.position.x(), st.position.y(), st.position.z(), st.rest_size.data()}, &st.link_pose.data()->x,
               m.n_voxels);
  const QuatColumns& q = st.orientation;
  pack_records({q.w(), q.x(), q.y(), q.z()}, &st.link_orientation.data()->w, m.n_voxels);
}

// The block's end-voxel data (LinkGathered, state.h): both orientations, the offset pos - neg and
// the mean rest size, four links at a time from whole records (quaternions, poses). The vectors
// and the quaternions' vector parts go in the links' permuted axes (`axis`, link_frame.h).
void gather(const Model& m, const State& st, const AxisMap& axis, LinkGatheredColumns::View g, int first, int count) {
  static_assert(sizeof(Quat) == 4 * sizeof(double) && sizeof(VoxelPose) == 4 * sizeof(double), "records of four");
  const int32_t* __restrict neg = m.link_neg_at.data() + first;
  const int32_t* __restrict pos = m.link_pos_at.data() + first;
  gather_orientations(&st.link_orientation.data()->w, neg, count, axis, g, kQnW);
  gather_orientations(&st.link_orientation.data()->w, pos, count, axis, g, kQpW);
  const double* __restrict pose = &st.link_pose.data()->x;
  double* const offset[3] = {g[column_after(kDx, axis.to[0])], g[column_after(kDx, axis.to[1])],
                             g[column_after(kDx, axis.to[2])]};
  lanes::for_groups_of_four(count, [&](int k, int a, int b, int e, int d) {
    lanes::Double4 pn[4], pp[4];  // x, y, z, rest of the four neg ends, then of the pos ends
    gather_detail::load4(pose, neg[a], neg[b], neg[e], neg[d], pn);
    gather_detail::load4(pose, pos[a], pos[b], pos[e], pos[d], pp);
    for (int i = 0; i < 3; ++i) lanes::store(offset[i] + k, pp[i] - pn[i]);
    lanes::store(g[kRest] + k, 0.5 * (pn[3] + pp[3]));
  });
}

// 1 once there is a previous step to difference against (the bond dashpots), else 0.
Real damping_valid(const State& st) { return st.history_valid ? Real(1) : Real(0); }

// Output and history columns of one block, as restrict pointers for the vectorised loops. The
// history is updated in place: each row is read before it is written, in the same iteration.
struct BlockOut {
  LinkForceColumns::View f;
  LinkHistoryColumns::View hist;
  Real* __restrict strain;
};

// The block's rows for the paths after the vectorised passes (LinkLocal's kScalar): small-angle
// before and after, done; large-angle before, to the large-angle batch; small-angle before and
// switching mode or turning beyond the series, to the scalar path. Those the passes leave keep
// their history as it was, which the later paths read. collect_large_angle reads the codes as
// bytes (1: to the batch, 2: scalar).
inline constexpr Real kDone = 0, kToBatch = 1, kToScalar = 2;

// Pass 1 of the small-angle case: the link's kinematics (docs/model.md §2.2) in double, since u is a
// small difference of voxel positions and q_rel's vector part a small difference of
// orientations; both are then rounded to Real, where they keep their small sizes' precision
// (docs/engine.md, "Precision"). The gathered data is in the link's permuted axes already. Two
// passes instead of one keep each loop within the vector
// registers (no spills). The strain of a link that changes mode is left to the scalar path. It
// writes no history (pass 2 does, for the rows done). A small-angle link's theta1, 0 in this mode,
// is not stored: the scalar path takes its previous theta1 as 0, and the large-angle paths store
// theirs.
void small_angle_kinematics(LinkGatheredColumns::ConstView g, LinkLocalColumns::View c, const BlockOut& o, int count) {
#pragma GCC ivdep
  for (int k = 0; k < count; ++k) {
    const GatheredLink e = gathered_row(g, k);
    const double rest = e.rest;
    const auto [d, q_rel] = link_relative(e.offset, e.qn, e.qp);
    const bool was_small = o.hist[kSmallAngle][k] != 0;
    const bool small = next_link_mode(was_small, d, rest);
    const Vec3R u = cast<Real>(Vec3{d.x - rest, d.y, d.z});
    const Real inv_rest = static_cast<Real>(1.0 / rest);
    const bool stays_small = was_small & small;
    c[kInvRest][k] = inv_rest;
    c[kLocalUx][k] = u.x, c[kLocalUy][k] = u.y, c[kLocalUz][k] = u.z;
    const QuatR q = cast<Real>(q_rel);
    c[kRelW][k] = q.w, c[kRelX][k] = q.x, c[kRelY][k] = q.y, c[kRelZ][k] = q.z;
    const Real strain = stays_small ? std::abs(u.x * inv_rest) : Real(0);
    o.strain[k] = strain;
    c[kScalar][k] = stays_small ? kDone : was_small ? kToScalar : kToBatch;
  }
}

// The Model's per-link constants of one block.
struct BlockConstants {
  const Real* __restrict modulus, * __restrict modulus_sqrt, * __restrict damp_neg, * __restrict damp_pos;
};

// What the vectorised pass leaves to the caller: links for the scalar path, a broken strain limit.
struct BlockFlags {
  bool scalar, over;
};

// Pass 2: theta2, the beam forces, and the forces in each end voxel's frame (with the link's
// axes); and the block's flags, as integer OR reductions (those vectorise; conditional ones do not).
BlockFlags small_angle_forces(const BlockConstants& link, const BeamConstants& kc, Real valid, Real max_strain,
                              LinkLocalColumns::View c, const BlockOut& o, int count) {
  RealBits any_scalar = 0;  // flag_bits ORed
  // For floats >= 0 the bits, as integers, order like the numbers (NaN above +Inf), so strain >
  // max_strain exactly when bits(max_strain) - bits(strain) is negative: the OR keeps that sign.
  const RealSignedBits max_bits = std::bit_cast<RealSignedBits>(max_strain);
  RealBits any_over = 0;
#pragma GCC ivdep
  for (int k = 0; k < count; ++k) {
    const Vec3R u{c[kLocalUx][k], c[kLocalUy][k], c[kLocalUz][k]};
    const QuatR q_rel{c[kRelW][k], c[kRelX][k], c[kRelY][k], c[kRelZ][k]};
    const Real inv_rest = c[kInvRest][k];
    const auto [t2, r2] = rotation_vector_series(q_rel);
    const Vec3R pu{o.hist[kUx][k], o.hist[kUy][k], o.hist[kUz][k]};
    const Vec3R pt2{o.hist[kT2x][k], o.hist[kT2y][k], o.hist[kT2z][k]};
    const BeamForces b = beam_forces(kc, link.modulus[k], link.modulus_sqrt[k], inv_rest, u, Vec3R{}, t2, u - pu,
                                     Vec3R{}, t2 - pt2, valid * link.damp_neg[k], valid * link.damp_pos[k]);
    store_row(o.f, k, b.f1, b.m1, rotate_inv(q_rel, b.f2), rotate_inv(q_rel, b.m2));
    // Beyond the series, a row that was done goes to the scalar path.
    const Real path = c[kScalar][k], beyond = path == kDone ? kToScalar : path;
    const Real scalar = r2 < Real(kAtanSeriesLimit) ? path : beyond;
    c[kScalar][k] = scalar;
    const bool done = scalar == kDone;  // only these rows' history moves on here
    o.hist[kUx][k] = done ? u.x : pu.x, o.hist[kUy][k] = done ? u.y : pu.y, o.hist[kUz][k] = done ? u.z : pu.z;
    o.hist[kT2x][k] = done ? t2.x : pt2.x, o.hist[kT2y][k] = done ? t2.y : pt2.y;
    o.hist[kT2z][k] = done ? t2.z : pt2.z;
    any_scalar |= flag_bits(scalar);
    any_over |= static_cast<RealBits>(max_bits - std::bit_cast<RealSignedBits>(o.strain[k]));
  }
  return {any_scalar != 0, (any_over >> (8 * sizeof(Real) - 1)) != 0};
}

// Row k of a block (link first + k) into the next row of the large-angle batch.
void add_to_large_batch(const Model& m, State& st, LinkGatheredColumns::ConstView g, LinkHistoryColumns::ConstView hist,
                        int first, int k) {
  const int n = st.n_large++, l = first + k;
  st.large_link[n] = l;
  for (int x = 0; x < kGatheredColumns; ++x)
    st.large_gathered[static_cast<LinkGathered>(x)][n] = g[static_cast<LinkGathered>(x)][k];
  for (int x = 0; x <= kT2z - kUx; ++x) st.large_in[column_after(kInUx, x)][n] = hist[column_after(kUx, x)][k];
  st.large_in[kInModulus][n] = m.link_modulus[l], st.large_in[kInModulusSqrt][n] = m.link_modulus_sqrt[l];
  st.large_in[kInDampNeg][n] = m.link_damp_neg[l], st.large_in[kInDampPos][n] = m.link_damp_pos[l];
}

// Appends the block's links left to the scalar path that were large-angle to the large-angle
// batch (state.h): their gathered data, history and constants, packed in order. Returns how
// many others the block leaves to the scalar path (small-angle before: they switch mode or turn
// beyond the series). The test is a vectorised loop into one byte per row (1: to the batch, 2:
// scalar), read back eight rows at a time: most words are 0.
int collect_large_angle(const Model& m, State& st, LinkLocalColumns::ConstView c, LinkGatheredColumns::ConstView g,
                        const BlockOut& o, int first, int count) {
  alignas(8) uint8_t take[kLinkBlock];
  for (int k = 0; k < count; ++k) take[k] = static_cast<uint8_t>(c[kScalar][k]);  // the path's code is the byte
  std::fill(take + count, take + (count + 7) / 8 * 8, uint8_t{0});
  int scalar = 0;
  for (int w = 0; w < count; w += 8) {
    uint64_t bits;
    std::memcpy(&bits, take + w, sizeof bits);
    for (; bits != 0; bits &= bits - 1) {
      const int at = std::countr_zero(bits);
      if (at % 8 == 0) add_to_large_batch(m, st, g, o.hist, first, w + at / 8);
      else ++scalar;
    }
  }
  return scalar;
}

// Pass 3a, for the batch: link_frame's large-angle kinematics in double (the same formulas,
// without branches; the gathered data in the link's axes), into the scratch in Real. A link that enters
// small-angle mode, or turns beyond the series, is marked for the scalar path.
void large_angle_kinematics(LinkGatheredColumns::ConstView g, int n, LinkLargeColumns::View c) {
#pragma GCC ivdep
  for (int j = 0; j < n; ++j) {
    const GatheredLink e = gathered_row(g, j);
    const double rest = e.rest;
    const auto [d, q_rel] = link_relative(e.offset, e.qn, e.qp);
    const Quat q_a = rotation_onto_x(d);
    const Quat q2 = q_a * q_rel;
    const SeriesRotation<double> t1 = rotation_vector_series(q_a), t2 = rotation_vector_series(q2);
    const QuatR to_neg = cast<Real>(q_a), to_pos = cast<Real>(q2);
    c[kLargeUx][j] = static_cast<Real>(length(d) - rest);
    c[kLargeT1x][j] = static_cast<Real>(t1.v.x), c[kLargeT1y][j] = static_cast<Real>(t1.v.y);
    c[kLargeT1z][j] = static_cast<Real>(t1.v.z);
    c[kLargeT2x][j] = static_cast<Real>(t2.v.x), c[kLargeT2y][j] = static_cast<Real>(t2.v.y);
    c[kLargeT2z][j] = static_cast<Real>(t2.v.z);
    c[kLargeNegW][j] = to_neg.w, c[kLargeNegX][j] = to_neg.x, c[kLargeNegY][j] = to_neg.y, c[kLargeNegZ][j] = to_neg.z;
    c[kLargePosW][j] = to_pos.w, c[kLargePosX][j] = to_pos.x, c[kLargePosY][j] = to_pos.y, c[kLargePosZ][j] = to_pos.z;
    c[kLargeInvRest][j] = static_cast<Real>(1.0 / rest);
    // 1: left to the scalar path, as the link enters small-angle mode or turns beyond the series
    // (a NaN r^2 compares false: left to it too). Selects of doubles: bool logic here stops GCC
    // vectorising the loop.
    const double beyond = std::max(t1.r2 < kAtanSeriesLimit ? 0.0 : 1.0, t2.r2 < kAtanSeriesLimit ? 0.0 : 1.0);
    c[kLargeScalar][j] = static_cast<Real>(next_link_mode(false, d, rest) ? 1.0 : beyond);
  }
}

// Pass 3b: their beam forces, in each end voxel's frame with the link's axes, as the scalar path's.
void large_angle_forces(const BeamConstants& kc, LinkLargeColumns::ConstView c, LinkLargeInColumns::ConstView in,
                        Real valid, int n, LinkForceColumns::View f) {
#pragma GCC ivdep
  for (int j = 0; j < n; ++j) {
    const Vec3R u{c[kLargeUx][j], 0, 0};
    const Vec3R t1{c[kLargeT1x][j], c[kLargeT1y][j], c[kLargeT1z][j]};
    const Vec3R t2{c[kLargeT2x][j], c[kLargeT2y][j], c[kLargeT2z][j]};
    const Vec3R pu{in[kInUx][j], in[kInUy][j], in[kInUz][j]};
    const Vec3R pt1{in[kInT1x][j], in[kInT1y][j], in[kInT1z][j]};
    const Vec3R pt2{in[kInT2x][j], in[kInT2y][j], in[kInT2z][j]};
    const BeamForces b = beam_forces(kc, in[kInModulus][j], in[kInModulusSqrt][j], c[kLargeInvRest][j], u, t1, t2,
                                     u - pu, t1 - pt1, t2 - pt2, valid * in[kInDampNeg][j], valid * in[kInDampPos][j]);
    const QuatR to_neg{c[kLargeNegW][j], c[kLargeNegX][j], c[kLargeNegY][j], c[kLargeNegZ][j]};
    const QuatR to_pos{c[kLargePosW][j], c[kLargePosX][j], c[kLargePosY][j], c[kLargePosZ][j]};
    store_row(f, j, rotate_inv(to_neg, b.f1), rotate_inv(to_neg, b.m1), rotate_inv(to_pos, b.f2),
              rotate_inv(to_pos, b.m2));
  }
}

// Pass 3c: the batch's results into its links' history, strain and end records (in the voxels'
// own axes); the links it marked go through the scalar path first (into the batch's force rows).
// Returns whether one broke the strain limit.
bool store_large_angle(const Model& m, State& st, const BeamConstants& kc, int n, Real max_strain) {
  const LinkLargeColumns& c = st.link_large;
  LinkHistoryColumns& hist = st.history;
  const AxisMap maps[3] = {axis_map(0), axis_map(1), axis_map(2)};
  bool over = false;
  for (int j = 0; j < n; ++j) {
    const int l = st.large_link[j];
    if (c[kLargeScalar][j] != 0) {
      over |= !(link_scalar(m, st, kc, l, st.large_force, j) <= max_strain);
    } else {
      hist[kUx][l] = c[kLargeUx][j], hist[kUy][l] = 0, hist[kUz][l] = 0;
      hist[kT1x][l] = c[kLargeT1x][j], hist[kT1y][l] = c[kLargeT1y][j], hist[kT1z][l] = c[kLargeT1z][j];
      hist[kT2x][l] = c[kLargeT2x][j], hist[kT2y][l] = c[kLargeT2y][j], hist[kT2z][l] = c[kLargeT2z][j];
      hist[kSmallAngle][l] = 0;
      const Real strain = std::abs(c[kLargeUx][j] * c[kLargeInvRest][j]);
      st.link_strain[l] = strain;
      over |= !(strain <= max_strain);
    }
    const AxisMap& a = maps[link_axis(m, l)];
    for (int x = 0; x < 6; ++x) {
      st.link_end_force[neg_end(l)].v[x] = st.large_force[record_column(kF1x, a, x)][j];
      st.link_end_force[pos_end(l)].v[x] = st.large_force[record_column(kF2x, a, x)][j];
    }
  }
  return over;
}

// Pass 3: the large-angle batch, computed and emptied. Returns whether a link broke the strain
// limit.
bool flush_large_angle(const Model& m, State& st, const BeamConstants& kc, Real max_strain) {
  const int n = st.n_large;
  if (n == 0) return false;
  // The loops run on whole vectors: up to a multiple of 8 rows. Those past n hold what an earlier
  // batch left there, or the zeros of make_state (NaNs from them cost nothing and go nowhere):
  // only the first n rows are stored.
  const int padded = (n + 7) / 8 * 8;
  large_angle_kinematics(st.large_gathered.view(), padded, st.link_large.view());
  large_angle_forces(kc, st.link_large.view(), st.large_in.view(), damping_valid(st), padded, st.large_force.view());
  st.n_large = 0;
  return store_large_angle(m, st, kc, n, max_strain);
}

// The block's force columns into the links' end records (LinkEndForce, model.h), in the voxels'
// own axes (from the links', `axis`): F1, M1 into the neg end's, F2, M2 into the pos end's, by
// transposes of groups of 8 links (lanes.h). A
// group past `count` reads rows the block has but does not use, and stores only the links it
// has. The float build writes whole records, the pads with copies of other numbers (a row past
// `count` may lend them its stale ones); the double build leaves the pads 0. Nothing reads them.
void store_end_forces(LinkForceColumns::ConstView f, const AxisMap& axis, LinkEndForce* __restrict out, int count) {
  std::array<const Real*, 6> ends[2];  // neg, pos
  for (int x = 0; x < 6; ++x)
    ends[0][x] = f[record_column(kF1x, axis, x)], ends[1][x] = f[record_column(kF2x, axis, x)];
  for (int k = 0; k < count; k += 8)
    for (int end = 0; end < 2; ++end)
      lanes::columns_to_records(ends[end], k, out[2 * k + end].v, 2 * LinkEndForce::kFields, std::min(8, count - k));
}

// Returns whether a link of the axis broke the strain limit. One compiled loop for the three axes:
// the gather and the records permute them (AxisMap).
bool links_of_axis(const Model& m, State& st, const BeamConstants& k, int axis) {
  const AxisMap map = axis_map(axis);
  const Real max_strain = static_cast<Real>(m.settings.max_strain);
  bool over = false;
  const LinkGatheredColumns::View g = st.link_gathered.view();
  const LinkLocalColumns::View c = st.link_local.view();
  LinkHistoryColumns& hist = st.history;
  for (int first = m.axis_begin[axis]; first < m.axis_begin[axis + 1]; first += kLinkBlock) {
    const int count = std::min(kLinkBlock, m.axis_begin[axis + 1] - first);
    gather(m, st, map, g, first, count);
    const BlockOut o{st.link_block_force.view(), hist.view(first), st.link_strain.data() + first};
    small_angle_kinematics(g, c, o, count);
    const BlockConstants link{m.link_modulus.data() + first, m.link_modulus_sqrt.data() + first,
                              m.link_damp_neg.data() + first, m.link_damp_pos.data() + first};
    const BlockFlags flags = small_angle_forces(link, k, damping_valid(st), max_strain, c, o, count);
    over |= flags.over;
    if (flags.scalar) {
      if (st.n_large + count > kLinkBlock) over |= flush_large_angle(m, st, k, max_strain);
      if (collect_large_angle(m, st, c, g, o, first, count) > 0)
        for (int j = 0; j < count; ++j)
          if (c[kScalar][j] == kToScalar)
            over |= !(link_scalar(m, st, k, first + j, st.link_block_force, j) <= max_strain);
    }
    store_end_forces(st.link_block_force.view(), map, st.link_end_force.data() + neg_end(first), count);
  }
  return over;
}

}  // namespace

void stage_links(const Model& m, State& st) {
  pack_voxels(m, st);
  const BeamConstants k(m.s);
  bool over = false;
  for (int axis = 0; axis < 3; ++axis) over |= links_of_axis(m, st, k, axis);
  over |= flush_large_angle(m, st, k, static_cast<Real>(m.settings.max_strain));  // the batch's last links
  st.history_valid = true;
  if (over) {
    const int worst = largest_strain_link(st);
    report_divergence(st, DivergenceCause::Strain, worst, largest_link_strain(st), m.settings.max_strain);
  }
}

}  // namespace evovox::physics
