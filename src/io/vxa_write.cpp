// VXA writing: build the document with pugixml, then write it atomically (io/atomic_file.h).
#include "io/vxa_write.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <pugixml.hpp>
#include <sstream>

#include "io/atomic_file.h"
#include "io/base64.h"
#include "io/vxa_read.h"

namespace evovox::io {
namespace {

using physics::SceneDef;

constexpr std::size_t kMaxAsciiMaterials = 9;  // one digit per voxel; BASE64 beyond
constexpr std::size_t kMaxMaterials = 255;     // one byte per voxel

// Shortest text that reads back as the same double (or float).
template <typename T>
std::string format_double(T value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

pugi::xml_node add(pugi::xml_node parent, const char* name) { return parent.append_child(name); }

void add_text(pugi::xml_node parent, const char* name, const std::string& text) {
  add(parent, name).text().set(text.c_str());
}
void add_number(pugi::xml_node parent, const char* name, double value) { add_text(parent, name, format_double(value)); }
void add_flag(pugi::xml_node parent, const char* name, bool value) { add_text(parent, name, value ? "1" : "0"); }

void add_cdata_layer(pugi::xml_node parent, const std::string& text) {
  add(parent, "Layer").append_child(pugi::node_cdata).set_value(text.c_str());
}

// The cycles value c whose reading, 2*pi*c, gives `phase` back exactly, when one lies within a
// few ulps of phase / (2*pi). Multiplying by 2*pi skips some doubles, so for about a third of
// all phases there is none: then nullopt (and PhaseRadians carries the exact value).
std::optional<double> exact_cycles(double phase) {
  const double estimate = phase / kTwoPi;
  double up = estimate, down = estimate;
  for (int step = 0; step < 4; ++step) {
    if (kTwoPi * up == phase) return up;
    if (kTwoPi * down == phase) return down;
    up = std::nextafter(up, HUGE_VAL);
    down = std::nextafter(down, -HUGE_VAL);
  }
  return std::nullopt;
}

double phase_to_cycles(double phase) { return exact_cycles(phase).value_or(phase / kTwoPi); }

// ---------------------------------------------------------------------------------------------
// The lattice: every voxel in its cell

struct Grid {
  std::array<int, 3> size = {1, 1, 1};
  std::vector<int> voxel_at;  // per cell (global index): index into scene.voxels, or -1

  std::size_t layer_cells() const { return static_cast<std::size_t>(size[0]) * size[1]; }
  std::size_t index(const std::array<int, 3>& c) const {
    return c[0] + static_cast<std::size_t>(size[0]) * (c[1] + static_cast<std::size_t>(size[1]) * c[2]);
  }
};

// The scene's lattice, grown where needed to hold every voxel (voxels keep their cells).
Grid make_grid(const SceneDef& scene, const std::string& name) {
  const auto fail = [&](const std::string& what) { throw InputError(name + ": " + what); };
  if (scene.materials.size() > kMaxMaterials)
    fail(std::to_string(scene.materials.size()) + " materials; VXA holds at most " + std::to_string(kMaxMaterials));
  Grid grid;
  for (int axis = 0; axis < 3; ++axis) grid.size[axis] = std::max(scene.lattice[axis], 1);
  for (std::size_t i = 0; i < scene.voxels.size(); ++i) {
    const physics::VoxelDef& voxel = scene.voxels[i];
    if (voxel.material < 0 || static_cast<std::size_t>(voxel.material) >= scene.materials.size())
      fail("voxel " + std::to_string(i) + " has material " + std::to_string(voxel.material) + " but the scene has " +
           std::to_string(scene.materials.size()) + " materials");
    for (int axis = 0; axis < 3; ++axis) {
      if (voxel.cell[axis] < 0 || voxel.cell[axis] >= kMaxLatticeCells)
        fail("voxel " + std::to_string(i) + " has cell coordinate " + std::to_string(voxel.cell[axis]) +
             " out of range");
      grid.size[axis] = std::max(grid.size[axis], voxel.cell[axis] + 1);
    }
  }
  const long long layer = 1LL * grid.size[0] * grid.size[1];
  if (std::min(layer, kMaxLatticeCells + 1) * grid.size[2] > kMaxLatticeCells)
    fail("the lattice has more than " + std::to_string(kMaxLatticeCells) + " cells");

  grid.voxel_at.assign(layer * grid.size[2], -1);
  for (std::size_t i = 0; i < scene.voxels.size(); ++i) {
    int& slot = grid.voxel_at[grid.index(scene.voxels[i].cell)];
    if (slot >= 0) fail("voxels " + std::to_string(slot) + " and " + std::to_string(i) + " share a cell");
    slot = static_cast<int>(i);
  }
  return grid;
}

// ---------------------------------------------------------------------------------------------
// Temperature: VXA has one waveform for all voxels. evovox's own elements (Thermal/TempOffset,
// Structure/Amplitude) carry what it cannot say, and other programs ignore them.

struct Thermal {
  bool enabled = false;
  bool varying = false;
  double amplitude = 0.0;     // TempAmplitude
  double extra_offset = 0.0;  // TempOffset
  bool per_voxel_amplitude = false;
};

Thermal plan_thermal(const SceneDef& scene) {
  Thermal thermal;
  const auto& voxels = scene.voxels;
  const auto largest = std::max_element(voxels.begin(), voxels.end(), [](const auto& a, const auto& b) {
    return std::abs(a.amplitude) < std::abs(b.amplitude);
  });
  const double offset = scene.settings.temp_offset;
  if (largest != voxels.end() && largest->amplitude != 0) {
    thermal = {true, true, largest->amplitude, offset, false};
    thermal.per_voxel_amplitude =
        std::any_of(voxels.begin(), voxels.end(), [&](const auto& v) { return v.amplitude != largest->amplitude; });
  } else if (offset != 0) {
    thermal = {true, false, offset, 0.0, false};  // a constant temperature
  }
  return thermal;
}

// ---------------------------------------------------------------------------------------------
// Sections

void add_simulator(pugi::xml_node vxa, const physics::Settings& s) {
  pugi::xml_node sim = add(vxa, "Simulator");
  pugi::xml_node integration = add(sim, "Integration");
  add_text(integration, "Integrator", "0");
  add_number(integration, "DtFrac", s.dt_frac);
  pugi::xml_node damping = add(sim, "Damping");
  add_number(damping, "BondDampingZ", s.bond_damping);
  add_number(damping, "ColDampingZ", s.collision_damping);
  add_number(damping, "SlowDampingZ", s.global_damping);
  add_flag(add(sim, "Collisions"), "SelfColEnabled", s.collisions);     // VoxCAD
  add_flag(add(sim, "AttachDetach"), "EnableCollision", s.collisions);  // voxcraft
  add_flag(sim, "EnableExpansion", s.expansion);
  pugi::xml_node stop = add(sim, "StopCondition");
  add_text(stop, "StopConditionType", "2");
  add_number(stop, "StopConditionValue", s.duration);
  pugi::xml_node sub = add(add(stop, "StopConditionFormula"), "mtSUB");  // voxcraft: stop at t - c
  add_text(sub, "mtVAR", "t");
  add_number(sub, "mtCONST", s.duration);
  pugi::xml_node own = add(sim, "Evovox");
  add_number(own, "MaxSpeed", s.max_speed);
  add_number(own, "MaxStrain", s.max_strain);
  add_number(own, "CollisionMargin", s.collision_margin);
}

void add_environment(pugi::xml_node vxa, const physics::Settings& s, const Thermal& t) {
  pugi::xml_node env = add(vxa, "Environment");
  pugi::xml_node gravity = add(env, "Gravity");
  add_flag(gravity, "GravEnabled", s.gravity);
  add_number(gravity, "GravAcc", s.gravity_acc);
  add_flag(gravity, "FloorEnabled", s.floor);
  pugi::xml_node thermal = add(env, "Thermal");
  add_flag(thermal, "TempEnabled", t.enabled);
  add_flag(thermal, "VaryTempEnabled", t.varying);
  add_number(thermal, "TempBase", kVoxcadTempBase);
  add_number(thermal, "TempAmplitude", t.amplitude);
  add_number(thermal, "TempPeriod", s.temp_period);
  if (t.extra_offset != 0) add_number(thermal, "TempOffset", t.extra_offset);
  pugi::xml_node fluid = add(env, "Fluid");
  add_flag(fluid, "Enabled", s.fluid.enabled);
  add_number(fluid, "Density", s.fluid.density);
  add_number(fluid, "DragCoefficient", s.fluid.drag_coefficient);
  add_text(fluid, "DragMode", physics::kDragModeNames.name(s.fluid.drag_mode));
}

void add_material(pugi::xml_node palette, const physics::Material& m, std::size_t index) {
  pugi::xml_node material = add(palette, "Material");
  material.append_attribute("ID").set_value(std::to_string(index + 1).c_str());
  add_text(material, "MatType", "0");
  add_text(material, "Name", m.name);
  pugi::xml_node display = add(material, "Display");
  add_text(display, "Red", format_double(m.rgba[0]));
  add_text(display, "Green", format_double(m.rgba[1]));
  add_text(display, "Blue", format_double(m.rgba[2]));
  add_text(display, "Alpha", format_double(m.rgba[3]));
  pugi::xml_node mech = add(material, "Mechanical");
  add_text(mech, "MatModel", "0");
  add_number(mech, "Elastic_Mod", m.youngs_modulus);
  add_text(mech, "Plastic_Mod", "0");
  add_text(mech, "Yield_Stress", "0");
  add_text(mech, "FailModel", "0");
  add_text(mech, "Fail_Stress", "0");
  add_text(mech, "Fail_Strain", "0");
  add_number(mech, "Density", m.density);
  add_number(mech, "Poissons_Ratio", m.poisson_ratio);
  add_number(mech, "CTE", m.cte);
  add_number(mech, "uStatic", m.mu_static);
  add_number(mech, "uDynamic", m.mu_kinetic);
  add_flag(mech, "Fixed", m.fixed);
}

// Z layers of X*Y comma-separated numbers, one per cell (0 for empty cells).
template <typename ValueOf>
void add_number_layers(pugi::xml_node parent, const SceneDef& scene, const Grid& grid, ValueOf value_of) {
  const std::size_t per_layer = grid.layer_cells();
  for (int z = 0; z < grid.size[2]; ++z) {
    std::string text;
    for (std::size_t i = 0; i < per_layer; ++i) {
      const int voxel = grid.voxel_at[z * per_layer + i];
      if (i > 0) text += ',';
      text += format_double(voxel < 0 ? 0.0 : value_of(scene.voxels[voxel]));
    }
    add_cdata_layer(parent, text);
  }
}

void add_structure(pugi::xml_node vxc, const SceneDef& scene, const Grid& grid, const Thermal& thermal) {
  const bool ascii = scene.materials.size() <= kMaxAsciiMaterials;
  pugi::xml_node structure = add(vxc, "Structure");
  structure.append_attribute("Compression").set_value(ascii ? "ASCII_READABLE" : "BASE64");
  add_text(structure, "X_Voxels", std::to_string(grid.size[0]));
  add_text(structure, "Y_Voxels", std::to_string(grid.size[1]));
  add_text(structure, "Z_Voxels", std::to_string(grid.size[2]));

  pugi::xml_node data = add(structure, "Data");
  const std::size_t per_layer = grid.layer_cells();
  std::vector<unsigned char> layer(per_layer);
  for (int z = 0; z < grid.size[2]; ++z) {
    for (std::size_t i = 0; i < per_layer; ++i) {
      const int voxel = grid.voxel_at[z * per_layer + i];
      layer[i] = static_cast<unsigned char>(voxel < 0 ? 0 : scene.voxels[voxel].material + 1);
    }
    if (ascii) {
      std::string text(per_layer, '0');
      for (std::size_t i = 0; i < per_layer; ++i) text[i] = static_cast<char>('0' + layer[i]);
      add_cdata_layer(data, text);
    } else {
      add_cdata_layer(data, base64_encode(layer));
    }
  }

  const bool any_phase =
      std::any_of(scene.voxels.begin(), scene.voxels.end(), [](const auto& v) { return v.phase != 0; });
  if (any_phase)
    add_number_layers(add(structure, "PhaseOffset"), scene, grid,
                      [](const physics::VoxelDef& v) { return phase_to_cycles(v.phase); });
  const bool inexact_phase =
      std::any_of(scene.voxels.begin(), scene.voxels.end(), [](const auto& v) { return !exact_cycles(v.phase); });
  if (inexact_phase)
    add_number_layers(add(structure, "PhaseRadians"), scene, grid, [](const physics::VoxelDef& v) { return v.phase; });
  if (thermal.per_voxel_amplitude)
    add_number_layers(add(structure, "Amplitude"), scene, grid, [](const physics::VoxelDef& v) { return v.amplitude; });
}

void add_vxc(pugi::xml_node vxa, const SceneDef& scene, const Grid& grid, const Thermal& thermal) {
  pugi::xml_node vxc = add(vxa, "VXC");
  vxc.append_attribute("Version").set_value("0.94");
  pugi::xml_node lattice = add(vxc, "Lattice");
  add_number(lattice, "Lattice_Dim", scene.settings.voxel_size);
  for (const char* name : {"X_Dim_Adj", "Y_Dim_Adj", "Z_Dim_Adj"}) add_text(lattice, name, "1");
  for (const char* name : {"X_Line_Offset", "Y_Line_Offset", "X_Layer_Offset", "Y_Layer_Offset"})
    add_text(lattice, name, "0");
  pugi::xml_node voxel = add(vxc, "Voxel");
  add_text(voxel, "Vox_Name", "BOX");
  for (const char* name : {"X_Squeeze", "Y_Squeeze", "Z_Squeeze"}) add_text(voxel, name, "1");
  pugi::xml_node palette = add(vxc, "Palette");
  for (std::size_t i = 0; i < scene.materials.size(); ++i) add_material(palette, scene.materials[i], i);
  add_structure(vxc, scene, grid, thermal);
}

}  // namespace

std::string write_vxa_string(const SceneDef& scene, const std::string& name_for_messages) {
  const Grid grid = make_grid(scene, name_for_messages);
  const Thermal thermal = plan_thermal(scene);

  pugi::xml_document doc;
  pugi::xml_node declaration = doc.append_child(pugi::node_declaration);
  declaration.append_attribute("version").set_value("1.0");
  declaration.append_attribute("encoding").set_value("UTF-8");
  doc.append_child(pugi::node_comment).set_value(" written by evovox ");
  pugi::xml_node vxa = doc.append_child("VXA");
  vxa.append_attribute("Version").set_value("1.1");
  add_simulator(vxa, scene.settings);
  add_environment(vxa, scene.settings, thermal);
  add_vxc(vxa, scene, grid, thermal);

  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

void write_vxa(const SceneDef& scene, const std::string& path) {
  write_file_atomic(path, write_vxa_string(scene, path));
}

}  // namespace evovox::io
