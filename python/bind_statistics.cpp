// The report's statistics (report/statistics.h, Boost.Math's distributions) for a researcher's own
// comparisons (docs/python.md, "Statistics"): the same numbers as the report's figures and claims.
#include <cmath>
#include <vector>

#include <pybind11/stl.h>

#include "base/error.h"
#include "module.h"
#include "report/statistics.h"

namespace evovox::python {

namespace {

// Every value finite, or ValueError naming the argument.
const std::vector<double>& finite_values(const std::vector<double>& values, const std::string& what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw InputError(what + "[" + std::to_string(i) + "]: expected a finite number, got " +
                       std::to_string(values[i]));
    }
  }
  return values;
}

py::dict mean_interval(const std::vector<double>& values) {
  const report::MeanInterval m = report::mean_interval(finite_values(values, "evovox.mean_interval: values"));
  py::dict d;
  d["mean"] = m.mean, d["lo"] = m.lo, d["hi"] = m.hi, d["n"] = m.n, d["defined"] = m.defined;
  return d;
}

py::dict mann_whitney(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) throw InputError("evovox.mann_whitney: expected two non-empty samples");
  const report::MannWhitney t =
      report::mann_whitney(finite_values(a, "evovox.mann_whitney: a"), finite_values(b, "evovox.mann_whitney: b"));
  py::dict d;
  d["u"] = t.u, d["p"] = t.p, d["exact"] = t.exact, d["sign"] = t.sign;
  return d;
}

}  // namespace

// clang-format off
void bind_statistics(py::module_& m) {
  m.def("mean_interval", &mean_interval, py::arg("values"),
        "The mean with its 95 % Student t interval, mean +- t(0.975, n-1) sd / sqrt(n), as the report draws it: "
        "a dict of mean, lo, hi, n and defined (False for fewer than 2 values: lo = hi = mean).");
  m.def("mann_whitney", &mann_whitney, py::arg("a"), py::arg("b"),
        "The two-sided Mann-Whitney U test of samples a and b, as the report's claims use it: a dict of u (a's U, "
        "ties counting one half), p, exact (the U distribution enumerated: at most 20 values each, no ties; else "
        "the normal approximation with tie and continuity corrections) and sign (+1: a tends higher, -1: lower).");
}
// clang-format on

}  // namespace evovox::python
