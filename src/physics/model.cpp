// compile_model: validate a SceneDef and lay it out as flat arrays.
#include "model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <unordered_map>

#include "base/error.h"
#include "base/text.h"
#include "fluid_model.h"

namespace evovox::physics {
namespace {

[[noreturn]] void fail(const std::string& what) { throw InputError(what); }

// A number the engine's arithmetic cannot hold (Lattice_Dim 1e300, GravAcc -1e308, a phase of
// 1e308 radians) is bad input, refused here, not a divergence at step 0 (docs/reliability.md).
bool holds(double v) { return std::isfinite(v) && std::isfinite(static_cast<Real>(v)); }

void check_holds(double v, const std::string& what) {
  if (!holds(v)) fail(what + " must be a finite number in the engine's precision, got " + format_double(v));
}

void check_settings_hold(const Settings& st) {
  check_holds(st.voxel_size, "voxel size");
  check_holds(st.dt_frac, "DtFrac");
  check_holds(st.gravity_acc, "gravity");
  check_holds(st.temp_period, "temperature period");
  check_holds(st.temp_offset, "temperature offset");
  check_holds(st.collision_margin, "collision margin");
  for (const double zeta : {st.bond_damping, st.collision_damping, st.global_damping})
    check_holds(zeta, "a damping ratio");
  check_holds(st.fluid.density, "fluid density");
  check_holds(st.fluid.drag_coefficient, "fluid drag coefficient");
  check_holds(st.fluid.viscosity, "fluid viscosity");
}

// A voxel's mass, moment of inertia and stiffness, from the material and the voxel size, must be
// positive numbers the engine can hold (a density of 1e-300 makes a mass of 0).
void check_voxel_of(const Material& mat, double s, const std::string& where) {
  const double mass = mat.density * s * s * s, inertia = mass * s * s / 6.0, stiffness = mat.youngs_modulus * s;
  for (const auto& [v, name] : {std::pair{mass, "mass (density x voxel size^3)"},
                                std::pair{inertia, "moment of inertia (mass x voxel size^2 / 6)"},
                                std::pair{stiffness, "stiffness (Young's modulus x voxel size)"}}) {
    if (!(holds(v) && static_cast<Real>(v) > 0))
      fail(where + ": a voxel's " + name + " is " + format_double(v) + ", not a positive finite number");
  }
  check_holds(mat.cte, where + ": CTE");
}

void validate(const SceneDef& scene) {
  const Settings& st = scene.settings;
  check_settings_hold(st);
  if (!(st.voxel_size > 0)) fail("voxel size must be > 0, got " + std::to_string(st.voxel_size));
  if (!(st.dt_frac > 0)) fail("DtFrac must be > 0, got " + std::to_string(st.dt_frac));
  if (st.bond_damping < 0 || st.collision_damping < 0 || st.global_damping < 0) fail("damping ratios must be >= 0");
  if (!(st.fluid.viscosity >= 0)) fail("fluid viscosity must be >= 0");
  if (!(st.temp_period > 0)) fail("temperature period must be > 0");
  if (!(st.collision_margin > 0)) fail("collision margin must be > 0");
  if (!(st.floor_slope >= 0 && st.floor_slope < 90)) fail("floor slope must be in [0, 90) degrees");
  if (!std::isfinite(st.floor_slope_direction)) fail("floor slope direction must be finite");
  if (!(st.friction_scale >= 0 && std::isfinite(st.friction_scale))) fail("friction scale must be finite and >= 0");
  for (double u : st.fluid.current)
    if (!std::isfinite(u)) fail("fluid current must be finite");
  for (int a = 0; a < 3; ++a)
    if (scene.lattice[a] < 1) fail("lattice dimensions must be >= 1");
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    const Material& mat = scene.materials[m];
    const std::string where = "material " + std::to_string(m) + " (" + mat.name + ")";
    if (!(mat.youngs_modulus > 0)) fail(where + ": Young's modulus must be > 0");
    if (!(mat.density > 0)) fail(where + ": density must be > 0");
    if (mat.poisson_ratio != 0.0)
      fail(where + ": Poisson ratio must be 0 (volume effects are not modelled), got " +
           std::to_string(mat.poisson_ratio));
    if (mat.mu_static < 0 || mat.mu_kinetic < 0) fail(where + ": friction must be >= 0");
    check_holds(mat.mu_static + mat.mu_kinetic, where + ": friction");
    check_voxel_of(mat, st.voxel_size, where);
  }
  for (size_t i = 0; i < scene.voxels.size(); ++i) {
    check_holds(scene.voxels[i].amplitude, "voxel " + std::to_string(i) + ": actuation amplitude");
    check_holds(scene.voxels[i].phase, "voxel " + std::to_string(i) + ": actuation phase");
  }
  if (scene.voxels.empty()) fail("the scene has no voxels");
}

void find_bodies(Model& m) {
  // Union of link-connected voxels by flood fill; voxel order is ascending lattice index, so the
  // first unvisited voxel is its body's lowest index.
  m.body.assign(m.n_voxels, -1);
  std::vector<int> stack;
  for (int seed = 0; seed < m.n_voxels; ++seed) {
    if (m.body[seed] >= 0) continue;
    const int id = m.n_bodies++;
    m.body_label.push_back(m.lattice_index[seed]);
    m.body[seed] = id;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int f = 0; f < 6; ++f) {
        const int l = m.voxel_link[6 * v + f];
        if (l == kNoLink) continue;
        const int o = (f % 2 == 0) ? m.link_pos[l] : m.link_neg[l];
        if (m.body[o] < 0) {
          m.body[o] = id;
          stack.push_back(o);
        }
      }
    }
  }
}

