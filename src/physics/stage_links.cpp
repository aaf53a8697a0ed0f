// Beam forces of every link (MODEL.md 2.2-2.3), written to per-link slots in each end voxel's
// body frame. Links are independent, so the order does not matter.
#include <cmath>

#include "link_frame.h"
#include "stages.h"

namespace evovox::physics {
namespace {

// Voxelyze applies half of the rotational bond damping; this matches its measured modal damping.
constexpr double kMomentDampingScale = 0.5;

template <int Axis>
void links_of_axis(const Model& m, State& st, int begin, int end) {
  const double s = m.s, area = s * s;
  double max_strain = st.max_abs_strain;
  for (int l = begin; l < end; ++l) {
    const int n = m.link_neg[l], p = m.link_pos[l];
    const double rest_length = 0.5 * (st.rest_size[n] + st.rest_size[p]);
    uint8_t small = st.small_angle[l];
    const LinkFrame f = link_frame(Axis, st.position[n], st.orientation[n], st.position[p],
                                   st.orientation[p], rest_length, small);
    const bool damp = st.damping_valid[l] && small == st.small_angle[l];
    st.small_angle[l] = small;

    const double E = m.link_modulus[l];
    const double a2 = E * s * s * s / 12.0, b1 = E * s, b2 = E * s * s / 2.0, b3 = E * s * s * s / 6.0;
    const Vec3 u = f.u, t1 = f.theta1, t2 = f.theta2;
    const double strain = u.x / rest_length;
    max_strain = std::fmax(max_strain, std::abs(strain));

    Vec3 f1{E * strain * area, b1 * u.y - b2 * (t1.z + t2.z), b1 * u.z + b2 * (t1.y + t2.y)};
    Vec3 f2 = -f1;
    Vec3 m1{a2 * (t2.x - t1.x), -b2 * u.z - b3 * (2 * t1.y + t2.y), b2 * u.y - b3 * (2 * t1.z + t2.z)};
    Vec3 m2{a2 * (t1.x - t2.x), -b2 * u.z - b3 * (t1.y + 2 * t2.y), b2 * u.y - b3 * (t1.z + 2 * t2.z)};

    if (damp) {
      // Dashpots on half the change since the previous step, with sqrt-stiffness weights.
      const double sa1 = std::sqrt(E * s), sb1 = sa1, sb2 = std::sqrt(b2 * s / 2.0);
      const double sa2 = std::sqrt(a2 * s * s / 6.0), sb3 = std::sqrt(b3 * s * s / 6.0);
      const Vec3 du = 0.5 * (u - st.prev_u[l]);
      const Vec3 d1 = 0.5 * (t1 - st.prev_theta1[l]), d2 = 0.5 * (t2 - st.prev_theta2[l]);
      const Vec3 fd{sa1 * du.x, sb1 * du.y - sb2 * (d1.z + d2.z), sb1 * du.z + sb2 * (d1.y + d2.y)};
      const Vec3 md1{sa2 * (d2.x - d1.x), -sb2 * du.z - sb3 * (2 * d1.y + d2.y), sb2 * du.y - sb3 * (2 * d1.z + d2.z)};
      const Vec3 md2{sa2 * (d1.x - d2.x), -sb2 * du.z - sb3 * (d1.y + 2 * d2.y), sb2 * du.y - sb3 * (d1.z + 2 * d2.z)};
      const double cn = m.bond_damp_mult[n], cp = m.bond_damp_mult[p];
      f1 += cn * fd;
      f2 -= cp * fd;
      m1 += (kMomentDampingScale * cn) * md1;
      m2 += (kMomentDampingScale * cp) * md2;
    }
    st.prev_u[l] = u;
    st.prev_theta1[l] = t1;
    st.prev_theta2[l] = t2;
    st.damping_valid[l] = 1;

    st.f_neg[l] = from_link_axis(Axis, rotate_inv(f.to_neg_frame, f1));
    st.m_neg[l] = from_link_axis(Axis, rotate_inv(f.to_neg_frame, m1));
    st.f_pos[l] = from_link_axis(Axis, rotate_inv(f.to_pos_frame, f2));
    st.m_pos[l] = from_link_axis(Axis, rotate_inv(f.to_pos_frame, m2));
  }
  st.max_abs_strain = max_strain;
}

}  // namespace

void stage_links(const Model& m, State& st) {
  st.max_abs_strain = 0.0;
  links_of_axis<0>(m, st, m.axis_begin[0], m.axis_begin[1]);
  links_of_axis<1>(m, st, m.axis_begin[1], m.axis_begin[2]);
  links_of_axis<2>(m, st, m.axis_begin[2], m.axis_begin[3]);
  if (!(st.max_abs_strain <= m.settings.max_strain))
    report_divergence(st, "link strain %g exceeds the limit %g", st.max_abs_strain, m.settings.max_strain);
}

}  // namespace evovox::physics
