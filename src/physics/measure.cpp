#include "measure.h"

#include "link_frame.h"

namespace evovox::physics {

std::vector<Vec3> body_centres(const Model& m, const State& st) {
  std::vector<Vec3> sum(m.n_bodies);
  std::vector<double> mass(m.n_bodies, 0.0);
  for (int i = 0; i < m.n_voxels; ++i) {
    sum[m.body[i]] += m.mass[i] * st.position[i];
    mass[m.body[i]] += m.mass[i];
  }
  for (int b = 0; b < m.n_bodies; ++b) sum[b] = (1.0 / mass[b]) * sum[b];
  return sum;
}

Vec3 centre_of_mass(const Model& m, const State& st) {
  Vec3 sum{};
  double mass = 0;
  for (int i = 0; i < m.n_voxels; ++i) {
    sum += m.mass[i] * st.position[i];
    mass += m.mass[i];
  }
  return (1.0 / mass) * sum;
}

double kinetic_energy(const Model& m, const State& st) {
  double e = 0;
  for (int i = 0; i < m.n_voxels; ++i)
    e += 0.5 *
         (dot(st.lin_mom[i], st.lin_mom[i]) * m.inv_mass[i] + dot(st.ang_mom[i], st.ang_mom[i]) * m.inv_inertia[i]);
  return e;
}

double gravity_energy(const Model& m, const State& st) {
  if (!m.settings.gravity) return 0.0;
  double e = 0;
  const Vec3 g = m.gravity;  // on a slope, tilted: the height that counts is along -g
  for (int i = 0; i < m.n_voxels; ++i) {
    const Vec3 x = st.position[i];
    e -= m.mass[i] * g.z * x.z + (m.gravity_tilted ? m.mass[i] * (g.x * x.x + g.y * x.y) : 0.0);
  }
  return e;
}

double elastic_energy(const Model& m, const State& st) {
  // The quadratic form whose negative gradient is the link forces of stage_links.
  const double s = m.s;
  double e = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int l = m.axis_begin[axis]; l < m.axis_begin[axis + 1]; ++l) {
      const int n = m.link_neg[l], p = m.link_pos[l];
      const double rest = 0.5 * (st.rest_size[n] + st.rest_size[p]);
      Flag mode = link_small_angle(st, l);
      const Quat qn = st.orientation[n], qp = st.orientation[p];
      const LinkFrame<double> f = link_frame(axis, Vec3(st.position[p]) - st.position[n], qn, qp, rest, mode);
      const double E = link_modulus_of(m, l);
      const double a2 = E * s * s * s / 12.0, b1 = E * s, b2 = E * s * s / 2.0, b3 = E * s * s * s / 6.0;
      const Vec3 u = f.u, t1 = f.theta1, t2 = f.theta2;
      e += 0.5 * E * s * s / rest * u.x * u.x;
      e += 0.5 * a2 * (t2.x - t1.x) * (t2.x - t1.x);
      e += 0.5 * b1 * u.y * u.y - b2 * u.y * (t1.z + t2.z) + b3 * (t1.z * t1.z + t1.z * t2.z + t2.z * t2.z);
      e += 0.5 * b1 * u.z * u.z + b2 * u.z * (t1.y + t2.y) + b3 * (t1.y * t1.y + t1.y * t2.y + t2.y * t2.y);
    }
  return e;
}

double floor_energy(const Model& m, const State& st) {
  if (!m.settings.floor) return 0.0;
  double e = 0;
  for (int i = 0; i < m.n_voxels; ++i) {
    const double pen = 0.5 * (st.rest_size[i] - m.s) - st.position[i].z;
    if (pen > 0) e += 0.5 * m.floor_stiffness[i] * pen * pen;
  }
  return e;
}

}  // namespace evovox::physics