// The voxels within kNearHops link hops of v, their depth[] set (the caller resets it); frontier
// and next are scratch.
void reach_within_hops(const Model& m, int v, std::vector<int>& depth, std::vector<int>& reached,
                       std::vector<int>& frontier, std::vector<int>& next) {
  frontier.assign(1, v);
  depth[v] = 0;
  reached.assign(1, v);
  for (int d = 1; d <= kNearHops && !frontier.empty(); ++d) {
    next.clear();
    for (int u : frontier)
      for (int f = 0; f < 6; ++f) {
        const int l = m.voxel_link[6 * u + f];
        if (l == kNoLink) continue;
        const int o = (f % 2 == 0) ? m.link_pos[l] : m.link_neg[l];
        if (depth[o] < 0) {
          depth[o] = d;
          next.push_back(o);
          reached.push_back(o);
        }
      }
    frontier.swap(next);
  }
}

// The voxel at lattice cell c, or -1 (voxels are in ascending lattice index).
int voxel_at(const Model& m, const std::array<int, 3>& lattice, const std::array<int, 3>& c) {
  for (int a = 0; a < 3; ++a)
    if (c[a] < 0 || c[a] >= lattice[a]) return -1;
  const int index = c[0] + lattice[0] * (c[1] + lattice[1] * c[2]);
  const auto it = std::lower_bound(m.lattice_index.begin(), m.lattice_index.end(), index);
  return it != m.lattice_index.end() && *it == index ? static_cast<int>(it - m.lattice_index.begin()) : -1;
}

// Voxels fewer than 6 link hops apart in one body never collide (docs/model.md §2.5). A link joins
// face neighbours, so such voxels are at most 5 lattice steps apart (|dx| + |dy| + |dz| <= 5); the
// Model keeps, per surface voxel, only the surface voxels of its body within 5 steps that are 6 or
// more hops away (a body that bends back on itself), the exceptions to that rule. Most lists are
// empty, so the contact search tests a pair with a subtraction, not a search of every near voxel.
void find_hop_exceptions(Model& m, const std::array<int, 3>& lattice) {
  constexpr int r = kNearHops;
  m.hop_exception_begin.assign(m.n_voxels + 1, 0);
  std::vector<int> depth(m.n_voxels, -1), reached, frontier, next;
  for (int v = 0; v < m.n_voxels; ++v) {
    m.hop_exception_begin[v] = static_cast<int32_t>(m.hop_exceptions.size());
    if (!m.is_surface[v]) continue;
    reach_within_hops(m, v, depth, reached, frontier, next);
    // z, then y, then x: ascending lattice index, so each list comes out sorted.
    for (int dz = -r; dz <= r; ++dz)
      for (int dy = -(r - std::abs(dz)); dy <= r - std::abs(dz); ++dy) {
        const int rx = r - std::abs(dz) - std::abs(dy);  // |dx| + |dy| + |dz| <= r
        for (int dx = -rx; dx <= rx; ++dx) {
          const int o = voxel_at(m, lattice, {m.cell[v][0] + dx, m.cell[v][1] + dy, m.cell[v][2] + dz});
          if (o >= 0 && o != v && m.is_surface[o] && m.body[o] == m.body[v] && depth[o] < 0)
            m.hop_exceptions.push_back(o);
        }
      }
    for (int o : reached) depth[o] = -1;
  }
  m.hop_exception_begin[m.n_voxels] = static_cast<int32_t>(m.hop_exceptions.size());
}

}  // namespace

