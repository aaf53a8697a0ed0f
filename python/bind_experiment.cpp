// Experiments and reports (docs/python.md, "Experiments"): what `evovox evolve` and `evovox
// report` run, from the same library calls, with the GIL released while they run.
#include <cmath>
#include <optional>
#include <vector>

#include <pybind11/stl.h>

#include "base/error.h"
#include "base/text.h"
#include "experiment/experiment.h"
#include "experiment/launch.h"
#include "module.h"
#include "report/report.h"

namespace evovox::python {

namespace {

// `set` as --set KEY=VALUE overrides, in the dict's order; `call` names the function in messages.
std::vector<std::string> overrides_of(const py::dict& set, const std::string& call) {
  std::vector<std::string> out;
  for (const auto& [k, v] : set) {
    const std::string key = py::str(k);
    // KEY=VALUE is split at its first '=': one in the key would move the split (docs/python.md).
    if (key.find('=') != std::string::npos)
      throw InputError(call + ": set: '" + key + "' is not a key ('=' is no part of a key name)");
    out.push_back(key + "=" + settings_text(v, call + ": set", key));
  }
  return out;
}

// A duration as --stop-after takes it: a text ("2h30m"), or a number of seconds; `what` names the
// argument in the message of a bad one.
double seconds_of(const py::object& v, const std::string& what) {
  if (py::isinstance<py::str>(v)) return experiment::stop_after_seconds(v.cast<std::string>(), what);
  if (!py::isinstance<py::bool_>(v) && (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v))) {
    return experiment::stop_after_seconds(v.cast<double>(), py::repr(v), what);
  }
  throw InputError(what + ": expected a duration such as '2h30m' or a number of seconds, got a " +
                   std::string(py::str(v.get_type().attr("__name__"))));
}

py::dict evolve(const std::optional<std::string>& config, const std::optional<std::string>& out, const py::dict& set,
                int threads, bool resume, const py::object& stop_after) {
  check_threads(threads, "evovox.evolve");
  const experiment::NamedConfig named =
      experiment::load_config_or_quick(config.value_or(""), overrides_of(set, "evovox.evolve"));
  experiment::check_evaluation_work(named.config, threads, task::WorkLimits{});
  experiment::ExperimentOptions options;
  options.out = out.value_or("results/" + named.name);
  options.threads = threads;
  options.resume = resume;
  options.progress = 0;  // plain lines: a notebook is no terminal
  options.stop_after = stop_after.is_none() ? 0.0 : seconds_of(stop_after, "evovox.evolve: stop_after");
  options.names = {"resume=True", "out=", "stop_after="};  // the messages name this function's arguments
  experiment::ExperimentSummary s;
  run_interruptibly([&] { s = experiment::run_experiment(named.config, options); });
  py::dict d;
  d["out"] = options.out;
  d["runs_computed"] = s.runs_computed;
  d["runs_resumed"] = s.runs_resumed;
  d["runs_complete"] = s.runs_complete;
  d["generations_computed"] = s.generations_computed;
  d["runs_incomplete"] = s.runs_incomplete;
  d["complete"] = s.runs_incomplete == 0;
  d["wall_s"] = s.wall_s;
  return d;
}

// `evovox evolve --config C --set K=V... --print-config`: every key of the experiment, as TOML.
std::string resolved_config(const std::optional<std::string>& config, const py::dict& set) {
  return experiment::resolved_toml(
      experiment::load_config_or_quick(config.value_or(""), overrides_of(set, "evovox.resolved_config")).config);
}

// For a script's own time limit (scripts/evolve_variants.py's --stop-after), read as evolve's.
double duration_seconds(const py::object& duration) { return seconds_of(duration, "evovox.duration_seconds"); }

py::dict report(const std::string& folder, const std::vector<std::string>& replays, bool record,
                std::optional<double> multi_target_duration, std::optional<int> up_to) {
  report::ReportOptions options;
  options.replays = replays;
  options.record = record;
  if (up_to) {
    if (*up_to < 0)  // as the CLI's --up-to
      throw InputError("evovox.report: up_to: expected a whole number >= 0, got " + std::to_string(*up_to));
    options.up_to = static_cast<int>(*up_to);
  }
  if (multi_target_duration) {
    const double v = *multi_target_duration;
    if (!(std::isfinite(v) && v >= 0))  // as the CLI's --multi-target-duration
      throw InputError("evovox.report: multi_target_duration: expected a finite number >= 0, got " + format_double(v));
    options.multi_target_duration = v;
  }
  report::ReportFiles r;
  run_interruptibly([&] { r = report::make_report(folder, options); });
  py::dict d;
  d["dir"] = r.dir;
  d["files"] = r.files;
  d["missing"] = r.missing;
  d["warnings"] = r.warnings;
  return d;
}

}  // namespace

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
void bind_experiment(py::module_& m) {
  m.def("evolve", &evolve, py::arg("config") = py::none(), py::arg("out") = py::none(), py::arg("set") = py::dict(),
        py::arg("threads") = 0, py::arg("resume") = false, py::arg("stop_after") = py::none(),
        "Run an experiment, as `evovox evolve --config CONFIG --out OUT --set KEY=VALUE... --threads N`: no config "
        "is the quick one, no out is results/<config name>. `set` maps config keys (docs/evolve.md) to values, "
        "e.g. {'evolution.generations': 3, 'experiment.conditions': ['ground']}; a bad key or value raises "
        "ValueError with the CLI's message. stop_after ('2h30m', '90m', or seconds) is --stop-after: past it every "
        "run stops at its next generation boundary, checkpointed, and complete is False (resume=True continues). "
        "Progress is printed to stdout, one line per generation. Returns the summary: out, runs_computed, "
        "runs_resumed, runs_complete, generations_computed, runs_incomplete, complete, wall_s.");
  m.def("resolved_config", &resolved_config, py::arg("config") = py::none(), py::arg("set") = py::dict(),
        "The resolved config of evolve(config, set=set), every key with the settings applied, as the TOML text "
        "`evovox evolve --config CONFIG --set KEY=VALUE... --print-config` prints; runs nothing. A bad key or value "
        "raises ValueError with the CLI's message.");
  m.def("duration_seconds", &duration_seconds, py::arg("duration"),
        "The seconds of a duration as evolve's stop_after and `evovox evolve --stop-after` take it: '2h30m', '90m', "
        "'600s', or a number of seconds; a bad one raises ValueError with the CLI's message.");
  m.def("report", &report, py::arg("folder"), py::arg("replays") = std::vector<std::string>{},
        py::arg("record") = true, py::arg("multi_target_duration") = py::none(), py::arg("up_to") = py::none(),
        "Write the report of a results folder, as `evovox report FOLDER` (docs/report.md); record=False is "
        "--no-replays, up_to=N is --up-to N (the results as they stood at generation N). Returns dir, files, "
        "missing and warnings.");
}
// clang-format on

}  // namespace evovox::python
