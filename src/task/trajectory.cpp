#include "task/trajectory.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "base/error.h"
#include "task/simulation.h"

namespace evovox::task {

namespace {

// Fixed-point text: 1e-6 m is 1e-4 voxel, finer than anything drawn.
void put_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[40];
  const int n = std::snprintf(buf, sizeof buf, "%.6f", v);
  out.append(buf, static_cast<size_t>(n));
}

std::string header_json(const TaskSimulation& sim, const TaskScene& scene, const std::string& env_name,
                        double frame_rate) {
  const physics::Model& m = sim.model();
  const TaskModel& t = sim.task();
  const TaskConfig& c = sim.config();
  nlohmann::ordered_json j;
  j["format"] = "evovox-trajectory";
  j["version"] = 1;
  j["env"] = env_name;
  // The medium, so that a render draws a liquid as one whatever the environment is called.
  const physics::Fluid& fluid = scene.def.settings.fluid;
  j["fluid_density"] = fluid.enabled ? fluid.density : 0.0;
  j["voxel_size"] = m.s;
  j["dt"] = m.dt;
  j["frame_rate"] = frame_rate;
  j["duration"] = c.duration;
  j["origin_cells"] = scene.origin_cells;
  auto palette = nlohmann::ordered_json::array();
  for (size_t k = 0; k < scene.def.materials.size(); ++k) {
    const physics::Material& mat = scene.def.materials[k];
    nlohmann::ordered_json e;
    e["name"] = mat.name;
    e["rgba"] = {mat.rgba[0], mat.rgba[1], mat.rgba[2], mat.rgba[3]};
    e["part"] = static_cast<int>(k) < scene.robot_materials ? "robot" : "box";
    palette.push_back(e);
  }
  j["palette"] = palette;
  j["box_size"] = c.box_size;
  auto boxes = nlohmann::ordered_json::array();
  for (size_t k = 0; k < c.boxes.size(); ++k)
    boxes.push_back({{"centre", c.boxes[k].centre}, {"corner", scene.box_corner[k]}});
  j["boxes"] = boxes;
  auto targets = nlohmann::ordered_json::array();
  for (const TargetEntry& e : c.targets) targets.push_back({{"t_start", e.t_start}, {"box", e.box}});
  j["targets"] = targets;
  auto voxels = nlohmann::ordered_json::array();
  for (int i = 0; i < m.n_voxels; ++i)
    voxels.push_back({{"part", t.part[i]}, {"material", m.material[i]}, {"cell", m.cell[i]}});
  j["voxels"] = voxels;
  return j.dump();
}

std::string frame_json(const TaskSimulation& sim) {
  const physics::State& st = sim.state();
  const int n = sim.model().n_voxels;
  std::string out;
  out.reserve(static_cast<size_t>(n) * 80 + 64);
  out += "{\"t\":";
  put_number(out, st.t);
  out += ",\"target\":" + std::to_string(sim.target()) + ",\"p\":[";
  for (int i = 0; i < n; ++i) {
    const physics::Vec3 p = sim.task_position(i);
    if (i) out += ',';
    put_number(out, p.x), out += ',', put_number(out, p.y), out += ',', put_number(out, p.z);
  }
  out += "],\"q\":[";
  for (int i = 0; i < n; ++i) {
    const physics::Quat q = st.orientation[i];
    if (i) out += ',';
    put_number(out, q.w), out += ',', put_number(out, q.x), out += ',', put_number(out, q.y);
    out += ',', put_number(out, q.z);
  }
  out += "]}";
  return out;
}

}  // namespace

EvaluationResult evaluate_frames(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config,
                                 double frame_rate, const std::function<void(const TaskSimulation&)>& frame) {
  if (!(frame_rate > 0) || !std::isfinite(frame_rate))
    throw InputError("--frame-rate: must be a positive number of frames per second");
  const auto start = std::chrono::steady_clock::now();
  TaskSimulation sim(robot, env, config);
  double last_t = -1.0;
  auto capture = [&] {
    if (sim.diverged() || sim.t() == last_t) return;
    frame(sim);
    last_t = sim.t();
  };
  for (long k = 0;; ++k) {
    const double t_frame = static_cast<double>(k) / frame_rate;
    if (t_frame >= config.duration) break;
    sim.advance_to(t_frame);
    if (sim.diverged()) break;
    capture();
  }
  sim.advance_to(config.duration);
  capture();
  EvaluationResult r = sim.result();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

EvaluationResult evaluate_and_record(const develop::Robot& robot, const physics::Environment& env,
                                     const TaskConfig& config, const std::string& path, double frame_rate) {
  const TaskScene scene = build_scene(robot, env, config);
  io::AtomicFile file(path);
  bool first = true;
  // The header needs the compiled simulation: it is written with the first frame.
  const EvaluationResult r = evaluate_frames(robot, env, config, frame_rate, [&](const TaskSimulation& sim) {
    if (first) {
      std::string head = header_json(sim, scene, env.name, frame_rate);
      head.pop_back();  // the closing brace: frames and the result follow
      file.write(head + ",\n\"frames\":[\n");
    }
    file.write((first ? "" : ",\n") + frame_json(sim));
    first = false;
  });
  file.write("\n],\n\"result\":" + result_json(r) + "}\n");
  file.commit();
  return r;
}

}  // namespace evovox::task
