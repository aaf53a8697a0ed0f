// The Euler-Bernoulli beam forces of one link in its own frame (docs/model.md §2.2-2.3), shared by the
// vectorised small-angle path and the scalar path of stage_links.
#pragma once
#include "real.h"
#include "vec.h"

namespace evovox::physics {

// Constants of the lattice pitch s: stiffness terms are E_L times these, dashpot weights
// sqrt(E_L) times the half_sqrt_ ones. The dashpots act on half the change since the previous
// step; the half is in their weights (exact: a power of two), which saves the beam a
// multiplication per component.
// In Real (real.h), computed in double.
struct BeamConstants {
  Real area, a2, b1, b2, b3;  // s^2, s^3/12, s, s^2/2, s^3/6
  // 1/2 of sqrt(s), sqrt(s^3/4), sqrt(s^5/72), sqrt(s^5/36)
  Real half_sqrt_a1, half_sqrt_b2, half_sqrt_a2, half_sqrt_b3;
  explicit BeamConstants(double s);
};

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
[[gnu::always_inline]] inline BeamForces beam_forces(const BeamConstants& k, Real E, Real sqrt_e, Real inv_rest,
                                                     Vec3R u, Vec3R t1, Vec3R t2, Vec3R du, Vec3R d1, Vec3R d2,
                                                     Real c_neg, Real c_pos) {
  const Real a2 = E * k.a2, b1 = E * k.b1, b2 = E * k.b2, b3 = E * k.b3;
  const Real strain = u.x * inv_rest;
  BeamForces r;
  r.f1 = {E * strain * k.area, b1 * u.y - b2 * (t1.z + t2.z), b1 * u.z + b2 * (t1.y + t2.y)};
  r.m1 = {a2 * (t2.x - t1.x), -b2 * u.z - b3 * (2 * t1.y + t2.y), b2 * u.y - b3 * (2 * t1.z + t2.z)};
  r.m2 = {a2 * (t1.x - t2.x), -b2 * u.z - b3 * (t1.y + 2 * t2.y), b2 * u.y - b3 * (t1.z + 2 * t2.z)};
  // Dashpots on half the change since the previous step, with sqrt-stiffness weights.
  const Real sa1 = sqrt_e * k.half_sqrt_a1, sb2 = sqrt_e * k.half_sqrt_b2, sa2 = sqrt_e * k.half_sqrt_a2,
             sb3 = sqrt_e * k.half_sqrt_b3;
  const Vec3R fd{sa1 * du.x, sa1 * du.y - sb2 * (d1.z + d2.z), sa1 * du.z + sb2 * (d1.y + d2.y)};
  const Vec3R md1{sa2 * (d2.x - d1.x), -sb2 * du.z - sb3 * (2 * d1.y + d2.y), sb2 * du.y - sb3 * (2 * d1.z + d2.z)};
  const Vec3R md2{sa2 * (d1.x - d2.x), -sb2 * du.z - sb3 * (d1.y + 2 * d2.y), sb2 * du.y - sb3 * (d1.z + 2 * d2.z)};
  r.f2 = -r.f1 - c_pos * fd;
  r.f1 += c_neg * fd;
  r.m1 += (kMomentDampingScale * c_neg) * md1;
  r.m2 += (kMomentDampingScale * c_pos) * md2;
  return r;
}

}  // namespace evovox::physics
