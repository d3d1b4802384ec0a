#pragma once
// The pieces of the gridnav Python module (_gridnav): each bind_* adds one area's classes and
// functions; the helpers convert between numpy arrays and the library's types.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "gridnav/core/types.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/smooth/smoother.hpp"

namespace gridnav::python {

namespace py = pybind11;

using Cells = py::array_t<int32_t>;

/// A (n, 2) int32 array of cells.
Cells cells_array(const std::vector<Cell>& cells);
/// Cells from any (n, 2) integer sequence or array; ValueError naming `what` otherwise.
std::vector<Cell> cells_from(const py::object& obj, const char* what);
/// A (n, 2) float array of points [m].
py::array_t<double> points_array(const std::vector<Point2D>& points);
/// Points from any (n, 2) number sequence or array.
std::vector<Point2D> points_from(const py::object& obj, const char* what);

/// Smoothed path samples as an (n, 5) float array: x [m], y [m], yaw [rad], s [m], curvature [1/m].
py::array_t<double> samples_array(const std::vector<smooth::PathSample>& samples);

template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
  py::array_t<T> out(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

inline Point2D point_of(std::pair<double, double> p) { return {p.first, p.second}; }
inline py::tuple tuple_of(Point2D p) { return py::make_tuple(p.x, p.y); }

/// For a long call with the GIL released: every `cycles` calls, take the GIL and let Python run
/// its signal handlers; KeyboardInterrupt (or any exception they raise) then propagates out.
std::function<void()> check_signals_every(int cycles);

/// bijps's turn_penalty [cells]: ValueError unless finite and >= 0.
void set_turn_penalty(plan::PlannerOptions& o, double v);

void bind_params(py::module_& m);    // PlannerOptions, RobotParams, DwaParams, TrackerParams, NavigatorParams
void bind_grids(py::module_& m);     // Grid, inflation, DistanceField, maps, .scen queries
void bind_planning(py::module_& m);  // PlanResult, Planner, path_length, smoothing
void bind_control(py::module_& m);   // RobotParams, DwaParams, MovingObstacle, DwaPlanner
void bind_experiments(py::module_& m);  // BARN data, worlds, robot and score; the suites' navigator
void bind_simulation(py::module_& m);   // Mover, Scenario, Navigator, episodes
void bind_paper(py::module_& m);        // Moving AI tallies, the paper's map tables and dynamic runs

}  // namespace gridnav::python
