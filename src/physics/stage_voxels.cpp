// The per-voxel update (MODEL.md 2.8 step 3), one pass over the voxels: the sum of the six faces'
// link forces (body frame, rotated once to world), external loads, gravity, global damping, the
// fluid and contact forces already accumulated this step, then floor contact and friction
// (MODEL.md 2.4, which needs every other force), semi-implicit Euler with the friction fix-up,
// fixed voxels, and the divergence checks.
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

void stage_clear_forces(const Model& m, State& st) {
  for (int i = 0; i < m.n_voxels; ++i) st.force[i] = st.moment[i] = Vec3{};
}

void stage_voxels(const Model& m, State& st) {
  const double dt = m.dt, max_speed2 = m.settings.max_speed * m.settings.max_speed;
  const double g = m.settings.gravity ? m.settings.gravity_acc : 0.0;
  const bool floor = m.settings.floor;
  const LinkColumns& lf = st.link_force;
  // Raw pointers and component-wise stores: no aliasing reloads, no partial-struct copies.
  Vec3* __restrict pos = st.position.data();
  Vec3* __restrict mom = st.lin_mom.data();
  Vec3* __restrict ang = st.ang_mom.data();
  Quat* __restrict ori = st.orientation.data();
  Flag* __restrict stuck = st.stuck.data();
  const Vec3* __restrict acc_force = st.force.data();
  const Vec3* __restrict acc_moment = st.moment.data();
  const double* __restrict rest = st.rest_size.data();
  const double* __restrict inv_mass = m.inv_mass.data();
  const double* __restrict inv_inertia = m.inv_inertia.data();
  double worst = 0.0;   // largest v^2
  double finite = 0.0;  // NaN or Inf in any voxel sticks here
  for (int i = 0; i < m.n_voxels; ++i) {
    // Link forces through the six faces: + faces (even) see this voxel as the neg end (F1, M1).
    Vec3 fb{}, mb{};
    const int32_t* row = &m.face_row[6 * i];
    for (int face = 0; face < 6; ++face) {
      const int c = face % 2 == 0 ? kF1x : kF2x, l = row[face];
      fb += Vec3{lf[c][l], lf[c + 1][l], lf[c + 2][l]};
      mb += Vec3{lf[c + 3][l], lf[c + 4][l], lf[c + 5][l]};
    }
    const Quat q = ori[i];
    const Vec3 p0 = mom[i], L0 = ang[i];
    Vec3 f = rotate(q, fb) + m.ext_force[i] + acc_force[i] - (m.global_damp_lin[i] * inv_mass[i]) * p0;
    const Vec3 mo = rotate(q, mb) + m.ext_moment[i] + acc_moment[i] - (m.global_damp_ang[i] * inv_inertia[i]) * L0;
    f.z += m.mass[i] * g;

    // Floor: penalty normal force with a dashpot; Coulomb friction with a stick/slip state.
    bool contact = false;
    double fric_x = 0, fric_y = 0;
    if (floor) {
      const double pen = 0.5 * (rest[i] - m.s) - pos[i].z;
      contact = pen >= 0;
      if (contact) {
        const double normal = m.floor_stiffness[i] * pen;  // the spring part carries friction
        f.z += normal - m.contact_damping[i] * inv_mass[i] * p0.z;
        if (stuck[i]) {
          if (std::sqrt(f.x * f.x + f.y * f.y) > m.mu_static[i] * normal) stuck[i] = 0;  // breaks loose
        } else {
          const double ph = std::sqrt(p0.x * p0.x + p0.y * p0.y);
          if (ph > 0) {
            const double k = -m.mu_kinetic[i] * normal / ph;
            fric_x = k * p0.x, fric_y = k * p0.y;
            f.x += fric_x, f.y += fric_y;
          }
        }
      } else {
        stuck[i] = 0;  // out of contact: slipping
      }
    }

    // Semi-implicit Euler.
    double px = p0.x + dt * f.x, py = p0.y + dt * f.y;
    const double pz = p0.z + dt * f.z;
    const double k = dt * inv_mass[i];
    double mx = k * px, my = k * py;
    if (contact) {
      // Friction that would reverse the horizontal motion this step sticks the voxel instead.
      const double work = fric_x * mx + fric_y * my;
      const double ke = 0.5 * inv_mass[i] * (px * px + py * py);
      const Flag now_stuck = stuck[i] | (ke + work <= 0);
      stuck[i] = now_stuck;
      const double keep = now_stuck ? 0.0 : 1.0;
      px *= keep, py *= keep, mx *= keep, my *= keep;
    }
    mom[i].x = px, mom[i].y = py, mom[i].z = pz;
    pos[i].x += mx, pos[i].y += my, pos[i].z += k * pz;

    const double Lx = L0.x + dt * mo.x, Ly = L0.y + dt * mo.y, Lz = L0.z + dt * mo.z;
    ang[i].x = Lx, ang[i].y = Ly, ang[i].z = Lz;
    const double r = dt * inv_inertia[i];
    const Quat qn = renormalized(from_rotation_vector({r * Lx, r * Ly, r * Lz}) * q);
    ori[i].w = qn.w, ori[i].x = qn.x, ori[i].y = qn.y, ori[i].z = qn.z;

    const double v2 = (px * px + py * py + pz * pz) * inv_mass[i] * inv_mass[i];
    worst = v2 > worst ? v2 : worst;
    finite += (pos[i].x + pos[i].y + pos[i].z) + (Lx + Ly + Lz) + v2;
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
