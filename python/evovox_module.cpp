// `import evovox` (docs/python.md): the module, its exceptions and its version. The library's error
// types become Python's: InputError -> ValueError (the message the CLI prints), OutputError,
// ResourceError (a thread the system refused) and a path the file system refused -> OSError;
// divergence in Simulation -> evovox.DivergedError, a RuntimeError.
#include <filesystem>

#include "base/error.h"
#include "io/temp_files.h"
#include "module.h"

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
PYBIND11_MODULE(evovox, m) {
  namespace py = pybind11;
  using namespace evovox::python;
  m.doc() = "evovox: grow, simulate, score and evolve soft robots (docs/python.md).";
  py::register_exception<DivergedError>(m, "DivergedError", PyExc_RuntimeError);
  // Translators run newest first; what this one does not catch goes on to the next.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const evovox::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const evovox::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::filesystem::filesystem_error& e) {  // a path the file system refused, as the CLI's status 3
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const evovox::ResourceError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  // SIGTERM and SIGHUP, left at their default by Python, remove the locks and temporary files in
  // flight as in the CLI; Python's own SIGINT (KeyboardInterrupt) is left to Python.
  evovox::io::remove_temp_files_on_signals();
  bind_scene(m);
  bind_robot(m);
  bind_evaluate(m);
  bind_experiment(m);
  bind_statistics(m);
  m.attr("__version__") = EVOVOX_VERSION;
}
// clang-format on
