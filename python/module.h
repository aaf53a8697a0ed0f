// The Python module `evovox` (docs/python.md): bindings of the C++ library, one file per area.
// Each bind_* adds its classes and functions to the module; none holds logic of its own beyond
// converting between Python and the library's types.
#pragma once
#include <functional>
#include <stdexcept>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include "develop/cppn.h"
#include "develop/genome.h"
#include "physics/environment.h"
#include "task/scenario.h"

namespace evovox::python {

namespace py = pybind11;

// A simulation diverged: raised as evovox.DivergedError (a RuntimeError) with the engine's reason.
struct DivergedError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// evovox.Genome: the weights in a struct of their own, as pybind11/stl.h converts a bare std::array
// to a list.
struct Genome {
  develop::Genome weights;
};
// evovox.Cppn: the genes of the CPPN encoding (develop/cppn.h), likewise.
struct Cppn {
  develop::CppnGenome genes;
};

void bind_scene(py::module_& m);       // Scene, read_vxa, Simulation (bind_scene.cpp)
void bind_robot(py::module_& m);       // Genome, Cppn, random_genome, develop, Robot (bind_robot.cpp)
void bind_evaluate(py::module_& m);    // Result, evaluate, evaluate_many (bind_evaluate.cpp)
void bind_experiment(py::module_& m);  // evolve, report (bind_experiment.cpp)
void bind_statistics(py::module_& m);  // mean_interval, mann_whitney (bind_statistics.cpp)

// Runs work() in the library, the GIL released, on a thread of its own, while the calling thread
// takes the GIL every 50 ms to run Python's signal handlers (PyErr_CheckSignals): Ctrl-C raises
// KeyboardInterrupt within about a second instead of at the end. The interrupt sets the library's
// cancel flag (base/cancel.h), the work unwinds from its next check as from an error (locks
// released, an evolution's generation in progress abandoned, its checkpoint the previous one), and
// KeyboardInterrupt is raised once it has (interruptible.cpp). An error of work() is rethrown.
void run_interruptibly(const std::function<void()>& work);

// Keyword settings as the table a TOML file would give (settings.cpp): bool, int, float, str,
// lists of them and dicts (a [section]) map to their TOML kinds, so the key tables read them with
// the file's checks and messages. Another type is an InputError naming `source` and the key.
toml::table settings_table(const py::dict& settings, const std::string& source);
// One value as TOML text, for a KEY=VALUE override (evolve's `set`).
std::string settings_text(const py::handle& value, const std::string& source, const std::string& key);

// A threads= argument: 0 (every hardware thread) or a count, as the CLI's --threads; else an
// InputError naming `source`.
void check_threads(int threads, const std::string& source);

// The task config of keyword task settings over a scenario ("paper", "multi-target" or a .toml
// file), read by the scenario file's key table (task/task_keys.h); `source` names the call.
task::TaskConfig task_config(const py::dict& settings, const std::string& scenario, const std::string& source);
// The same over the task `base` (a config file's, read over a scenario).
task::TaskConfig task_config(const py::dict& settings, const task::TaskConfig& base, const std::string& source);
// An environment preset by name ("ground", "water"), as --env, with `settings` (the keys of an
// [environment.<env>] section: gravity=False, global_damper="viscosity", ...) over it, read by the
// environment's key table (task/task_keys.h); `source` names the call.
physics::Environment environment(const std::string& name, const py::dict& settings = {},
                                 const std::string& source = "env");
// The same over the environment `base` (a config file's [environment.<env>]).
physics::Environment environment(const physics::Environment& base, const py::dict& settings, const std::string& source);

}  // namespace evovox::python
