// The Euler-Bernoulli beam forces of one link in its own frame (docs/model.md §2.2-2.3), shared by the
// vectorised small-angle path and the scalar path of stage_links.
#pragma once
#include "columns.h"
#include "real.h"
#include "vec.h"

namespace evovox::physics {

// A link's beam stiffnesses (docs/model.md §2.3): its E_L times the lattice pitch s's constants
// (s^2, s^3/12, s, s^2/2, s^3/6), and its dashpot weights, sqrt(E_L) times theirs (sqrt(s),
// sqrt(s^3/4), sqrt(s^5/72), sqrt(s^5/36)) times 1/2, as the dashpots act on half the change since
// the previous step (a power of two: folded in here, it rounds as it would there). Per link in
// the Model, computed in double and rounded to Real once, so that the step multiplies no constant
// into another (columns.h layout; BeamStiffness is one row).
enum BeamTerm : int { kEA, kA2, kB1, kB2, kB3, kDampA1, kDampB2, kDampA2, kDampB3, kBeamTerms };
using LinkBeamColumns = Columns<Real, kBeamTerms>;
struct BeamStiffness {
  Real ea, a2, b1, b2, b3, da1, db2, da2, db3;
};
// Row l of `beam`: the stiffnesses of a link of modulus E_L in a lattice of pitch s.
void set_beam_stiffness(LinkBeamColumns& beam, int l, double modulus, double s);
// Row k of the kBeamTerms columns from `first` on (the Model's, or a copy in a batch's layout).
template <class Layout, class Column>
[[gnu::always_inline]] inline BeamStiffness beam_row(const Layout& c, Column first, int k) {
  const auto at = [&](BeamTerm t) { return c[column_after(first, t)][k]; };
  return {at(kEA), at(kA2), at(kB1), at(kB2), at(kB3), at(kDampA1), at(kDampB2), at(kDampA2), at(kDampB3)};
}

// Voxelyze applies half of the rotational bond damping; this matches its measured modal damping.
inline constexpr Real kMomentDampingScale = 0.5;

using Vec3R = Vec3T<Real>;
using QuatR = QuatT<Real>;

struct BeamForces {
  Vec3R f1, m1, f2, m2;  // on the neg (1) and pos (2) ends, in the link frame
};

// inv_rest: 1 / rest length; u, t1, t2: displacement and end rotations; du, d1, d2: their change
// since the previous step; c_neg, c_pos: each end's 2 zeta sqrt(m) / dt, already zero when
// damping is skipped.
[[gnu::always_inline]] inline BeamForces beam_forces(const BeamStiffness& k, Real inv_rest, Vec3R u, Vec3R t1, Vec3R t2,
                                                     Vec3R du, Vec3R d1, Vec3R d2, Real c_neg, Real c_pos) {
  const Real strain = u.x * inv_rest;
  BeamForces r;
  r.f1 = {k.ea * strain, k.b1 * u.y - k.b2 * (t1.z + t2.z), k.b1 * u.z + k.b2 * (t1.y + t2.y)};
  r.m1 = {k.a2 * (t2.x - t1.x), -k.b2 * u.z - k.b3 * (2 * t1.y + t2.y), k.b2 * u.y - k.b3 * (2 * t1.z + t2.z)};
  r.m2 = {k.a2 * (t1.x - t2.x), -k.b2 * u.z - k.b3 * (t1.y + 2 * t2.y), k.b2 * u.y - k.b3 * (t1.z + 2 * t2.z)};
  // Dashpots on half the change (in the weights), with sqrt-stiffness weights.
  const Vec3R fd{k.da1 * du.x, k.da1 * du.y - k.db2 * (d1.z + d2.z), k.da1 * du.z + k.db2 * (d1.y + d2.y)};
  const Vec3R md1{k.da2 * (d2.x - d1.x), -k.db2 * du.z - k.db3 * (2 * d1.y + d2.y), k.db2 * du.y - k.db3 * (2 * d1.z + d2.z)};
  const Vec3R md2{k.da2 * (d1.x - d2.x), -k.db2 * du.z - k.db3 * (d1.y + 2 * d2.y), k.db2 * du.y - k.db3 * (d1.z + 2 * d2.z)};
  r.f2 = -r.f1 - c_pos * fd;
  r.f1 += c_neg * fd;
  r.m1 += (kMomentDampingScale * c_neg) * md1;
  r.m2 += (kMomentDampingScale * c_pos) * md2;
  return r;
}

}  // namespace evovox::physics
