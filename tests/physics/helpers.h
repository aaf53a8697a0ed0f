// Shared pieces of the physics tests: reference CSVs and scene builders.
#pragma once
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics/model.h"
#include "physics/shapes.h"
#include "physics/state.h"
#include "physics/step.h"

namespace evovox::test {

// Standard gravity (m/s^2) and the voxel size (m) of the tests' scenes.
inline constexpr double kG = 9.80665;
inline constexpr double kS = 0.01;

// A Voxelyze reference table (tests/data/voxelyze/NAME): columns of numbers after a header.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(size_t c) const {
    std::vector<double> out;
    for (const auto& r : rows) out.push_back(r.at(c));
    return out;
  }
};

inline Table read_reference(const std::string& name) {
  const std::string path = std::string(EVOVOX_TEST_DATA) + "/voxelyze/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Table t;
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) t.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    t.rows.push_back(row);
  }
  return t;
}

// Settings of the reference scenes: DtFrac 1, everything off unless a test turns it on.
inline physics::Settings reference_settings() {
  physics::Settings s;
  s.dt_frac = 1.0;
  s.bond_damping = 0.0;
  s.collision_damping = 0.0;
  s.global_damping = 0.0;
  s.gravity = false;
  s.floor = false;
  s.collisions = false;
  return s;
}

inline physics::Material material(double E, double density) {
  physics::Material m;
  m.youngs_modulus = E;
  m.density = density;
  return m;
}

// A block on the floor as the slide reference has it: gravity and floor on, bond damping 1,
// collision damping 0.8; E 1e6, rho 1000, friction 0.6 static, 0.5 kinetic.
inline physics::Settings floor_settings() {
  physics::Settings s = reference_settings();
  s.gravity = s.floor = true;
  s.bond_damping = 1.0;
  s.collision_damping = 0.8;
  return s;
}
inline physics::Material floor_material() {
  physics::Material m = material(1e6, 1000);
  m.mu_static = 0.6;
  m.mu_kinetic = 0.5;
  return m;
}

// The slide reference's start: a 2x2x2 block of floor_material settled for 0.2 s, then every
// voxel given 0.5 m/s along x and set slipping.
inline void start_slide(const physics::Model& m, physics::State& st) {
  EXPECT_TRUE(physics::run_until(m, st, 0.2));
  for (int i = 0; i < m.n_voxels; ++i) {
    st.lin_mom[i] = {0.5 * m.mass[i], st.lin_mom[i].y, st.lin_mom[i].z};
    st.stuck[i] = 0;
  }
}
// The mass-weighted mean x velocity.
inline double mean_vx(const physics::Model& m, const physics::State& st) {
  double p = 0, mass = 0;
  for (int i = 0; i < m.n_voxels; ++i) p += st.lin_mom[i].x, mass += m.mass[i];
  return p / mass;
}

// Runs until t_end, calling sample(state) at t = 0 and at the first step at or after each
// multiple of `every` (the reference CSVs' sampling rule).
template <class Sample>
bool run_sampled(const physics::Model& m, physics::State& st, double t_end, double every, Sample sample) {
  const double t0 = st.t;
  sample(st);
  long next = 1;
  while (st.t - t0 < t_end) {
    if (!physics::step(m, st)) return false;
    if (st.t - t0 >= next * every) {
      sample(st);
      while (next * every <= st.t - t0) ++next;
    }
  }
  return true;
}

// Largest |a - b| over the common rows.
inline double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}
inline double max_abs(const std::vector<double>& a) {
  double d = 0;
  for (double x : a) d = std::max(d, std::abs(x));
  return d;
}

}  // namespace evovox::test
