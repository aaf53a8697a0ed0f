// Scored evaluations (docs/python.md, "Evaluations"): the task::evaluate of `evovox evaluate`, one
// at a time or many on the thread pool, with the GIL released while they run.
#include <vector>

#include <pybind11/stl.h>

#include <optional>

#include "develop/robot.h"
#include "exec/thread_pool.h"
#include "experiment/config.h"
#include "experiment/run_config_of.h"
#include "module.h"
#include "task/evaluate.h"
#include "task/scenario_toml.h"
#include "task/trajectory.h"
#include "task/work_limits.h"

namespace evovox::python {

namespace {

// A recorded run, gathered frame by frame without the GIL and turned into arrays after.
struct Frames {
  int n = 0;  // voxels
  std::vector<double> t, p, q;
  std::vector<int> target, part, material;

  void add(const task::TaskSimulation& sim) {
    if (t.empty()) {
      n = sim.model().n_voxels;
      part = sim.task().part;
      material = sim.model().material;
    }
    t.push_back(sim.t());
    target.push_back(sim.target());
    for (int i = 0; i < n; ++i) {
      const physics::Vec3 v = sim.task_position(i);
      const physics::Quat o = sim.state().orientation[i];
      p.insert(p.end(), {v.x, v.y, v.z});
      q.insert(q.end(), {o.w, o.x, o.y, o.z});
    }
  }
  py::dict arrays() const {
    const auto frames = static_cast<py::ssize_t>(t.size());
    py::dict d;
    d["t"] = py::array_t<double>(frames, t.data());
    d["target"] = py::array_t<int>(frames, target.data());
    d["positions"] = py::array_t<double>({frames, py::ssize_t{n}, py::ssize_t{3}}, p.data());
    d["orientations"] = py::array_t<double>({frames, py::ssize_t{n}, py::ssize_t{4}}, q.data());
    d["part"] = py::array_t<int>(static_cast<py::ssize_t>(part.size()), part.data());
    d["material"] = py::array_t<int>(static_cast<py::ssize_t>(material.size()), material.data());
    return d;
  }
};

// What an evaluation runs under: the scenario's task and `env`'s preset, or with `config` (a TOML
// file, as evovox evaluate --config) its [task] and [environment.<env>] keys over them; then the
// keyword settings over either.
struct Setting {
  task::TaskConfig task;
  physics::Environment env;
};

Setting setting_of(const std::string& env, const std::string& scenario, const std::optional<std::string>& config,
                   const py::dict& environment_settings, const py::kwargs& settings, const std::string& source) {
  if (!config) return {task_config(settings, scenario, source), environment(env, environment_settings, source)};
  experiment::ExperimentConfig base;
  base.task = task::load_scenario(scenario);
  const experiment::ExperimentConfig file = experiment::load_experiment(*config, {}, base);
  const physics::Environment& preset = experiment::config_environment(file, env, "env");
  return {task_config(settings, file.task, source), environment(preset, environment_settings, source)};
}

struct Result {
  task::EvaluationResult r;
  py::object trajectory = py::none();
};

Result evaluate_one(const develop::Robot& robot, const std::string& env, bool record, double frame_rate,
                    const std::string& scenario, const py::dict& environment_settings,
                    const std::optional<std::string>& config_file, const py::kwargs& settings) {
  const Setting setting = setting_of(env, scenario, config_file, environment_settings, settings, "evovox.evaluate");
  const task::TaskConfig& config = setting.task;
  const physics::Environment& medium = setting.env;
  task::check_evaluation(robot, medium, config, task::WorkLimits{}, "evovox.evaluate");
  if (record) task::check_samples(config.duration, frame_rate, task::WorkLimits{}, "evovox.evaluate: frame_rate");
  Frames frames;
  task::EvaluationResult r;
  run_interruptibly([&] {
    r = record ? task::evaluate_frames(robot, medium, config, frame_rate,
                                       [&](const task::TaskSimulation& sim) { frames.add(sim); })
               : task::evaluate(robot, medium, config);
  });
  return {r, record ? py::object(frames.arrays()) : py::none()};
}

std::vector<Result> evaluate_many(const std::vector<develop::Robot>& robots, const std::string& env, int threads,
                                  const std::string& scenario, const py::dict& environment_settings,
                                  const std::optional<std::string>& config_file, const py::kwargs& settings) {
  const Setting setting =
      setting_of(env, scenario, config_file, environment_settings, settings, "evovox.evaluate_many");
  const task::TaskConfig& config = setting.task;
  const physics::Environment& medium = setting.env;
  check_threads(threads, "evovox.evaluate_many");
  for (std::size_t i = 0; i < robots.size(); ++i)
    task::check_evaluation(robots[i], medium, config, task::WorkLimits{},
                           "evovox.evaluate_many: robots[" + std::to_string(i) + "]");
  std::vector<task::EvaluationResult> results(robots.size());
  run_interruptibly([&] {
    exec::ThreadPool pool(threads > 0 ? threads : exec::hardware_threads());
    pool.run(robots.size(), [&](std::size_t i) { results[i] = task::evaluate(robots[i], medium, config); });
  });
  std::vector<Result> out;
  for (const task::EvaluationResult& r : results) out.push_back({r});
  return out;
}

py::array_t<double> vec(const physics::Vec3& v) {
  const double xyz[3] = {v.x, v.y, v.z};
  return py::array_t<double>(3, xyz);
}

py::array_t<double> vecs(const std::vector<physics::Vec3>& vs) {
  py::array_t<double> out({static_cast<py::ssize_t>(vs.size()), py::ssize_t{3}});
  auto a = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const physics::Vec3& v = vs[static_cast<std::size_t>(i)];
    a(i, 0) = v.x, a(i, 1) = v.y, a(i, 2) = v.z;
  }
  return out;
}

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
void bind_result(py::module_& m) {
  py::class_<Result>(m, "Result",
                     "One evaluation: the fields of `evovox evaluate --json` (docs/task.md). A diverged run is a "
                     "result (diverged True, reason set, fitness NaN), not an exception.")
      .def_property_readonly("env", [](const Result& x) { return x.r.env; })
      .def_property_readonly("unit", [](const Result& x) { return x.r.unit; }, "of d_box and d_robot: voxels or metres")
      .def_property_readonly("fitness", [](const Result& x) { return x.r.fitness; }, "(1 + d_box) / (1 + d_robot)")
      .def_property_readonly("d_box", [](const Result& x) { return x.r.d_box; }, "in `unit`")
      .def_property_readonly("d_robot", [](const Result& x) { return x.r.d_robot; }, "in `unit`")
      .def_property_readonly("diverged", [](const Result& x) { return x.r.diverged; })
      .def_property_readonly("reason", [](const Result& x) { return x.r.reason; }, "why it diverged, or ''")
      .def_property_readonly("steps", [](const Result& x) { return x.r.steps; })
      .def_property_readonly("dt", [](const Result& x) { return x.r.dt; }, "s")
      .def_property_readonly("t_end", [](const Result& x) { return x.r.t_end; }, "s simulated")
      .def_property_readonly("voxels", [](const Result& x) { return x.r.voxels; }, "robot voxels")
      .def_property_readonly("scene_voxels", [](const Result& x) { return x.r.scene_voxels; })
      .def_property_readonly("scored_box", [](const Result& x) { return x.r.scored_box; })
      .def_property_readonly("robot_start", [](const Result& x) { return vec(x.r.robot_start); }, "m, task frame")
      .def_property_readonly("robot_end", [](const Result& x) { return vec(x.r.robot_end); }, "m, task frame")
      .def_property_readonly("box_start", [](const Result& x) { return vecs(x.r.box_start); }, "(boxes, 3), m")
      .def_property_readonly("box_end", [](const Result& x) { return vecs(x.r.box_end); }, "(boxes, 3), m")
      .def_property_readonly("wall_s", [](const Result& x) { return x.r.wall_s; }, "wall time of the run, s")
      .def_readonly("trajectory", &Result::trajectory,
                    "With record=True, a dict of arrays: t (frames,), target (frames,), positions (frames, n, 3) "
                    "m in the task frame, orientations (frames, n, 4) as w, x, y, z, part (n,) -1 robot or box "
                    "index, material (n,); else None.")
      .def("to_json", [](const Result& x) { return task::result_json(x.r); },
           "The line `evovox evaluate --json` prints.")
      .def("__repr__", [](const Result& x) { return "<evovox.Result " + task::result_text(x.r) + ">"; });
}
// clang-format on

}  // namespace

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
void bind_evaluate(py::module_& m) {
  bind_result(m);
  m.def("evaluate", &evaluate_one, py::arg("robot"), py::arg("env") = "ground", py::arg("record") = false,
        py::arg("frame_rate") = task::kDefaultFrameRate, py::arg("scenario") = "paper",
        py::arg("environment") = py::dict(), py::arg("config") = py::none(),
        "Score a Robot on the box-pushing task in `env` (a preset: 'ground', 'water', 'ice', 'slope', 'moon', "
        "'river'; or with config= one of the file's [environment.NAME]), as `evovox evaluate --env ENV`. "
        "Keyword arguments are the task's keys over the scenario's (docs/task.md): duration=2.0, "
        "phase_update_interval=..., scored_box=..., boxes=[{'centre': [x, y]}], box={'size': [2, 2, 2]}, "
        "physics={'dt_frac': 0.5}; a bad key or value raises ValueError. environment={...} sets the keys of "
        "`env`'s [environment.<env>] section (docs/readings.md), e.g. environment={'gravity': False, "
        "'global_damper': 'viscosity'}, as --set environment.<env>.KEY=VALUE. record=True keeps the trajectory "
        "(frame_rate frames per simulated second) as arrays in Result.trajectory. config='F.toml' is --config: "
        "the file's [task] and [environment.<env>] keys over the scenario's, the keyword settings over them; a run's "
        "robot file gets its recorded fitness with config=evovox.run_config(path).");
  m.def("evaluate_many", &evaluate_many, py::arg("robots"), py::arg("env") = "ground", py::arg("threads") = 0,
        py::arg("scenario") = "paper", py::arg("environment") = py::dict(), py::arg("config") = py::none(),
        "Score many Robots in `env` on `threads` threads (0: every hardware thread), the GIL released; returns "
        "the Results in the robots' order (each equal to evaluate()'s). Keyword task settings, environment= and config= as for evaluate().");
  m.def(
      "run_config",
      [](const std::string& robot_path) -> std::optional<std::string> {
        const std::string path = experiment::run_config_of(robot_path);
        return path.empty() ? std::nullopt : std::optional<std::string>(path);
      },
      py::arg("robot_path"),
      "The config a run scored a robot file under: RUN/config.toml for a file at RUN/best/<env>/gen-NNNN.json "
      "(the rule of evovox evaluate, docs/task.md), else None. evaluate(Robot.read(p), env, config=run_config(p)) "
      "gives the fitness the run recorded.");
}
// clang-format on

}  // namespace evovox::python
