// Shared helpers of the VXA tests: test file paths, caught error messages, scene comparison.
#pragma once
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "base/error.h"
#include "physics/scene.h"
#include "support/text.h"

namespace evovox::io::testing {

inline std::string vxa_data(const std::string& name) { return std::string(EVOVOX_TEST_DATA) + "/vxa/" + name; }

using test::contains;

// The message of the InputError that `action` throws; a test failure if it throws none.
inline std::string input_error(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

inline void expect_same_settings(const physics::Settings& a, const physics::Settings& b) {
  EXPECT_EQ(a.voxel_size, b.voxel_size);
  EXPECT_EQ(a.dt_frac, b.dt_frac);
  EXPECT_EQ(a.bond_damping, b.bond_damping);
  EXPECT_EQ(a.collision_damping, b.collision_damping);
  EXPECT_EQ(a.global_damping, b.global_damping);
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.gravity_acc, b.gravity_acc);
  EXPECT_EQ(a.floor, b.floor);
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.temp_period, b.temp_period);
  EXPECT_EQ(a.temp_offset, b.temp_offset);
  EXPECT_EQ(a.expansion, b.expansion);
  EXPECT_EQ(a.max_speed, b.max_speed);
  EXPECT_EQ(a.max_strain, b.max_strain);
  EXPECT_EQ(a.collision_margin, b.collision_margin);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.fluid.enabled, b.fluid.enabled);
  EXPECT_EQ(a.fluid.density, b.fluid.density);
  EXPECT_EQ(a.fluid.drag_coefficient, b.fluid.drag_coefficient);
  EXPECT_EQ(a.fluid.drag_mode, b.fluid.drag_mode);
}

inline void expect_same_material(const physics::Material& a, const physics::Material& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.youngs_modulus, b.youngs_modulus);
  EXPECT_EQ(a.density, b.density);
  EXPECT_EQ(a.poisson_ratio, b.poisson_ratio);
  EXPECT_EQ(a.cte, b.cte);
  EXPECT_EQ(a.mu_static, b.mu_static);
  EXPECT_EQ(a.mu_kinetic, b.mu_kinetic);
  EXPECT_EQ(a.fixed, b.fixed);
  EXPECT_EQ(a.rgba, b.rgba);
}

// Everything a VXA holds, exactly (voxel order included; group and initial conditions are not
// part of a VXA and are not compared).
inline void expect_same_scene(const physics::SceneDef& a, const physics::SceneDef& b) {
  expect_same_settings(a.settings, b.settings);
  EXPECT_EQ(a.lattice, b.lattice);
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    SCOPED_TRACE("material " + std::to_string(i));
    expect_same_material(a.materials[i], b.materials[i]);
  }
  ASSERT_EQ(a.voxels.size(), b.voxels.size());
  for (std::size_t i = 0; i < a.voxels.size(); ++i) {
    SCOPED_TRACE("voxel " + std::to_string(i));
    EXPECT_EQ(a.voxels[i].cell, b.voxels[i].cell);
    EXPECT_EQ(a.voxels[i].material, b.voxels[i].material);
    EXPECT_EQ(a.voxels[i].amplitude, b.voxels[i].amplitude);
    EXPECT_EQ(a.voxels[i].phase, b.voxels[i].phase);
  }
}

}  // namespace evovox::io::testing
