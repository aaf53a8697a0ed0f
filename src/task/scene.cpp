#include "task/scene.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <string>
#include <unordered_map>

#include "develop/robot_scene.h"
#include "base/error.h"
#include "task/box_layout.h"

namespace evovox::task {

TaskScene build_scene(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config) {
  validate(config);
  if (robot.cells.empty()) throw InputError("robot: it has no voxels; there is nothing to evaluate");

  TaskScene out;
  develop::RobotSceneOptions options;
  options.place_on_floor = true;  // the lowest layer at z = 0, on the floor
  options.duration = config.duration;
  out.def = develop::robot_scene(robot, options);
  out.robot_materials = static_cast<int>(out.def.materials.size());
  const int box_material = out.robot_materials;
  out.def.materials.push_back(config.box_material);

  // Lay everything out with the robot's design-space cells at x, y as they are, then shift the
  // lattice so that the smallest cell is 0.
  const double cx = 0.5 * (robot.design_space[0] - 1), cy = 0.5 * (robot.design_space[1] - 1);
  std::array<double, 3> origin = {cx, cy, 0.0};
  const int n_robot = static_cast<int>(out.def.voxels.size());
  out.part.assign(n_robot, kRobotPart);
  for (int k = 0; k < static_cast<int>(config.boxes.size()); ++k) {
    const std::array<int, 2> footprint = box_corner_cell(config, k, robot.design_space);
    const std::array<int, 3> corner = {footprint[0], footprint[1], 0};  // resting on the floor
    out.box_corner.push_back(corner);
    for (int z = 0; z < config.box_size[2]; ++z)
      for (int y = 0; y < config.box_size[1]; ++y)
        for (int x = 0; x < config.box_size[0]; ++x) {
          physics::VoxelDef v;
          v.cell = {corner[0] + x, corner[1] + y, corner[2] + z};
          v.material = box_material;
          v.group = k + 1;  // its own body: no links to the robot or another box
          v.amplitude = 0.0;
          out.def.voxels.push_back(v);
          out.part.push_back(k);
        }
  }

  std::array<int, 3> lo = {INT_MAX, INT_MAX, INT_MAX}, hi = {INT_MIN, INT_MIN, INT_MIN};
  for (const physics::VoxelDef& v : out.def.voxels)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], v.cell[a]);
      hi[a] = std::max(hi[a], v.cell[a]);
    }
  for (physics::VoxelDef& v : out.def.voxels)
    for (int a = 0; a < 3; ++a) v.cell[a] -= lo[a];
  for (auto& corner : out.box_corner)
    for (int a = 0; a < 3; ++a) corner[a] -= lo[a];
  for (int a = 0; a < 3; ++a) {
    origin[a] -= lo[a];
    out.def.lattice[a] = hi[a] - lo[a] + 1;
  }
  out.origin_cells = origin;

  // No box may share a cell with the robot or another box.
  const auto [X, Y, Z] = out.def.lattice;
  std::unordered_map<long, int> owner;
  owner.reserve(out.def.voxels.size() * 2);
  for (size_t i = 0; i < out.def.voxels.size(); ++i) {
    const auto& c = out.def.voxels[i].cell;
    const long index = c[0] + static_cast<long>(X) * (c[1] + static_cast<long>(Y) * c[2]);
    const auto [it, inserted] = owner.emplace(index, out.part[i]);
    if (!inserted) {
      const int k = out.part[i];
      const std::string other = it->second == kRobotPart ? "the robot" : "box " + std::to_string(it->second);
      throw InputError("task config: box " + std::to_string(k) + " (centre [" +
                       std::to_string(config.boxes[k].centre[0]) + ", " + std::to_string(config.boxes[k].centre[1]) +
                       "]) overlaps " + other);
    }
  }
  (void)Z;

  physics::Settings& s = out.def.settings;
  static_cast<physics::SolverSettings&>(s) = config;  // every engine setting of the task at once
  s.duration = config.duration;
  s.collisions = true;  // the robot must be able to push the box
  physics::apply_environment(env, s);
  return out;
}

TaskModel compile_task(const TaskScene& scene) {
  TaskModel t;
  t.model = physics::compile_model(scene.def);
  const physics::Model& m = t.model;
  const double s = m.s;
  t.origin = {scene.origin_cells[0] * s, scene.origin_cells[1] * s, scene.origin_cells[2] * s};

  // compile_model orders voxels by lattice index; find each one's part by its cell.
  const auto [X, Y, Z] = scene.def.lattice;
  std::unordered_map<long, int> part_at;
  part_at.reserve(scene.def.voxels.size() * 2);
  for (size_t i = 0; i < scene.def.voxels.size(); ++i) {
    const auto& c = scene.def.voxels[i].cell;
    part_at[c[0] + static_cast<long>(X) * (c[1] + static_cast<long>(Y) * c[2])] = scene.part[i];
  }
  (void)Z;
  t.part.resize(m.n_voxels);
  t.box_voxels.resize(scene.box_corner.size());
  for (int i = 0; i < m.n_voxels; ++i) {
    const int p = part_at.at(m.lattice_index[i]);
    t.part[i] = p;
    if (p == kRobotPart) t.robot_voxels.push_back(i);
    else t.box_voxels[p].push_back(i);
  }
  t.sensing = sensing_faces(m, t.part);
  return t;
}

physics::Vec3 centre_of(const physics::Model& m, const physics::State& st, const std::vector<int32_t>& voxels) {
  physics::Vec3 sum{};
  double mass = 0.0;
  for (int32_t i : voxels) {
    sum += m.mass[i] * st.position[i];
    mass += m.mass[i];
  }
  return (1.0 / mass) * sum;
}

}  // namespace evovox::task
