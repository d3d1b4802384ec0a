// The gridnav Python module (_gridnav; python/gridnav/__init__.py re-exports it): grids to and
// from numpy, map loading, every planner with its statistics, the smoother, one DWA cycle, and the
// navigator in a scenario, cycle by cycle or as a whole episode with its trace. Each area's
// bindings are in their own file (bindings.hpp).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/version.hpp"

namespace py = pybind11;
using namespace gridnav;

PYBIND11_MODULE(_gridnav, m) {
  m.doc() =
      "gridnav: grid planners (A*, JPS, the paper's improved JPS), B-spline smoothing, DWA and the hybrid "
      "navigator on occupancy grids";
  m.attr("__version__") = kVersion;

  // io::ParseError -> gridnav.ParseError (a ValueError) with file, line and message.
  static py::exception<io::ParseError> parse_error(m, "ParseError", PyExc_ValueError);
  parse_error.attr("__doc__") =
      "A file that cannot be read as its format: a ValueError with file, line (0: none) and message";
  // pybind11's translator type takes the pointer by value.
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::ParseError& e) {
      py::object type = py::reinterpret_borrow<py::object>(parse_error.ptr());
      py::object err = type(e.what());
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("message") = e.message();
      PyErr_SetObject(parse_error.ptr(), err.ptr());
    }
  });

  // The parameter classes first: the other bindings' default arguments are made of them.
  python::bind_params(m);
  python::bind_grids(m);
  python::bind_planning(m);
  python::bind_control(m);
  python::bind_simulation(m);
  python::bind_experiments(m);
  python::bind_paper(m);
}
