// Semi-implicit Euler for every voxel, the friction fix-up, fixed DOFs, and divergence checks.
#include <cmath>

#include "stages.h"

namespace evovox::physics {
namespace {

// Finds and reports the first voxel that broke a limit (only runs once a check has failed).
void report_bad_voxel(const Model& m, State& st) {
  const double max_speed2 = m.settings.max_speed * m.settings.max_speed;
  for (int i = 0; i < m.n_voxels; ++i) {
    const Vec3 p = st.lin_mom[i], x = st.position[i], L = st.ang_mom[i];
    const double v2 = dot(p, p) * m.inv_mass[i] * m.inv_mass[i];
    if (!std::isfinite(v2) || !std::isfinite(x.x + x.y + x.z + L.x + L.y + L.z))
      return report_divergence(st, "voxel %d has a non-finite position or momentum", i);
    if (v2 > max_speed2)
      return report_divergence(st, "voxel %d speed %g m/s exceeds the limit %g m/s", i, std::sqrt(v2),
                               m.settings.max_speed);
  }
}

}  // namespace

void stage_integrate(const Model& m, State& st) {
  const double dt = m.dt, max_speed2 = m.settings.max_speed * m.settings.max_speed;
  // Raw pointers and component-wise stores: no aliasing reloads, no partial-struct copies.
  Vec3* __restrict pos = st.position.data();
  Vec3* __restrict mom = st.lin_mom.data();
  Vec3* __restrict ang = st.ang_mom.data();
  Quat* __restrict ori = st.orientation.data();
  Flag* __restrict stuck = st.stuck.data();
  const Vec3* __restrict force = st.force.data();
  const Vec3* __restrict moment = st.moment.data();
  const Vec3* __restrict friction = st.friction.data();
  const Flag* __restrict contact = st.in_contact.data();
  const double* __restrict inv_mass = m.inv_mass.data();
  const double* __restrict inv_inertia = m.inv_inertia.data();
  double worst = 0.0;  // largest v^2 / limit^2, NaN-propagating through the sum below
  double finite = 0.0;
  for (int i = 0; i < m.n_voxels; ++i) {
    double px = mom[i].x + dt * force[i].x, py = mom[i].y + dt * force[i].y, pz = mom[i].z + dt * force[i].z;
    const double k = dt * inv_mass[i];
    double mx = k * px, my = k * py;
    if (contact[i]) {
      // Friction that would reverse the horizontal motion this step sticks the voxel instead.
      const double work = friction[i].x * mx + friction[i].y * my;
      const double ke = 0.5 * inv_mass[i] * (px * px + py * py);
      const Flag now_stuck = stuck[i] | (ke + work <= 0);
      stuck[i] = now_stuck;
      const double keep = now_stuck ? 0.0 : 1.0;
      px *= keep, py *= keep, mx *= keep, my *= keep;
    }
    mom[i].x = px, mom[i].y = py, mom[i].z = pz;
    pos[i].x += mx, pos[i].y += my, pos[i].z += k * pz;

    const double Lx = ang[i].x + dt * moment[i].x, Ly = ang[i].y + dt * moment[i].y, Lz = ang[i].z + dt * moment[i].z;
    ang[i].x = Lx, ang[i].y = Ly, ang[i].z = Lz;
    const double r = dt * inv_inertia[i];
    const Quat q = renormalized(from_rotation_vector({r * Lx, r * Ly, r * Lz}) * ori[i]);
    ori[i].w = q.w, ori[i].x = q.x, ori[i].y = q.y, ori[i].z = q.z;

    const double v2 = (px * px + py * py + pz * pz) * inv_mass[i] * inv_mass[i];
    worst = v2 > worst ? v2 : worst;
    finite += (pos[i].x + pos[i].y + pos[i].z) + (Lx + Ly + Lz) + v2;  // NaN or Inf sticks
  }
  for (int i : m.fixed_voxels) {  // held at the initial pose
    st.position[i] = m.initial_position[i];
    st.orientation[i] = Quat{};
    st.lin_mom[i] = {};
    st.ang_mom[i] = {};
  }
  if (!(worst <= max_speed2) || !std::isfinite(finite)) report_bad_voxel(m, st);
}

}  // namespace evovox::physics
