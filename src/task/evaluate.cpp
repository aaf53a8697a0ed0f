#include "task/evaluate.h"

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "base/rng.h"
#include "develop/body.h"
#include "develop/material_keys.h"
#include "task/simulation.h"
#include "task/task_keys.h"

namespace evovox::task {

using physics::Vec3;

Score score(Vec3 box_start, Vec3 box_end, Vec3 robot_end, double unit) {
  Score s;
  s.d_box = physics::length(box_end - box_start) / unit;
  s.d_robot = physics::length(box_end - robot_end) / unit;
  s.fitness = fitness_value(s.d_box, s.d_robot);
  return s;
}

EvaluationResult evaluate(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config) {
  const auto start = std::chrono::steady_clock::now();
  TaskSimulation sim(robot, env, config);
  sim.run();
  EvaluationResult r = sim.result();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

// ---- hashing ------------------------------------------------------------------------------------

namespace {

// Version of what the key covers; bump it when the meaning of an evaluation changes.
constexpr std::uint64_t kKeyVersion = 2;  // 2: the task and environment hashed as key text

// Integer and bit-pattern arithmetic only: the same key on every platform.
struct Hasher {
  std::uint64_t h;
  explicit Hasher(std::uint64_t seed) : h(mix64(0xcbf29ce484222325ULL ^ seed)) {}
  void add(std::uint64_t v) { h = mix64(h ^ v) + 0x9e3779b97f4a7c15ULL; }
  void add(double v) { add(std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v)); }  // -0 == +0
  void add(int v) { add(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  void add(bool v) { add(std::uint64_t{v ? 1u : 0u}); }
  void add(const std::string& s) {
    add(static_cast<std::uint64_t>(s.size()));
    std::uint64_t word = 0;
    for (size_t i = 0; i < s.size(); ++i) {
      word |= static_cast<std::uint64_t>(static_cast<unsigned char>(s[i])) << (8 * (i % 8));
      if (i % 8 == 7 || i + 1 == s.size()) add(word), word = 0;
    }
  }
};

}  // namespace

// The resolved value of every key of the environment and the task (task/task_keys.h): a key added
// to those tables is part of the cache key with no edit here; one at its neutral value is left
// out (base/keys.h, Key::neutral), so that old configs keep their keys.
std::uint64_t task_hash(const physics::Environment& env, const TaskConfig& c) {
  return key_text_hash(env.name + "\n" + environment_keys().toml(env, false, true) + task_keys().toml(c, false, true));
}

std::uint64_t key_text_hash(const std::string& text) {
  Hasher h(kKeyVersion);
  h.add(text);
  return h.h;
}

namespace {

// A key's resolved value (its TOML text) added as the value it reads back as: a number by its bits,
// a boolean as 0 or 1, which is what this hash added field by field before it was driven by the table.
void add_key_value(Hasher& h, const std::string& text) {
  const toml::table t = toml::parse("v = " + text);
  const toml::node& v = *t.get("v");
  if (v.is_boolean()) {
    h.add(v.as_boolean()->get());
  } else if (v.is_number()) {
    h.add(v.value<double>().value_or(0.0));
  } else {
    h.add(text);
  }
}

}  // namespace

// Every key of the palette's material table (develop/material_keys.h) but those that only name or
// draw a material: a field added to the table is part of the cache key with no edit here.
std::uint64_t robot_settings_hash(const develop::Robot& robot) {
  Hasher h(kKeyVersion);
  h.add(robot.voxel_size);
  for (int d : robot.design_space) h.add(d);
  h.add(static_cast<int>(robot.palette.size()));
  for (const develop::RobotMaterial& m : robot.palette) {
    for (const Key<develop::RobotMaterial>& k : develop::robot_material_keys().keys()) {
      const std::string value = k.get(m);
      if (develop::is_appearance_key(k.name) || value == k.neutral) continue;
      add_key_value(h, value);
    }
  }
  return h.h;
}

namespace {

std::uint64_t combine(std::uint64_t body, std::uint64_t robot_settings, std::uint64_t task) {
  Hasher h(kKeyVersion);
  h.add(body);
  h.add(robot_settings);
  h.add(task);
  return h.h;
}

}  // namespace

std::uint64_t cache_key(const develop::Robot& robot, const physics::Environment& env, const TaskConfig& config) {
  return combine(develop::body_hash(robot.cells), robot_settings_hash(robot), task_hash(env, config));
}

std::uint64_t cache_key(std::uint64_t body_hash, const physics::Environment& env, const TaskConfig& config) {
  static const std::uint64_t kPaperRobot = robot_settings_hash(develop::make_robot(develop::Body{}, nullptr));
  return combine(body_hash, kPaperRobot, task_hash(env, config));
}

// ---- output -------------------------------------------------------------------------------------

namespace {

nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json vec(Vec3 v) { return {number(v.x), number(v.y), number(v.z)}; }

}  // namespace

std::string result_json(const EvaluationResult& r) {
  nlohmann::ordered_json j;
  j["env"] = r.env;
  j["fitness"] = number(r.fitness);
  j["d_box"] = number(r.d_box);
  j["d_robot"] = number(r.d_robot);
  j["diverged"] = r.diverged;
  j["reason"] = r.reason;
  j["steps"] = r.steps;
  j["dt"] = r.dt;
  j["voxels"] = r.voxels;
  j["wall_s"] = r.wall_s;
  j["scene_voxels"] = r.scene_voxels;
  j["t_end"] = r.t_end;
  j["scored_box"] = r.scored_box;
  j["robot_start"] = vec(r.robot_start);
  j["robot_end"] = vec(r.robot_end);
  j["box_start"] = nlohmann::ordered_json::array();
  for (const Vec3& b : r.box_start) j["box_start"].push_back(vec(b));
  j["box_end"] = nlohmann::ordered_json::array();
  for (const Vec3& b : r.box_end) j["box_end"].push_back(vec(b));
  return j.dump();
}

std::string result_text(const EvaluationResult& r) {
  char buf[512];
  if (r.diverged) {
    std::snprintf(buf, sizeof buf, "%s: diverged, no fitness (%s); %d voxels, %ld steps of %.4g s, wall %.2f s",
                  r.env.c_str(), r.reason.c_str(), r.voxels, r.steps, r.dt, r.wall_s);
  } else if (!std::isfinite(r.fitness)) {
    std::snprintf(buf, sizeof buf, "%s: no box to score; %d voxels, %ld steps of %.4g s, wall %.2f s", r.env.c_str(),
                  r.voxels, r.steps, r.dt, r.wall_s);
  } else {
    std::snprintf(buf, sizeof buf,
                  "%s: fitness %.6f (D_box %.4f, D_robot %.4f %s); %d voxels, %.3f s simulated in "
                  "%ld steps of %.4g s, wall %.2f s",
                  r.env.c_str(), r.fitness, r.d_box, r.d_robot, r.unit.c_str(), r.voxels, r.t_end, r.steps, r.dt,
                  r.wall_s);
  }
  return buf;
}

}  // namespace evovox::task