double recommended_dt(const Model& m) {
  double omega2 = 0.0;
  for (int l = 0; l < m.n_links(); ++l) {
    const double k = link_modulus_of(m, l) * m.s;
    omega2 = std::max(omega2, k / std::min(m.mass[m.link_neg[l]], m.mass[m.link_pos[l]]));
  }
  for (int v = 0; v < m.n_voxels; ++v) {  // a voxel with no link: its own E s / m
    bool lone = true;
    for (int f = 0; f < 6; ++f) lone = lone && m.voxel_link[6 * v + f] == kNoLink;
    if (lone) omega2 = std::max(omega2, m.youngs[v] * m.s / m.mass[v]);
  }
  return 1.0 / (2.0 * std::numbers::pi * std::sqrt(omega2));
}

namespace {

Model compile(const SceneDef& scene) {
  validate(scene);
  Model m;
  m.settings = scene.settings;
  m.gravity = gravity_vector(scene.settings);
  m.gravity_tilted = scene.settings.gravity && scene.settings.floor_slope != 0;
  m.fluid_current = scene.settings.fluid.current != std::array<double, 3>{};
  m.s = scene.settings.voxel_size;
  const double s = m.s;
  const auto [X, Y, Z] = scene.lattice;

  // Voxels in ascending lattice index.
  std::vector<int> order(scene.voxels.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto index_of = [&](const VoxelDef& v) { return v.cell[0] + X * (v.cell[1] + Y * v.cell[2]); };
  for (size_t i = 0; i < scene.voxels.size(); ++i) {
    const VoxelDef& v = scene.voxels[i];
    for (int a = 0; a < 3; ++a)
      if (v.cell[a] < 0 || v.cell[a] >= scene.lattice[a])
        fail("voxel " + std::to_string(i) + ": cell (" + std::to_string(v.cell[0]) + "," + std::to_string(v.cell[1]) +
             "," + std::to_string(v.cell[2]) + ") is outside the lattice");
    if (v.material < 0 || v.material >= static_cast<int>(scene.materials.size()))
      fail("voxel " + std::to_string(i) + ": material index " + std::to_string(v.material) +
           " is beyond the palette of " + std::to_string(scene.materials.size()));
  }
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return index_of(scene.voxels[a]) < index_of(scene.voxels[b]); });
  for (size_t i = 1; i < order.size(); ++i)
    if (index_of(scene.voxels[order[i]]) == index_of(scene.voxels[order[i - 1]]))
      fail("two voxels share the cell with lattice index " + std::to_string(index_of(scene.voxels[order[i]])));

  const int n = m.n_voxels = static_cast<int>(order.size());
  std::unordered_map<int, int> voxel_at;  // lattice index -> voxel
  voxel_at.reserve(n * 2);
  const double zeta_g = scene.settings.global_damping, zeta_c = scene.settings.collision_damping;
  m.ext_force.assign(n, Vec3{});
  m.ext_moment.assign(n, Vec3{});
  for (int i = 0; i < n; ++i) {
    const VoxelDef& v = scene.voxels[order[i]];
    const Material& mat = scene.materials[v.material];
    const double mass = mat.density * s * s * s, inertia = mass * s * s / 6.0, E = mat.youngs_modulus;
    m.cell.push_back(v.cell);
    m.lattice_index.push_back(index_of(v));
    voxel_at[index_of(v)] = i;
    m.material.push_back(v.material);
    m.mass.push_back(mass);
    m.inv_mass.push_back(1.0 / mass);
    m.inertia.push_back(inertia);
    m.inv_inertia.push_back(1.0 / inertia);
    m.youngs.push_back(E);
    m.cte.push_back(mat.cte);
    const double friction = scene.settings.friction ? scene.settings.friction_scale : 0.0;
    m.mu_static.push_back(friction * mat.mu_static);
    m.mu_kinetic.push_back(friction * mat.mu_kinetic);
    m.amplitude.push_back(v.amplitude);
    m.phase.push_back(v.phase);
    m.fixed.push_back(mat.fixed ? 1 : 0);
    m.initial_position.push_back({v.cell[0] * s, v.cell[1] * s, v.cell[2] * s});
    m.initial_velocity.push_back({v.velocity[0], v.velocity[1], v.velocity[2]});
    m.ext_force[i] = Vec3{v.ext_force[0], v.ext_force[1], v.ext_force[2]};
    m.ext_moment[i] = Vec3{v.ext_moment[0], v.ext_moment[1], v.ext_moment[2]};
    m.global_damp_lin.push_back(zeta_g * 2.0 * std::sqrt(mass * E * s));
    m.global_damp_ang.push_back(zeta_g * 2.0 * std::sqrt(inertia * E * s * s * s));
    m.floor_stiffness.push_back(2.0 * E * s);
    m.contact_damping.push_back(zeta_c * 2.0 * std::sqrt(mass * E * s));
    const double temp_bound = std::abs(scene.settings.temp_offset) + std::abs(v.amplitude);
    m.max_rest_size = std::max(m.max_rest_size, s * (1.0 + std::abs(mat.cte) * temp_bound));
  }

