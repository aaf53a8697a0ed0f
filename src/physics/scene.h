// The definition of a scene: what the user (a VXA file, a task) asks to simulate.
// Plain data with the model's defaults (docs/model.md); compile_model() turns it into a Model.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "base/name_table.h"

namespace evovox::physics {

// One material record for the whole tree: a scene's materials, a robot's palette (develop::RobotMaterial
// adds its actuation) and the task's box; its keys are one table (develop/material_keys.h).
struct Material {
  std::string name = "material";
  double youngs_modulus = 1e6;  // Pa
  double density = 1000.0;      // kg/m^3
  double poisson_ratio = 0.0;   // must be 0: volume effects are not modelled
  double cte = 0.0;             // 1/degC
  double mu_static = 0.0;
  double mu_kinetic = 0.0;
  bool fixed = false;  // all 6 DOF held at the initial pose
  std::array<float, 4> rgba = {0.5f, 0.5f, 0.5f, 1.0f};
  friend bool operator==(const Material&, const Material&) = default;
};

struct VoxelDef {
  std::array<int, 3> cell = {0, 0, 0};          // lattice coordinates, >= 0 and < SceneDef::lattice
  int material = 0;                             // index into SceneDef::materials
  int group = 0;                                // links join face-adjacent voxels of the same group only (robot vs box)
  double amplitude = 0.0;                       // actuation amplitude in degC; 0 = not actuated
  double phase = 0.0;                           // actuation phase in radians
  std::array<double, 3> velocity = {0, 0, 0};   // initial linear velocity, m/s
  std::array<double, 3> ext_force = {0, 0, 0};  // constant world-frame force, N
  std::array<double, 3> ext_moment = {0, 0, 0};  // constant world-frame moment, N m
};

enum class DragMode : int { TwoSided, OneSided };
inline constexpr NameTable<DragMode, 2> kDragModeNames{"drag mode", {"two-sided", "one-sided"}};

struct Fluid {
  bool enabled = false;
  double density = 0.0;           // kg/m^3
  double drag_coefficient = 1.0;  // per face [reading]
  DragMode drag_mode = DragMode::TwoSided;
  // Pa s, dynamic viscosity: a linear (Stokes-like) drag on every exposed face, folded into the
  // global damper's coefficients (docs/fluid.md, "Viscous drag"); 0: none.
  double viscosity = 0.0;
  // m/s, the fluid's uniform velocity (world frame): face drag acts on the velocity relative to
  // it (docs/fluid.md, "Current"); the global damper does not.
  std::array<double, 3> current = {0, 0, 0};
};

// The engine settings a task sets too (task::TaskConfig derives from this): their defaults live
// here only, so a task's and a scene's defaults cannot drift apart.
struct SolverSettings {
  double dt_frac = 0.9;            // dt = dt_frac * recommended step
  double bond_damping = 1.0;       // zeta_int [reading: Voxelyze default]
  double collision_damping = 0.5;  // zeta_c (floor and voxel contacts)
  double max_speed = 100.0;        // m/s; faster means diverged
  double max_strain = 100.0;       // |strain| beyond this means diverged
  friend bool operator==(const SolverSettings&, const SolverSettings&) = default;
};

struct Settings : SolverSettings {
  double voxel_size = 0.01;     // m, lattice pitch and nominal voxel edge
  double global_damping = 0.0;  // zeta_g
  bool gravity = true;
  double gravity_acc = -9.80665;  // m/s^2 along z (negative: down); of the floor's normal on a slope
  // An inclined floor, modelled as gravity tilted in the floor's frame (docs/model.md §2.4): the
  // floor stays z = 0 and gravity gains a downhill component. Degrees: the slope in [0, 90), and
  // the uphill azimuth in the x-y plane (0: uphill along +x).
  double floor_slope = 0.0;
  double floor_slope_direction = 0.0;
  bool floor = true;
  bool friction = true;           // false: floor friction off (mu_s = mu_k = 0 for every voxel)
  double friction_scale = 1.0;    // multiplies every material's floor mu_s and mu_k
  bool collisions = false;        // voxel-voxel contacts
  double temp_period = 0.02;      // s, period of the actuation waveform
  double temp_offset = 0.0;       // degC added to every voxel's temperature
  bool expansion = true;          // false: temperatures are clamped to <= 0 (contraction only)
  double collision_margin = 0.5;  // voxel edges a voxel may move before contacts are re-found
  double duration = 1.0;          // s, the stop condition
  Fluid fluid;
};

struct SceneDef {
  Settings settings;
  std::vector<Material> materials;
  std::vector<VoxelDef> voxels;
  std::array<int, 3> lattice = {1, 1, 1};  // X, Y, Z; global voxel index = x + X*y + X*Y*z
};

}  // namespace evovox::physics
