// manipopt._manipopt: the C++ half of the Python package (python/manipopt/ is the other).
#include <pybind11/pybind11.h>

#include <manipopt/core/error.h>
#include <manipopt/core/version.h>
#include <manipopt/solver/backend_logging.h>
#include <manipopt/solver/planner.h>

#include "bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_manipopt, m) {
  m.doc() = "manipopt's C++ core; use the manipopt package, not this module.";
  // Ceres' glog lines would otherwise reach the user's stderr (the CLI silences them too).
  manipopt::SilenceBackendLogging();
  m.attr("__version__") = manipopt::Version();

  // manipopt.Error: a ValueError with the CLI's one-line message and its parts as attributes.
  // Leaked on purpose: a static py::object would be released after the interpreter is gone.
  static auto* error = new py::exception<manipopt::Error>(m, "Error", PyExc_ValueError);
  error->doc() =
      "Bad input: a ValueError whose text is the CLI's one-line message "
      "\"file:line: key: message\"; also .message, .file, .key and .line.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const manipopt::Error& e) {
      py::object instance = py::handle(error->ptr())(e.what());
      instance.attr("message") = e.message();
      instance.attr("file") = e.file();
      instance.attr("key") = e.key();
      instance.attr("line") = e.line();
      PyErr_SetObject(error->ptr(), instance.ptr());
    }
  });

  manipopt::python::BindRobot(m);
  manipopt::python::BindPlanning(m);
  manipopt::python::BindBench(m);
}