  // Links between face-adjacent voxels of the same group, grouped by axis.
  m.voxel_link.assign(6 * n, kNoLink);
  for (int axis = 0; axis < 3; ++axis) {
    m.axis_begin[axis] = m.n_links();
    for (int i = 0; i < n; ++i) {
      std::array<int, 3> c = m.cell[i];
      if (++c[axis] >= scene.lattice[axis]) continue;
      const auto it = voxel_at.find(c[0] + X * (c[1] + Y * c[2]));
      if (it == voxel_at.end()) continue;
      const int j = it->second;
      if (scene.voxels[order[i]].group != scene.voxels[order[j]].group) continue;
      const int l = m.n_links();
      const double modulus = link_modulus_of(m.youngs[i], m.youngs[j]);
      m.link_neg.push_back(i);
      m.link_pos.push_back(j);
      m.link_modulus.push_back(static_cast<Real>(modulus));
      m.link_modulus_sqrt.push_back(static_cast<Real>(std::sqrt(modulus)));
      m.voxel_link[6 * i + 2 * axis] = l;      // i is the neg end: its + face
      m.voxel_link[6 * j + 2 * axis + 1] = l;  // j is the pos end: its - face
    }
  }
  m.axis_begin[3] = m.n_links();
  for (int l = 0; l < m.n_links(); ++l) {
    m.link_neg_at.push_back(4 * m.link_neg[l]);
    m.link_pos_at.push_back(4 * m.link_pos[l]);
  }
  m.face_at.resize(m.voxel_link.size());
  for (size_t r = 0; r < m.face_at.size(); ++r) {
    const int l = m.voxel_link[r];  // + faces (even) are the neg end of their link
    m.face_at[r] = LinkEndForce::kFields * (l == kNoLink ? 2 * m.n_links() : r % 2 == 0 ? neg_end(l) : pos_end(l));
  }
  for (int i = 0; i < n; ++i)
    if (m.fixed[i]) m.fixed_voxels.push_back(i);
  (void)Z;

  find_bodies(m);
  m.is_surface.assign(n, 0);
  for (int i = 0; i < n; ++i)
    for (int f = 0; f < 6; ++f)
      if (m.voxel_link[6 * i + f] == kNoLink) {
        m.is_surface[i] = 1;
        m.exposed_face_voxel.push_back(i);
        m.exposed_face_dir.push_back(static_cast<uint8_t>(f));
      }
  for (int i = 0; i < n; ++i)
    if (m.is_surface[i]) m.surface_voxels.push_back(i);
  if (scene.settings.collisions) find_hop_exceptions(m, scene.lattice);

  m.dt = scene.settings.dt_frac * recommended_dt(m);
  // Gravity that would pass the speed of light within one step is no physics (GravAcc -1e308).
  constexpr double kSpeedOfLight = 299792458.0;  // m/s
  if (scene.settings.gravity && std::abs(scene.settings.gravity_acc) * m.dt > kSpeedOfLight)
    fail("gravity " + format_double(scene.settings.gravity_acc) +
         " m/s^2 would pass the speed of light within one step of " + format_double(m.dt) + " s");
  const double zeta_int = scene.settings.bond_damping;
  // Per link rather than per voxel, so that stage_links reads them in order.
  for (int l = 0; l < m.n_links(); ++l) {
    m.link_damp_neg.push_back(static_cast<Real>(2.0 * zeta_int * std::sqrt(m.mass[m.link_neg[l]]) / m.dt));
    m.link_damp_pos.push_back(static_cast<Real>(2.0 * zeta_int * std::sqrt(m.mass[m.link_pos[l]]) / m.dt));
  }
  compile_fluid(m);  // Fluid: face lists for the drag stage (fluid_model.cpp)
  return m;
}

}  // namespace

Vec3 gravity_vector(const Settings& s) {
  if (!s.gravity) return {};
  const double slope = s.floor_slope * std::numbers::pi / 180,
               uphill = s.floor_slope_direction * std::numbers::pi / 180;
  const double along = s.gravity_acc * std::sin(slope);  // gravity_acc < 0: downhill
  return {along * std::cos(uphill), along * std::sin(uphill), s.gravity_acc * std::cos(slope)};
}

Model compile_model(const SceneDef& scene, const std::string& source) {
  try {
    return compile(scene);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

}  // namespace evovox::physics
