// Scenes and the engine (docs/python.md, "Scenes and simulations"): VXA files in and out, and a
// simulation stepped from Python with its state as numpy arrays.
#include <cmath>
#include <optional>
#include <vector>

#include <pybind11/stl.h>

#include "base/error.h"
#include "base/text.h"
#include "io/vxa_read.h"
#include "io/vxa_write.h"
#include "module.h"
#include "physics/measure.h"
#include "physics/model.h"
#include "physics/step.h"
#include "task/work_limits.h"

namespace evovox::python {

namespace {

// The engine's model and state of one scene. Stepping releases the GIL; a diverged step raises.
class Simulation {
 public:
  explicit Simulation(const physics::SceneDef& scene)
      : duration_(scene.settings.duration), model_(compiled(scene)), state_(physics::make_state(model_)) {}

  void step(long n) {
    if (n < 0) throw InputError("Simulation.step: n: expected a number >= 0, got " + std::to_string(n));
    task::check_step_count(static_cast<double>(n), task::WorkLimits{}, "Simulation.step");
    bool ok = !state_.divergence.diverged();
    {
      py::gil_scoped_release release;
      for (long k = 0; k < n && ok; ++k) ok = physics::step(model_, state_);
    }
    check();
  }
  void run(std::optional<double> seconds) {
    const double t_end = seconds ? state_.t + *seconds : duration_;
    if (seconds && !(*seconds >= 0)) throw InputError("Simulation.run: seconds: expected a number >= 0");
    check_steps(t_end - state_.t, "Simulation.run");
    if (!state_.divergence.diverged()) run_interruptibly([&] { physics::run_until(model_, state_, t_end); });
    check();
  }
  const physics::Model& model() const { return model_; }
  const physics::State& state() const { return state_; }

 private:
  // The limits of `evovox simulate` (task/work_limits.h), before the engine's memory is taken
  // and before every run of steps.
  static physics::Model compiled(const physics::SceneDef& scene) {
    task::WorkEstimate e;
    e.voxels = static_cast<double>(scene.voxels.size());
    task::check_memory(e, task::WorkLimits{}, "evovox.Simulation");
    return physics::compile_model(scene);
  }
  void check_steps(double seconds, const std::string& what) const {
    task::WorkEstimate e;
    e.dt = model_.dt;
    e.duration = seconds;
    task::check_steps(e, task::WorkLimits{}, what);
  }
  void check() const {
    if (state_.divergence.diverged()) throw DivergedError(physics::divergence_message(state_.divergence));
  }
  double duration_;
  physics::Model model_;
  physics::State state_;
};

// Rows of `n` 3-vectors as an (n, 3) float64 array.
template <class Get>
py::array_t<double> rows(int n, Get get) {
  py::array_t<double> out({n, 3});
  auto a = out.mutable_unchecked<2>();
  for (int i = 0; i < n; ++i) {
    const physics::Vec3 v = get(i);
    a(i, 0) = v.x, a(i, 1) = v.y, a(i, 2) = v.z;
  }
  return out;
}

physics::SceneDef read_scene(const std::string& path, const std::vector<std::string>& vxd) {
  std::vector<std::string> warnings;
  physics::SceneDef scene = io::read_vxa(path, vxd, &warnings);
  for (const std::string& w : warnings) PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1);
  return scene;
}

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
void bind_scene_class(py::module_& m) {
  py::class_<physics::SceneDef>(m, "Scene",
                                "A scene: voxels, materials and the engine's settings (docs/vxa.md). Made by "
                                "read_vxa() or Robot.to_scene(); simulated by Simulation.")
      .def("write_vxa", [](const physics::SceneDef& s, const std::string& path) { io::write_vxa(s, path); },
           py::arg("path"), "Write the scene as a VXA file (atomically) that read_vxa reads back to the same scene.")
      .def("__len__", [](const physics::SceneDef& s) { return s.voxels.size(); }, "The number of voxels.")
      .def_property_readonly("lattice", [](const physics::SceneDef& s) { return s.lattice; },
                             "Cells of the lattice along x, y, z.")
      .def_property_readonly("materials", [](const physics::SceneDef& s) {
            std::vector<std::string> names;
            for (const physics::Material& mat : s.materials) names.push_back(mat.name);
            return names;
          }, "The material names, in palette order.")
      .def_property(
          "duration", [](const physics::SceneDef& s) { return s.settings.duration; },
          [](physics::SceneDef& s, double v) {
            if (!(std::isfinite(v) && v >= 0))
              throw InputError("Scene.duration: expected a finite number >= 0, got " + format_double(v));
            s.settings.duration = v;
          },
          "Simulated seconds of the scene's stop condition: what Simulation.run() runs to.")
      .def_property(
          "dt_frac", [](const physics::SceneDef& s) { return s.settings.dt_frac; },
          [](physics::SceneDef& s, double v) { s.settings.dt_frac = v; },
          "The step as a fraction of the recommended step (checked when a Simulation compiles it).");
  m.def("read_vxa", &read_scene, py::arg("path"), py::arg("vxd") = std::vector<std::string>{},
        "Read a VXA scene, with VXD files overlaid in order (docs/vxa.md). Bad input raises ValueError naming "
        "the file and element; non-fatal findings are UserWarnings.");
}
// clang-format on

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
void bind_simulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation",
                         "The engine on one scene (docs/engine.md): step it, read its state as numpy arrays. "
                         "A diverged step raises DivergedError with the step, time and reason.")
      .def(py::init<const physics::SceneDef&>(), py::arg("scene"))
      .def("step", &Simulation::step, py::arg("n") = 1, "Advance n steps of dt (the GIL is released).")
      .def("run", &Simulation::run, py::arg("seconds") = py::none(),
           "Advance by `seconds` of simulated time (at least), or with none to the scene's duration.")
      .def_property_readonly("t", [](const Simulation& s) { return s.state().t; }, "Simulated time, s.")
      .def_property_readonly("dt", [](const Simulation& s) { return s.model().dt; }, "The fixed step, s.")
      .def_property_readonly("steps", [](const Simulation& s) { return s.state().step; }, "Steps taken.")
      .def_property_readonly("voxels", [](const Simulation& s) { return s.model().n_voxels; }, "Voxels simulated.")
      .def_property_readonly("positions", [](const Simulation& s) {
            return rows(s.model().n_voxels, [&](int i) { return physics::Vec3(s.state().position[i]); });
          }, "Voxel centres as an (n, 3) float64 array, m (a copy), in the scene's voxel order.")
      .def_property_readonly("velocities", [](const Simulation& s) {
            const physics::State& st = s.state();
            return rows(s.model().n_voxels,
                        [&](int i) { return physics::Vec3(st.lin_mom[i]) * s.model().inv_mass[i]; });
          }, "Voxel velocities (momentum / mass) as an (n, 3) float64 array, m/s (a copy).")
      .def_property_readonly("body_centres", [](const Simulation& s) {
            const std::vector<physics::Vec3> c = physics::body_centres(s.model(), s.state());
            return rows(static_cast<int>(c.size()), [&](int i) { return c[i]; });
          }, "Mass-weighted centre of each body (connected voxels) as a (bodies, 3) float64 array, m.")
      .def_property_readonly("body_labels", [](const Simulation& s) { return s.model().body_label; },
                             "Each body's name: its lowest global voxel index x + X*y + X*Y*z (as --record).");
}
// clang-format on

}  // namespace

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
void bind_scene(py::module_& m) {
  bind_scene_class(m);
  bind_simulation(m);
}
// clang-format on

}  // namespace evovox::python
